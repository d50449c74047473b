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
  ocp/kernel_structure.cpp
  ocp/nlp.cpp
  ocp/radau.cpp
  ocp/radau_transcription.cpp
  problems/pendulum/pendulum_guess.cpp
  problems/pendulum/pendulum_osim.cpp
  problems/pendulum/pendulum_problem.cpp
  solve/derivative_backend.cpp
  solve/fd_backend.cpp
  solve/graph_backends.cpp
  solve/traced_kernel.cpp
  solve/ipopt_solver.cpp
  solve/nlp_evaluator.cpp
  solve/solver_options.cpp
  io/spec.cpp
  io/yaml_reader.cpp
  report/run_report.cpp
  report/trajectory_files.cpp
  run/solve_spec.cpp
)
target_include_directories(gaitopt_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(gaitopt_core PRIVATE GAITOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(gaitopt_core
  PUBLIC fmt::fmt yaml-cpp Eigen3::Eigen
  PRIVATE PkgConfig::IPOPT nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
