#include "dsl/units.h"

#include <numbers>

namespace ukemi {

const std::vector<Unit>& Units() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  static const std::vector<Unit> kUnits = {
      {"mm", Dimension::kLength, 1e-3},
      {"cm", Dimension::kLength, 1e-2},
      {"m", Dimension::kLength, 1.0},
      {"ms", Dimension::kDuration, 1e-3},
      {"s", Dimension::kDuration, 1.0},
      {"deg", Dimension::kAngle, kDeg},
      {"rad", Dimension::kAngle, 1.0},
      {"N", Dimension::kForce, 1.0},
      {"N*m", Dimension::kTorque, 1.0},
      {"Pa", Dimension::kPressure, 1.0},
      {"kPa", Dimension::kPressure, 1e3},
      {"MPa", Dimension::kPressure, 1e6},
      {"N/m", Dimension::kLinearStiffness, 1.0},
      {"kg", Dimension::kMass, 1.0},
      {"g", Dimension::kAcceleration, 9.80665},
      {"m/s^2", Dimension::kAcceleration, 1.0},
      {"m/s", Dimension::kVelocity, 1.0},
      {"rad/s", Dimension::kAngularVelocity, 1.0},
      {"deg/s", Dimension::kAngularVelocity, kDeg},
      {"Hz", Dimension::kFrequency, 1.0},
      {"fps", Dimension::kFrequency, 1.0},
      {"s/m", Dimension::kDissipation, 1.0},
      {"kg*m^2", Dimension::kInertia, 1.0},
      {"%", Dimension::kFraction, 0.01},
  };
  return kUnits;
}

const Unit* FindUnit(std::string_view name) {
  for (const Unit& u : Units())
    if (u.name == name) return &u;
  return nullptr;
}

std::string_view DimensionName(Dimension d) {
  switch (d) {
    case Dimension::kNone:
      return "a plain number";
    case Dimension::kLength:
      return "a length";
    case Dimension::kDuration:
      return "a duration";
    case Dimension::kAngle:
      return "an angle";
    case Dimension::kForce:
      return "a force";
    case Dimension::kTorque:
      return "a torque";
    case Dimension::kLinearStiffness:
      return "a stiffness";
    case Dimension::kPressure:
      return "a stiffness";
    case Dimension::kMass:
      return "a mass";
    case Dimension::kAcceleration:
      return "an acceleration";
    case Dimension::kVelocity:
      return "a velocity";
    case Dimension::kAngularVelocity:
      return "an angular velocity";
    case Dimension::kFrequency:
      return "a frequency";
    case Dimension::kDissipation:
      return "a dissipation";
    case Dimension::kInertia:
      return "an inertia";
    case Dimension::kFraction:
      return "a percentage";
  }
  return "a quantity";
}

std::string_view SiUnit(Dimension d) {
  switch (d) {
    case Dimension::kNone:
      return "";
    case Dimension::kLength:
      return "m";
    case Dimension::kDuration:
      return "s";
    case Dimension::kAngle:
      return "rad";
    case Dimension::kForce:
      return "N";
    case Dimension::kTorque:
      return "N*m";
    case Dimension::kLinearStiffness:
      return "N/m";
    case Dimension::kPressure:
      return "Pa";
    case Dimension::kMass:
      return "kg";
    case Dimension::kAcceleration:
      return "m/s^2";
    case Dimension::kVelocity:
      return "m/s";
    case Dimension::kAngularVelocity:
      return "rad/s";
    case Dimension::kFrequency:
      return "Hz";
    case Dimension::kDissipation:
      return "s/m";
    case Dimension::kInertia:
      return "kg*m^2";
    case Dimension::kFraction:
      return "";
  }
  return "";
}

std::string DescribeDimensions(Dimensions dims) {
  // Names in the order of the unit table, without repeats ("a stiffness" covers Pa and N/m).
  std::string names, units;
  Dimension last = Dimension::kNone;
  for (const Unit& u : Units()) {
    if (!(dims & Dim(u.dimension))) continue;
    if (u.dimension != last) {
      const std::string_view name = DimensionName(u.dimension);
      if (names.find(name) == std::string::npos) {
        if (!names.empty()) names += " or ";
        names += name;
      }
      last = u.dimension;
    }
    if (!units.empty()) units += ", ";
    units += u.name;
  }
  if (dims & Dim(Dimension::kNone)) {
    if (!names.empty()) names += " or ";
    names += "a plain number";
  }
  return units.empty() ? names : names + " (" + units + ")";
}

}  // namespace ukemi
