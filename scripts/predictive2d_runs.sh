#!/usr/bin/env bash
# The seed paper's 2D predictive walking problem, full size (N = 50), measured here: the three
# initial guesses × {fd, adolc, codegen} with mumps and L-BFGS, plus codegen with the exact
# Hessian, each repeated R times (CPU medians; MUMPS's default ordering is not reproducible run
# to run, so iterations vary too). Writes reports/predictive2d_runs/table.md: per guess the
# iterations, objective, CPU time with its breakdown and the R² table of the codegen run; the
# FD/codegen and ADOL-C/codegen CPU ratios per guess with the exclusion rule of FORMULATION
# §4.4 (runs whose cost exceeds 1.01 × the setting's lowest are excluded), as the paper's
# Fig 3 "Pred" bar.
#
# Usage: scripts/predictive2d_runs.sh [REPEATS] [SETTINGS]     (defaults 3 and all four)
#        TABLE_ONLY=1 scripts/predictive2d_runs.sh             (re-tabulate existing runs)
#        SPEC=specs/predictive2d/walk.yaml OUT=reports/predictive2d_walk \
#          scripts/predictive2d_runs.sh 1 "codegen:limited-memory fd:limited-memory"
#          (one spec for all three guesses, the guess set with --set; default: the paper's
#          walk_ig{1,2,3}.yaml into reports/predictive2d_runs)
# Runs whose report exists are not repeated (RERUN=1 repeats them); exact-Hessian runs stop
# after EXACT_CPU_LIMIT CPU seconds (default 900).
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
settings=${2:-"codegen:limited-memory fd:limited-memory adolc:limited-memory codegen:exact"}
[ -x build/release/app/gaitopt ] || { scripts/setup.sh && scripts/build.sh release; }
out=${OUT:-reports/predictive2d_runs}
mkdir -p "$out"

if [ "${TABLE_ONLY:-0}" != 1 ]; then
  for r in $(seq 1 "$repeats"); do
    for g in 1 2 3; do
      for s in $settings; do
        d=${s%%:*} h=${s#*:}
        dir="$out/ig${g}_${d}_${h}_r$r"
        [ -f "$dir/metrics.json" ] && [ "${RERUN:-0}" != 1 ] && continue  # done before
        # The exact Hessian is given a CPU budget: far from the optimum MUMPS needs seconds per
        # iteration on its denser KKT system.
        limit=()
        [ "$h" = exact ] && limit=(--set "solver.ipopt.max_cpu_time=${EXACT_CPU_LIMIT:-900}")
        if [ -n "${SPEC:-}" ]; then
          spec=(solve "$SPEC" --set "initial_guess.number=$g")
        else
          spec=(solve "specs/predictive2d/walk_ig$g.yaml")
        fi
        build/release/app/gaitopt "${spec[@]}" -q -o "$dir" \
          --set "derivatives=$d" --set "solver.hessian=$h" "${limit[@]}" > "$dir.log" 2>&1 || true
        echo "$(tail -1 "$dir.log")" >&2
      done
    done
  done
fi

paper_specs='specs/predictive2d/walk_ig{1,2,3}.yaml'  # braces: a default inside ${:-} would end it
python3 - "$out" "$repeats" "${SPEC:-$paper_specs}" <<'PY' | tee "$out/table.md"
import json, os, statistics, sys, subprocess, glob
out, repeats, spec = sys.argv[1], int(sys.argv[2]), sys.argv[3]
settings = ["codegen_limited-memory", "fd_limited-memory", "adolc_limited-memory", "codegen_exact"]
def load(g, s, r):
    p = os.path.join(out, f"ig{g}_{s}_r{r}", "metrics.json")
    return json.load(open(p)) if os.path.exists(p) else None
runs = {(g, s): [m for m in (load(g, s, r) for r in range(1, 20)) if m] for g in (1, 2, 3) for s in settings}
cpu = subprocess.run(["sh", "-c", "grep -m1 'model name' /proc/cpuinfo | cut -d: -f2"], capture_output=True, text=True).stdout.strip()
print(f"Machine: {cpu}, {os.cpu_count()} cores, one per solve. IPOPT 3.11.9 + MUMPS 5.5 (default ordering), reference BLAS, tol 1e-6.")
print(f"Spec: `{spec}` (the guess set per run).\n")
print("Medians over the repeated runs of each setting (successful runs only; n = runs).\n")
print("| guess | setting | n | iterations (median, range) | objective (median) | CPU s | IPOPT/other | nlp_f | nlp_g | grad_f | jac_g | hess_l | per iteration ms |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
med = {}
for g in (1, 2, 3):
    for s in settings:
        ok = [m for m in runs[(g, s)] if m["solver"]["success"]]
        failed = len(runs[(g, s)]) - len(ok)
        if not ok:
            if runs[(g, s)]: print(f"| {g} | {s} | 0 | failed: {', '.join(m['solver']['status'] for m in runs[(g, s)])} | | | | | | | | | |")
            continue
        T = lambda k: statistics.median(m["timing_s"][k] for m in ok)
        it = [m["solver"]["iterations"] for m in ok]
        obj = statistics.median(m["solver"]["objective"] for m in ok)
        med[(g, s)] = {"cpu": T("total"), "iter": statistics.median(it), "obj": obj, "min_obj": min(m["solver"]["objective"] for m in ok)}
        print(f"| {g} | {s} | {len(ok)}{f' (+{failed} failed)' if failed else ''} | {statistics.median(it):.0f} ({min(it)}–{max(it)}) | {obj:.6f} |"
              f" {T('total'):.2f} | {T('ipopt_other'):.2f} | {T('nlp_f'):.3f} | {T('nlp_g'):.3f} | {T('grad_f'):.3f} | {T('jac_g'):.3f} | {T('hess_l'):.3f} |"
              f" {1000 * statistics.median(m['timing_s']['total'] / max(1, m['solver']['iterations']) for m in ok):.1f} |")
print()
# §4.4: within a setting, a guess whose cost exceeds 1.01 × the setting's lowest is excluded.
print("Exclusion rule (FORMULATION §4.4) on the median objectives:\n")
excluded = set()
for s in settings:
    costs = {g: med[(g, s)]["obj"] for g in (1, 2, 3) if (g, s) in med}
    if not costs: continue
    low = min(costs.values())
    bad = [g for g, c in costs.items() if c > 1.01 * low]
    for g in bad: excluded.add((g, s))
    spread = 100 * (max(costs.values()) - low) / low
    print(f"- {s}: lowest {low:.6f}; spread over guesses {spread:.2f} %; excluded guesses: {bad or 'none'}")
print("\nRatios per guess (median CPU of one setting over the median of codegen L-BFGS), then mean ± SD over the kept guesses:\n")
print("| ratio | guess 1 | guess 2 | guess 3 | mean ± SD | iterations ratio (mean) |")
print("|---|---|---|---|---|---|")
base = "codegen_limited-memory"
for s, name in [("fd_limited-memory", "FD / codegen"), ("adolc_limited-memory", "ADOL-C / codegen"), ("codegen_exact", "exact Hessian / L-BFGS (codegen)")]:
    cells, vals, its = [], [], []
    for g in (1, 2, 3):
        if (g, s) in med and (g, base) in med and (g, s) not in excluded and (g, base) not in excluded:
            r = med[(g, s)]["cpu"] / med[(g, base)]["cpu"]; vals.append(r); its.append(med[(g, s)]["iter"] / med[(g, base)]["iter"])
            cells.append(f"{r:.2f}")
        else:
            cells.append("excl./n.a.")
    ms = f"{statistics.mean(vals):.2f} ± {statistics.stdev(vals):.2f}" if len(vals) > 1 else (f"{vals[0]:.2f}" if vals else "n/a")
    print(f"| {name} | {' | '.join(cells)} | {ms} | {statistics.mean(its):.2f} |" if its else f"| {name} | {' | '.join(cells)} | {ms} | n/a |")
print("\nR² of the codegen L-BFGS runs (first repeat) against subject1's measured gait, and their plots:\n")
for g in (1, 2, 3):
    m = load(g, base, 1)
    if not m: continue
    c = m.get("results", {}).get("curves", {})
    row = ", ".join(f"{k.replace('angle_', '').replace('torque_', 'moment ').replace('activation_', 'a ')} {v['r2']:.2f}" for k, v in c.items())
    r = m.get("results", {})
    print(f"- guess {g}: stride {r.get('stride_length_m', 0):.3f} m, cadence {r.get('cadence_steps_per_min', 0):.1f}/min, stance {100 * r.get('stance_fraction', 0):.0f} %,"
          f" peak vertical GRF {100 * r.get('peak_vertical_grf_bw', 0):.0f} %BW; R²: {row}")
    print(f"  plots: {out}/ig{g}_{base}_r1/plots/kinematics.png, activations.png")
PY
