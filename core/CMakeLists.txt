add_library(gaitopt_core STATIC
  ad/codegen.cpp
  ad/compiler.cpp
  ad/derivatives.cpp
  ad/function.cpp
  ad/graph.cpp
  ad/op.cpp
  ad/sym.cpp
  common/coloring.cpp
  common/numeric_table.cpp
  common/signal.cpp
  common/spline.cpp
  common/subprocess.cpp
  common/atomic_file.cpp
  muscle/surrogate.cpp
  ocp/kernel_structure.cpp
  ocp/nlp.cpp
  ocp/radau.cpp
  ocp/radau_transcription.cpp
  ocp/transcription_options.cpp
  problems/musculoskeletal/muscle_driven_layout.cpp
  problems/musculoskeletal/musculoskeletal_dynamics.cpp
  problems/predictive2d/gait_cycle.cpp
  problems/predictive2d/gait_files.cpp
  problems/predictive2d/predictive2d_guess.cpp
  problems/predictive2d/predictive2d_problem.cpp
  problems/predictive2d/predictive2d_session.cpp
  problems/predictive2d/predictive2d_spec.cpp
  problems/pendulum/pendulum_guess.cpp
  problems/pendulum/pendulum_osim.cpp
  problems/pendulum/pendulum_problem.cpp
  problems/pendulum/pendulum_session.cpp
  problems/pendulum/pendulum_spec.cpp
  problems/registry.cpp
  problems/tracking3d/tracked_trial.cpp
  problems/tracking3d/tracking3d_guess.cpp
  problems/tracking3d/tracking3d_problem.cpp
  problems/tracking3d/tracking3d_session.cpp
  problems/tracking3d/tracking3d_spec.cpp
  problems/tracking3d/tracking_files.cpp
  solve/adolc_backend.cpp
  solve/blas_choice.cpp
  solve/derivative_backend.cpp
  solve/fd_backend.cpp
  solve/graph_backends.cpp
  solve/traced_kernel.cpp
  solve/ipopt_solver.cpp
  solve/mumps_hook.cpp
  solve/reference_dgemm.cpp
  solve/nlp_evaluator.cpp
  solve/solver_options.cpp
  dynamics/multibody_model.cpp
  io/model_file.cpp
  io/motion_file.cpp
  io/osim_import.cpp
  io/data_dirs.cpp
  io/option_emitter.cpp
  io/option_reader.cpp
  io/surrogate_file.cpp
  io/yaml_reader.cpp
  report/curves.cpp
  report/option_listing.cpp
  report/compare_reports.cpp
  report/run_report.cpp
  report/trajectory_files.cpp
  run/check_derivatives.cpp
  run/eval_paths.cpp
  run/memory_estimate.cpp
  run/solve_spec.cpp
  run/spec.cpp
  sweep/slurm.cpp
  sweep/sweep_report.cpp
  sweep/sweep_runner.cpp
  sweep/sweep_spec.cpp
)
target_include_directories(gaitopt_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(gaitopt_core PRIVATE GAITOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# gaitopt's own dmumps_c (core/solve/mumps_hook) and dgemm_ (core/solve/reference_dgemm) come
# before the libraries' for IPOPT and MUMPS: every executable linking the core pulls them in and
# exports them to the dynamic linker. The dgemm must round exactly as the reference BLAS:
# a multiply and an add, never contracted into one fused multiply-add.
target_link_options(gaitopt_core INTERFACE
  "LINKER:--undefined=dgemm_" "LINKER:--export-dynamic-symbol=dgemm_"
  "LINKER:--undefined=dmumps_c" "LINKER:--export-dynamic-symbol=dmumps_c")
set_source_files_properties(solve/reference_dgemm.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")

# METIS orders the KKT matrix for MUMPS (solver.ordering: metis; core/solve/mumps_hook).
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
target_include_directories(gaitopt_core PRIVATE ${METIS_INCLUDE_DIR})
target_link_libraries(gaitopt_core
  PUBLIC fmt::fmt yaml-cpp Eigen3::Eigen
  PRIVATE PkgConfig::IPOPT nlohmann_json::nlohmann_json pugixml::pugixml ${METIS_LIBRARY}
          ${CMAKE_DL_LIBS})

# ADOL-C is optional: without it gaitopt builds and says `adolc` is unavailable. Link plain
# -ladolc (its pkg-config file adds -lboost_system, which needs another package).
find_path(ADOLC_INCLUDE_DIR adolc/adolc.h)
find_library(ADOLC_LIBRARY adolc)
if(ADOLC_INCLUDE_DIR AND ADOLC_LIBRARY)
  message(STATUS "ADOL-C found: ${ADOLC_LIBRARY}")
  target_compile_definitions(gaitopt_core PUBLIC GAITOPT_HAVE_ADOLC)
  target_include_directories(gaitopt_core SYSTEM PUBLIC ${ADOLC_INCLUDE_DIR})
  target_link_libraries(gaitopt_core PUBLIC ${ADOLC_LIBRARY})
else()
  message(STATUS "ADOL-C not found: the adolc backend is unavailable")
endif()

# libtcc is optional: `codegen.compiler: libtcc` compiles kernels in memory in milliseconds.
# Its runtime (libtcc1.a, float.h) comes with Debian's tcc package.
find_path(LIBTCC_INCLUDE_DIR libtcc.h)
find_library(LIBTCC_LIBRARY NAMES libtcc.a tcc)
find_path(TCC_LIB_PATH libtcc1.a PATHS /usr/lib/x86_64-linux-gnu/tcc /usr/lib/tcc /usr/local/lib/tcc)
if(LIBTCC_INCLUDE_DIR AND LIBTCC_LIBRARY AND TCC_LIB_PATH)
  message(STATUS "libtcc found: ${LIBTCC_LIBRARY} (runtime ${TCC_LIB_PATH})")
  target_compile_definitions(gaitopt_core PRIVATE GAITOPT_HAVE_LIBTCC
                             GAITOPT_TCC_LIB_PATH="${TCC_LIB_PATH}")
  target_include_directories(gaitopt_core SYSTEM PRIVATE ${LIBTCC_INCLUDE_DIR})
  target_link_libraries(gaitopt_core PRIVATE ${LIBTCC_LIBRARY} ${CMAKE_DL_LIBS})
else()
  message(STATUS "libtcc not found: codegen.compiler: libtcc is unavailable")
endif()
