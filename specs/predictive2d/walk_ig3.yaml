# The seed paper's 2D predictive walking problem (Falisse et al. 2019, Table 2; docs/formulation.md §2)
# from initial guess 3, data-informed: the measured average running half cycle.
# Exactly the paper's formulation, including the plain min() in the contact friction law.
problem: predictive2d
model:
  file: ../../data/models/gait2d.yaml
  surrogates: ../../data/surrogates/gait2d.yaml
  contact_friction: paper
ocp:
  speed: 1.33
transcription:
  intervals: 50
derivatives: codegen
solver:
  linear_solver: mumps
  hessian: limited-memory
  lbfgs_system: sherman-morrison   # IPOPT's default, as the paper ran (gaitopt's default: extended)
  tol: 1e-6
  max_iter: 10000
initial_guess:
  number: 3
