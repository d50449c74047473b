#!/usr/bin/env bash
# The seed paper's 3D tracking solve (specs/tracking3d/track_ig2.yaml; GUESSES="2 3" adds
# track_ig3.yaml), solved side by side by an earlier gaitopt (its binary and its spec) and by
# this checkout's, interleaved run by run on one core, REPEATS times. Each binary compiles its
# kernels once into a cache of its own first (that compile is reported apart); the solves then
# start from that cache. Tabulates iterations, CPU time, its breakdown (IPOPT and MUMPS, the
# factorizations, the callbacks), the objective and the tracking R², and the ratio new/old, in
# reports/tracking3d_speed/table.md.
#
# Usage: scripts/tracking3d_speed.sh BASE_COMMIT [REPEATS] [-- --set key=value ...]
#   BASE_COMMIT  the earlier version (built once into build/base-<commit>)
#   --set ...    extra overrides for the new runs only (to try a lever against the base)
# GUESSES="2 3" (default "2"); TABLE_ONLY=1 re-tabulates the runs already in the folder.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=lib/side_by_side.sh
source scripts/lib/side_by_side.sh
side_by_side_setup tracking3d_speed 1 "$@"
guesses=${GUESSES:-2}

run() {  # label binary spec dir [--set ...]
  local label=$1 bin=$2 spec=$3 dir=$4; shift 4
  GAITOPT_CACHE_DIR="$PWD/$out/cache-$label" "$bin" solve "$spec" -q --overwrite -o "$dir" "$@" \
    > "$dir.log" 2>&1 || true
  echo "$(basename "$dir"): $(tail -1 "$dir.log")" >&2
}

if [ "${TABLE_ONLY:-0}" != 1 ]; then
  # The kernel compile, once per binary, into an empty cache: a solve stopped before its first
  # iteration.
  for label in old new; do
    rm -rf "$out/cache-$label" && mkdir -m 700 "$out/cache-$label"
    if [ $label = old ]; then bin=$old_bin spec=$tree/specs/tracking3d/track_ig2.yaml; set=()
    else bin=$new_bin spec=specs/tracking3d/track_ig2.yaml; set=("${extra[@]}"); fi
    run $label "$bin" "$spec" "$out/${label}_compile" --set solver.max_iter=0 "${set[@]}"
  done
  for r in $(seq 1 "$repeats"); do
    for g in $guesses; do
      # Alternate which goes first, so that a drift of the machine favours neither.
      order="old new"; (( (r + g) % 2 )) || order="new old"
      for label in $order; do
        if [ $label = old ]; then
          run old "$old_bin" "$tree/specs/tracking3d/track_ig$g.yaml" "$out/old_g${g}_r$r"
        else
          run new "$new_bin" "specs/tracking3d/track_ig$g.yaml" "$out/new_g${g}_r$r" "${extra[@]}"
        fi
      done
    done
  done
fi

python3 - "$out" "$sha" "$(git rev-parse --short=12 HEAD)" "${extra[*]:-}" <<'PY' | tee "$out/table.md"
import json, os, statistics, sys
sys.path.insert(0, "scripts/lib")
from side_by_side_runs import table_inputs
out, old_sha, new_sha, extra, runs = table_inputs(sys.argv)
print(f"track_ig<guess>.yaml, old = {old_sha} (its spec), new = {new_sha}"
      + (f" with {extra}" if extra else "") + "; one core, medians over repeats, CPU s.\n")
for label in ("old", "new"):
    p = os.path.join(out, f"{label}_compile", "metrics.json")
    if os.path.exists(p):
        print(f"- {label}: kernels compiled into an empty cache in {json.load(open(p))['timing_s']['setup']:.1f} s wall")
print()
cols = ["guess", "build", "runs", "iterations", "CPU s", "s per iteration", "IPOPT+MUMPS s",
        "factorizations s (count)", "solves s (count)", "jac_g s", "grad_f s", "nlp_f+nlp_g s", "hess_l s",
        "objective", "R² mean", "finish", "new/old CPU"]
print("| " + " | ".join(cols) + " |")
print("|" + "---|" * len(cols))
med = lambda ms, f: statistics.median(f(m) for m in ms)
for g in sorted({g for _, g in runs}):
    cpu = {}
    for label in ("old", "new"):
        ms = runs.get((label, g), [])
        if not ms: continue
        T = lambda k: med(ms, lambda m: m["timing_s"].get(k, 0.0))
        cpu[label] = T("total")
        its = med(ms, lambda m: m["solver"]["iterations"])
        ls = [m.get("linear_system", {}) for m in ms]
        fact = statistics.median(l.get("factorization_cpu_s", 0.0) for l in ls)
        nfact = statistics.median(l.get("factorizations", 0) for l in ls)
        solve = statistics.median(l.get("solve_cpu_s", 0.0) for l in ls)
        nsolve = statistics.median(l.get("solves", 0) for l in ls)
        objs = "/".join(sorted({f"{m['solver']['objective']:.6f}" for m in ms}))
        if not all(m["solver"]["success"] for m in ms): objs += " NOT solved"
        r2 = "/".join(sorted({f"{m.get('results', {}).get('tracking', {}).get('r2_mean', float('nan')):.3f}" for m in ms}))
        fin = ms[0]["solver"].get("finish", {})
        fin_text = (f"at {fin.get('switch_iteration', '?')}" if fin.get("ran") else "—")
        ratio = f"{cpu['new'] / cpu['old']:.2f}" if label == "new" and "old" in cpu else ""
        print(f"| {g} | {label} | {len(ms)} | {its:.0f} | {T('total'):.1f} | {T('total') / max(its, 1):.3f} |"
              f" {T('ipopt_other'):.1f} | {fact:.1f} ({nfact:.0f}) | {solve:.1f} ({nsolve:.0f}) | {T('jac_g'):.1f} | {T('grad_f'):.1f} |"
              f" {T('nlp_f') + T('nlp_g'):.1f} | {T('hess_l'):.1f} | {objs} | {r2} | {fin_text} | {ratio} |")
PY
