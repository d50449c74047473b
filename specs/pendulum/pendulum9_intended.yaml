# The 9-DOF pendulum of the seed paper with the scaling it intended (paper Table 1):
# every angle divided by s_q = 3 and every angular velocity by s_v = 15, so the bounds are the
# nominal ones (|q| <= pi/2, |qdot| <= 20 rad/s). Compare with pendulum9.yaml, whose quirky
# scaling makes |qdot1|, |qdot2| <= 4 rad/s effective bounds that are active at the paper's
# optimum (J* = 2.1223233): here they are not, and the optimum is lower.

problem: pendulum
model:
  dofs: 9
ocp:
  scaling: intended
transcription:
  intervals: 50
derivatives: codegen             # fd, adolc, vm: the paper compared them (specs/sweeps/derivatives.yaml)
solver:
  linear_solver: mumps
  hessian: limited-memory
  lbfgs_system: sherman-morrison   # IPOPT's default, as the paper ran (gaitopt's default: extended)
initial_guess:
  number: 1
output:
  dir: reports/pendulum9_intended
