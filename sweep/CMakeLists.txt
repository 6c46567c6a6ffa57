# Sweeps (docs/cli.md "ukemi sweep"): a scenario's variations → per-run `--set` overrides,
# shards, run records, and the merged outputs (sweep.csv, sweep.json, junit.xml, PNG maps).
add_library(ukemi_sweep
  variation_value.cc
  sweep_plan.cc
  shard.cc
  run_record.cc
  sweep_results.cc
  push_boundary.cc
  sweep_csv.cc
  sweep_json.cc
  sweep_junit.cc
  sweep_maps.cc
)
target_include_directories(ukemi_sweep PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_sweep
  PUBLIC ukemi_report ukemi_image nlohmann_json::nlohmann_json
  PRIVATE ukemi_canvas ukemi_warnings fmt::fmt)
