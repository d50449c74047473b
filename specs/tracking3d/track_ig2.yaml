# The seed paper's 3D tracking simulation with contact-model calibration (Falisse et al. 2019,
# Table 3; docs/formulation.md §3) from initial guess 2, data-informed (the tracked coordinates and their spline derivatives).
# Exactly the paper's formulation: the plain min() in the contact friction law, tracking
# samples spaced window/(N − 1) and paired with the mesh points by index. 61 318 variables,
# 56 050 equality and 9 200 inequality constraints. Two departures, in the linear algebra
# only: the L-BFGS system is gaitopt's extended one, which solves for the same quasi-Newton
# step as IPOPT's Sherman–Morrison default (the paper's) — with Sherman–Morrison this problem
# had not converged after 1 156 iterations (docs/design.md, "3D tracking") —, and the L-BFGS
# model keeps 10 update pairs instead of IPOPT's 6 (below).
problem: tracking3d
model:
  file: ../../data/models/subject1_3d.yaml
  surrogates: ../../data/surrogates/subject1_3d.yaml
  gravity: [0, -9.81, 0]     # the seed paper's (the model file's is 9.80665)
  contact_friction: paper
tracking:
  window: [3.45, 4.25]
  sampling: paper
ocp:
  calibration:
    free: [x, z, radius]
transcription:
  intervals: 50
derivatives: codegen
solver:
  linear_solver: mumps
  hessian: limited-memory
  lbfgs_system: extended   # the paper ran IPOPT's sherman-morrison (see above)
  tol: 1e-6
  max_iter: 10000
  ipopt:
    # 10 pairs instead of IPOPT's default 6 (the paper's): from guesses 2 and 3, 550 and 573
    # iterations instead of 687 and 684, and fewer inertia corrections (1.03–1.06
    # factorizations per iteration instead of 1.25–1.46), for 3 % more per factorization
    # (docs/measurements/2026-12-23-tracking3d-speed.md).
    limited_memory_max_history: 10
initial_guess:
  number: 2
