// GCRF → ITRF rotation for the force models, fast enough to call at every derivative evaluation.
// The IAU 2006/2000A CIO-based chain (IERS Conventions 2010 §5.4.4, via ERFA: eraXys06a, eraC2ixys,
// eraEra00, eraSp00, eraPom00) is evaluated exactly on a grid of nodes; between nodes the slowly
// varying precession-nutation matrix Q(t)ᵀ and polar-motion matrix W(t) are interpolated (cubic
// Lagrange, elementwise) and the Earth rotation angle is computed exactly from UT1 (UT1−TAI
// interpolated the same way; it is continuous across leap seconds): R = W · R3(ERA) · Q.
// The rate Ṙ keeps only the Earth rotation (dERA/dt): it neglects dQ/dt and dW/dt (precession
// ≈ 7.7e-12 rad/s), i.e. 0.3 mm/s at GEO — good for the co-rotating atmosphere it is used for. The error this adds is measured in
// tests/unit/dynamics/test_earth_rotation.cpp and documented in docs/notes/propagation.md.
#pragma once

#include <functional>
#include <vector>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"

namespace sk {

// Earth orientation parameters at one instant (IERS conventions: x_p, y_p, dX, dY in radians).
struct EarthOrientationSample {
  double ut1_minus_utc = 0.0;  // s
  double xp = 0.0;             // rad
  double yp = 0.0;             // rad
  double dx = 0.0;             // rad, celestial pole offset added to X of IAU 2006/2000A
  double dy = 0.0;             // rad
};

// Where the EOP come from (an EOP table lookup); an empty function means all zero.
using EarthOrientationSource = std::function<EarthOrientationSample(const Epoch&)>;

struct EarthRotationState {
  Mat3d rotation;       // x_itrf = R x_gcrf
  Mat3d rotation_rate;  // v_itrf = R v_gcrf + Ṙ x_gcrf
};

// The exact chain at one epoch (no interpolation): the reference the cached version is measured by.
EarthRotationState gcrf_to_itrf_exact(const Epoch& t, const EarthOrientationSample& eop);

class EarthRotation {
 public:
  // Nodes every node_spacing seconds over [begin, end] (extended by two nodes on either side); epochs
  // outside fall back to the exact chain. node_spacing = 0 disables the grid (always exact).
  EarthRotation(const Epoch& begin, const Epoch& end, EarthOrientationSource eop,
                double node_spacing = 21600.0);

  // At `seconds` (SI) after `reference()`.
  Mat3d gcrf_to_itrf(double seconds) const;
  EarthRotationState state(double seconds) const;
  // Earth angular velocity vector in GCRF (rad/s): the axis of the rotation R(t), magnitude dERA/dt.
  Vec3d angular_velocity_gcrf(double seconds) const;
  const Epoch& reference() const { return begin_; }
  const EarthOrientationSource& eop() const { return eop_; }

 private:
  struct Node {
    Mat3d celestial_to_intermediate;  // Q(t)ᵀ, GCRS → CIRS
    Mat3d polar_motion;               // W(t), TIRS → ITRS
    double ut1_minus_tai;             // s
  };
  Node node_at(const Epoch& t) const;
  bool interpolated(double seconds, Mat3d* q, Mat3d* pm, double* era) const;
  Epoch begin_;
  EarthOrientationSource eop_;
  double spacing_;
  double first_node_;  // seconds after begin_ of node 0
  std::vector<Node> nodes_;
  double tai_jd1_, tai_jd2_;  // begin_ as a TAI Julian date, for the exact ERA
  double era_reference_;      // ERA at UT1 = TAI of begin_ (numerically), rad
};

}  // namespace sk
