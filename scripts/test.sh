#!/usr/bin/env bash
# Runs every test of railcosim on a fresh machine (Rust, gcc and Python 3.11 with pip are enough):
# makes .venv with FMPy and pythonfmu from PyPI if it is missing, then runs the whole workspace's
# tests in release mode (the numerics are heavy in debug builds).
set -euo pipefail
cd "$(dirname "$0")/.."

if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c 'import fmpy, pythonfmu' 2>/dev/null; then
  python3 -m venv .venv
  .venv/bin/python -m pip install --quiet --upgrade pip
  .venv/bin/python -m pip install --quiet -r scripts/requirements.txt
fi
export RAILCOSIM_PYTHON="$PWD/.venv/bin/python"

cargo test --workspace --release --no-fail-fast "$@"
