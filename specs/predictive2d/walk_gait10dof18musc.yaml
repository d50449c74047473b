# 2D predictive simulation of walking (as walk.yaml) on OpenSim's generic gait10dof18musc model:
# 10 DOF with spline knees (the knee translations are SimmSplines of the knee angle), 18
# Millard2012 muscles imported as De Groote 2016 muscles (docs/models.md), 75.2 kg. The model
# file adds 2D_gait.osim's four contact spheres (scaled to this foot) and its lumbar actuator;
# the surrogates are fitted over the walking ranges of subject1's trial ± 10°
# (data/surrogates/gait10dof18musc_fit.md).
problem: predictive2d
model:
  file: ../../data/models/gait10dof18musc.yaml
  surrogates: ../../data/surrogates/gait10dof18musc.yaml
  contact_friction: smooth
ocp:
  speed: 1.33            # m/s, average forward speed of the pelvis
  metabolics:
    enabled: false
transcription:
  intervals: 50
derivatives: codegen
solver:
  linear_solver: mumps
  hessian: limited-memory
  lbfgs_system: extended
  tol: 1e-6
  ipopt:
    alpha_for_y: bound-mult
initial_guess:
  number: 2              # measured walking
