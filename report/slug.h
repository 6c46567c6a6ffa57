#pragma once
#include <string>

namespace ukemi {

/// A folder-safe name for a scenario: lowercase ASCII letters and digits, every other run of
/// characters becomes one '_', no leading/trailing '_'; "scenario" when nothing is left.
/// "Front fall (200 N)" → "front_fall_200_n".
std::string Slugify(const std::string& name);

}  // namespace ukemi
