# The safe-fall matrix (issue "Safe falls on every humanoid", docs/controller.md "The matrix"):
# each scene of scenes/matrix under stiff, adaptive and adaptive_mpc, its own expectations and
# the compliant strategies' IMU peaks against stiff's. Label `matrix`: `ctest -L matrix`. The
# README's test command leaves it out (-LE matrix) until every cell holds; docs/controller.md
# reports each cell.
add_executable(ukemi_matrix_tests matrix_test.cc)
target_link_libraries(ukemi_matrix_tests PRIVATE ukemi::ukemi GTest::gtest_main ukemi_warnings)
target_compile_definitions(ukemi_matrix_tests PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
gtest_discover_tests(ukemi_matrix_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "matrix" TIMEOUT 900)
