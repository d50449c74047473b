# The seed paper's Fig 4: the exact Hessian against L-BFGS (generated code, mumps), per
# initial guess, on the pendulums and the 2D walk. The paper found the exact Hessian faster on
# the pendulums and about 6× slower on walking.
specs: [../pendulum/pendulum2.yaml, ../pendulum/pendulum3.yaml, ../pendulum/pendulum4.yaml, ../pendulum/pendulum5.yaml, ../pendulum/pendulum6.yaml, ../pendulum/pendulum7.yaml, ../pendulum/pendulum8.yaml, ../pendulum/pendulum9.yaml, ../pendulum/pendulum10.yaml, ../predictive2d/walk.yaml]
grid:
  solver.hessian: [limited-memory, exact]
  initial_guess.number: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
per_spec:
  # L-BFGS against the exact Hessian, as the paper compared them: walk.yaml's exact-Hessian finish off
  walk: {initial_guess.number: [1, 2, 3], solver.finish.hessian: none}
compare:
  axis: solver.hessian
  reference: limited-memory
  per: initial_guess.number
  metrics: [total, iterations, time_per_iteration, ipopt_other, hess_l]
