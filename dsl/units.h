#pragma once
// Units of the scenario language: every quantity is written with a unit and stored in SI.
// A value of the wrong dimension is an error that names the expected dimension and lists the
// accepted units, e.g. "expected a duration (ms, s), got 'm'".
#include <string>
#include <string_view>
#include <vector>

namespace ukemi {

enum class Dimension {
  kNone,             ///< A plain number (friction, accuracy, weights).
  kLength,           ///< m
  kDuration,         ///< s
  kAngle,            ///< rad
  kForce,            ///< N
  kTorque,           ///< N·m
  kLinearStiffness,  ///< N/m (converted to Hertz stiffness, HertzStiffnessFromLinear)
  kPressure,         ///< Pa (Hertz stiffness E)
  kMass,             ///< kg
  kAcceleration,     ///< m/s²
  kVelocity,         ///< m/s
  kAngularVelocity,  ///< rad/s
  kFrequency,        ///< Hz
  kDissipation,      ///< s/m (Hunt–Crossley c, viscous friction)
  kInertia,          ///< kg·m² (joint armature, reflected rotor inertia)
  kFraction,         ///< A share, written in % and stored as a fraction (1 = 100 %)
};

/// A set of dimensions, one bit per Dimension (a value may accept several: Pa or N/m).
using Dimensions = unsigned;
constexpr Dimensions Dim(Dimension d) { return 1u << static_cast<unsigned>(d); }

struct Unit {
  std::string_view name;  ///< As written: "ms", "m/s^2", "N*m".
  Dimension dimension;
  double to_si;  ///< SI value of 1 of this unit.
};

/// All units, grouped by dimension in a stable order.
const std::vector<Unit>& Units();

/// The unit written `name` (case-sensitive: "g" is 9.80665 m/s², "Pa" a pascal); nullptr if none.
const Unit* FindUnit(std::string_view name);

/// "a duration (ms, s)"; for several dimensions "an angle or a length (deg, rad, mm, cm, m)".
std::string DescribeDimensions(Dimensions dims);

/// "a duration", "a length", ... for one dimension.
std::string_view DimensionName(Dimension d);

/// The SI unit of a dimension as reports print it: "s", "m", "m/s^2", "N"; "" for kNone and
/// kFraction.
std::string_view SiUnit(Dimension d);

}  // namespace ukemi
