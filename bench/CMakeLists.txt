find_package(benchmark REQUIRED)
add_executable(mhs_bench bench_grid.cpp bench_puzzle.cpp bench_parking.cpp bench_robots.cpp)
target_link_libraries(mhs_bench PRIVATE mhs_grid mhs_puzzle mhs_parking mhs_lattice mhs_arm
                      benchmark::benchmark_main)
target_compile_definitions(mhs_bench PRIVATE MHS_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

# Peers: OMPL, only when it is installed (libompl-dev); the core never depends on it.
find_package(ompl QUIET)
if(ompl_FOUND OR OMPL_FOUND)
  message(STATUS "OMPL ${OMPL_VERSION} found: building the OMPL peer benchmarks")
  target_sources(mhs_bench PRIVATE peers/bench_ompl_reeds_shepp.cpp)
  target_include_directories(mhs_bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # OMPL's config lists Boost libraries whose -dev packages libompl-dev does not pull in; the
  # OMPL library itself is all these benchmarks link.
  find_library(MHS_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH REQUIRED)
  target_link_libraries(mhs_bench PRIVATE ${MHS_OMPL_LIBRARY})
  add_subdirectory(peers)
endif()

# Round robin against DTS on an ensemble of weak tile heuristics (a table from one run).
add_executable(mhs_dts_tiles dts_tiles.cpp)
target_link_libraries(mhs_dts_tiles PRIVATE mhs_puzzle)
target_compile_definitions(mhs_dts_tiles PRIVATE MHS_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
