# The affine-scaling (Mehrotra-type) corrector against IPOPT's default of none, per initial
# guess, with walk.yaml's other settings (the quality function's log centrality among them).
# walk.yaml sets the corrector: with the log centrality both together take the three guesses
# to the common optimum in about two thirds of the iterations (docs/measurements/
# 2026-12-18-walking-solve.md); `--set solver.ipopt.quality_function_centrality=none` compares the corrector alone.
specs: [../predictive2d/walk.yaml]
grid:
  solver.ipopt.corrector_type: [none, affine]
  initial_guess.number: [1, 2, 3]
compare:
  axis: solver.ipopt.corrector_type
  reference: none
  per: initial_guess.number
  metrics: [total, iterations, time_per_iteration, objective]
