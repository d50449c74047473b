# The regression sweep CI runs (scripts/regress.sh): pendulums 2–5, a coarse 2D walk and a
# coarse 3D track, each from one guess; gaitopt compare checks every run's status, sizes,
# objective, iterations and R² against tests/baselines/regression/.
specs: [../pendulum/pendulum2.yaml, ../pendulum/pendulum3.yaml, ../pendulum/pendulum4.yaml,
        ../pendulum/pendulum5.yaml, ../predictive2d/walk.yaml, ../tracking3d/track.yaml]
grid:
  initial_guess.number: [2]
per_spec:
  # walk.yaml's centrality and corrector suit its 50 intervals; at 25 they end in other gaits
  walk: {transcription.intervals: 25, solver.ipopt.quality_function_centrality: none,
         solver.ipopt.corrector_type: none}
  track: {transcription.intervals: 10, codegen.compiler: libtcc}   # compiles in a second
