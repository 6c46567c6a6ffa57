# Tests of controller/qp: every backend against Ipopt on the same fixtures (built in, and every
# *.qp dump in data/, globbed at run time), the warm start, the dump format.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(qp_test_fixtures STATIC qp_fixtures.cc)
target_include_directories(qp_test_fixtures PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(qp_test_fixtures PUBLIC ukemi_controller_qp PRIVATE ukemi_warnings)

add_executable(qp_tests qp_test.cc qp_io_test.cc ipopt_reference.cc)
target_link_libraries(qp_tests PRIVATE qp_test_fixtures ukemi_controller_qp PkgConfig::IPOPT
                      ukemi_warnings GTest::gtest_main)
target_compile_definitions(qp_tests PRIVATE
  UKEMI_QP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Labels "unit" and "controller". CMake 3.25's gtest_discover_tests writes a list-valued
# PROPERTIES LABELS "unit;controller" as two words (the tests get "unit" only: ctest -L
# controller finds nothing), so the second label is a directory label, which CTest adds to every
# test of this folder.
gtest_discover_tests(qp_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
set_property(DIRECTORY APPEND PROPERTY LABELS controller)
