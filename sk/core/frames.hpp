// Earth-centred reference frames and the rotations between them, with the rate term that a rotating
// frame adds to velocities. Two chains, all models evaluated by ERFA: the IAU 2006/2000A CIO-based
// chain (IERS Conventions 2010 ch. 5: GCRF → CIRF → TIRF → ITRF) and the classical IAU-1976/1980
// FK5 chain (Vallado 2013 §3.7: EME2000 → MOD → TOD → PEF → ITRF, GAST by IAU 1994). TEME is the
// SGP4 frame of Vallado et al. 2006 (AIAA 2006-6753): x_TEME = R3(−GMST82) W(xp, yp)ᵀ x_ITRF.
// docs/time-and-frames.md states every convention used here.
#pragma once

#include <cmath>
#include <string_view>

#include "sk/core/eop.hpp"
#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"

namespace sk {

// R3(θ) (ERFA's eraRz): the passive rotation of the axes by θ about z, x' = R3(θ) x.
inline Mat3d rotation_z(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Mat3d m;
  m << c, s, 0, -s, c, 0, 0, 0, 1;
  return m;
}

// dR3(θ)/dθ.
inline Mat3d rotation_z_derivative(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Mat3d m;
  m << -s, c, 0, -c, -s, 0, 0, 0, 0;
  return m;
}

// An ERFA rotation matrix (double r[3][3], row-major) as an Eigen matrix.
inline Mat3d matrix_from_erfa(const double r[3][3]) {
  Mat3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i][j];
  return m;
}


enum class Frame {
  GCRF,     // Geocentric Celestial Reference Frame (ICRS axes)
  EME2000,  // mean equator and equinox of J2000 (FK5 J2000): GCRF rotated by the IAU 2000 frame bias
  MOD,      // mean of date
  TOD,      // true of date
  TEME,     // true equator, mean equinox (SGP4/TLE)
  CIRF,     // Celestial Intermediate Reference Frame (IAU 2006/2000A, always)
  TIRF,     // Terrestrial Intermediate Reference Frame; under IAU1976_FK5 the PEF
  ITRF      // International Terrestrial Reference Frame (the realisation of the EOP given)
};

std::string_view to_string(Frame frame);
// Accepts the frame names above and the CCSDS/common aliases: ICRF → GCRF (the ICRS axes at the
// geocentre, the right reading for Earth-orbit data), J2000 → EME2000, CIRS/TIRS/ITRS, PEF, TDR,
// GTOD → TIRF, ITRF93/ITRF-93/ITRF97/ITRF2000/.../ITRF2020 → ITRF. Case-insensitive. Throws
// InputError on anything else.
Frame parse_frame(std::string_view name);

// Which theory realises MOD, TOD, TIRF and ITRF (the chain to the Earth-fixed frames).
enum class EarthModel {
  IAU2006_CIO,  // IAU 2006 precession, IAU 2000A nutation, ERA, s' (IERS 2010)
  IAU1976_FK5   // IAU 1976 precession, IAU 1980 nutation, GAST (IAU 1994 equation of the equinoxes)
};

std::string_view to_string(EarthModel model);
EarthModel parse_earth_model(std::string_view name);  // "IAU2006"/"CIO", "IAU1976"/"FK5"

// True for the frames that rotate with the Earth (TIRF, ITRF).
bool is_earth_fixed(Frame frame);

// x_to = rotation · x_from;  v_to = rotation · v_from + rotation_rate · x_from.
struct FrameRotation {
  Mat3d rotation;
  Mat3d rotation_rate;  // 1/s; zero between quasi-inertial frames
};

// Rotation from one frame to another at t. Only the Earth rotation contributes to rotation_rate;
// the rates of precession and nutation (< 1e-11 rad/s, < 0.5 mm/s at GEO) are neglected, so the
// celestial frames are treated as inertial at each instant, as in Vallado 2013 §3.7.
FrameRotation frame_rotation(Frame from, Frame to, const Epoch& t, const EopValues& eop = {},
                             EarthModel model = EarthModel::IAU2006_CIO);

// Applies a rotation to [r; v] (SI).
Vec6d apply(const FrameRotation& rotation, const Vec6d& state);
// The 6×6 Jacobian ∂[r_to; v_to]/∂[r_from; v_from] = [[R, 0], [Ṙ, R]].
Mat6d state_jacobian(const FrameRotation& rotation);

Vec6d transform_state(const Vec6d& state, Frame from, Frame to, const Epoch& t,
                      const EopValues& eop = {}, EarthModel model = EarthModel::IAU2006_CIO);
// J · cov · Jᵀ with the Jacobian above (position/velocity covariance, SI).
Mat6d transform_covariance(const Mat6d& cov, Frame from, Frame to, const Epoch& t,
                           const EopValues& eop = {}, EarthModel model = EarthModel::IAU2006_CIO);

// Greenwich mean sidereal time, IAU 1982 (eraGmst82), rad in [0, 2π). dut1 = UT1 − UTC, s.
double greenwich_mean_sidereal_angle(const Epoch& t, double dut1 = 0);
// Greenwich apparent sidereal time, IAU 1994 (eraGst94: GMST82 + equation of the equinoxes), rad.
double greenwich_apparent_sidereal_angle_94(const Epoch& t, double dut1 = 0);
// Earth rotation angle, IAU 2000 (eraEra00), rad in [0, 2π).
double earth_rotation_angle(const Epoch& t, double dut1 = 0);

}  // namespace sk
