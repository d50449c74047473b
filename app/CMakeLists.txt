add_executable(gaitopt main.cpp)
target_link_libraries(gaitopt PRIVATE gaitopt_core CLI11::CLI11)
target_compile_definitions(gaitopt PRIVATE GAITOPT_VERSION="${PROJECT_VERSION}")
