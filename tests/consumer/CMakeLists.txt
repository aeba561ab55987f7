# A tiny project that uses an installed mhs through find_package.
cmake_minimum_required(VERSION 3.25)
project(mhs_consumer LANGUAGES CXX)
find_package(mhs 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mhs::grid)
