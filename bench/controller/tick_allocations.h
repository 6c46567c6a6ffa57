#pragma once
// Heap allocations per control tick (issue "One idea per folder, arrows one way", point 6):
// a counting global operator new (tick_allocations.cc) and a hook and a model that wrap the
// scenario's own controller and the World's RobotModel, so that each tick's allocations are
// counted in all, and inside the model's queries.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ukemi/ukemi.h"

namespace ukemi::bench {

/// Heap allocations (operator new, every thread) since the program started.
std::uint64_t AllocationCount();

/// Per phase of the controller ("standing", "falling", ...): the allocations of each tick,
/// the allocations inside RobotModel queries during those ticks, and how many frame look-ups
/// by name (FindFrame) the ticks made.
struct TickAllocations {
  std::vector<std::uint64_t> total, model;
  std::vector<int> find_frame;
};

/// The scenario's controller (`inner`), its ticks counted into `out` by phase. The model the
/// inner controller sees in a tick forwards every query to the World's and counts what they
/// allocate.
std::unique_ptr<ControlHook> CountAllocations(std::unique_ptr<ControlHook> inner,
                                              std::map<std::string, TickAllocations>* out);

}  // namespace ukemi::bench
