# The 2D predictive walk from its three initial guesses (quasi-random, measured walking,
# measured running), three repeats each for timing: do they reach one gait, and how fast?
specs: [../predictive2d/walk.yaml]
grid:
  initial_guess.number: [1, 2, 3]
repeat: 3
