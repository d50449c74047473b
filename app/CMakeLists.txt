# The app layer: CLI11 commands that parse arguments, call core and map outcomes to exit codes.
# Its headers are found through an include root of their own, as core's layers' are.
set(app_root ${CMAKE_BINARY_DIR}/layers/app)
file(MAKE_DIRECTORY ${app_root})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${app_root}/app SYMBOLIC)

# What a process that solves sets up for itself (the allocator, SCOTCH's threads, the BLAS it
# runs on): the gaitopt command and the tests' main.
add_library(gaitopt_process STATIC process_setup.cpp)
target_include_directories(gaitopt_process PUBLIC ${app_root})
target_link_libraries(gaitopt_process PUBLIC gaitopt_solve)

# The command line as a library: the gaitopt command is main.cpp around it, and the test build's
# command (tests/app/gaitopt_with_test_hooks.cpp) the same program with test hooks.
add_library(gaitopt_cli STATIC cli.cpp compare_command.cpp model_commands.cpp spec_commands.cpp
                               sweep_command.cpp)
target_link_libraries(gaitopt_cli PUBLIC gaitopt_sweep gaitopt_process CLI11::CLI11)
target_compile_definitions(gaitopt_cli PRIVATE GAITOPT_VERSION="${PROJECT_VERSION}")

add_executable(gaitopt main.cpp)
target_link_libraries(gaitopt PRIVATE gaitopt_cli gaitopt_kkt_interposer)
# `cmake --install build/release --prefix ~/.local` puts gaitopt on PATH (PREFIX/bin) with its
# data and the shipped specs under PREFIX/share/gaitopt (the specs find the data as in the tree).
install(TARGETS gaitopt RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/specs DESTINATION share/gaitopt)
