#!/usr/bin/env bash
# Where the time of a 3D tracking solve goes, per iteration, lever by lever: the first ITER
# iterations (default 40) of specs/tracking3d/track.yaml (guess 2, codegen, mumps, L-BFGS,
# N = 50) under each setting, medians over REPEATS runs, side by side in
# reports/tracking3d_levers/table.md (CPU per iteration, the IPOPT share, the callbacks).
# Levers: BLAS (reference; OpenBLAS serial and on two threads, from Debian's
# libopenblas0-serial / libopenblas0-pthread), the L-BFGS system, MUMPS orderings (SCOTCH,
# AMD, AMF, PORD, QAMD), MUMPS scaling, the L-BFGS history, kernels on two threads, the codegen
# compiler. Levers that change the iteration count are compared on full solves with
# scripts/tracking3d_runs.sh (EXTRA="--set ...").
#
# Usage: scripts/tracking3d_levers.sh [REPEATS]    TABLE_ONLY=1 re-tabulates;
#        LEVERS="0 2" runs only those (indices in the list below); ITER=40.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-1}
iter=${ITER:-40}
[ -x build/release/app/gaitopt ] || { scripts/setup.sh && scripts/build.sh release; }
out=reports/tracking3d_levers
mkdir -p "$out"
bin="$out/gaitopt"
cp build/release/app/gaitopt "$bin"
L=/usr/lib/x86_64-linux-gnu
ob="LD_LIBRARY_PATH=$L/openblas-serial"
# name|environment|--set arguments. The environment picks the BLAS here (solver.blas: system
# below), because the pthreads OpenBLAS has no solver.blas choice of its own.
levers=(
  "baseline: reference BLAS, extended L-BFGS system, SCOTCH|LD_LIBRARY_PATH=$L/blas|"
  "OpenBLAS serial|$ob|"
  "OpenBLAS on 2 threads|LD_LIBRARY_PATH=$L/openblas-pthread OPENBLAS_NUM_THREADS=2|"
  "OpenBLAS serial, Sherman–Morrison L-BFGS system|$ob|--set solver.lbfgs_system=sherman-morrison"
  "OpenBLAS serial, MUMPS ordering AMD|$ob|--set solver.ipopt.mumps_pivot_order=0"
  "OpenBLAS serial, MUMPS ordering AMF|$ob|--set solver.ipopt.mumps_pivot_order=2"
  "OpenBLAS serial, MUMPS ordering PORD|$ob|--set solver.ipopt.mumps_pivot_order=4"
  "OpenBLAS serial, MUMPS ordering QAMD|$ob|--set solver.ipopt.mumps_pivot_order=6"
  "OpenBLAS serial, MUMPS without scaling|$ob|--set solver.ipopt.mumps_scaling=0"
  "OpenBLAS serial, L-BFGS history 3|$ob|--set solver.ipopt.limited_memory_max_history=3"
  "OpenBLAS serial, kernels on 2 threads|$ob|--set solver.threads=2"
  "OpenBLAS serial, codegen libtcc|$ob|--set codegen.compiler=libtcc"
)
if [ "${TABLE_ONLY:-0}" != 1 ]; then
  "$bin" solve specs/tracking3d/track.yaml -q -o "$out/warm" --set solver.max_iter=0 > /dev/null 2>&1 || true
  for r in $(seq 1 "$repeats"); do
    for i in ${LEVERS:-${!levers[@]}}; do
      IFS='|' read -r name env sets <<< "${levers[$i]}"
      dir="$out/lever${i}_r$r"
      eval "args=($sets)"
      # shellcheck disable=SC2086
      env $env "$bin" solve specs/tracking3d/track.yaml -q -o "$dir" \
        --set "solver.max_iter=$iter" --set solver.blas=system "${args[@]}" > "$dir.log" 2>&1 || true
      echo "$name: $(tail -1 "$dir.log")" >&2
    done
  done
fi
printf '%s\n' "${levers[@]}" | cut -d'|' -f1 > "$out/names.txt"
python3 - "$out" <<'PY' | tee "$out/table.md"
import json, os, statistics, sys, glob
out = sys.argv[1]
names = open(os.path.join(out, "names.txt")).read().splitlines()
print("specs/tracking3d/track.yaml (guess 2, N = 50, codegen, mumps, L-BFGS), the first iterations of each run; medians over repeats.\n")
print("| lever | runs | iterations | CPU s | s per iteration | vs baseline | IPOPT/other share | jac_g s | wall s |")
print("|---|---|---|---|---|---|---|---|---|")
base = None
for i, name in enumerate(names):
    ms = [json.load(open(p)) for p in glob.glob(os.path.join(out, f"lever{i}_r*", "metrics.json"))]
    if not ms: continue
    per = statistics.median(m["timing_s"]["total"] / max(1, m["solver"]["iterations"]) for m in ms)
    if base is None: base = per
    T = lambda k: statistics.median(m["timing_s"][k] for m in ms)
    print(f"| {name} | {len(ms)} | {statistics.median(m['solver']['iterations'] for m in ms):.0f} | {T('total'):.1f} | {per:.3f} | {per / base:.2f} |"
          f" {100 * T('ipopt_other') / T('total'):.0f} % | {T('jac_g'):.2f} | {T('wall'):.1f} |")
PY
