#!/usr/bin/env bash
# Sets up whatever is missing (apt packages, a virtual environment, the package), then runs
#   scripts/quickstart.sh demo [ARGS...]   the demo on the embedded defaults
#   scripts/quickstart.sh test [ARGS...]   the whole test suite (then the tests in PyBullet's window, alone)
# Safe to run again: each step is skipped when already done.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
venv="${CLARIFY_BT_VENV:-$here/.venv}"
python="${PYTHON:-python3}"
# The demo speaks through pyttsx3, which loads espeak-ng's library; nothing else of apt's.
apt_packages=(libespeak-ng1)
# The tests also use the microphone path (PortAudio on ALSA files), graphviz's renderer, espeak-ng's command,
# and open PyBullet's window on a virtual display to play a person's mouse and keys.
test_apt_packages=(espeak-ng libportaudio2 graphviz xvfb xdotool libgl1-mesa-dri libglx-mesa0)

say() { printf 'quickstart: %s\n' "$*" >&2; }

install_apt() {
  local missing=()
  for pkg in "${apt_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
      say "missing system packages: ${missing[*]} (install them as root: apt-get install -y ${missing[*]})"; return 1
    fi
  fi
  say "installing system packages: ${missing[*]}"
  $sudo apt-get update -q >/dev/null
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${missing[@]}" >/dev/null
}

# Installs only from the lock files (requirements/, made by scripts/lock.sh): exact versions with hashes,
# the same on every machine. The demo installs requirements/demo.txt, a subset of test.txt at the same
# versions, so a venv made for the tests serves the demo unchanged.
install_venv() {
  local lock="requirements/$cmd.txt" stamp="$venv/.clarify-bt-installed"
  local want
  want="$cmd $(cat requirements/uv.txt "$lock" pyproject.toml | sha256sum | cut -c1-16)"
  if [ -f "$stamp" ] && "$venv/bin/python" -c "import agent, bt, core, ros, sim, speech, vision" 2>/dev/null; then
    local have; have="$(cat "$stamp")"
    [ "$have" = "$want" ] && return 0
    # A venv made for test.txt already holds demo.txt's pins.
    [ "$cmd" = demo ] && [ "${have%% *}" = test ] \
      && [ "${have#* }" = "$(cat requirements/uv.txt requirements/test.txt pyproject.toml | sha256sum | cut -c1-16)" ] && return 0
  fi
  if [ ! -x "$venv/bin/python" ]; then
    say "creating the virtual environment in $venv"
    "$python" -m venv "$venv"
  fi
  say "installing clarify-bt and its locked dependencies ($lock)"
  if [ ! -x "$venv/bin/uv" ]; then
    "$venv/bin/python" -m pip install -q --no-deps --require-hashes -r requirements/uv.txt 2> >(grep -v "is ignored: it is neither" >&2)
  fi
  # torch's CPU build is not on PyPI: it comes from pip's configured wheel folder, or CLARIFY_BT_FIND_LINKS.
  local find_links=() dir
  for dir in ${CLARIFY_BT_FIND_LINKS:-$("$venv/bin/python" -m pip config get global.find-links 2>/dev/null || true)}; do
    find_links+=(--find-links "$dir")
  done
  local uv=("$venv/bin/uv" pip) compile=()
  # The tests start hundreds of Python processes (the CLI, the ROS nodes, the workers), each importing numpy,
  # PyBullet, torch: with the bytecode compiled once here, none compiles its imports again (where
  # PYTHONDONTWRITEBYTECODE is set, every one did: seconds of CPU a process). The demo starts one, and compiles
  # only what it imports.
  [ "$cmd" = test ] && compile=(--compile-bytecode)
  # install, not sync: the ROS 2 wheels carry an egg-info for each Python package inside them
  # (sensor_msgs-5.3.6-py3.11.egg-info), which sync takes for a package the lock does not name and
  # uninstalls, deleting the package's files; a venv synced twice could no longer import rclpy.
  "${uv[@]}" install -q --python "$venv/bin/python" --require-hashes "${compile[@]}" "${find_links[@]}" -r "$lock"
  "${uv[@]}" install -q --python "$venv/bin/python" --no-deps --no-build-isolation -e .
  echo "$want" > "$stamp"
}

cmd="${1:-}"
[ $# -gt 0 ] && shift
case "$cmd" in
  demo|test) ;;
  *) echo "usage: scripts/quickstart.sh demo|test [ARGS...]" >&2; exit 2 ;;
esac

# The tests also run the ROS 2 nodes (the "ros" extra, locked in test.txt: ROS 2 Jazzy wheels, docs/ros2.md).
[ "$cmd" = test ] && apt_packages+=("${test_apt_packages[@]}")
install_apt
install_venv
say "set up in ${SECONDS} s"
export HF_HUB_OFFLINE=1 TRANSFORMERS_OFFLINE=1

if [ "$cmd" = demo ]; then
  exec "$venv/bin/clarify-bt" demo "$@"
fi
# The architecture's import rules and the lint (pyproject.toml), then every test but the window ones in one
# pytest-xdist session (the longest first, tests/conftest.py), then the window ones alone.
checks_from=$SECONDS
# The checkout's own modules, compiled once for all the test processes (see install_venv); a file changed later
# is compiled again by the process that imports it.
"$venv/bin/python" -m compileall -q -j 0 agent bt core ros sim speech vision bench scripts tests >/dev/null
say "checking that the lock files agree with pyproject.toml (scripts/check_lock.py)"
"$venv/bin/python" scripts/check_lock.py
say "checking the import contracts (lint-imports)"
"$venv/bin/lint-imports" --no-cache
say "linting (ruff check, rules in pyproject.toml)"
"$venv/bin/ruff" check .
say "type checking (mypy: strict for core/ and agent/disambiguation/)"
"$venv/bin/mypy"
# One worker more than cores: many end-to-end tests wait on the wall clock (a person speaking through ALSA,
# ROS discovery and link timeouts), and the spare worker fills that time (2 cores: 536 s against 559 s).
jobs="${CLARIFY_BT_TEST_JOBS:-$(( $(nproc) + 1 ))}"
# One thread for each library's own pool (OpenBLAS under numpy, OpenMP under torch and CTranslate2) in every
# test process: the workers are the parallelism, and a pool's threads beside them only spin and contend (the
# speech tests took 66 s against 60 s with one). A value already set is kept.
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}" \
  MKL_NUM_THREADS="${MKL_NUM_THREADS:-1}"
say "the checks took $(( SECONDS - checks_from )) s"
say "the tests, fast and slow, on $jobs workers (plain pytest runs the fast ones only: -m 'not slow')"
"$venv/bin/python" -m pytest -n "$jobs" --dist loadgroup -m "not window" -q "$@"
# PyBullet's window tests played by xdotool (marker "window": those using the xvfb fixture) run alone, so the
# window keeps its frame rate: beside other workers the lead-through's key taps were missed. The window tests
# on simulated time (a scripted lead-through, the watched demo: slower beside others, the same run) go above.
say "the tests in PyBullet's window, alone"
"$venv/bin/python" -m pytest -m window -q "$@" || { rc=$?; [ $rc -eq 5 ] || exit $rc; }
# The figure the README states: checks and tests, without the setup above.
say "the test command took $(( SECONDS - checks_from )) s after the setup (${SECONDS} s in all)"
