# 2D predictive simulation of walking (docs/formulation.md §2): the 10-DOF, 18-muscle model walks
# half a gait cycle at 1.33 m/s, with left–right symmetry, minimizing effort per distance.
# The full gait cycle, its plots against measured gait and the OpenSim files are in the
# report. This default uses the smooth contact friction; walk_ig{1,2,3}.yaml reproduce the
# paper exactly (its plain min() in the friction law).
problem: predictive2d
model:
  file: ../../data/models/gait2d.yaml
  surrogates: ../../data/surrogates/gait2d.yaml
  contact_friction: smooth
ocp:
  speed: 1.33            # m/s, average forward speed of the pelvis
  metabolics:
    enabled: false       # true adds 1e-4 · Σ Bhargava 2004 energy rates to the objective
transcription:
  intervals: 50          # mesh intervals over the half cycle (the paper: 50)
derivatives: codegen
solver:
  linear_solver: mumps
  hessian: limited-memory
  lbfgs_system: extended   # L-BFGS columns in the KKT matrix (IPOPT's sherman-morrison: 2·history extra solves per factorization)
  tol: 1e-6
  # From the first iteration with barrier parameter ≤ 1e-7 and scaled error ≤ 1e-2 (about 0.3 %
  # above the optimum), IPOPT goes on from that primal–dual point with the exact Hessian: 21 /
  # 32 / 26 Newton-like iterations replace L-BFGS's last 65 / 64 / 67 (docs/measurements/
  # 2026-12-18-walking-solve.md); the exact stage's tol is 1e-8 (solver.tol / 100), which takes it to the
  # same objective digits as the L-BFGS runs.
  finish:
    hessian: exact
  ipopt:
    # The equality-constraint multipliers take the bound multipliers' (dual) step instead of
    # the primal one (IPOPT's default): with it all three initial guesses reach the same
    # optimum (docs/design.md, "walking settings"); with the default guess 3 ends in another gait.
    alpha_for_y: bound-mult
    # The barrier parameter's quality function also weighs how far the iterate is from the
    # central path (log), and each step gets the affine-scaling (Mehrotra-type) corrector.
    # Together they take the three guesses to the same optimum in 350 / 191 / 197 iterations
    # instead of 513 / 191 / 367 (on OpenBLAS's round-off path 260 / 174 / 202), 0.55–0.62 of
    # the CPU time before gaitopt's dgemm and these two (docs/measurements/2026-12-18-walking-solve.md).
    # At 25 intervals they end in other gaits; the coarse test and regression runs keep
    # IPOPT's defaults for both (none).
    quality_function_centrality: log
    corrector_type: affine
    # Iterative refinement only when a step's residual is above 1e-8 of the right-hand side
    # (IPOPT's default: always once, and to 1e-10): 3.1–3.4 MUMPS solves per iteration instead
    # of 3.8–4.0, and 261 / 152 / 134 iterations with the finish instead of 306 / 159 / 156.
    min_refinement_steps: 0
    residual_ratio_max: 1e-8
initial_guess:
  number: 2              # 1 quasi-random, 2 measured walking, 3 measured running
