#!/usr/bin/env bash
# Writes gaitopt's copy of the 3D tracking trial (data/tracking3d/) from the shared reference
# data: subject1's walking trial gait_1 (IK, ID, GRF), the columns of the 29 free coordinates of
# the 3D model and both force plates, the GRF rows of the IK trial's time span (3.05–4.50 s).
# The numbers are unchanged; the specs read these files so that they run without ../shared.
# Usage: scripts/make_tracking3d_data.sh [SHARED_DATA_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
shared=${1:-${GAITOPT_SHARED_DATA:-../shared/data}}
src="$shared/experimental/subject1"
out=data/tracking3d
mkdir -p "$out"

coordinates="pelvis_tilt pelvis_list pelvis_rotation pelvis_tx pelvis_ty pelvis_tz
hip_flexion_r hip_adduction_r hip_rotation_r knee_angle_r ankle_angle_r subtalar_angle_r
hip_flexion_l hip_adduction_l hip_rotation_l knee_angle_l ankle_angle_l subtalar_angle_l
lumbar_extension lumbar_bending lumbar_rotation arm_flex_r arm_add_r arm_rot_r elbow_flex_r
arm_flex_l arm_add_l arm_rot_l elbow_flex_l"

# pick_columns TITLE IN OUT SUFFIXES...: keeps `time` and, per coordinate, the first column named
# coordinate+suffix; rows with t0 <= time <= t1 (T0/T1 in the environment, default all).
pick_columns() {
  local title=$1 in=$2 out=$3
  shift 3
  awk -v title="$title" -v coords="$coordinates" -v suffixes="$*" \
      -v t0="${T0:--1e300}" -v t1="${T1:-1e300}" '
    BEGIN { FS = "\t"; nc = split(coords, c, /[ \n]+/); ns = split(suffixes, s, " ") }
    header == 0 && /^inDegrees/ { degrees = $0 }
    header == 0 && /^endheader/ { header = 1; next }
    header == 1 {
      for (i = 1; i <= NF; i++) col[$i] = i
      keep[1] = col["time"]; names = "time"; n = 1
      if (nc == 0 || coords == "") {
        for (i = 2; i <= NF; i++) { keep[++n] = i; names = names "\t" $i }
      } else {
        for (j = 1; j <= nc; j++) {
          found = 0
          for (k = 1; k <= ns && !found; k++) {
            name = c[j] (s[k] == "-" ? "" : s[k])
            if (name in col) { keep[++n] = col[name]; names = names "\t" name; found = 1 }
          }
          if (!found) { print "missing column for " c[j] > "/dev/stderr"; exit 1 }
        }
      }
      header = 2; next
    }
    header == 2 && $1 + 0 >= t0 - 1e-9 && $1 + 0 <= t1 + 1e-9 {
      line = $keep[1]
      for (i = 2; i <= n; i++) line = line "\t" $keep[i]
      rows[++nr] = line
    }
    END {
      print title; print "version=1"; print "nRows=" nr; print "nColumns=" n
      print (degrees == "" ? "inDegrees=no" : degrees); print "endheader"; print names
      for (r = 1; r <= nr; r++) print rows[r]
    }' "$in" > "$out"
}

pick_columns "IK_gait_1 (subject1, 29 free coordinates; written by scripts/make_tracking3d_data.sh)" \
  "$src/IK_gait_1.mot" "$out/ik_gait_1.mot" -
pick_columns "ID_gait_1 (subject1, 29 free coordinates; written by scripts/make_tracking3d_data.sh)" \
  "$src/ID_gait_1.sto" "$out/id_gait_1.sto" _moment _force
coordinates="" T0=3.05 T1=4.50 \
  pick_columns "GRF_gait_1 (subject1, 3.05-4.50 s; written by scripts/make_tracking3d_data.sh)" \
  "$src/GRF_gait_1.mot" "$out/grf_gait_1.mot" -
wc -l "$out"/*_gait_1.*

# The muscle-redundancy solution of initial guess 3 (t = 3.35–4.35 s; rates one sample
# shorter), one file per quantity, header `time,<muscle>,...`.
for q in a:activation FTtilde:tendon_force vA:activation_rate dFTtilde:tendon_force_rate; do
  from=${q%%:*} to=${q##*:}
  {
    echo "# muscle-redundancy solution of subject1's gait_1 trial ($to), the seed paper's 3D initial guess 3;"
    echo "# numbers from algodiff trackingSimulations_3D/Guess/mvar.mat (field $from), written by scripts/make_tracking3d_data.sh"
    grep -v '^# Converted' "$shared/tracking3d/muscle_guess/mvar_$from.csv" | sed 's/^# time,/time,/'
  } > "$out/muscle_guess_$to.csv"
done
wc -l "$out"/muscle_guess_*.csv
