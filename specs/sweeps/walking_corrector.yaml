# The one IPOPT lever that reached the common walking optimum from all three guesses with
# fewer iterations (docs/design.md, "The walking solve"): the affine (Mehrotra-type)
# corrector against IPOPT's default of none, per initial guess. walk.yaml keeps the default,
# because at 25 intervals the corrector sends guess 2 to another gait.
specs: [../predictive2d/walk.yaml]
grid:
  solver.ipopt.corrector_type: [none, affine]
  initial_guess.number: [1, 2, 3]
compare:
  axis: solver.ipopt.corrector_type
  reference: none
  per: initial_guess.number
  metrics: [total, iterations, time_per_iteration, objective]
