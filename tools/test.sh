#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine: install dependencies, build, run every test
# (GPU tests on lavapipe with the Vulkan validation layers on; windowed tests under Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
ctest --test-dir build --output-on-failure -j "${VANTAGE_JOBS:-2}"
