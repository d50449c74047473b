# 3D muscle-driven tracking of walking with calibration of the foot-contact model
# (docs/formulation.md §3): the 29-DOF, 92-muscle subject follows its measured joint angles, joint
# torques and ground reactions over 0.8 s of a walking trial with the least muscle effort,
# while the optimizer places and sizes the six contact spheres of each foot (x, z within
# 25 mm of the generic positions, radii 16–48 mm, both feet alike). The report holds the R²
# of the 36 tracked curves, the calibrated spheres and OpenSim files. This default uses
# gaitopt's choices; track_ig{1,2,3}.yaml reproduce the paper exactly.
problem: tracking3d
model:
  file: ../../data/models/subject1_3d.yaml
  surrogates: ../../data/surrogates/subject1_3d.yaml
  gravity: [0, -9.81, 0]     # the seed paper's (the model file's is 9.80665)
  contact_friction: smooth   # the paper: plain min() in the friction law
tracking:
  window: [3.45, 4.25]       # s of the trial gait_1 (data/tracking3d/)
  sampling: mesh             # sample k at mesh point k (the paper: window/(N − 1) spacing)
ocp:
  weights: {coordinates: 10, grf: 1, grm: 1, torques: 10, activations: 1, controls: 0.001}
  calibration:
    free: [x, z, radius]     # [] tracks with the spheres as given
transcription:
  intervals: 50
derivatives: codegen
solver:
  linear_solver: mumps
  hessian: limited-memory
  lbfgs_system: extended
  tol: 1e-6
  ipopt:
    # 10 L-BFGS pairs instead of IPOPT's 6: 450 iterations instead of 457 from guess 2 and
    # fewer inertia corrections, 0.80 of the CPU time (docs/measurements/2026-12-23-tracking3d-speed.md)
    limited_memory_max_history: 10
initial_guess:
  number: 2                  # 1 quasi-random, 2 data-informed, 3 with a muscle-redundancy solution
