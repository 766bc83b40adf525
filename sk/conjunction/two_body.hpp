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

// The same flow from one state to many times (the simulated-dynamics Monte Carlo's closest-approach
// search): the state's invariants are computed once, and Newton's iteration for the universal
// anomaly χ starts from the previous solution advanced by dχ/dt = √μ/r (Vallado Algorithm 8's
// derivative), which needs one or two iterations instead of four to six from the elliptic guess.
// The iteration stops at the same relative step (1e-14) and keeps the last iterate's Stumpff values
// (no final evaluation), so the states agree with propagate_two_body to about 1e-13 relative.
class TwoBodyFlow {
 public:
  explicit TwoBodyFlow(const Vec6d& state, double mu = constants::gm_earth);
  Vec6d at(double dt);

 private:
  Vec3d r0_, v0_;
  double mu_, r0n_, sqrt_mu_, vr0_, alpha_;
  bool has_last_ = false;
  double last_dt_ = 0.0, last_chi_ = 0.0, last_r_ = 0.0;
};

}  // namespace sk::conjunction
