# Tests of controller/singularity (Def. 1, Eq. 2.1), on hand-built arms.
add_executable(singularity_tests singularity_test.cc)
target_link_libraries(singularity_tests PRIVATE ukemi_controller_singularity ukemi_warnings
                      GTest::gtest_main)
target_include_directories(singularity_tests PRIVATE ${UKEMI_SOURCE_DIR})
gtest_discover_tests(singularity_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")
# CMake 3.25's gtest_discover_tests flattens the LABELS list (the tests get only "unit"; ctest -L
# controller finds none): the directory property labels every test of this folder with both.
set_property(DIRECTORY PROPERTY LABELS unit controller)
