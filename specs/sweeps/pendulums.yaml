# The seed paper's pendulums (Falisse et al. 2019, example 1): Table 1's sizes and the optima
# J* of docs/formulation.md §1.8 for n = 2..10 links, each from the paper's ten initial guesses
# (90 runs, a few minutes). runs.csv holds variables, constraints, iterations and objective.
specs: [../pendulum/pendulum2.yaml, ../pendulum/pendulum3.yaml, ../pendulum/pendulum4.yaml, ../pendulum/pendulum5.yaml, ../pendulum/pendulum6.yaml, ../pendulum/pendulum7.yaml, ../pendulum/pendulum8.yaml, ../pendulum/pendulum9.yaml, ../pendulum/pendulum10.yaml]
grid:
  initial_guess.number: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
