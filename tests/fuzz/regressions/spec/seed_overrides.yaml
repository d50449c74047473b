problem: predictive2d
transcription:
  intervals: 5
#%set
initial_guess.number=2
solver.tol=1e-3
