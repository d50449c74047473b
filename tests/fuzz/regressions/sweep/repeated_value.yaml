specs: [../pendulum/pendulum2.yaml]
grid:
  initial_guess.number: [1, 1]
