# PredSim's reference problem (docs/formulation.md §6): the Falisse et al. 2022 model (31
# coordinates, 92 muscles, 12 contact spheres, torque-driven arms) walking at 1.33 m/s over half a
# gait cycle with left–right symmetry, effort per distance travelled. PredSim's reference solve
# (KULeuvenNeuromechanics/PredSim, Tests/ReferenceResults/Falisse_et_al_2022): 74 504 variables,
# 69 504 equalities, 28 350 inequalities, 895 iterations to 339.98777.
#
# PredSim's quirks are kept here and said where they are:
#  - F̃_T is bounded by 25, not 5 (scaleBounds.m divides the bounds into a copy it discards;
#    inactive at the optimum, max F̃_T = 0.72): ocp.muscles.tendon_force_upper: 25;
#  - the toe muscles' moments about mtp are left out of the mtp balance although their lengths
#    depend on mtp_angle ('2022paper' mtp): ocp.muscle_moments_dropped.
# specs/predictive3d/walk3d.yaml is the same problem with gaitopt's choices instead.
problem: predictive3d
model:
  file: ../../data/models/falisse2022.yaml
  surrogates: ../../data/surrogates/falisse2022.yaml
  forward_coordinate: pelvis_tx
ocp:
  speed: 1.33
  duration: {guess: 0.65, lower: 0.1, upper: 1.0}   # half cycle [s]; PredSim's [0.1, 2] halved
  coordinate_bounds: ../../data/predictive3d/coordinate_bounds.csv
  pelvis_height: {coordinate: pelvis_ty, relative_bounds: [0.5, 1.2]}   # × 0.939777 m
  limit_torques: ../../data/predictive3d/limit_torques.csv
  damping: 0.1                 # N·m·s/rad on every coordinate but the floating base
  spring_dampers:              # mtp: passive only (§6.2, §6.5)
    mtp_angle_r: {stiffness: 25, damping: 2}
    mtp_angle_l: {stiffness: 25, damping: 2}
  muscle_moments_dropped: [mtp_angle_r, mtp_angle_l]   # PredSim quirk (see above)
  distances:                   # body origins, squared x–z distance in [min², max²] (§6.11)
    - {bodies: [calcn_r, calcn_l], min: 0.09}
    - {bodies: [hand_r, femur_r], min: 0.18}
    - {bodies: [hand_l, femur_l], min: 0.18}
    - {bodies: [tibia_r, tibia_l], min: 0.11}
    - {bodies: [toes_r, toes_l], min: 0.10}
  muscles: {activation_lower: 0.05, tendon_force_upper: 25}   # PredSim quirk (see above)
  metabolics: ../../data/muscle/falisse2022_metabolics.csv
  weights: {metabolic: 500, activation: 2000, acceleration: 50000, limit_torque: 1000,
            slack: 0.001, actuator_excitation: 1e6}
transcription:
  intervals: 50
derivatives: codegen
solver:
  linear_solver: mumps
  hessian: limited-memory
  tol: 1e-4                    # PredSim: tol_ipopt = 4 (an exponent)
  max_iter: 10000
  ipopt:
    constr_viol_tol: 1e-6      # PredSim: constr_viol_tol_ipopt = 6
    limited_memory_max_history: 10   # gaitopt's choice from the 3D tracking solve (PredSim: 6)
    # gaitopt's: IPOPT 3.11.9's adaptive barrier stalls at this optimum (μ at its floor, the
    # dual infeasibility stuck at 1e-2…10 after iteration ~900, docs/measurements/
    # 2026-12-24-predictive3d.md), so the solve also ends at the acceptable level: 15
    # iterations in a row with the scaled error below 1e-2 and the violation below 1e-3
    # (777 iterations, objective 339.763; PredSim's log: 895 to 339.988 under IPOPT 3.14).
    acceptable_tol: 1e-2
    acceptable_iter: 15
    acceptable_constr_viol_tol: 1e-3
initial_guess:
  file: ../../data/predictive3d/ik_guess_full_cycle.mot
  cutoff_hz: 6                 # Butterworth 2nd order, forward–backward, over the whole cycle
  fraction: 0.5                # the first half of the cycle's samples for the half cycle
reference:                     # PredSim's reference solve, its first gait cycle (data/README.md)
  motion: ../../data/predictive3d/predsim_reference_gait_cycle.mot
  label: PredSim reference solve
