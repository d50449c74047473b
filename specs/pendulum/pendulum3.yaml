# 3-DOF inverted pendulum balancing a base-of-support perturbation: example 1 of
# Falisse et al. 2019 (PLoS ONE 14(10): e0217730), exactly as the paper's code states it.
# Paper Table 1: 756 variables, 687 equality constraints; optimum J* = 0.017456555.
#
# scaling: paper reproduces the code's quirk (docs/formulation.md §1.5): the scale vector
# [3 x3, 15 x3] is applied element-wise to the INTERLEAVED state [q1, qdot1, q2, qdot2, ...],
# so state element j is divided by 3 if j <= 3 and by 15 otherwise. Bounds are stated in
# scaled units ([q/3, qdot/15] repeated), which makes the effective physical bounds differ from
# the nominal ones (e.g. |qdot1| <= 4 rad/s). The initial guesses are placed the same quirky way.

problem: pendulum
model:
  dofs: 3                 # links as docs/formulation.md §1.1 (the default)
ocp:
  duration: 1.0
  scaling: paper
  bounds:
    q: 9.42477796076938  # 3*pi: the paper's 3-DOF code uses +-3*pi (Table 1 says so for all n)
    qdot: 20
    qddot: 500
    torque: 1000
transcription:
  scheme: radau3
  intervals: 25
derivatives: codegen             # fd, adolc, vm: the paper compared them (specs/sweeps/derivatives.yaml)
solver:
  linear_solver: mumps
  hessian: limited-memory
  lbfgs_system: sherman-morrison   # IPOPT's default, as the paper ran (gaitopt's default: extended)
  tol: 1.0e-6
  mu_strategy: adaptive
  max_iter: 3000            # IPOPT's default; the paper's pendulum scripts do not set it
initial_guess:
  number: 1                 # 1 = zeros; 2..10 = the paper's frozen random-spline guesses
output:
  dir: reports/pendulum3
