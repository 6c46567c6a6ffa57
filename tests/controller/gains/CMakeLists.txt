# Tests of controller/gains: the closed forms of the 1-dof analysis against a numerical
# integration, the NLP of Eq. 3.20 against a dense grid, and `ukemi gains1d` end to end.
add_executable(gains_tests one_dof_test.cc one_dof_nlp_test.cc servo_bounds_test.cc)
target_link_libraries(gains_tests PRIVATE ukemi_controller_gains GTest::gtest_main ukemi_warnings)
gtest_discover_tests(gains_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")

if(TARGET ukemi)
  add_executable(gains1d_e2e_tests gains1d_e2e_test.cc)
  target_include_directories(gains1d_e2e_tests PRIVATE ${UKEMI_SOURCE_DIR})
  target_compile_definitions(gains1d_e2e_tests PRIVATE UKEMI_EXE="$<TARGET_FILE:ukemi>")
  target_link_libraries(gains1d_e2e_tests PRIVATE GTest::gtest_main ukemi_warnings)
  add_dependencies(gains1d_e2e_tests ukemi)
  gtest_discover_tests(gains1d_e2e_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 120 LABELS "e2e;controller")
endif()

# The post-impact adaptive-gain QP (§3.3.2) on hrp4like and JVRC-1 (needs a World for the
# model), on a 1-dof closed form, against both backends and the Ipopt reference of tests/controller/qp.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_executable(adaptive_qp_tests adaptive_qp_test.cc adaptive_qp_one_joint_test.cc
               ${UKEMI_SOURCE_DIR}/tests/controller/qp/ipopt_reference.cc)
target_link_libraries(adaptive_qp_tests PRIVATE ukemi_controller_adaptive ukemi_engine
                      PkgConfig::IPOPT ukemi_warnings GTest::gtest_main)
target_include_directories(adaptive_qp_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(adaptive_qp_tests PRIVATE
  UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(adaptive_qp_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")
# CMake 3.25 keeps only the first of gtest_discover_tests LABELS: label the folder instead.
set_property(DIRECTORY PROPERTY LABELS unit controller)
