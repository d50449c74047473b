#!/usr/bin/env bash
# Reproduces the seed paper's Table 1 and optima (FORMULATION.md §1.8) for n = 2..10:
# solves specs/pendulum/pendulumN.yaml from the given initial guesses and prints, per run,
# sizes, iterations, objective vs J*, and the CPU-time breakdown from metrics.json.
#
# Usage: scripts/pendulum_table.sh [GUESSES] [extra gaitopt args...]
#   GUESSES  comma-separated guess numbers (default 1), e.g. 1,2,3 or 1-10
# Example: scripts/pendulum_table.sh 1-10 --set derivatives=fd
# Exit status: 0 when every run converged to J* within 1e-5 relative.
set -euo pipefail
cd "$(dirname "$0")/.."
guesses=${1:-1}
shift || true
if [[ $guesses == *-* ]]; then guesses=$(seq -s, "${guesses%-*}" "${guesses#*-}"); fi

[ -x build/release/app/gaitopt ] || { scripts/setup.sh && scripts/build.sh release; }
out=reports/pendulum_table
mkdir -p "$out"

for n in 2 3 4 5 6 7 8 9 10; do
  for g in ${guesses//,/ }; do
    build/release/app/gaitopt solve "specs/pendulum/pendulum$n.yaml" -q \
      -o "$out/n${n}_ig$g" --set "initial_guess.number=$g" "$@" >/dev/null || true
  done
done

python3 - "$out" "$guesses" <<'PY'
import json, sys, os
out, guesses = sys.argv[1], sys.argv[2].split(',')
paper = {2: 0.0051309220, 3: 0.017456555, 4: 0.053808532, 5: 0.14309353, 6: 0.33108517,
         7: 0.65160606, 8: 1.2247838, 9: 2.1223233, 10: 3.5742278}
print("| n | guess | variables | equalities | status | iter | objective | J* (paper) | rel. diff |"
      " CPU total [s] | IPOPT other | nlp_f | nlp_g | grad_f | jac_g |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
ok = True
for n in range(2, 11):
    for g in guesses:
        path = os.path.join(out, f"n{n}_ig{g}", "metrics.json")
        if not os.path.exists(path):
            print(f"| {n} | {g} | (no report) |"); ok = False; continue
        m = json.load(open(path))
        s, t, p = m["solver"], m["timing_s"], m["problem"]
        rel = abs(s["objective"] - paper[n]) / paper[n]
        ok &= s["success"] and rel <= 1e-5
        print(f"| {n} | {g} | {p['variables']} | {p['equality_constraints']} | {s['status']} |"
              f" {s['iterations']} | {s['objective']:.8g} | {paper[n]:.8g} | {rel:.1e} |"
              f" {t['total']:.3f} | {t['ipopt_other']:.3f} | {t['nlp_f']:.4f} | {t['nlp_g']:.4f} |"
              f" {t['grad_f']:.4f} | {t['jac_g']:.4f} |")
sys.exit(0 if ok else 1)
PY
