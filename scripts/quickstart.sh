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
apt_packages=(espeak-ng libespeak-ng1 libportaudio2 graphviz)
# The tests also open PyBullet's window on a virtual display and play a person's mouse and keys.
test_apt_packages=(xvfb xdotool libgl1-mesa-dri libglx-mesa0)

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

install_venv() {
  local stamp="$venv/.clarify-bt-installed"
  local want
  want="$(sha256sum pyproject.toml | cut -c1-16) $extras"
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] && "$venv/bin/python" -c "import agent, bt, core, ros, sim, speech, vision, pybullet" 2>/dev/null; then
    return 0
  fi
  if [ ! -x "$venv/bin/python" ]; then
    say "creating the virtual environment in $venv"
    "$python" -m venv "$venv"
  fi
  say "installing clarify-bt and its dependencies (a few minutes the first time)"
  "$venv/bin/python" -m pip install -q --upgrade pip
  # The CPU build of torch first, pinned, so no resolver pulls a multi-GB CUDA build.
  "$venv/bin/python" -m pip install -q "torch==2.13.0"
  "$venv/bin/python" -m pip install -q -e ".[$extras]"
  echo "$want" > "$stamp"
}

cmd="${1:-}"
[ $# -gt 0 ] && shift
case "$cmd" in
  demo|test) ;;
  *) echo "usage: scripts/quickstart.sh demo|test [ARGS...]" >&2; exit 2 ;;
esac

# The tests also run the ROS 2 nodes (the "ros" extra: ROS 2 Jazzy wheels, docs/ros2.md).
extras="test"
[ "$cmd" = test ] && { apt_packages+=("${test_apt_packages[@]}"); extras="test,ros"; }
install_apt
install_venv
export HF_HUB_OFFLINE=1 TRANSFORMERS_OFFLINE=1

if [ "$cmd" = demo ]; then
  exec "$venv/bin/clarify-bt" demo "$@"
fi
# The architecture's import rules and the lint (pyproject.toml), then every test but the window ones in one
# pytest-xdist session (the longest first, tests/conftest.py), then the window ones alone.
say "checking the import contracts (lint-imports)"
"$venv/bin/lint-imports" --no-cache
say "linting (ruff check, rules in pyproject.toml)"
"$venv/bin/ruff" check .
say "type checking (mypy: strict for core/ and agent/disambiguation/)"
"$venv/bin/mypy"
# One worker more than cores: many end-to-end tests wait on the wall clock (a person speaking through ALSA,
# ROS discovery and link timeouts), and the spare worker fills that time (2 cores: 536 s against 559 s).
jobs="${CLARIFY_BT_TEST_JOBS:-$(( $(nproc) + 1 ))}"
say "the tests, fast and slow, on $jobs workers (plain pytest runs the fast ones only: -m 'not slow')"
"$venv/bin/python" -m pytest -n "$jobs" --dist loadgroup -m "not window" -q "$@"
# PyBullet's window tests played by xdotool (marker "window": those using the xvfb fixture) run alone, so the
# window keeps its frame rate: beside other workers the lead-through's key taps were missed. The window tests
# on simulated time (a scripted lead-through, the watched demo: slower beside others, the same run) go above.
say "the tests in PyBullet's window, alone"
"$venv/bin/python" -m pytest -m window -q "$@" || { rc=$?; [ $rc -eq 5 ] && exit 0; exit $rc; }
