// Scalar helpers for the orbit formulas that are templated on the scalar type (double or the DA
// number of sk/da). A non-double scalar type must provide, findable by argument-dependent lookup,
// `double constant_part(const T&)` (the value used for branch decisions and domain checks) besides
// the usual sin, cos, atan2, sqrt, ... overloads.
#pragma once

#include <cmath>

#include "sk/core/constants.hpp"

namespace sk::orbit {

inline double constant_part(double x) { return x; }

// x wrapped to (−π, π].
inline double wrap_angle(double x) {
  double y = std::remainder(x, constants::two_pi);  // in [−π, π]
  if (y <= -constants::pi) y += constants::two_pi;
  return y;
}

}  // namespace sk::orbit
