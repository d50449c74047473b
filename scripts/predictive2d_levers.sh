#!/usr/bin/env bash
# Where the time of a 2D walking solve goes, lever by lever (guess 2, codegen, mumps, L-BFGS,
# N = 50), each setting repeated R times; medians of CPU time, iterations and CPU per
# iteration side by side in reports/predictive2d_levers/table.md. Levers: the heap reuse for
# MUMPS's workspace (GAITOPT_REUSE_FREED_MEMORY=0 turns it off), BLAS (solver.blas: reference
# vs openblas), MUMPS orderings (Debian's MUMPS has SCOTCH, AMD, AMF, PORD, QAMD; gaitopt adds
# METIS), the codegen compiler and flags, IPOPT's L-BFGS history, and
# the kernel evaluations on two threads (compare wall times: CPU sums over threads).
#
# Usage: scripts/predictive2d_levers.sh [REPEATS]      TABLE_ONLY=1 re-tabulates;
#        LEVERS="0 15" runs only those levers (indices in the list below, 0 = baseline).
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
[ -x build/release/app/gaitopt ] || { scripts/setup.sh && scripts/build.sh release; }
out=reports/predictive2d_levers
mkdir -p "$out"
openblas=/usr/lib/x86_64-linux-gnu/openblas-serial
# name|environment|--set arguments
levers=(
  "baseline (heap reuse, reference BLAS, SCOTCH ordering on 1 thread, cc -O1)||"
  "glibc default allocation|GAITOPT_REUSE_FREED_MEMORY=0|"
  "OpenBLAS (serial)||--set solver.blas=openblas"
  "SCOTCH ordering on 2 threads (not reproducible)|SCOTCH_PTHREAD_NUMBER=2|"
  "MUMPS ordering AMF||--set solver.ipopt.mumps_pivot_order=2"
  "MUMPS ordering AMD||--set solver.ipopt.mumps_pivot_order=0"
  "MUMPS ordering PORD||--set solver.ipopt.mumps_pivot_order=4"
  "METIS ordering (solver.ordering: metis)||--set solver.ordering=metis"
  "codegen cc -O2||--set codegen.flags=-O2"
  "codegen cc -O3 -march=native||--set 'codegen.flags=-O3 -march=native'"
  "codegen libtcc||--set codegen.compiler=libtcc"
  "kernels on two threads||--set solver.threads=2"
  "MUMPS without scaling (mumps_scaling 0)||--set solver.ipopt.mumps_scaling=0"
  "MUMPS without permuting scaling||--set solver.ipopt.mumps_permuting_scaling=0"
  "L-BFGS history 3 (IPOPT default 6)||--set solver.ipopt.limited_memory_max_history=3"
  "L-BFGS history 12||--set solver.ipopt.limited_memory_max_history=12"
  "extended KKT system (lbfgs_system: extended, gaitopt's default)||--set solver.lbfgs_system=extended"
  "extended KKT system, history 3||--set solver.lbfgs_system=extended --set solver.ipopt.limited_memory_max_history=3"
  "extended KKT system, history 12||--set solver.lbfgs_system=extended --set solver.ipopt.limited_memory_max_history=12"
)
if [ "${TABLE_ONLY:-0}" != 1 ]; then
  for r in $(seq 1 "$repeats"); do
    for i in ${LEVERS:-${!levers[@]}}; do
      IFS='|' read -r name env sets <<< "${levers[$i]}"
      if [[ $sets == *blas=openblas* && ! -d $openblas ]]; then continue; fi
      dir="$out/lever${i}_r$r"
      eval "args=($sets)"  # the --set arguments, quotes honoured
      # shellcheck disable=SC2086
      env $env build/release/app/gaitopt solve specs/predictive2d/walk_ig2.yaml -q -o "$dir" \
        "${args[@]}" > "$dir.log" 2>&1 || true
      echo "$name: $(tail -1 "$dir.log")" >&2
    done
  done
fi
printf '%s\n' "${levers[@]}" | cut -d'|' -f1 > "$out/names.txt"
python3 - "$out" <<'PY' | tee "$out/table.md"
import json, os, statistics, sys
out = sys.argv[1]
names = open(os.path.join(out, "names.txt")).read().splitlines()
print("Guess 2, N = 50, codegen + mumps + L-BFGS; medians over repeats (successful runs).\n")
print("| lever | n | CPU s | wall s | iterations (range) | CPU per iteration ms | wall per iteration ms | IPOPT/other s | callbacks s | vs baseline (wall per iteration) |")
print("|---|---|---|---|---|---|---|---|---|---|")
base = None
for i, name in enumerate(names):
    ms = []
    for r in range(1, 20):
        p = os.path.join(out, f"lever{i}_r{r}", "metrics.json")
        if os.path.exists(p):
            m = json.load(open(p))
            if m["solver"]["success"]: ms.append(m)
    if not ms:
        print(f"| {name} | 0 | not run or failed | | | | | | | |"); continue
    cpu = statistics.median(m["timing_s"]["total"] for m in ms)
    it = [m["solver"]["iterations"] for m in ms]
    per = statistics.median(1000 * m["timing_s"]["total"] / m["solver"]["iterations"] for m in ms)
    wall = statistics.median(m["timing_s"]["wall"] for m in ms)
    wper = statistics.median(1000 * m["timing_s"]["wall"] / m["solver"]["iterations"] for m in ms)
    other = statistics.median(m["timing_s"]["ipopt_other"] for m in ms)
    cb = cpu - other
    if base is None: base = wper
    print(f"| {name} | {len(ms)} | {cpu:.2f} | {wall:.2f} | {statistics.median(it):.0f} ({min(it)}–{max(it)}) | {per:.1f} | {wper:.1f} | {other:.2f} | {cb:.3f} | {wper / base:.2f} |")
PY
