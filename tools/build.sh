#!/usr/bin/env bash
# Configures and builds Vantage into ./build (Release with debug info, warnings as errors).
# Two parallel jobs: the reference machine has two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVANTAGE_WERROR=ON >/dev/null
cmake --build build -j "${VANTAGE_JOBS:-2}"
