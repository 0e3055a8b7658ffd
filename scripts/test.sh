#!/usr/bin/env bash
# The whole test suite, as README.md gives it: installs the pinned SUMO if needed (into .venv/),
# the Python example clients' packages, then builds once (with the wgpu backend) and runs every
# test of the workspace. Tests that need SUMO fail, never skip,
# when it is missing.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
SUMO_HOME="$(scripts/install-sumo.sh)"
export SUMO_HOME
# The Python example clients' packages (tests/integration/examples.rs runs them), into the same .venv/.
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r client/python/requirements.txt
# With the wgpu backend, whose test runs on any Vulkan driver (CI: Mesa's lavapipe), and with
# training (the `train` feature), whose tests train small models.
cargo test --workspace --locked --features maip/wgpu,maip/train "$@"
