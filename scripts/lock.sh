#!/usr/bin/env bash
# Refreshes the lock files from pyproject.toml (the one command to run after changing a dependency):
#   requirements/test.txt   every dependency of the test command (the package, its test and ros extras)
#   requirements/demo.txt   what the demo imports (requirements/demo.in), at test.txt's versions
#   requirements/uv.txt     the installer alone (pip bootstraps it from here; the other two pin it too)
# Exact versions with hashes, for Linux x86_64 and CPython 3.11 (the platform the quickstart supports).
# Needs uv on PATH or in .venv/bin, and the CPU torch wheel reachable (pip's find-links folder, or
# CLARIFY_BT_FIND_LINKS=DIR). scripts/check_lock.py, run by the test command, says when they are stale.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
uv="$(command -v uv || true)"
[ -n "$uv" ] || uv=".venv/bin/uv"
[ -x "$uv" ] || { echo "lock: uv is needed (scripts/quickstart.sh test installs it in .venv)" >&2; exit 2; }
find_links="${CLARIFY_BT_FIND_LINKS:-$(pip config get global.find-links 2>/dev/null || true)}"
target=(--generate-hashes --python-version 3.11 --python-platform x86_64-manylinux_2_28 --no-header
        --override requirements/torch-cpu.txt)
for dir in $find_links; do target+=(--find-links "$dir"); done
header() { printf '# Locked by scripts/lock.sh from %s; do not edit by hand.\n' "$1"; }
compile() {  # OUT SOURCE... [OPTIONS]
  local out="$1"; shift
  local tmp; tmp="$(mktemp "$out.XXXXXX")"
  { header "$*"; "$uv" pip compile -q "$@" "${target[@]}"; } > "$tmp"
  mv "$tmp" "$out"
}
compile requirements/test.txt pyproject.toml requirements/build.in requirements/uv.in --extra test --extra ros
compile requirements/demo.txt requirements/demo.in requirements/build.in requirements/uv.in --constraint requirements/test.txt
compile requirements/uv.txt requirements/uv.in --constraint requirements/test.txt
echo "lock: wrote requirements/test.txt, demo.txt, uv.txt" >&2
