#include "dsl/materials.h"

namespace ukemi {

namespace {
Material Make(double stiffness_pa, double dissipation_s_per_m, double mu_s, double mu_d) {
  Material m;
  m.stiffness_pa = stiffness_pa;
  m.dissipation_s_per_m = dissipation_s_per_m;
  m.static_friction = mu_s;
  m.dynamic_friction = mu_d;
  m.viscous_friction = 0.0;
  return m;
}
}  // namespace

const std::vector<MaterialPreset>& MaterialPresets() {
  // Stiffnesses are Hertz moduli chosen for simulation, not the real materials' (concrete's
  // 30 GPa would need microsecond steps). foam and mattress are ≈ 9000 N/m and ≈ 3000 N/m
  // through HertzStiffnessFromLinear (E ≈ 33.5 k).
  static const std::vector<MaterialPreset> kPresets = {
      {"default", Material{}, {0.6, 0.6, 0.6, 1.0}},
      {"concrete", Make(3e7, 0.5, 0.9, 0.8), {0.55, 0.55, 0.52, 1.0}},
      {"wood", Make(1e7, 0.8, 0.6, 0.5), {0.62, 0.45, 0.27, 1.0}},
      {"rubber", Make(3e6, 2.0, 1.0, 0.9), {0.15, 0.15, 0.15, 1.0}},
      {"foam", Make(3e5, 2.0, 0.7, 0.6), {0.9, 0.85, 0.4, 1.0}},
      {"mattress", Make(1e5, 3.0, 0.6, 0.5), {0.3, 0.45, 0.8, 1.0}},
  };
  return kPresets;
}

const MaterialPreset* FindMaterialPreset(std::string_view name) {
  for (const MaterialPreset& p : MaterialPresets())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace ukemi
