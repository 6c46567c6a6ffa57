# Tests of controller/geometry: the canonical 3-D hull mesh, the 2-D monotone chain and the
# closest point of a segment, on hand-built and seeded random point sets.
add_executable(geometry_tests hull_mesh_test.cc monotone_chain_test.cc segment_test.cc)
target_link_libraries(geometry_tests PRIVATE ukemi_controller_geometry ukemi_warnings
                      GTest::gtest_main)
target_include_directories(geometry_tests PRIVATE ${UKEMI_SOURCE_DIR})
gtest_discover_tests(geometry_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "geometry."
                     PROPERTIES LABELS "unit;controller")
# CMake 3.25 keeps only the first of gtest_discover_tests LABELS: label the folder instead.
set_property(DIRECTORY PROPERTY LABELS unit controller)
