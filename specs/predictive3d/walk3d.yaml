# 3D predictive walking on the Falisse et al. 2022 model with gaitopt's choices where PredSim's
# reference problem (predsim_falisse2022.yaml, docs/formulation.md §6) has quirks:
#  - F̃_T ≤ 5, the bound PredSim states (its scaleBounds.m discards the scaled copy, so its
#    reference bounds F̃_T by 25; at its optimum max F̃_T = 0.72, so the optimum is the same);
#  - the toe muscles' moments enter the mtp balance: their lengths depend on mtp_angle, so they
#    pull on the toes (PredSim's '2022paper' mtp drops them, keeping only a spring and damper).
# Everything else is the reference problem's.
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
  spring_dampers:              # mtp: spring and damping besides the toe muscles (§6.5)
    mtp_angle_r: {stiffness: 25, damping: 2}
    mtp_angle_l: {stiffness: 25, damping: 2}
  muscle_moments_dropped: []   # the toe muscles act at mtp too (PredSim drops them)
  distances:                   # body origins, squared x–z distance in [min², max²] (§6.11)
    - {bodies: [calcn_r, calcn_l], min: 0.09}
    - {bodies: [hand_r, femur_r], min: 0.18}
    - {bodies: [hand_l, femur_l], min: 0.18}
    - {bodies: [tibia_r, tibia_l], min: 0.11}
    - {bodies: [toes_r, toes_l], min: 0.10}
  muscles: {activation_lower: 0.05, tendon_force_upper: 5}    # F̃_T ≤ 5, as PredSim intends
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
