# Google Benchmark programs: they report, they do not assert. Built with the tool (-O2).
add_executable(kernel_bench kernel_bench.cpp)
target_link_libraries(kernel_bench PRIVATE gaitopt_core benchmark::benchmark)
