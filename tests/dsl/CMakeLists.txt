# Tests of the scenario language (dsl/): one per construct, exact diagnostics, includes,
# `--set`, robot names, the scenes, and a bounded robustness run over mutated inputs.
add_executable(dsl_tests
  check_diagnostics_test.cc
  controller_statement_test.cc
  docs_test.cc
  expectations_test.cc
  includes_test.cc
  lexer_test.cc
  overrides_test.cc
  robustness_test.cc
  robot_names_test.cc
  published_robot_test.cc
  scenes_test.cc
  set_diagnostics_test.cc
  statements_test.cc
  syntax_diagnostics_test.cc
  units_test.cc
  vary_diagnostics_test.cc
  vary_test.cc
)
target_link_libraries(dsl_tests PRIVATE ukemi_dsl GTest::gtest_main ukemi_warnings)
target_compile_definitions(dsl_tests PRIVATE
  UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(dsl_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS "unit;dsl")

# libFuzzer target (clang only): scripts/fuzz.sh configures build-fuzz/ with -DUKEMI_FUZZ=ON.
if(UKEMI_FUZZ)
  add_executable(fuzz_parser fuzz_parser.cc)
  target_compile_options(fuzz_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_parser PRIVATE ukemi_dsl ukemi_warnings)
endif()
