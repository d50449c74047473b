#!/usr/bin/env bash
# The seed paper's 3D tracking problem with contact calibration, full size (N = 50, 61 318
# variables), measured here: the initial guesses × derivative settings (default: codegen with
# L-BFGS from guesses 1, 2, 3, and fd and adolc from guess 2, the paper's Fig 3 "Track" bar),
# each repeated R times. Writes reports/tracking3d_runs/table.md: per run the iterations,
# objective, CPU time with its breakdown, the R² of the 36 tracked curves (mean ± SD); the
# calibrated contact parameters against the generic ones; the FD/codegen and ADOL-C/codegen
# CPU ratios per guess with the exclusion rule of docs/formulation.md §4.4.
#
# Usage: scripts/tracking3d_runs.sh [REPEATS] [RUNS]
#   RUNS: space-separated GUESS:BACKEND:HESSIAN (default
#         "1:codegen:limited-memory 2:codegen:limited-memory 3:codegen:limited-memory
#          2:fd:limited-memory 2:adolc:limited-memory")
#   SPEC=specs/tracking3d/track.yaml (default: the paper's track_ig{1,2,3}.yaml; with SPEC the
#        guess is set with --set), OUT=reports/tracking3d_runs, BLAS=openblas (--set
#        solver.blas=openblas: Debian's serial OpenBLAS, package libopenblas0-serial), EXTRA="--set …"
#   TABLE_ONLY=1 re-tabulates; a run whose metrics.json exists is not repeated (RERUN=1 does).
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-1}
runs=${2:-"1:codegen:limited-memory 2:codegen:limited-memory 3:codegen:limited-memory 2:fd:limited-memory 2:adolc:limited-memory"}
[ -x build/release/app/gaitopt ] || { scripts/setup.sh && scripts/build.sh release; }
out=${OUT:-reports/tracking3d_runs}
mkdir -p "$out"
blas_set=(--set "solver.blas=${BLAS:-reference}")
# A copy of the binary, so that a rebuild during hours of runs does not touch them.
bin="$out/gaitopt"
cp build/release/app/gaitopt "$bin"

if [ "${TABLE_ONLY:-0}" != 1 ]; then
  for r in $(seq 1 "$repeats"); do
    for run in $runs; do
      IFS=: read -r g d h <<< "$run"
      dir="$out/ig${g}_${d}_${h}_r$r"
      [ -f "$dir/metrics.json" ] && [ "${RERUN:-0}" != 1 ] && continue
      if [ -n "${SPEC:-}" ]; then
        spec=(solve "$SPEC" --set "initial_guess.number=$g")
      else
        spec=(solve "specs/tracking3d/track_ig$g.yaml")
      fi
      # shellcheck disable=SC2086
      "$bin" "${spec[@]}" -q -o "$dir" "${blas_set[@]}" --set "derivatives=$d" \
        --set "solver.hessian=$h" ${EXTRA:-} > "$dir.log" 2>&1 || true
      echo "$(tail -1 "$dir.log")" >&2
    done
  done
fi

paper_specs='specs/tracking3d/track_ig{1,2,3}.yaml'
python3 - "$out" "${SPEC:-$paper_specs}" "${BLAS:-reference}" <<'PY' | tee "$out/table.md"
import json, os, statistics, sys, subprocess, glob, re
out, spec, blas = sys.argv[1], sys.argv[2], sys.argv[3]
runs = {}
for p in sorted(glob.glob(os.path.join(out, "ig*_r*", "metrics.json"))):
    g, d, h, r = re.match(r"ig(\d)_(\w+)_([\w-]+)_r(\d+)", os.path.basename(os.path.dirname(p))).groups()
    runs.setdefault((int(g), f"{d}_{h}"), []).append(json.load(open(p)))
cpu = subprocess.run(["sh", "-c", "grep -m1 'model name' /proc/cpuinfo | cut -d: -f2"], capture_output=True, text=True).stdout.strip()
print(f"Machine: {cpu}, {os.cpu_count()} cores, one solve at a time. IPOPT 3.11.9 + MUMPS 5.5 (SCOTCH on one thread), {blas} BLAS, tol 1e-6.")
print(f"Spec: `{spec}`. N = 50.\n")
print("| guess | setting | n | status | iterations | objective | CPU s | IPOPT/other | nlp_f | nlp_g | grad_f | jac_g | s per iteration | set-up s (wall) | R² mean ± SD |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
med = {}
for (g, s), ms in sorted(runs.items()):
    ok = [m for m in ms if m["solver"]["success"]]
    use = ok or ms
    T = lambda k: statistics.median(m["timing_s"][k] for m in use)
    it = statistics.median(m["solver"]["iterations"] for m in use)
    obj = statistics.median(m["solver"]["objective"] for m in use)
    tr = use[0].get("results", {}).get("tracking", {})
    r2 = f"{tr['r2_mean']:.3f} ± {tr['r2_sd']:.3f}" if tr else ""
    status = ", ".join(sorted(set(m["solver"]["status"] for m in ms)))
    if ok: med[(g, s)] = {"cpu": T("total"), "iter": it, "obj": obj}
    print(f"| {g} | {s} | {len(ms)} | {status} | {it:.0f} | {obj:.6g} | {T('total'):.1f} | {T('ipopt_other'):.1f} | {T('nlp_f'):.2f} | {T('nlp_g'):.2f} |"
          f" {T('grad_f'):.2f} | {T('jac_g'):.2f} | {T('total') / max(1, it):.2f} | {T('setup'):.1f} | {r2} |")
print("\nExclusion rule (docs/formulation.md §4.4) per setting:\n")
excluded = set()
for s in sorted({s for _, s in med}):
    costs = {g: v["obj"] for (g, t), v in med.items() if t == s}
    low = min(costs.values())
    bad = [g for g, c in costs.items() if c > 1.01 * low]
    excluded.update((g, s) for g in bad)
    print(f"- {s}: lowest {low:.6g} over guesses {sorted(costs)}; excluded: {bad or 'none'}")
base = "codegen_limited-memory"
print("\nRatios per guess (CPU of a setting / CPU of codegen L-BFGS from the same guess):\n")
print("| ratio | guess 1 | guess 2 | guess 3 | mean ± SD |\n|---|---|---|---|---|")
for s, name in [("fd_limited-memory", "FD / codegen"), ("adolc_limited-memory", "ADOL-C / codegen"), ("codegen_exact", "exact / L-BFGS")]:
    cells, vals = [], []
    for g in (1, 2, 3):
        if (g, s) in med and (g, base) in med and (g, s) not in excluded and (g, base) not in excluded:
            v = med[(g, s)]["cpu"] / med[(g, base)]["cpu"]; vals.append(v); cells.append(f"{v:.2f} ({med[(g, s)]['iter'] / med[(g, base)]['iter']:.2f}× iterations)")
        else:
            cells.append("–")
    if vals:
        ms = f"{statistics.mean(vals):.2f} ± {statistics.stdev(vals):.2f}" if len(vals) > 1 else f"{vals[0]:.2f}"
        print(f"| {name} | {' | '.join(cells)} | {ms} |")
print("\nCalibrated contact parameters (codegen, first run per guess), mm; generic in brackets:\n")
for g in (1, 2, 3):
    m = (runs.get((g, base)) or [None])[0]
    if not m: continue
    p = m["results"].get("contact_parameters", {})
    print(f"- guess {g}: " + ", ".join(f"{k} {1e3 * v['value']:.1f} ({1e3 * v['generic']:.1f})" for k, v in p.items()))
print("\nR² per curve (codegen, first run per guess):\n")
for g in (1, 2, 3):
    m = (runs.get((g, base)) or [None])[0]
    if not m: continue
    r2 = m["results"]["tracking"]["r2"]
    print(f"- guess {g}: " + ", ".join(f"{k} {v:.2f}" for k, v in r2.items()))
    print(f"  plots: {out}/ig{g}_{base}_r1/plots/angles.png, torques.png, ground_reactions.png, feet.png")
PY
