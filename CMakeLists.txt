cmake_minimum_required(VERSION 3.25)
project(gaitopt VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Release | Debug | DebugAsan" FORCE)
endif()
# Release is -O2 (not CMake's -O3): measured to be as fast for this code, and what benchmarks use.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")
# Debug with AddressSanitizer and UndefinedBehaviorSanitizer, for the test suite.
set(sanitize "-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined")
set(CMAKE_CXX_FLAGS_DEBUGASAN "-O0 -g ${sanitize}")
set(CMAKE_C_FLAGS_DEBUGASAN "-O0 -g ${sanitize}")
set(CMAKE_EXE_LINKER_FLAGS_DEBUGASAN "${sanitize}")

add_compile_options(-Wall -Wextra -Wpedantic)

# Fuzz build (scripts/fuzz.sh, clang): every object instrumented for libFuzzer's coverage and
# checked by ASan + UBSan; only the core library and the harnesses of tests/fuzz are built.
option(GAITOPT_FUZZ "build the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)
if(GAITOPT_FUZZ)
  set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                 -fno-omit-frame-pointer -g -O1)
  add_compile_options(${fuzz_flags})
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(pugixml REQUIRED)

add_subdirectory(core)
# The tests' own headers (tests/test_support.hpp, …) through an include root of their own, as
# core's layers' (core/CMakeLists.txt).
set(tests_root ${CMAKE_BINARY_DIR}/layers/tests)
file(MAKE_DIRECTORY ${tests_root})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/tests ${tests_root}/tests SYMBOLIC)
if(GAITOPT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(app)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  find_package(Simbody 3.7 REQUIRED)
  add_subdirectory(tests)
endif()
