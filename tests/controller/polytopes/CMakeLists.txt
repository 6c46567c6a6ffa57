# Tests of controller/polytopes: the pure geometry against closed forms and a brute-force vertex
# enumeration (no robot), and the limb force map of Eq. 4.6 on a closed-form 2-link arm and on
# hrp4like and JVRC-1 (needs a World for the model) against a direct KKT solve. Test names are
# prefixed "polytopes." (ctest -R polytopes).
add_executable(polytope_tests polytope_test.cc intersect_test.cc)
target_link_libraries(polytope_tests PRIVATE ukemi_controller_polytopes GTest::gtest_main
                      ukemi_warnings)
target_include_directories(polytope_tests PRIVATE ${UKEMI_SOURCE_DIR})
gtest_discover_tests(polytope_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "polytopes."
                     PROPERTIES LABELS "unit;controller")

add_executable(limb_polytope_tests limb_polytope_test.cc)
target_link_libraries(limb_polytope_tests PRIVATE ukemi_controller_polytopes ukemi_engine
                      GTest::gtest_main ukemi_warnings)
target_include_directories(limb_polytope_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(limb_polytope_tests PRIVATE
  UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(limb_polytope_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "polytopes."
                     PROPERTIES LABELS "unit;controller")
# CMake 3.25 keeps only the first of gtest_discover_tests LABELS: label the folder instead.
set_property(DIRECTORY PROPERTY LABELS unit controller)
