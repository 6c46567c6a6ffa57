#pragma once
// `ukemi compare`: one scenario under several strategies, side by side (table and compare.json).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "report/run_report.h"

namespace ukemi {

/// One strategy's run and the folder its outputs went to.
struct CompareEntry {
  RunReport report;
  std::string out_dir;
};


/// {"scenario", "file", "runs": [{"strategy", "out", "passed", "complete", "metrics"}]}.
nlohmann::ordered_json CompareJson(const std::vector<CompareEntry>& entries);

/// Writes CompareJson(entries) to `path` atomically.
void WriteCompareJson(const std::string& path, const std::vector<CompareEntry>& entries);

}  // namespace ukemi
