#pragma once
// The files `ukemi merge` writes (docs/outputs.md "Sweeps"), each atomically: sweep.csv (one
// row per finished run: index, varied values in SI, pass/fail, exit code, every deterministic
// metric), sweep.json (the same with the values as written, every metric, the missing runs and
// the push boundaries) and junit.xml (one test case per run, missing runs as errors).
#include <string>
#include <vector>

#include "sweep/push_boundary.h"
#include "sweep/sweep_results.h"

namespace ukemi {

void WriteSweepCsv(const std::string& path, const SweepResults& results);
void WriteSweepJson(const std::string& path, const SweepResults& results,
                    const std::vector<PushBoundary>& boundaries);
void WriteSweepJunit(const std::string& path, const SweepResults& results);

/// "push.1.magnitude=150 N, push.1.direction=90 deg"
std::string DescribeRunValues(const RunRecord& record);

}  // namespace ukemi
