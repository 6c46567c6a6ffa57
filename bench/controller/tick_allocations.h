#pragma once
// Heap allocations per control tick (issue "One idea per folder, arrows one way", point 6):
// a counting malloc (tick_allocations.cc) and a hook and a model that wrap the
// scenario's own controller and the World's RobotModel, so that each tick's allocations are
// counted in all, and inside the model's queries.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ukemi/ukemi.h"

namespace ukemi::bench {

/// Heap allocations (malloc, calloc, realloc and the aligned forms, every thread) since the
/// program started.
std::uint64_t AllocationCount();

/// Per phase of the controller ("standing", "falling", ...): the allocations of each tick,
/// the allocations inside RobotModel queries during those ticks, and how many frame look-ups
/// by name (FindFrame) the ticks made.
/// One RobotModel query's calls and what they allocated, over a phase.
struct QueryAllocations {
  std::uint64_t calls = 0, allocations = 0;
};

struct TickAllocations {
  std::vector<std::uint64_t> total, model;
  std::vector<int> find_frame;
  /// By query name (a literal, so that counting allocates nothing), all ticks of the phase.
  std::map<const char*, QueryAllocations> queries;
};

/// The scenario's controller (`inner`), its ticks counted into `out` by phase. The model the
/// inner controller sees in a tick forwards every query to the World's and counts what they
/// allocate.
std::unique_ptr<ControlHook> CountAllocations(std::unique_ptr<ControlHook> inner,
                                              std::map<std::string, TickAllocations>* out);

}  // namespace ukemi::bench
