#pragma once
// `ukemi compare`: one scenario under several strategies, side by side (table and compare.json).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "report/run_report.h"

namespace ukemi {
struct KneeStop;
}

namespace ukemi {

/// One strategy's run and the folder its outputs went to.
struct CompareEntry {
  RunReport report;
  std::string out_dir;
};

/// {"scenario", "file", "runs": [{"strategy", "out", "passed", "complete", "metrics",
/// "table"}]}; "table" is the run's column of the console table (StrategyTableRows, `knee`
/// parallel to `entries`): {"fall detected": "yes at 0.12 s", ...}, in the table's order.
nlohmann::ordered_json CompareJson(const std::vector<CompareEntry>& entries,
                                   const std::vector<KneeStop>& knee = {});

/// Writes CompareJson(entries, knee) to `path` atomically.
void WriteCompareJson(const std::string& path, const std::vector<CompareEntry>& entries,
                      const std::vector<KneeStop>& knee = {});

}  // namespace ukemi
