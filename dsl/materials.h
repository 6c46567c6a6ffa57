#pragma once
// Contact-material presets (`material wood`), documented in docs/scenario-language.md.
#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "engine/world/world_spec.h"

namespace ukemi {

struct MaterialPreset {
  std::string_view name;
  Material material;
  Eigen::Vector4d rgba;  ///< Colour of surfaces made of it (unless `color` is given).
};

/// default, concrete, wood, rubber, foam, mattress — in that order.
const std::vector<MaterialPreset>& MaterialPresets();
const MaterialPreset* FindMaterialPreset(std::string_view name);

}  // namespace ukemi
