add_executable(gaitopt main.cpp sweep_command.cpp)
target_link_libraries(gaitopt PRIVATE gaitopt_core CLI11::CLI11)
target_include_directories(gaitopt PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(gaitopt PRIVATE GAITOPT_VERSION="${PROJECT_VERSION}")
