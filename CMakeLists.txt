cmake_minimum_required(VERSION 3.25)
project(mhs VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Multi-heuristic search: A*, weighted A*, SMHA*, IMHA*, bidirectional")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MHS_BUILD_TESTS "Build the tests" ON)
option(MHS_BUILD_BENCH "Build the Google Benchmark microbenchmarks" ON)
option(MHS_BUILD_APPS "Build the mhs command-line tool" ON)
option(MHS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MHS_TSAN "Build with ThreadSanitizer (the threaded tests: tsan preset)" OFF)
option(MHS_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(MHS_BUILD_PYTHON "Build the Python package (skipped with a message when pybind11 is missing)" ON)

if(MHS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MHS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MHS_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

include(GNUInstallDirs)
set(MHS_WARNINGS -Wall -Wextra -Wpedantic -Werror)

# Header-only layers
add_library(mhs_search INTERFACE)
target_include_directories(mhs_search INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/search/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(mhs_search INTERFACE cxx_std_20)
set_target_properties(mhs_search PROPERTIES EXPORT_NAME search)
add_library(mhs::search ALIAS mhs_search)

add_library(mhs_heuristics INTERFACE)
target_include_directories(mhs_heuristics INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/heuristics/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mhs_heuristics INTERFACE mhs_search)
set_target_properties(mhs_heuristics PROPERTIES EXPORT_NAME heuristics)
add_library(mhs::heuristics ALIAS mhs_heuristics)

add_library(mhs_common INTERFACE)
target_include_directories(mhs_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/domains/common/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(mhs_common INTERFACE cxx_std_20)
set_target_properties(mhs_common PROPERTIES EXPORT_NAME common)
add_library(mhs::common ALIAS mhs_common)

# Domains: one library each, named mhs::NAME, with its headers in domains/NAME/include.
# mhs_domain(NAME SOURCES... LINKS public-deps... [PRIVATE_LINKS private-deps...])
find_package(nlohmann_json 3 REQUIRED)
function(mhs_domain name)
  cmake_parse_arguments(D "" "" "SOURCES;LINKS;PRIVATE_LINKS" ${ARGN})
  add_library(mhs_${name} ${D_SOURCES})
  target_include_directories(mhs_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/domains/${name}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(mhs_${name} PUBLIC ${D_LINKS} PRIVATE ${D_PRIVATE_LINKS})
  target_compile_options(mhs_${name} PRIVATE ${MHS_WARNINGS})
  set_target_properties(mhs_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  add_library(mhs::${name} ALIAS mhs_${name})
endfunction()

mhs_domain(grid SOURCES domains/grid/src/movingai.cpp domains/grid/src/scenario_solver.cpp LINKS mhs_search mhs_heuristics mhs_common)
mhs_domain(puzzle SOURCES domains/puzzle/src/instances.cpp domains/puzzle/src/instance_solver.cpp LINKS mhs_search mhs_heuristics mhs_common)
mhs_domain(parking
  SOURCES domains/parking/src/vehicle.cpp domains/parking/src/scenario.cpp
          domains/parking/src/occupancy.cpp domains/parking/src/collision.cpp
          domains/parking/src/environment.cpp domains/parking/src/footprint_reachability.cpp
          domains/parking/src/hybrid_domain.cpp domains/parking/src/shortcut.cpp
          domains/parking/src/planner.cpp domains/parking/src/report.cpp domains/parking/src/lot.cpp
          domains/parking/src/sweep.cpp domains/parking/src/plan_settings.cpp
  LINKS mhs_search mhs_heuristics mhs_common PRIVATE_LINKS mhs_robot nlohmann_json::nlohmann_json)
# What every robot domain shares: costmap, swept cells, footprints, pictures, plan outcome.
mhs_domain(robot
  SOURCES domains/robot/src/costmap.cpp domains/robot/src/swept_cells.cpp
          domains/robot/src/footprint.cpp domains/robot/src/svg_map.cpp
          domains/robot/src/distance_transform.cpp
  LINKS mhs_search mhs_common PRIVATE_LINKS mhs_grid)
mhs_domain(lattice
  SOURCES domains/lattice/src/primitives.cpp domains/lattice/src/environment.cpp
          domains/lattice/src/lattice_domain.cpp domains/lattice/src/lattice_heuristics.cpp
          domains/lattice/src/block_heading_table.cpp
          domains/lattice/src/planner.cpp domains/lattice/src/report.cpp
  LINKS mhs_search mhs_robot mhs_common PRIVATE_LINKS nlohmann_json::nlohmann_json)
mhs_domain(arm
  SOURCES domains/arm/src/robarm.cpp domains/arm/src/arm_domain.cpp domains/arm/src/goal_configurations.cpp
          domains/arm/src/body_routes.cpp domains/arm/src/king_hops.cpp
          domains/arm/src/reach_slack.cpp domains/arm/src/route_length.cpp domains/arm/src/connect_trees.cpp domains/arm/src/arm_planner.cpp domains/arm/src/report.cpp
  LINKS mhs_search mhs_heuristics mhs_robot mhs_common PRIVATE_LINKS nlohmann_json::nlohmann_json)

if(MHS_BUILD_APPS)
  add_subdirectory(apps/mhs)
endif()
if(MHS_BUILD_PYTHON AND NOT MHS_SANITIZE AND NOT MHS_FUZZ)
  # An ASan extension would not load into a plain interpreter; a TSan one loads with libtsan
  # preloaded (the Python.Threads test).
  add_subdirectory(python)
endif()

# Install and export
install(TARGETS mhs_search mhs_heuristics mhs_common mhs_grid mhs_puzzle mhs_parking mhs_robot
                mhs_lattice mhs_arm EXPORT mhsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY search/include/ heuristics/include/ domains/common/include/
                  domains/grid/include/ domains/puzzle/include/ domains/parking/include/
                  domains/robot/include/ domains/lattice/include/ domains/arm/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mhsTargets NAMESPACE mhs:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mhs)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/mhsConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/mhsConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mhs)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mhsConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mhsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mhsConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mhs)

if(MHS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(MHS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MHS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
