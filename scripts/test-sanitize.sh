#!/usr/bin/env bash
# The default suite (label "unit") built with AddressSanitizer + UBSan (-DSPHFRAC_SANITIZE=ON) in
# build-asan: memory errors, leaks and undefined behaviour abort the test that caused them.
# Only the test binaries and the CLI they call are built. About twice the normal build and test time.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${SANITIZE_BUILD_DIR:-build-asan}
mkdir -p "$BUILD_DIR"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPHFRAC_SANITIZE=ON ${CMAKE_ARGS:-} \
  > "$BUILD_DIR.configure.log" 2>&1 || { cat "$BUILD_DIR.configure.log"; exit 1; }
cmake --build "$BUILD_DIR" -j"$(nproc)" --target sphfrac_tests sphfrac sphfrac_parallel_tests
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp}
ctest --test-dir "$BUILD_DIR" -L unit --output-on-failure -j"$(nproc)" --timeout 1200
