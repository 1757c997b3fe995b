#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer with Eigen's and libstdc++'s
# assertions on (CMake SANITIZE=ON, no NDEBUG, -O1 -g): every sanitizer report, leak or assertion
# fails the test that caused it. Builds into build-asan/ (same set-up as scripts/setup.sh first).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_TYPE=Release bash scripts/setup.sh >/dev/null  # the packages (and the Release build the demo uses)
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DSANITIZE=ON >/dev/null
cmake --build build-asan -j "$(nproc)"
asan=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitizers.supp:print_suppressions=0"
# The MPI tests with the slow unwinder: OpenMPI's leaks come through modules compiled without frame
# pointers, and only whole stacks reach the library frames the suppressions name. The WindWEC
# pipeline (scripts/windwec.sh, 54 cases) is the Release run's: its code runs here in TdsimBatch.*.
mpi='^(BemgenMpi\.|TdsimBatch\.MpiRanks)'
ASAN_OPTIONS=$asan ctest --test-dir build-asan -j "$(nproc)" --output-on-failure --timeout 1800 \
  -E "$mpi|^WindwecPipeline\."
ASAN_OPTIONS=$asan:fast_unwind_on_malloc=0 ctest --test-dir build-asan -j "$(nproc)" --output-on-failure \
  --timeout 1800 -R "$mpi"
