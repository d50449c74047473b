# One static library per layer of core/ (docs/design.md, "Layers"), each depending only on the
# layers below it. The build enforces the order: a layer's include path holds only its own
# headers and those of the layers it depends on, so an include against the order does not find
# its header (tests/layers/ checks that it fails).
#
#   common → ad → dynamics → muscle → io → ocp → solve → report → problems → run → sweep
#
# Each layer gets an include root of its own, build/layers/<layer>/, holding a link core/<layer>
# to its folder; CMake passes a layer's root on to everything that links it.

function(gaitopt_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 L "" "" "SOURCES;DEPENDS")
  set(root ${CMAKE_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${root}/core)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${layer} ${root}/core/${layer} SYMBOLIC)
  add_library(gaitopt_${layer} STATIC ${L_SOURCES})
  target_include_directories(gaitopt_${layer} PUBLIC ${root})
  target_link_libraries(gaitopt_${layer} PUBLIC ${L_DEPENDS})
endfunction()

gaitopt_layer(common
  SOURCES common/atomic_file.cpp common/closest_names.cpp common/coloring.cpp common/file_lock.cpp common/numeric_table.cpp common/signal.cpp
          common/spline.cpp common/statistics.cpp common/subprocess.cpp common/warning.cpp
  DEPENDS fmt::fmt Eigen3::Eigen)

gaitopt_layer(ad
  SOURCES ad/codegen.cpp ad/compiler.cpp ad/derivatives.cpp ad/function.cpp ad/graph.cpp
          ad/kernel_cache.cpp
          ad/op.cpp ad/sym.cpp
  DEPENDS gaitopt_common ${CMAKE_DL_LIBS})

gaitopt_layer(dynamics SOURCES dynamics/body_inertia.cpp dynamics/multibody_model.cpp
  DEPENDS gaitopt_common)

gaitopt_layer(muscle SOURCES muscle/surrogate.cpp DEPENDS gaitopt_ad gaitopt_dynamics)

gaitopt_layer(io
  SOURCES io/data_dirs.cpp io/model_file.cpp io/motion_file.cpp io/option_emitter.cpp
          io/model_file_reader.cpp io/option_reader.cpp io/osim_import.cpp io/surrogate_file.cpp
          io/yaml_reader.cpp
  DEPENDS gaitopt_muscle yaml-cpp)
target_link_libraries(gaitopt_io PRIVATE pugixml::pugixml)
target_compile_definitions(gaitopt_io PRIVATE GAITOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

gaitopt_layer(ocp
  SOURCES ocp/kernel_structure.cpp ocp/nlp.cpp ocp/radau.cpp ocp/radau_transcription.cpp
          ocp/transcription_options.cpp
  DEPENDS gaitopt_ad)

gaitopt_layer(solve
  SOURCES solve/adolc_backend.cpp solve/blas_choice.cpp solve/derivative_backend.cpp
          solve/fd_backend.cpp solve/graph_backends.cpp solve/ipopt_options.cpp
          solve/ipopt_solver.cpp solve/ipopt_tnlp.cpp solve/mumps_activity.cpp
          solve/nlp_evaluator.cpp solve/solver_options.cpp solve/traced_kernel.cpp
  DEPENDS gaitopt_ocp PkgConfig::IPOPT)

gaitopt_layer(report
  SOURCES report/compare_reports.cpp report/curves.cpp report/option_listing.cpp
          report/report_folder.cpp report/run_report.cpp
          report/trajectory_files.cpp
  DEPENDS gaitopt_solve nlohmann_json::nlohmann_json)

gaitopt_layer(problems
  SOURCES problems/musculoskeletal/coordinate_locks.cpp problems/musculoskeletal/feet.cpp
          problems/musculoskeletal/foot_contact_keys.cpp
          problems/musculoskeletal/gait_cycle.cpp problems/musculoskeletal/gait_report.cpp
          problems/musculoskeletal/gait_keys.cpp
          problems/musculoskeletal/half_cycle_guess.cpp
          problems/musculoskeletal/muscle_driven_layout.cpp
          problems/musculoskeletal/musculoskeletal_dynamics.cpp
          problems/musculoskeletal/metabolics.cpp problems/musculoskeletal/motion_guess.cpp
          problems/musculoskeletal/musculoskeletal_files.cpp problems/musculoskeletal/named_rows.cpp
          problems/pendulum/pendulum_guess.cpp problems/pendulum/pendulum_osim.cpp
          problems/pendulum/pendulum_problem.cpp problems/pendulum/pendulum_session.cpp
          problems/pendulum/pendulum_section.cpp
          problems/predictive2d/gait_files.cpp problems/predictive2d/gait_samples.cpp
          problems/predictive2d/predictive2d_guess.cpp
          problems/predictive2d/predictive2d_problem.cpp
          problems/predictive2d/predictive2d_session.cpp
          problems/predictive2d/predictive2d_section.cpp
          problems/predictive3d/predictive3d_files.cpp
          problems/predictive3d/predictive3d_problem.cpp
          problems/predictive3d/predictive3d_section.cpp
          problems/predictive3d/predictive3d_session.cpp
          problems/tracking3d/tracked_trial.cpp problems/tracking3d/tracking3d_guess.cpp
          problems/tracking3d/tracking3d_problem.cpp problems/tracking3d/tracking3d_session.cpp
          problems/tracking3d/tracking3d_section.cpp problems/tracking3d/tracking_files.cpp
          problems/registry.cpp
  DEPENDS gaitopt_report gaitopt_io)

gaitopt_layer(run
  SOURCES run/check_derivatives.cpp run/eval_paths.cpp run/fit_surrogates.cpp
          run/memory_estimate.cpp run/solve.cpp run/spec.cpp run/warm_start.cpp
  DEPENDS gaitopt_problems)

gaitopt_layer(sweep
  SOURCES sweep/slurm.cpp sweep/sweep_folder.cpp sweep/sweep_plots.cpp sweep/sweep_report.cpp
          sweep/sweep_runner.cpp
          sweep/sweep_definition.cpp
  DEPENDS gaitopt_run)
# The sweep report's gnuplot scripts, kept as files (core/sweep/plots/) and compiled in.
set(plot_scripts ${CMAKE_CURRENT_SOURCE_DIR}/sweep/plots/runs.gp
                 ${CMAKE_CURRENT_SOURCE_DIR}/sweep/plots/ratios.gp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${plot_scripts})
file(READ sweep/plots/runs.gp GAITOPT_RUNS_GP)
file(READ sweep/plots/ratios.gp GAITOPT_RATIOS_GP)
configure_file(sweep/plot_templates.hpp.in
               ${CMAKE_BINARY_DIR}/generated/sweep/core/sweep/plot_templates.hpp @ONLY)
target_include_directories(gaitopt_sweep PRIVATE ${CMAKE_BINARY_DIR}/generated/sweep)

# Every layer, for programs that use all of them (the tests, the benchmarks).
add_library(gaitopt_core INTERFACE)
target_link_libraries(gaitopt_core INTERFACE gaitopt_sweep)

# ADOL-C is optional: without it gaitopt builds and says `adolc` is unavailable. Link plain
# -ladolc (its pkg-config file adds -lboost_system, which needs another package). The kernels
# (core/ocp) are templates evaluated on ADOL-C's adouble too.
find_path(ADOLC_INCLUDE_DIR adolc/adolc.h)
find_library(ADOLC_LIBRARY adolc)
if(ADOLC_INCLUDE_DIR AND ADOLC_LIBRARY)
  message(STATUS "ADOL-C found: ${ADOLC_LIBRARY}")
  target_compile_definitions(gaitopt_ocp PUBLIC GAITOPT_HAVE_ADOLC)
  target_include_directories(gaitopt_ocp SYSTEM PUBLIC ${ADOLC_INCLUDE_DIR})
  target_link_libraries(gaitopt_solve PUBLIC ${ADOLC_LIBRARY})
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
  target_compile_definitions(gaitopt_ad PRIVATE GAITOPT_HAVE_LIBTCC
                             GAITOPT_TCC_LIB_PATH="${TCC_LIB_PATH}")
  target_include_directories(gaitopt_ad SYSTEM PRIVATE ${LIBTCC_INCLUDE_DIR})
  target_link_libraries(gaitopt_ad PRIVATE ${LIBTCC_LIBRARY})
else()
  message(STATUS "libtcc not found: codegen.compiler: libtcc is unavailable")
endif()

# gaitopt's replacements of two library functions, for the programs that opt in (the gaitopt
# command; the tests of the replacements): dmumps_c between IPOPT and MUMPS (counts MUMPS's
# work, hands it a METIS ordering: core/solve/mumps_activity.hpp) and dgemm_, the reference
# BLAS's product bit for bit in AVX2 registers. MUMPS is a library built by Debian that calls
# dgemm_ through the dynamic linker: a definition in the executable, exported, is the only way
# to give it another kernel short of another BLAS (solver.blas). An object library, so that
# every object is linked and the MUMPS interposer registers itself at start-up.
add_library(gaitopt_kkt_interposer OBJECT solve/interpose/mumps_hook.cpp
                                          solve/interpose/reference_dgemm.cpp)
target_link_libraries(gaitopt_kkt_interposer PUBLIC gaitopt_solve ${CMAKE_DL_LIBS})
target_link_options(gaitopt_kkt_interposer INTERFACE
  "LINKER:--export-dynamic-symbol=dgemm_" "LINKER:--export-dynamic-symbol=dmumps_c")
# The dgemm must round exactly as the reference BLAS: a multiply and an add, never contracted
# into one fused multiply-add.
set_source_files_properties(solve/interpose/reference_dgemm.cpp PROPERTIES
                            COMPILE_OPTIONS "-ffp-contract=off")
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
target_include_directories(gaitopt_kkt_interposer PRIVATE ${METIS_INCLUDE_DIR})
target_link_libraries(gaitopt_kkt_interposer PUBLIC ${METIS_LIBRARY})
