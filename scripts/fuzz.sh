#!/usr/bin/env bash
# The readers' fuzzers (issue #16; tests/fuzz/fuzz_targets.hpp): builds build-fuzz/ with clang,
# libFuzzer, ASan and UBSan (CMake FUZZ=ON), then runs each target for the seconds given on its
# corpus (tests/fuzz/corpus/<target>, the new inputs it finds kept in build-fuzz/corpus/<target>).
# Prints per target the executions, the coverage and when the last new path was found; a finding
# (a crash, a hang, a sanitizer report, an exception other than meshes::Error) is copied to
# tests/fuzz/findings/<target>/ — test_fuzz_corpus replays it from then on — and the script fails.
# Usage: scripts/fuzz.sh [seconds per target, default 600] [target ...] (default: every target)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
all=(gdf modes wamit_1 wamit_3 wamit_hst bts mooring_file aerodyn_blade aerodyn_airfoil turbine_file model_file study_file
  tags sidecar elevation substructure bemgen_case stl obj)
targets=("$@")
((${#targets[@]})) || targets=("${all[@]}")
SETUP_TARGETS=none bash scripts/setup.sh >/dev/null  # the packages
command -v clang++ >/dev/null || { echo "fuzz: clang++ is missing (apt-get install clang)" >&2; exit 1; }
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DFUZZ=ON -DBUILD_TESTING=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}" >/dev/null
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
failed=0
for t in "${targets[@]}"; do
  work=build-fuzz/corpus/$t
  rm -rf "build-fuzz/artifacts/$t"
  mkdir -p "$work" "build-fuzz/artifacts/$t"
  start=$(date +%s.%N)
  set +e
  build-fuzz/bin/fuzz_"$t" "$work" "tests/fuzz/corpus/$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
    -max_len=65536 -artifact_prefix="build-fuzz/artifacts/$t/" -print_final_stats=1 2>&1 |
    while IFS= read -r line; do printf '%s %s\n' "$(date +%s.%N)" "$line"; done >"build-fuzz/$t.log"
  status=${PIPESTATUS[0]}
  set -e
  last_new=$(awk '/#[0-9]+[ \t]+NEW/{t=$1} END{print t}' "build-fuzz/$t.log")
  runs=$(sed -n 's/.*stat::number_of_executed_units: *//p' "build-fuzz/$t.log")
  cov=$(grep -o 'cov: [0-9]*' "build-fuzz/$t.log" | tail -1)
  since=$(echo "${last_new:-$start} - $start" | bc)
  printf '%-16s %6s s  %10s runs  %-10s  last new path at %6.0f s\n' "$t" "$seconds" "${runs:-?}" "$cov" "$since"
  if ((status != 0)); then
    failed=1
    mkdir -p "tests/fuzz/findings/$t"
    cp build-fuzz/artifacts/"$t"/* "tests/fuzz/findings/$t/" 2>/dev/null || true
    echo "fuzz: $t found a problem (build-fuzz/$t.log); the input is in tests/fuzz/findings/$t/" >&2
  fi
done
exit $failed
