# Fuzz harnesses, one per reader of user input. In a fuzz build (-DGAITOPT_FUZZ=ON, clang;
# scripts/fuzz.sh) each links libFuzzer; in the normal build each is linked with replay_main.cpp
# and ctest replays its regression inputs (regressions/<target>/: every input that ever made a
# harness fail) and the shipped files it reads.

set(src ${PROJECT_SOURCE_DIR})
file(GLOB shipped_specs ${src}/specs/*/*.yaml)
file(GLOB shipped_models ${src}/data/models/*.yaml)
file(GLOB shipped_tables ${src}/data/*/*.mot ${src}/data/*/*.sto ${src}/data/*/*.csv)
file(GLOB shipped_surrogates ${src}/data/surrogates/*.yaml)
set(seeds_spec ${shipped_specs})
set(seeds_model_yaml ${shipped_models})
set(seeds_osim "")
set(seeds_tables ${shipped_tables})
set(seeds_surrogates ${shipped_surrogates})
file(GLOB seeds_sweep ${src}/specs/sweeps/*.yaml)
file(GLOB seeds_metrics ${src}/tests/baselines/regression/runs/*/metrics.json)

foreach(target spec model_yaml osim tables surrogates sweep metrics)
  set(exe fuzz_${target})
  if(GAITOPT_FUZZ)
    add_executable(${exe} fuzz_${target}.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${exe} fuzz_${target}.cpp replay_main.cpp)
    add_test(NAME fuzz_replay_${target}
             COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target} ${seeds_${target}})
    set_tests_properties(fuzz_replay_${target} PROPERTIES TIMEOUT 300)
  endif()
  target_link_libraries(${exe} PRIVATE gaitopt_core)
  target_include_directories(${exe} PRIVATE ${tests_root})
  target_compile_definitions(${exe} PRIVATE GAITOPT_TEST_SOURCE_DIR="${src}")
endforeach()
