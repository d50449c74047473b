# The seed paper's Fig 3: CPU time of finite differences (fd) and ADOL-C (adolc) against
# generated code (codegen), per initial guess, then mean ± SD over the guesses, on the nine
# pendulums (10 guesses each) and the 2D predictive walk (its 3 guesses). Runs on another
# optimum are excluded (objective > 1.01 × the setting's best, docs/formulation.md §4.4).
# The walking runs dominate: fd takes minutes per guess. Locally: gaitopt sweep
# specs/sweeps/derivatives.yaml; on a cluster: add --slurm.
specs: [../pendulum/pendulum2.yaml, ../pendulum/pendulum3.yaml, ../pendulum/pendulum4.yaml, ../pendulum/pendulum5.yaml, ../pendulum/pendulum6.yaml, ../pendulum/pendulum7.yaml, ../pendulum/pendulum8.yaml, ../pendulum/pendulum9.yaml, ../pendulum/pendulum10.yaml, ../predictive2d/walk.yaml]
grid:
  derivatives: [fd, adolc, codegen]
  initial_guess.number: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
per_spec:
  # the derivative backends compared on L-BFGS alone, as the paper ran: walk.yaml's exact-Hessian finish (which fd cannot give) off
  walk: {initial_guess.number: [1, 2, 3], solver.finish.hessian: none}
compare:
  axis: derivatives
  reference: codegen
  per: initial_guess.number
  metrics: [total, iterations, time_per_iteration, ipopt_other, nlp_f, nlp_g, grad_f, jac_g]
