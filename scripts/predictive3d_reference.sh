#!/usr/bin/env bash
# The 3D predictive solve of PredSim's reference problem (specs/predictive3d/
# predsim_falisse2022.yaml, docs/formulation.md §6) and its comparison with PredSim's reference
# solve: sizes, iterations, objective and its terms, gait metrics, joint-angle R² and RMSE per
# coordinate against the reference cycle, CPU with its breakdown, each beside PredSim's number
# (its log, §6.17). Prints the table and writes it to OUT/comparison.md.
#
# Usage: scripts/predictive3d_reference.sh [OUT] [-- --set key=value ...]
#   OUT  report folder (default reports/predictive3d_reference); REPORT_ONLY=1 tabulates an
#        existing report there without solving.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-reports/predictive3d_reference}
[ $# -gt 0 ] && shift
[ "${1:-}" = "--" ] && shift
bin=${GAITOPT:-build/release/app/gaitopt}
spec=specs/predictive3d/predsim_falisse2022.yaml
if [ "${REPORT_ONLY:-0}" != 1 ]; then
  mkdir -p "$out"
  # Every derivative backend against the interpreter on the problem's kernels (3 intervals).
  "$bin" check-derivatives "$spec" --set transcription.intervals=3 --points 1 --set codegen.compiler=libtcc \
    > "$out.check-derivatives.txt" 2>&1 || echo "check-derivatives failed: $out.check-derivatives.txt" >&2
  tail -n 20 "$out.check-derivatives.txt"
  "$bin" solve "$spec" --overwrite -o "$out" "$@" || true
fi
python3 - "$out" <<'PY'
import json, os, re, sys
out = sys.argv[1]
j = json.load(open(os.path.join(out, "metrics.json")))
s, t, r, ls = j["solver"], j["timing_s"], j["results"], j["linear_system"]
log = open(os.path.join(out, "ipopt.log")).read()
def count(label):
    m = re.search(label + r"\.*:\s+(\d+)", log)
    return int(m.group(1)) if m else -1
terms = r.get("objective_terms", {})
ref_terms = {"metabolic": 165.148, "acceleration": 85.469, "activation": 58.516,
             "actuator_excitation": 29.340, "limit_torque": 1.515}
rows = [
    ("variables", count("Total number of variables"), 74504),
    ("equality constraints", count("Total number of equality constraints"), 69504),
    ("inequality constraints", count("Total number of inequality constraints"), 28350),
    ("equality Jacobian nonzeros", count("Number of nonzeros in equality constraint Jacobian"), 673154),
    ("inequality Jacobian nonzeros", count("Number of nonzeros in inequality constraint Jacobian"), 65250),
    ("status", s["status"], "Optimal Solution Found"),
    ("iterations", s["iterations"], 895),
    ("objective", f'{s["objective"]:.5f}', "339.98777"),
]
for k in ["metabolic", "activation", "acceleration", "actuator_excitation", "limit_torque", "slack"]:
    rows.append((f"objective term: {k}", f'{terms.get(k, float("nan")):.4f}', ref_terms.get(k, "< 2e-5")))
rows += [
    ("half-cycle duration [s]", f'{r.get("half_cycle_duration_s", float("nan")):.6f}', "0.551369"),
    ("stride time [s]", f'{r.get("stride_time_s", float("nan")):.4f}', "1.1027"),
    ("stride length [m]", f'{r.get("stride_length_m", float("nan")):.4f}', "1.4666"),
    ("stance (right foot)", f'{100 * r.get("stance_fraction", float("nan")):.1f} %', "59 %"),
    ("joint angles: mean R² against the reference", f'{r.get("reference_angle_r2_mean", float("nan")):.3f}', "1"),
    ("joint angles: mean RMSE [deg]", f'{r.get("reference_angle_rmse_deg_mean", float("nan")):.2f}', "0"),
    ("CPU in the solve [s]", f'{t["total"]:.1f}', "5630 s in IPOPT (4 threads)"),
    ("  IPOPT + MUMPS [s]", f'{t["ipopt_other"]:.1f}', "≈ 4645"),
    ("  MUMPS factorizations [s] (count)", f'{ls["factorization_cpu_s"]:.1f} ({ls["factorizations"]})', "—"),
    ("  MUMPS solves [s] (count)", f'{ls["solve_cpu_s"]:.1f} ({ls["solves"]})', "—"),
    ("  jac_g [s]", f'{t["jac_g"]:.1f}', "853.0"),
    ("  grad_f [s]", f'{t["grad_f"]:.1f}', "59.2"),
    ("  nlp_f + nlp_g [s]", f'{t["nlp_f"] + t["nlp_g"]:.1f}', "73.4"),
    ("  setup (kernels compiled or loaded) [s]", f'{t["setup"]:.1f}', "—"),
    ("factor entries, GFlop per factorization", f'{ls["factor_entries"] / 1e6:.1f} M, {ls["factor_flops"] / 1e9:.2f}', "—"),
]
lines = ["| quantity | gaitopt | PredSim reference |", "|---|---|---|"]
lines += [f"| {a} | {b} | {c} |" for a, b, c in rows]
curves = r.get("curves", {})
angles = [(k[len("angle_"):], v) for k, v in curves.items() if k.startswith("angle_") and v["unit"] == "deg"]
if angles:
    lines += ["", "| coordinate | R² | RMSE [deg] |", "|---|---|---|"]
    lines += [f"| {k} | {v['r2']:.3f} | {v['rmse']:.2f} |" for k, v in angles]
text = "\n".join(lines) + "\n"
open(os.path.join(out, "comparison.md"), "w").write(text)
print(text)
PY
