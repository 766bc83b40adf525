#include "sk/propagate/events.hpp"

#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/env/shadow.hpp"

namespace sk::propagate {

double find_root_brent(const std::function<double(double)>& g, double a, double b, double ga,
                       double gb, double tolerance) {
  if (ga == 0.0) return a;
  if (gb == 0.0) return b;
  if ((ga < 0.0) == (gb < 0.0)) throw NumericalError("find_root_brent: root not bracketed");
  double c = a, gc = ga, d = b - a, e = d;
  for (int iter = 0; iter < 200; ++iter) {
    if ((gb < 0.0) == (gc < 0.0)) {
      c = a;
      gc = ga;
      d = e = b - a;
    }
    if (std::abs(gc) < std::abs(gb)) {
      a = b;
      b = c;
      c = a;
      ga = gb;
      gb = gc;
      gc = ga;
    }
    const double tol = 2.0 * 1e-16 * std::abs(b) + tolerance;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || gb == 0.0) return b;
    if (std::abs(e) >= tol && std::abs(ga) > std::abs(gb)) {
      // Inverse quadratic interpolation (secant when only two points are distinct).
      double p, q;
      const double s = gb / ga;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qa = ga / gc, r = gb / gc;
        p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q; else p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    ga = gb;
    b += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
    gb = g(b);
  }
  throw NumericalError("find_root_brent: no convergence");
}

EventDetector node_crossing_detector(EventDirection direction) {
  EventDetector e;
  e.name = direction == EventDirection::Increasing   ? "ascending_node"
           : direction == EventDirection::Decreasing ? "descending_node"
                                                     : "node";
  e.g = [](const Epoch&, const Vec6d& s) { return s[2]; };
  e.direction = direction;
  return e;
}

namespace {

EventDetector shadow_detector(const Dynamics& d, bool umbra) {
  if (!d.ephemeris) throw InputError("eclipse events need a Sun ephemeris");
  EventDetector e;
  e.name = umbra ? "umbra" : "penumbra";
  auto ephemeris = d.ephemeris;
  e.g = [ephemeris, umbra](const Epoch& t, const Vec6d& s) {
    const EclipseSwitching f = eclipse_switching_functions(s.head<3>(), ephemeris->sun(t));
    return umbra ? f.umbra : f.penumbra;
  };
  return e;
}

}  // namespace

EventDetector umbra_detector(const Dynamics& d) { return shadow_detector(d, true); }
EventDetector penumbra_detector(const Dynamics& d) { return shadow_detector(d, false); }

EventDetector longitude_box_detector(double lo, double hi, std::shared_ptr<const EarthRotation> rotation) {
  if (!rotation) throw InputError("longitude box events need the Earth rotation");
  EventDetector e;
  e.name = "longitude_box";
  e.direction = EventDirection::Any;
  e.g = [lo, hi, rotation](const Epoch& t, const Vec6d& s) {
    const Vec3d r_itrf = rotation->gcrf_to_itrf(t - rotation->reference()) * s.head<3>();
    const double lon = std::atan2(r_itrf[1], r_itrf[0]);
    // Distances from lon to the box edges measured on the circle, so that the function is
    // continuous at ±180° and positive exactly inside the box.
    const double width = std::remainder(hi - lo - constants::pi, constants::two_pi) + constants::pi;
    const double from_lo = std::remainder(lon - lo - constants::pi, constants::two_pi) + constants::pi;
    if (from_lo <= width) return std::min(from_lo, width - from_lo);
    return -std::min(from_lo - width, constants::two_pi - from_lo);
  };
  return e;
}

EventDetector latitude_box_detector(double lo, double hi) {
  EventDetector e;
  e.name = "latitude_box";
  e.g = [lo, hi](const Epoch&, const Vec6d& s) {
    const double lat = std::asin(s[2] / s.head<3>().norm());
    return std::min(lat - lo, hi - lat);
  };
  return e;
}

}  // namespace sk::propagate
