# The scenario language (docs/scenario-language.md): lexer → parser → syntax tree → checks
# → Scenario (scenario.h), with its diagnostics, includes, `--set` overrides and `vary` lines.
add_library(ukemi_dsl
  box_overlap.cc
  builder.cc
  checker.cc
  expectation_grammar.cc
  expectation_parser.cc
  grammar.cc
  lexer.cc
  materials.cc
  overrides.cc
  parse.cc
  parser.cc
  reporter.cc
  resolve.cc
  robot_names.cc
  scenario_reader.cc
  source_loader.cc
  source_set.cc
  suggest.cc
  token.cc
  units.cc
  value_parser.cc
  vary_parser.cc
  vary_resolver.cc
)
target_include_directories(ukemi_dsl PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_dsl
  PUBLIC ukemi_engine ukemi_controller Eigen3::Eigen
  PRIVATE ukemi_warnings)
if(UKEMI_FUZZ)
  # Coverage feedback for the fuzzer (tests/dsl/fuzz_parser.cc), and the sanitizers it runs with.
  target_compile_options(ukemi_dsl PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(ukemi_dsl PUBLIC -fsanitize=address,undefined)
endif()
