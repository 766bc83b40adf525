// Osculating-to-mean offsets of the synchronous elements at the slot centre (seed-002 §2.4, task AT1,
// Table 2.1): the luni-solar variations that the strategy deliberately leaves uncontrolled. The
// thesis evaluates Kamel's analytic ephemeris; here the same variations are obtained by integrating
// the linearised Gauss equations (2.13) along the ideal slot-centre orbit with the given perturbing
// acceleration (Sun and Moon third body), then (Table 2.1) keeping as offset the part that an affine
// fit over the span does not explain for Δn, e and i (periods ≤ 1 year) and the part an 8th-order
// polynomial does not explain for ΔL (periods ≤ about 1 month). Daily terms are removed by the
// planner's daily mean and are excluded here by a one-day moving average.
#pragma once

#include <functional>
#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/orbit/states.hpp"

namespace sk::geo {

class LongPeriodOffsets {
 public:
  // perturbing_acceleration_rtn(t): acceleration on a satellite at the slot centre, RTN, m/s²;
  // slot_right_ascension(t): α(t). Samples every sidereal day / 48 over [begin, end].
  LongPeriodOffsets(const std::function<Vec3d(const Epoch&)>& perturbing_acceleration_rtn,
                    const std::function<double(const Epoch&)>& slot_right_ascension,
                    const Epoch& begin, const Epoch& end);
  // An all-zero map (mean = daily mean).
  LongPeriodOffsets() = default;

  // Offset to subtract from the daily-mean elements: mean = daily mean − offset(t). Linear
  // interpolation between samples; zero outside the span.
  orbit::SynchronousElements offset(const Epoch& t) const;
  // Largest |offset| per element over the span (compare seed-002 Table 2.2).
  orbit::SynchronousElements max_abs_offset() const;

 private:
  Epoch begin_;
  double step_ = 0.0;
  std::vector<Vec6d> offsets_;
};

}  // namespace sk::geo
