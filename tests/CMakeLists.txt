# Tests mirror core/. Each file is its own executable so ctest runs them in parallel.
include(GoogleTest)

# One main for every test executable: a private temporary folder per test process, and the
# process set up for solving as the gaitopt command sets itself up (app/process_setup.hpp).
add_library(gaitopt_test_main STATIC test_main.cpp)
target_link_libraries(gaitopt_test_main PUBLIC GTest::gtest gaitopt_process)

# The gaitopt command with test hooks (the CLI tests that must hold a solve at an iteration or
# fail its finish); the command users run has none.
add_executable(gaitopt-test-hooks app/gaitopt_with_test_hooks.cpp)
target_link_libraries(gaitopt-test-hooks PRIVATE gaitopt_cli gaitopt_kkt_interposer)

function(gaitopt_test name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${tests_root})
  target_link_libraries(${name} PRIVATE gaitopt_core gaitopt_test_main GTest::gmock
                                        nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
  target_compile_definitions(${name} PRIVATE GAITOPT_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             GAITOPT_BINARY="$<TARGET_FILE:gaitopt>"
                                             GAITOPT_HOOKED_BINARY="$<TARGET_FILE:gaitopt-test-hooks>")
  # Compiled kernels go to a cache inside the build tree, not the user's.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
                       ENVIRONMENT "GAITOPT_CACHE_DIR=${CMAKE_BINARY_DIR}/kernel-cache")
endfunction()

# The fuzz harnesses replay their regression inputs and seeds (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

gaitopt_test(scratch_test common/scratch_test.cpp)
gaitopt_test(spline_test common/spline_test.cpp)
gaitopt_test(signal_test common/signal_test.cpp)
gaitopt_test(subprocess_test common/subprocess_test.cpp)
gaitopt_test(file_lock_test common/file_lock_test.cpp)
gaitopt_test(sym_test ad/sym_test.cpp)
gaitopt_test(codegen_test ad/codegen_test.cpp)
gaitopt_test(radau_test ocp/radau_test.cpp)
gaitopt_test(kernel_structure_test ocp/kernel_structure_test.cpp)
gaitopt_test(free_final_time_test ocp/free_final_time_test.cpp)
gaitopt_test(fd_backend_test solve/fd_backend_test.cpp)
gaitopt_test(nlp_evaluator_test solve/nlp_evaluator_test.cpp)
gaitopt_test(backends_test solve/backends_test.cpp)
gaitopt_test(reference_dgemm_test solve/reference_dgemm_test.cpp)
target_link_libraries(reference_dgemm_test PRIVATE gaitopt_kkt_interposer)
gaitopt_test(spec_test run/spec_test.cpp)
gaitopt_test(osim_import_test io/osim_import_test.cpp)
gaitopt_test(table_errors_test io/table_errors_test.cpp)
gaitopt_test(pendulum_guess_test problems/pendulum_guess_test.cpp)
gaitopt_test(pendulum_table_test problems/pendulum_table_test.cpp)
gaitopt_test(skeleton_muscle_kernel_test problems/skeleton_muscle_kernel_test.cpp)
gaitopt_test(predictive2d_test problems/predictive2d_test.cpp)
gaitopt_test(predictive3d_test problems/predictive3d_test.cpp)
gaitopt_test(tracked_trial_test problems/tracked_trial_test.cpp)
gaitopt_test(tracking3d_test problems/tracking3d_test.cpp)
gaitopt_test(musculoskeletal_test problems/musculoskeletal_test.cpp)
gaitopt_test(memory_estimate_test run/memory_estimate_test.cpp)
gaitopt_test(fit_surrogates_test run/fit_surrogates_test.cpp)
gaitopt_test(sweep_test sweep/sweep_test.cpp)
gaitopt_test(compare_reports_test report/compare_reports_test.cpp)
gaitopt_test(report_folder_test report/report_folder_test.cpp)
gaitopt_test(curves_test report/curves_test.cpp)
gaitopt_test(cli_test app/cli_test.cpp)
gaitopt_test(sweep_cli_test app/sweep_cli_test.cpp)
gaitopt_test(report_cli_test app/report_cli_test.cpp)
gaitopt_test(memory_cli_test app/memory_cli_test.cpp)
add_dependencies(memory_cli_test gaitopt)
add_dependencies(report_cli_test gaitopt gaitopt-test-hooks)
add_dependencies(sweep_cli_test gaitopt gaitopt-test-hooks)
gaitopt_test(slurm_cli_test app/slurm_cli_test.cpp)
add_dependencies(slurm_cli_test gaitopt)
add_dependencies(cli_test gaitopt gaitopt-test-hooks)
gaitopt_test(linear_system_cli_test app/linear_system_cli_test.cpp)
add_dependencies(linear_system_cli_test gaitopt)
gaitopt_test(predictive2d_cli_test app/predictive2d_cli_test.cpp)
add_dependencies(predictive2d_cli_test gaitopt)
gaitopt_test(tracking3d_cli_test app/tracking3d_cli_test.cpp)
add_dependencies(tracking3d_cli_test gaitopt)
gaitopt_test(predictive3d_cli_test app/predictive3d_cli_test.cpp)
add_dependencies(predictive3d_cli_test gaitopt)
gaitopt_test(own_model_cli_test app/own_model_cli_test.cpp)
add_dependencies(own_model_cli_test gaitopt)

# Simbody is the oracle. Debian's Simbody 3.7 was built without NDEBUG and its State layout
# depends on it, so code including its headers must not define NDEBUG (simbody#701).
gaitopt_test(inverse_dynamics_trace_test dynamics/inverse_dynamics_trace_test.cpp)
gaitopt_test(degroote2016_test muscle/degroote2016_test.cpp)
gaitopt_test(bhargava2004_test muscle/bhargava2004_test.cpp)
gaitopt_test(geometry_path_test muscle/geometry_path_test.cpp)
gaitopt_test(surrogate_test muscle/surrogate_test.cpp)
gaitopt_test(body_inertia_test dynamics/body_inertia_test.cpp)
gaitopt_test(smooth_contact_test dynamics/smooth_contact_test.cpp)
gaitopt_test(planar_chain_simbody_test dynamics/planar_chain_simbody_test.cpp)
target_link_libraries(planar_chain_simbody_test PRIVATE SimTKsimbody SimTKmath SimTKcommon)
target_compile_options(planar_chain_simbody_test PRIVATE -UNDEBUG)
# Simbody 3.7's headers do not compile as C++20 (ambiguous rewritten operator== in
# ContactGeometry.h), so the oracle is compiled as C++17; the code it tests is plain C++17.
set_target_properties(planar_chain_simbody_test PROPERTIES CXX_STANDARD 17)

gaitopt_test(inverse_dynamics_simbody_test dynamics/inverse_dynamics_simbody_test.cpp)
target_link_libraries(inverse_dynamics_simbody_test PRIVATE SimTKsimbody SimTKmath SimTKcommon pugixml::pugixml)
target_compile_options(inverse_dynamics_simbody_test PRIVATE -UNDEBUG)
set_target_properties(inverse_dynamics_simbody_test PROPERTIES CXX_STANDARD 17)

gaitopt_test(smooth_contact_simbody_test dynamics/smooth_contact_simbody_test.cpp)
target_link_libraries(smooth_contact_simbody_test PRIVATE SimTKsimbody SimTKmath SimTKcommon)
target_compile_options(smooth_contact_simbody_test PRIVATE -UNDEBUG)
set_target_properties(smooth_contact_simbody_test PROPERTIES CXX_STANDARD 17)

# Simbody behind an interface without its headers, for oracle tests compiled as C++20.
add_library(simbody_contact_oracle STATIC dynamics/simbody_contact_oracle.cpp)
target_include_directories(simbody_contact_oracle PUBLIC ${tests_root})
target_link_libraries(simbody_contact_oracle PUBLIC gaitopt_core SimTKsimbody SimTKmath SimTKcommon)
target_compile_options(simbody_contact_oracle PRIVATE -UNDEBUG)
set_target_properties(simbody_contact_oracle PROPERTIES CXX_STANDARD 17)
gaitopt_test(tracking3d_contact_simbody_test problems/tracking3d_contact_simbody_test.cpp)
target_link_libraries(tracking3d_contact_simbody_test PRIVATE simbody_contact_oracle)
gaitopt_test(muscle_assembly_test problems/muscle_assembly_test.cpp)
target_link_libraries(muscle_assembly_test PRIVATE simbody_contact_oracle)

# Layers (docs/design.md): an include against the layer order does not compile. Two probes
# built with the io layer's include path (core/io and the layers below it): one includes
# headers of io, muscle, ad and common and compiles; the other includes core/run's spec.hpp and
# must fail for want of that header. They are built by the tests, never by `all`.
foreach(probe allowed violation)
  add_library(layer_probe_${probe} OBJECT EXCLUDE_FROM_ALL layers/io_includes_${probe}.cpp)
  target_link_libraries(layer_probe_${probe} PRIVATE gaitopt_io)
  add_test(NAME Layers.${probe}_include
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layer_probe_${probe})
  set_tests_properties(Layers.${probe}_include PROPERTIES RESOURCE_LOCK build_tree)
endforeach()
set_tests_properties(Layers.violation_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "core/run/spec.hpp: No such file or directory")

# The problem interface (core/ocp/ocp_problem.hpp): a class without `dynamics` is refused, and the
# compiler says which requirement failed.
add_library(ocp_problem_probe OBJECT EXCLUDE_FROM_ALL ocp/ocp_problem_probe.cpp)
target_link_libraries(ocp_problem_probe PRIVATE gaitopt_ocp)
add_test(NAME Ocp.AProblemWithoutDynamicsIsRefusedByName
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ocp_problem_probe)
set_tests_properties(Ocp.AProblemWithoutDynamicsIsRefusedByName PROPERTIES
                     RESOURCE_LOCK build_tree
                     PASS_REGULAR_EXPRESSION "required expression [^ ]*problem.dynamics")

# The documentation's references: formulation citations and relative links resolve.
add_test(NAME Docs.ReferencesResolve
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.sh ${PROJECT_SOURCE_DIR})
