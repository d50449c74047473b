# The seed paper's Table 5: HSL's linear solvers against MUMPS (generated code, L-BFGS). HSL
# is loaded at run time from libhsl.so; without it those runs fail with a message saying how
# to provide it (their rows say so) and only MUMPS runs.
specs: [../pendulum/pendulum2.yaml, ../pendulum/pendulum3.yaml, ../pendulum/pendulum4.yaml, ../pendulum/pendulum5.yaml, ../pendulum/pendulum6.yaml, ../pendulum/pendulum7.yaml, ../pendulum/pendulum8.yaml, ../pendulum/pendulum9.yaml, ../pendulum/pendulum10.yaml, ../predictive2d/walk.yaml]
grid:
  solver.linear_solver: [mumps, ma27, ma57, ma77, ma86, ma97]
  initial_guess.number: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
per_spec:
  walk: {initial_guess.number: [1, 2, 3]}
compare:
  axis: solver.linear_solver
  reference: mumps
  per: initial_guess.number
  metrics: [total, iterations, time_per_iteration, ipopt_other]
