#!/usr/bin/env bash
# The seed paper's derivative comparison (its Fig 3 and Fig 4) on the pendulums, measured here:
# pendulums 2..10 × the 10 initial guesses × {fd, adolc, codegen} with mumps and L-BFGS, plus
# codegen with the exact Hessian. Writes reports/derivative_comparison/table.md with, per
# pendulum, mean ± SD over guesses of the CPU-time ratios FD/codegen, ADOL-C/codegen and
# exact/L-BFGS, and the iteration ratios, after excluding runs that converged to a different
# optimum (FORMULATION.md §4.4: final cost > 1.01 × the setting's lowest; failed runs).
#
# Usage: scripts/derivative_comparison.sh [GUESSES] [SIZES]   (defaults 1-10 and 2-10)
#        TABLE_ONLY=1 scripts/derivative_comparison.sh ...    (re-tabulate existing runs)
# The first codegen run of each size compiles its kernels; later runs load them from the cache
# (setup time is reported apart from the solve and is not in the ratios).
set -euo pipefail
cd "$(dirname "$0")/.."
guesses=${1:-1-10}
sizes=${2:-2-10}
expand() { if [[ $1 == *-* ]]; then seq -s' ' "${1%-*}" "${1#*-}"; else echo "${1//,/ }"; fi; }

[ -x build/release/app/gaitopt ] || { scripts/setup.sh && scripts/build.sh release; }
out=reports/derivative_comparison
mkdir -p "$out"
settings="fd:limited-memory adolc:limited-memory codegen:limited-memory codegen:exact"

for n in $(expand "$sizes"); do
  [ "${TABLE_ONLY:-0}" = 1 ] && break
  for g in $(expand "$guesses"); do
    for s in $settings; do
      d=${s%%:*} h=${s#*:}
      build/release/app/gaitopt solve "specs/pendulum/pendulum$n.yaml" -q \
        -o "$out/n${n}_ig${g}_${d}_${h}" --set "initial_guess.number=$g" \
        --set "derivatives=$d" --set "solver.hessian=$h" >/dev/null || true
    done
  done
  echo "pendulum $n done" >&2
done

python3 - "$out" "$(expand "$sizes")" "$(expand "$guesses")" <<'PY' | tee "$out/table.md"
import json, os, statistics, sys, platform, subprocess
warnings = []
out, sizes, guesses = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
settings = ["fd_limited-memory", "adolc_limited-memory", "codegen_limited-memory", "codegen_exact"]

def load(n, g, s):
    p = os.path.join(out, f"n{n}_ig{g}_{s}", "metrics.json")
    if not os.path.exists(p): return None
    m = json.load(open(p))
    return m if m["solver"]["success"] else None

def mean_sd(v):
    v = [x for x in v if x is not None]
    if not v: return "n/a"
    return f"{statistics.mean(v):.2f} ± {statistics.stdev(v):.2f}" if len(v) > 1 else f"{v[0]:.2f}"

cpu = subprocess.run(["sh", "-c", "grep -m1 'model name' /proc/cpuinfo | cut -d: -f2"],
                     capture_output=True, text=True).stdout.strip()
print(f"Machine: {cpu}, {os.cpu_count()} cores (one used per solve), {platform.system()}.")
print("IPOPT 3.11.9 + MUMPS, reference BLAS, tol 1e-6, mu adaptive. Ratios per guess, then mean ± SD"
      " over guesses. Excluded (§4.4): failed runs; for fd/adolc/codegen with L-BFGS, runs > 1.01 ×"
      " the setting's lowest cost; for exact/L-BFGS, guesses where the two optima differ by > 1 %.\n")
print("Columns: CPU = total solve CPU time; eval = CPU time inside the callbacks (nlp_f + nlp_g +"
      " grad_f + jac_g [+ hess_l]), i.e. the part the derivative backend decides.\n")
print("| n | FD/codegen CPU | ADOL-C/codegen CPU | exact/L-BFGS CPU | FD/codegen eval | ADOL-C/codegen eval |"
      " FD/codegen iter | ADOL-C/codegen iter | exact/L-BFGS iter | codegen L-BFGS CPU [s] |"
      " deriv. share, codegen exact | excluded |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for n in sizes:
    runs = {s: {g: load(n, g, s) for g in guesses} for s in settings}
    excluded = 0
    lbfgs = ["fd_limited-memory", "adolc_limited-memory", "codegen_limited-memory"]
    lowest = {}
    for s in lbfgs:
        costs = [m["solver"]["objective"] for m in runs[s].values() if m]
        if not costs: continue
        lowest[s] = min(costs)
        for g, m in runs[s].items():
            if m is None or m["solver"]["objective"] > 1.01 * lowest[s]:
                runs[s][g] = None; excluded += 1
    if lowest and max(lowest.values()) > 1.01 * min(lowest.values()):
        warnings.append(f"n = {n}: the lowest costs of the L-BFGS settings differ by more than 1 %: {lowest}")
    hessian_pairs = {}
    for g in guesses:
        a, e = runs["codegen_limited-memory"][g], runs["codegen_exact"][g]
        ok = a and e and abs(a["solver"]["objective"] - e["solver"]["objective"]) <= 0.01 * a["solver"]["objective"]
        hessian_pairs[g] = ok
        if not ok:
            excluded += 1
            if e and a:
                warnings.append(f"n = {n}, guess {g}: exact Hessian reached J = {e['solver']['objective']:.6g},"
                                f" L-BFGS {a['solver']['objective']:.6g} (pair excluded)")
    def evals(m):
        t = m["timing_s"]
        return t["nlp_f"] + t["nlp_g"] + t["grad_f"] + t["jac_g"] + t["hess_l"]
    def ratio(a, b, key):
        r = []
        for g in guesses:
            x, y = runs[a][g], runs[b][g]
            if a == "codegen_exact" and not hessian_pairs[g]: x = None
            if x and y:
                if key == "cpu": r.append(x["timing_s"]["total"] / y["timing_s"]["total"])
                elif key == "eval": r.append(evals(x) / evals(y))
                else: r.append(x["solver"]["iterations"] / max(1, y["solver"]["iterations"]))
            else: r.append(None)
        return r
    cg = [m["timing_s"]["total"] for m in runs["codegen_limited-memory"].values() if m]
    share = []
    for m in runs["codegen_exact"].values():
        if m:
            t = m["timing_s"]; share.append(100 * (t["grad_f"] + t["jac_g"] + t["hess_l"]) / t["total"])
    print(f"| {n} | {mean_sd(ratio('fd_limited-memory','codegen_limited-memory','cpu'))} |"
          f" {mean_sd(ratio('adolc_limited-memory','codegen_limited-memory','cpu'))} |"
          f" {mean_sd(ratio('codegen_exact','codegen_limited-memory','cpu'))} |"
          f" {mean_sd(ratio('fd_limited-memory','codegen_limited-memory','eval'))} |"
          f" {mean_sd(ratio('adolc_limited-memory','codegen_limited-memory','eval'))} |"
          f" {mean_sd(ratio('fd_limited-memory','codegen_limited-memory','iter'))} |"
          f" {mean_sd(ratio('adolc_limited-memory','codegen_limited-memory','iter'))} |"
          f" {mean_sd(ratio('codegen_exact','codegen_limited-memory','iter'))} |"
          f" {statistics.median(cg):.3f} (median) |"
          f" {statistics.mean(share):.1f} % |" if share else " n/a |", end="")
    print(f" {excluded} |")
if warnings:
    print("\nNotes:")
    for w in warnings: print(f"- {w}")
PY
