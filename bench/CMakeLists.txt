find_package(benchmark REQUIRED)
add_executable(mhs_bench bench_grid.cpp bench_puzzle.cpp)
target_link_libraries(mhs_bench PRIVATE mhs_grid mhs_puzzle benchmark::benchmark_main)
target_compile_definitions(mhs_bench PRIVATE MHS_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
