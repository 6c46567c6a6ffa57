# Sweeps (sweep/, `ukemi sweep` / `ukemi merge`): unit tests of the plan and the merge, then
# the tool end to end (a 12-run sweep of small_push, unsharded vs 4 shards through GNU
# parallel, resume after SIGINT), then the same sweep as a Slurm array job on a single-node
# cluster the script starts and stops (root only). Labels: sweep; the end-to-end ones also
# "long" (ctest -L long lists the slow tests).
find_package(ZLIB REQUIRED)
add_executable(sweep_unit_tests sweep_plan_test.cc sweep_merge_test.cc)
target_link_libraries(sweep_unit_tests
  PRIVATE ukemi_sweep ZLIB::ZLIB fmt::fmt GTest::gtest_main ukemi_warnings)
# gtest_add_tests (not _discover_): the test names are known at configure time, so that every
# label sticks (gtest_discover_tests keeps only the first of a list).
gtest_add_tests(TARGET sweep_unit_tests TEST_LIST _sweep_unit)
set_tests_properties(${_sweep_unit} PROPERTIES LABELS "unit;sweep")

if(NOT TARGET ukemi)
  return()
endif()
add_executable(sweep_e2e_tests sweep_e2e_test.cc)
target_include_directories(sweep_e2e_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(sweep_e2e_tests PRIVATE
  UKEMI_EXE="$<TARGET_FILE:ukemi>" UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
target_link_libraries(sweep_e2e_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main
  ukemi_warnings)
add_dependencies(sweep_e2e_tests ukemi)
gtest_add_tests(TARGET sweep_e2e_tests TEST_LIST _sweep_e2e)
set_tests_properties(${_sweep_e2e} PROPERTIES TIMEOUT 300 LABELS "e2e;sweep;long")

add_test(NAME sweep.slurm_array_job
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:ukemi>
          ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(sweep.slurm_array_job PROPERTIES TIMEOUT 300 LABELS "e2e;sweep;slurm;long")
