# Google Benchmark programs: they report, they do not assert. Built with the tool (-O2).
add_executable(kernel_bench kernel_bench.cpp)
target_link_libraries(kernel_bench PRIVATE gaitopt_core benchmark::benchmark)
add_executable(walking_bench walking_bench.cpp)
target_link_libraries(walking_bench PRIVATE gaitopt_core benchmark::benchmark)
target_compile_definitions(walking_bench PRIVATE GAITOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(dense_block_bench dense_block_bench.cpp)
target_link_libraries(dense_block_bench PRIVATE gaitopt_kkt_interposer lapack blas benchmark::benchmark)
