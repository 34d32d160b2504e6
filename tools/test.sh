#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine: install dependencies, build, run every test
# (GPU tests on lavapipe with the Vulkan validation layers on; windowed tests under Xvfb), then
# the same suite under AddressSanitizer and UndefinedBehaviorSanitizer with a short run of each
# fuzz target (tools/sanitize.sh; VANTAGE_SANITIZE=0 skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
ctest --test-dir build --output-on-failure -j "${VANTAGE_JOBS:-2}"
if [ "${VANTAGE_SANITIZE:-1}" != 0 ]; then
  bash tools/sanitize.sh
fi
