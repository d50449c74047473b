# A first sweep to try (under a minute): the 2- and 3-link pendulums, finite differences
# against generated code, from two initial guesses. Run: gaitopt sweep specs/sweeps/quick.yaml
specs: [../pendulum/pendulum2.yaml, ../pendulum/pendulum3.yaml]
grid:
  derivatives: [fd, codegen]
  initial_guess.number: [1, 2]
compare:
  axis: derivatives
  reference: codegen
  per: initial_guess.number
  metrics: [total, iterations, time_per_iteration, nlp_f, grad_f, jac_g, ipopt_other]
