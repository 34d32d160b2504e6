#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (clang) into
# ./build-sanitize, with the libFuzzer targets: every test under the sanitizers (LeakSanitizer
# included), then each fuzz target for VANTAGE_FUZZ_SECONDS (30 by default). tools/test.sh runs
# it after the normal suite.
set -euo pipefail
cd "$(dirname "$0")/.."
here=$(pwd)
# -O1 and line tables only: the build is most of the time on two cores.
CC=clang CXX=clang++ cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DVANTAGE_SANITIZE=ON -DVANTAGE_FUZZ=ON -DVANTAGE_FUZZ_SECONDS="${VANTAGE_FUZZ_SECONDS:-30}" >/dev/null
cmake --build build-sanitize -j "${VANTAGE_JOBS:-2}"
# Leaks inside the Vulkan driver, the validation layers and X are theirs (tests/sanitize/lsan.supp).
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1
export LSAN_OPTIONS=suppressions=$here/tests/sanitize/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$here/tests/sanitize/ubsan.supp
ctest --test-dir build-sanitize --output-on-failure -j "${VANTAGE_JOBS:-2}" -LE fuzz
ctest --test-dir build-sanitize --output-on-failure -j "${VANTAGE_JOBS:-2}" -L fuzz
