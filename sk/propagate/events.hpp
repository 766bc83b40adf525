// Events: instants where a switching function g(t, state) changes sign, located by Brent's method on
// the integrator's dense output (to a time tolerance of 1e-4 s by default, below the required 1 ms).
// Ready-made switching functions: node crossings, umbra/penumbra entry and exit (conical Earth
// shadow, the smooth switching functions of sk/env/shadow.hpp, Montenbruck & Gill 2000 §3.4.2), and
// longitude/latitude leaving a box. Burn start/stop are not searched for: they
// are known times, the propagator steps exactly onto them.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/dynamics/dynamics.hpp"

namespace sk::propagate {

enum class EventDirection { Any, Increasing, Decreasing };

struct EventDetector {
  std::string name;
  // GCRF state (m, m/s) at an epoch → switching value; the event is a sign change.
  std::function<double(const Epoch&, const Vec6d&)> g;
  EventDirection direction = EventDirection::Any;
  bool terminal = false;  // stop the propagation at the first occurrence
};

struct Event {
  std::string name;
  Epoch epoch;
  Vec6d state = Vec6d::Zero();
  bool increasing = true;  // g went from negative to positive
};

// Brent's method (Brent 1973, ch. 4) for a root of g in [a, b] with g(a), g(b) of opposite signs,
// to |bracket| ≤ 2·tolerance.
double find_root_brent(const std::function<double(double)>& g, double a, double b, double ga,
                       double gb, double tolerance);

// z of the GCRF position: Increasing = ascending node, Decreasing = descending node.
EventDetector node_crossing_detector(EventDirection direction = EventDirection::Any);

// Negative inside the umbra (respectively inside the penumbra or umbra), from
// eclipse_switching_functions(). Increasing = exit, Decreasing = entry. Needs d.ephemeris.
EventDetector umbra_detector(const Dynamics& d);
EventDetector penumbra_detector(const Dynamics& d);

// Positive while the Earth-fixed longitude (resp. geocentric latitude) lies inside [lo, hi] (rad);
// Decreasing = leaving the box. The longitude box may straddle ±180° (lo > hi means wrapping).
EventDetector longitude_box_detector(double lo, double hi, std::shared_ptr<const EarthRotation> rotation);
EventDetector latitude_box_detector(double lo, double hi);

}  // namespace sk::propagate
