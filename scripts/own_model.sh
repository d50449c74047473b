#!/usr/bin/env bash
# Runs every command of docs/own-model.md, in its order, into OUT (default /tmp/gaitopt-own-model):
# OpenSim's gait2392 tracked on the paper subject's trial and started again from its report,
# and OpenSim's gait10dof18musc walking. tests/docs checks that each gaitopt
# command of the walkthrough is in this script. About 10 minutes on one core.
# Usage: scripts/own_model.sh [OUT]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-/tmp/gaitopt-own-model}
gaitopt=${GAITOPT:-$root/build/release/app/gaitopt}
shared=${GAITOPT_SHARED_DATA:-$root/../shared/data}
mkdir -p "$out/my"
cd "$out"
ln -sfn "$shared" shared
ln -sfn "$root/data" data
step() { echo; echo "\$ $*"; "$@" 2>&1 | tail -n "${TAIL:-4}"; }
# What the walkthrough adds to a spec: LINE after the line ANCHOR of FILE.
add_after() { sed -i "/^$2\$/a\\$3" "$1"; }

# 1. The model and its muscle paths.
step "$gaitopt" import-osim shared/models/gait2392_thelen2003muscle.osim -o my/gait2392.yaml
step "$gaitopt" fit-surrogates my/gait2392.yaml -o my/gait2392_surrogates.yaml --ranges data/tracking3d/ik_gait_1.mot

# 2. A first spec: validate says what is missing.
cat > my/track.yaml <<'EOF'
problem: tracking3d
model:
  file: gait2392.yaml
  surrogates: gait2392_surrogates.yaml
tracking:
  ik: ../data/tracking3d/ik_gait_1.mot
  id: ../data/tracking3d/id_gait_1.sto
  grf: ../data/tracking3d/grf_gait_1.mot
  window: [3.45, 4.25]
EOF
step "$gaitopt" validate my/track.yaml || true
add_after my/track.yaml "  surrogates: gait2392_surrogates.yaml" "  contact: {spheres: paper_subject1}"
step "$gaitopt" validate my/track.yaml || true
add_after my/track.yaml "  contact: {spheres: paper_subject1}" "  lock: [mtp_angle_r, mtp_angle_l]"
TAIL=1 step "$gaitopt" validate my/track.yaml

# 3. Solve, then start again from the report (the same mesh: IPOPT resumes at its point).
step "$gaitopt" solve my/track.yaml -o reports/track
grep -E "^R²|Note: (coordinates locked|contact spheres|passive)" reports/track/summary.md | cut -c1-220
step "$gaitopt" solve my/track.yaml --set initial_guess.from=reports/track -o reports/track_again

# 4. Predictive 2D on OpenSim's gait10dof18musc.
step "$gaitopt" import-osim shared/models/gait10dof18musc.osim -o my/gait10.yaml
step "$gaitopt" fit-surrogates my/gait10.yaml -o my/gait10_surrogates.yaml --ranges data/predictive2d/ik_walking_half_cycle.mot
cat > my/walk.yaml <<'EOF'
problem: predictive2d
model:
  file: gait10.yaml
  surrogates: gait10_surrogates.yaml
  contact:
    stiffness: 3067776
    spheres:
      - {name: heel, body: calcn_r, location: [0.03425614672, 0.01141871557, 0], radius: 0.035}
      - {name: front, body: calcn_r, location: [0.1941181647, -0.01712807336, 0.005709357787], radius: 0.015}
  actuators:
    - {coordinate: lumbar_extension, optimal_force: 150}
ocp:
  speed: 1.33
EOF
TAIL=1 step "$gaitopt" validate my/walk.yaml
step "$gaitopt" solve my/walk.yaml -o reports/walk
grep -E "stride length|cadence|heel strike" reports/walk/summary.md | head -4
