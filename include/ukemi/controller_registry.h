#pragma once
// The controllers an embedding program offers to scenario files: `controller external NAME`
// resolves NAME here. Owned by the caller and passed to ukemi::Check / ukemi::Simulate through
// RunOptions; nothing is registered globally. See docs/library.md.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "engine/model/robot_model.h"
#include "engine/world/control_hook.h"

namespace ukemi {

class ControllerRegistry {
 public:
  /// Makes a fresh controller for one run. `model` is the robot at its initial state (valid for
  /// the whole run; the hook receives the current state at each tick); `spec` holds the
  /// scenario's controller settings (period, detection rule and threshold, task weights...).
  /// Throwing ukemi::InputError (or any exception) makes the scene invalid input.
  using Factory = std::function<std::unique_ptr<ControlHook>(const RobotModel& model,
                                                             const ControllerSpec& spec)>;

  /// Adds a controller. Throws std::invalid_argument if `name` is not a word of letters, digits
  /// and '_' starting with a letter or '_', if it is already registered, or if `factory` is empty.
  void Register(const std::string& name, Factory factory);

  bool Contains(const std::string& name) const;
  /// Registered names, sorted.
  std::vector<std::string> names() const;
  /// A new hook from the factory registered as `name`; nullptr if there is none (or if the
  /// factory returned none).
  std::unique_ptr<ControlHook> Make(const std::string& name, const RobotModel& model,
                                    const ControllerSpec& spec) const;

 private:
  std::map<std::string, Factory> factories_;
};

}  // namespace ukemi
