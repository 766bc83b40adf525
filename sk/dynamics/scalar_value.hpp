// The constant (floating-point) part of a scalar: the customisation point that lets templated force
// models and integrators take decisions (step control, shadow branches) on plain doubles while the
// arithmetic itself runs in double or in the DA type. The DA overload lives beside the DA type and is
// found by argument-dependent lookup, so always call it unqualified.
#pragma once

namespace sk {

inline double scalar_value(double x) { return x; }

// y += s x: the Runge-Kutta stage sums call it per component (unqualified) so that the DA type can
// accumulate in place instead of building a scaled temporary for every term.
inline void add_multiple(double& y, double s, double x) { y += s * x; }

}  // namespace sk
