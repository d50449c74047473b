#!/usr/bin/env bash
# Fuzz every reader of user input with libFuzzer (Debian's clang, ASan + UBSan).
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET=600] [TARGET ...]
#   targets: spec model_yaml osim tables surrogates sweep metrics (default: all)
# Builds build/fuzz, seeds each corpus (build/fuzz/corpus/<target>) with the regression inputs
# of tests/fuzz/regressions/<target>/ and the shipped files the reader takes (for osim also the
# OpenSim models of ../shared/data/models, read in place), runs each target, and prints
# executions, coverage and findings per target. A finding is a crash, a sanitizer report, an
# exception other than gaitopt::Error, a leak, an input slower than 3 s in this instrumented
# build (ASan + coverage run these readers 5–10× slower than the release build: 3 s here is
# well under 1 s there), or an allocation above 1 GiB; it is written to
# build/fuzz/findings/<target>/ (emptied at the start) — fix it and add the file to
# tests/fuzz/regressions/<target>/ so ctest replays it. Exit status 1 when any target found one.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(spec model_yaml osim tables surrogates sweep metrics)

bash scripts/setup.sh clang libclang-rt-14-dev >/dev/null
CC=clang CXX=clang++ cmake -S . -B build/fuzz -DGAITOPT_FUZZ=ON \
  -DCMAKE_BUILD_TYPE=None >/dev/null
cmake --build build/fuzz -j "$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}") >/dev/null

shipped() {
  case "$1" in
    spec) ls specs/*/*.yaml ;;
    model_yaml) ls data/models/*.yaml ;;
    osim) ls ../shared/data/models/BouncingBall_SmoothSphereHalfSpace.osim \
             ../shared/data/models/2D_gait.osim 2>/dev/null || true ;;
    tables) ls data/*/*.mot data/*/*.sto data/*/*.csv ;;
    surrogates) ls data/surrogates/*.yaml ;;
    sweep) ls specs/sweeps/*.yaml ;;
    metrics) ls tests/baselines/regression/runs/*/metrics.json ;;
  esac
}

printf '| target | seconds | executions | exec/s | coverage (edges) | features | corpus | findings |\n'
printf '|---|---|---|---|---|---|---|---|\n'
found=0
for t in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$t findings=build/fuzz/findings/$t log=build/fuzz/$t.log
  rm -rf "$findings"
  mkdir -p "$corpus" "$findings"
  cp -n tests/fuzz/regressions/"$t"/* "$corpus"/ 2>/dev/null || true
  for f in $(shipped "$t"); do cp -n "$f" "$corpus/shipped_$(basename "$(dirname "$f")")_$(basename "$f")"; done
  # The 2D model's 190 kB file is a seed; mutated inputs stay below 64 kB.
  set +e
  # The sweep target loads every run's spec (derivatives.yaml: 279 specs, 0.19 s in the release
  # build, over 3 s instrumented): its limit is 10 s.
  limit=3
  [ "$t" = sweep ] && limit=10
  build/fuzz/tests/fuzz/fuzz_"$t" "$corpus" -max_total_time="$seconds" -timeout="$limit" \
    -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$findings/" >"$log" 2>&1
  status=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2 || true)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2 || true)
  corp=$(grep -o 'corp: [0-9]*' "$log" | tail -1 | cut -d' ' -f2 || true)
  n=$(find "$findings" -type f | wc -l)
  if [ "$status" -ne 0 ] || [ "$n" -gt 0 ]; then found=1; fi
  printf '| %s | %s | %s | %s | %s | %s | %s | %s%s |\n' "$t" "$seconds" "${execs:-?}" "${rate:-?}" \
    "${cov:-?}" "${ft:-?}" "${corp:-?}" "$n" "$([ "$status" -ne 0 ] && echo " (exit $status, see $log)")"
done
exit "$found"
