#!/usr/bin/env bash
# Writes gaitopt's files for the 3D predictive problem (docs/formulation.md §6) from the shared
# reference data, which are byte-identical to PredSim at its MIT-licensed commit 04a892a:
#   data/models/falisse2022.yaml            gaitopt import-osim of Falisse_et_al_2022.osim
#   data/surrogates/falisse2022.yaml (+.md) gaitopt fit-surrogates at its default ranges
#                                           (PredSim's default_msk_geom_bounds.csv)
#   data/predictive3d/coordinate_bounds.csv Default_Coordinate_Bounds.csv, columns renamed
#   data/predictive3d/limit_torques.csv     default_coord_lim_torq_coeff.csv
#   data/predictive3d/ik_guess_full_cycle.mot  IK_Guess_Full_GC.mot (radians), header rewritten
#   data/muscle/falisse2022_metabolics.csv  specific tension and slow-twitch ratio per muscle
# The numbers are unchanged. Usage: scripts/make_predictive3d_data.sh [SHARED_DATA_DIR] [GAITOPT]
set -euo pipefail
cd "$(dirname "$0")/.."
shared=${1:-${GAITOPT_SHARED_DATA:-../shared/data}}
gaitopt=${2:-build/release/app/gaitopt}
src="$shared/predictive3d"
mkdir -p data/predictive3d data/muscle data/models data/surrogates

"$gaitopt" import-osim "$shared/models/Falisse_et_al_2022.osim" -o data/models/falisse2022.yaml
"$gaitopt" fit-surrogates data/models/falisse2022.yaml -o data/surrogates/falisse2022.yaml

python3 - "$src" "$shared/muscle/MTparameters_falisse2022_predsim.csv" <<'PY'
import csv, sys
src, mt = sys.argv[1], sys.argv[2]
origin = "KULeuvenNeuromechanics/PredSim at commit 04a892a (MIT)"

def rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))

bounds = rows(f"{src}/Default_Coordinate_Bounds.csv")
with open("data/predictive3d/coordinate_bounds.csv", "w") as out:
    out.write("# Bounds of every coordinate of the 3D predictive problem (rad, m; per second, per second\n"
              f"# squared): PredSim's OCP/Default_Coordinate_Bounds.csv, {origin}.\n"
              "# Scales are the larger bound magnitude (docs/formulation.md §6.10).\n")
    out.write("name,q_lower,q_upper,qdot_lower,qdot_upper,qddot_lower,qddot_upper\n")
    for r in bounds[1:]:
        out.write(",".join(r) + "\n")

limits = rows(f"{src}/default_coord_lim_torq_coeff.csv")
with open("data/predictive3d/limit_torques.csv", "w") as out:
    out.write("# Limit torques K_1·exp(K_2·(q − theta_2)) + K_3·exp(K_4·(q − theta_1)) [N·m, rad]:\n"
              f"# PredSim's PreProcessing/default_coord_lim_torq_coeff.csv, {origin}.\n")
    for r in limits:
        out.write(",".join(r) + "\n")

params = rows(mt)
head = params[0]
name, tension, slow = head.index("muscle"), head.index("specific_tension_MPa"), head.index("slow_twitch_ratio")
with open("data/muscle/falisse2022_metabolics.csv", "w") as out:
    out.write("# Metabolic parameters of the Falisse et al. 2022 model's 92 muscles: specific tension [MPa]\n"
              "# and slow-twitch fiber fraction, as PredSim's reference solve used them\n"
              f"# (default_specific_tensions.csv, getSlowTwitchRatios.m; {origin}).\n")
    out.write("muscle,specific_tension_MPa,slow_twitch_fraction\n")
    for r in params[1:]:
        out.write(f"{r[name]},{r[tension]},{r[slow]}\n")

with open(f"{src}/IK_Guess_Full_GC.mot") as f:
    lines = f.read().splitlines()
end = lines.index("endheader")
with open("data/predictive3d/ik_guess_full_cycle.mot", "w") as out:
    out.write("ik_guess_full_cycle\n")
    out.write(f"# one averaged gait cycle, radians: PredSim's OCP/IK_Guess_Full_GC.mot, {origin}\n")
    for l in lines[1:end + 1]:
        out.write(l + "\n")
    for l in lines[end + 1:]:
        out.write("\t".join(c for c in l.split()) + "\n")
PY
echo "wrote data/models/falisse2022.yaml, data/surrogates/falisse2022.yaml, data/predictive3d/*, data/muscle/falisse2022_metabolics.csv"

# PredSim's reference solve's gait cycle (its .mot holds two identical cycles; the first 100
# rows are one), for the comparison of scripts/predictive3d_reference.sh. Needs a PredSim
# clone: PREDSIM_REPO=path/to/PredSim scripts/make_predictive3d_data.sh
if [[ -n "${PREDSIM_REPO:-}" ]]; then
  ref=Tests/ReferenceResults/Falisse_et_al_2022/Falisse_et_al_2022_paper.mot
  git -C "$PREDSIM_REPO" show "04a892a:$ref" | python3 -c '
import sys
lines = sys.stdin.read().splitlines()
end = lines.index("endheader")
out = ["predsim_reference_gait_cycle",
       "# PredSim reference solve (Tests/ReferenceResults/Falisse_et_al_2022/Falisse_et_al_2022_paper.mot,",
       "# KULeuvenNeuromechanics/PredSim at commit 04a892a, MIT): its first gait cycle, from right heel strike",
       "version=1", "nRows=100", "nColumns=124", "inDegrees=yes", "endheader"]
out.append("\t".join(lines[end + 1].split()))
out += ["\t".join(l.split()) for l in lines[end + 2:end + 102]]
print("\n".join(out))' > data/predictive3d/predsim_reference_gait_cycle.mot
  echo "wrote data/predictive3d/predsim_reference_gait_cycle.mot"
fi
