#include "ukemi/controller_registry.h"

#include <cctype>
#include <stdexcept>

namespace ukemi {

namespace {

bool IsWord(const std::string& name) {
  if (name.empty()) return false;
  const auto first = static_cast<unsigned char>(name.front());
  if (!std::isalpha(first) && first != '_') return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

}  // namespace

void ControllerRegistry::Register(const std::string& name, Factory factory) {
  if (!IsWord(name))
    throw std::invalid_argument("ControllerRegistry::Register: '" + name +
                                "' is not a controller name (letters, digits and '_', not "
                                "starting with a digit)");
  if (!factory)
    throw std::invalid_argument("ControllerRegistry::Register: empty factory for '" + name + "'");
  if (!factories_.emplace(name, std::move(factory)).second)
    throw std::invalid_argument("ControllerRegistry::Register: '" + name +
                                "' is already registered");
}

bool ControllerRegistry::Contains(const std::string& name) const {
  return factories_.count(name) != 0;
}

std::vector<std::string> ControllerRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, factory] : factories_) out.push_back(name);
  return out;
}

std::unique_ptr<ControlHook> ControllerRegistry::Make(const std::string& name,
                                                      const RobotModel& model,
                                                      const ControllerSpec& spec) const {
  const auto it = factories_.find(name);
  if (it == factories_.end()) return nullptr;
  return it->second(model, spec);
}

}  // namespace ukemi
