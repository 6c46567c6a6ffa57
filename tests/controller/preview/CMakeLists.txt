# Tests of controller/preview (thesis §4.2–4.3, Appendix B): the condensed LMPC against
# step-by-step simulation and closed forms, the FDQP on symmetric, wall and infeasible set-ups
# against both backends and the Ipopt reference of tests/controller/qp, and
# FDQP → LMPC → CoM trajectory.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_executable(lmpc_tests lmpc_test.cc ${UKEMI_SOURCE_DIR}/tests/controller/qp/ipopt_reference.cc)
target_include_directories(lmpc_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_link_libraries(lmpc_tests PRIVATE ukemi_controller_lmpc PkgConfig::IPOPT ukemi_warnings
                      GTest::gtest_main)
gtest_discover_tests(lmpc_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(fdqp_tests force_distribution_test.cc
               ${UKEMI_SOURCE_DIR}/tests/controller/qp/ipopt_reference.cc)
target_include_directories(fdqp_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_link_libraries(fdqp_tests PRIVATE ukemi_controller_fdqp ukemi_controller_lmpc
                      PkgConfig::IPOPT ukemi_warnings GTest::gtest_main)
gtest_discover_tests(fdqp_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
# The whole preview on hrp4like against a wall (needs a World for the model), and its thread
# pool: serial and parallel plans are identical.
add_executable(preview_tests preview_test.cc)
target_include_directories(preview_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(preview_tests PRIVATE
  UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
target_link_libraries(preview_tests PRIVATE ukemi_controller_preview ukemi_controller_polytopes
                      ukemi_engine ukemi_warnings GTest::gtest_main)
gtest_discover_tests(preview_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
# CMake 3.25 keeps only the first of gtest_discover_tests LABELS: label the folder instead.
set_property(DIRECTORY PROPERTY LABELS unit controller)
