#pragma once
// Degrees and radians: the project's one pair of conversion constants (issue 23: they were
// defined in 31 files). Angles in files and on the command line are in degrees (names end
// in _deg); the maths is in radians.
#include <numbers>

namespace rv {

inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

}  // namespace rv
