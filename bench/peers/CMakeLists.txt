# SMHA* against OMPL's RRTConnect and BIT* on the same cases and collision geometry.
add_executable(mhs_ompl_peers ompl_tpcap.cpp)
target_include_directories(mhs_ompl_peers SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(mhs_ompl_peers PRIVATE mhs_parking ${MHS_OMPL_LIBRARY})
