#!/usr/bin/env bash
# The whole test suite, as README.md gives it: installs the pinned SUMO if needed (into .venv/),
# then builds once and runs every test of the workspace. Tests that need SUMO fail, never skip,
# when it is missing.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
SUMO_HOME="$(scripts/install-sumo.sh)"
export SUMO_HOME
cargo test --workspace --locked "$@"
