#!/usr/bin/env bash
# The Python module `inescapable` (issue 13): build it with pip (maturin,
# release) into a fresh virtual environment and run its pytest suite, which
# compares results with the `ics` binary built from the same workspace.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
# Reuse the workspace's target folder for both the CLI and the extension.
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$root/target}"
export CARGO_TERM_COLOR=never
cargo build --release -p ics-cli
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 -m venv "$work/venv"
py="$work/venv/bin/python"
"$py" -m pip install --quiet --disable-pip-version-check ./crates/ics-py numpy pytest
cd "$root/crates/ics-py/tests"
ICS_BIN="$CARGO_TARGET_DIR/release/ics" "$py" -m pytest -q -p no:cacheprovider .
