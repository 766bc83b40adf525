// Two-body (Kepler) propagation of a Cartesian state by the universal-variable formulation
// (Vallado, Fundamentals of Astrodynamics, Algorithm 8; Curtis §3.7), valid for every conic.
// Used by the conjunction Monte Carlo and the short-term usage check. (Private to sk/conjunction
// until sk/propagate offers an analytic two-body propagator.)
#pragma once

#include "sk/core/constants.hpp"
#include "sk/core/types.hpp"

namespace sk::conjunction {

// State (m, m/s) after dt seconds (dt may be negative).
Vec6d propagate_two_body(const Vec6d& state, double dt, double mu = constants::gm_earth);

}  // namespace sk::conjunction
