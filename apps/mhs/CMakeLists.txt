find_package(CLI11 CONFIG REQUIRED)
add_executable(mhs_cli main.cpp grid_command.cpp puzzle_command.cpp plan_command.cpp lot_command.cpp
                       bench_command.cpp lattice_command.cpp arm_command.cpp)
set_target_properties(mhs_cli PROPERTIES OUTPUT_NAME mhs)
target_link_libraries(mhs_cli PRIVATE mhs_grid mhs_puzzle mhs_parking mhs_lattice mhs_arm CLI11::CLI11)
target_compile_options(mhs_cli PRIVATE ${MHS_WARNINGS})
install(TARGETS mhs_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
