// Analytic drift models of the LEO control's inclination and node (Cavallari 2019 §3.1.1, ch. 6):
// the secular effect of the Sun on a sun-synchronous orbit, Kaula's l = 2, m = 2, p = 1, h = 0
// term, whose argument 2(Ω − λ_⊙) is constant on an SSO (eqs. 3.3 and 3.4):
//   di/dt = (3π/2)(T0/T_SO²) sin i cos⁴(i_SO/2) sin(4π(H/T_E − ½)),
//   dΩ/dt = (3π/2)(T0/T_SO²) cos i (cos⁴(i_SO/2) cos(4π(H/T_E − ½)) + (3/2) sin² i_SO − 1),
// with T0 the orbital period, T_SO the Sun's year, i_SO the obliquity, H the local time of the
// node and T_E = 24 h. It vanishes at H = 0, 6, 12, 18 h and is extreme at 3, 9, 15 and 21 h.
// Below: the tides (6.15, 6.16), the Moon (6.25–6.30), Lamy-Azema (2.29) and King-Hele (6.21–6.23).
#pragma once

#include "sk/core/constants.hpp"
#include "sk/core/types.hpp"

namespace sk::leo {

struct SunSecularSettings {
  double obliquity = 23.44 * constants::deg;  // i_SO (Cavallari 2019 Appendix B default)
  double year = 365.2422 * 86400.0;           // T_SO, s
};

// rad/s; local_time_hours = H (ascending or descending node: the term has a 12 h period).
double sun_secular_inclination_rate(double inclination, double local_time_hours, double orbital_period,
                                    const SunSecularSettings& settings = {});
double sun_secular_raan_rate(double inclination, double local_time_hours, double orbital_period,
                             const SunSecularSettings& settings = {});

// ---- [leodrift, issue #16 item 7] the other drift models of Cavallari 2019 ch. 6 ----------------

// Tides, secular, sun-synchronous (eq. 6.16): the Sun's secular term (3.3) scaled by the ratio of
// the tide raised by the Sun to its direct potential, k2 (R_⊕/a)⁵ (k2 = 0.302 as in the thesis).
double tides_secular_inclination_rate(double inclination, double local_time_hours, double orbital_period,
                                      double semi_major_axis, double k2 = 0.302,
                                      double earth_radius = constants::earth_radius,
                                      const SunSecularSettings& settings = {});

// The mean orbit the long-period models average over (inertial equator: GCRF/CIRF).
struct MeanOrbit {
  double a = 0.0;            // m
  double e = 0.0;
  double inclination = 0.0;  // rad
  double raan = 0.0;         // rad
  double arg_perigee = 0.0;  // rad (Lamy-Azema only)
};

// Tides, long period (eq. 6.15): the orbit average of the degree-2 tide potential, Kaula's
// l = 2, p = 1 terms for m = 1, 2 (m = 0 has no Ω), through Lagrange's equation
//   di/dt = −(∂V̄/∂Ω)/(n a² √(1−e²) sin i),
//   ∂V̄_211/∂Ω = −(3/2) G (μR²/a³) sin i cos i (A21 cos Ω + B21 sin Ω),
//   ∂V̄_221/∂Ω = 3 G (μR²/a³) sin² i (B22 cos 2Ω − A22 sin 2Ω),
// with A_lm = ΔC_lm cos mθ_G − ΔS_lm sin mθ_G, B_lm = ΔC_lm sin mθ_G + ΔS_lm cos mθ_G the
// unnormalised tide coefficients turned to the inertial frame (θ_G the angle of the ITRF x axis),
// and Kaula's G_210 = (1 − e²)^(−3/2). The thesis prints (1−e²)/(na² sin i) with a + sign; the sign
// and the factor here are those of the standard Lagrange equation, which the quadrature of the
// Gauss equation confirms (tests/unit/leo/test_drift_long_period.cpp).
// `dc_bar`, `ds_bar`: the fully normalised ΔC̄_2m, ΔS̄_2m (sk/dynamics/solid_earth_tides.hpp), [m].
double tides_long_period_inclination_rate(const MeanOrbit& orbit, const double dc_bar[3], const double ds_bar[3],
                                          double theta_g, double gm = constants::gm_earth,
                                          double earth_radius = constants::earth_radius);

// The Moon, long period (eqs. 6.25–6.30): the six l = 2, p = 1 terms of Kaula's third-body
// expansion, m ∈ {1, 2}, h ∈ {0, 1, 2}, of arguments m(Ω − Ω_M) − (2 − 2h)u_M:
//   di/dt_mh = (GM_M/r_M³) c_m m F_2m1(i) F_2mh(i_M) sin(m(Ω−Ω_M) − (2−2h)u_M)
//              · (1−e²)³/(2π n sin i) ∫₀^{2π}(1 + e cos ν)⁻⁴ dν,
// c_1 = 1/3, c_2 = 1/12 (k_m (2−m)!/(2+m)!), the integral by the trapezoidal rule (as the thesis).
// The thesis prints a − sign; this sign is the standard Lagrange equation's (checked by quadrature).
struct MoonDirection {
  double distance = 0.0;     // r_M, m
  double inclination = 0.0;  // i_M on the equator, rad
  double raan = 0.0;         // Ω_M, rad
  double arg_latitude = 0.0; // u_M, rad
};
// The Moon's (i_M, Ω_M, u_M, r_M) from its geocentric position and velocity (inertial equator).
MoonDirection moon_direction(const Vec3d& r_moon, const Vec3d& v_moon);
struct MoonTerms {
  double term[3][3] = {};  // [m][h], rad/s, m = 1, 2 (row 0 unused)
  double total() const;
};
MoonTerms moon_long_period_inclination_rate(const MeanOrbit& orbit, const MoonDirection& moon,
                                            double gm_moon = constants::gm_moon, double gm = constants::gm_earth,
                                            int trapezoid_points = 64);

// Lamy-Azema (Cavallari 2019 eq. 2.29), the orbit-averaged third-body di/dt:
//   di/dt = (3/2)(μ_3/(n d³)) Z/√(1−e²) (cos ω (1+4e²) X − sin ω (1−e²) Y),
// X, Y, Z the unit Earth→body direction in the perifocal frame (Appendix A: unit components, and
// "(e²)" read as (1 − e²)).
double lamy_azema_inclination_rate(const MeanOrbit& orbit, const Vec3d& body_position, double gm_body,
                                   double gm = constants::gm_earth);

// King-Hele drag (eqs. 6.21–6.23): the ratio C of the per-revolution Δi to Δa in an exponential
// atmosphere of scale height H rotating at ζ ω_⊕, so that di/dt = C da/dt:
//   C = ¼ (ζ ω_⊕ sin i/(a n √Q)) [I0 − 2eI1 + (I2 − 2eI1) cos 2ω]/[I0 + 2eI1],
// c = ae/H, Q = (1 − r_p ω_drag cos i/v_p)², I_s(c) modified Bessel functions. Valid for e < 0.2.
struct KingHeleSettings {
  double scale_height = 60e3;  // m (a project choice; Blitzer's heights in the thesis)
  double zeta = 1.0;           // atmosphere rotation / Earth rotation
  double earth_rate = constants::earth_rotation_rate;
};
double king_hele_inclination_to_sma_ratio(const MeanOrbit& orbit, const KingHeleSettings& settings = {},
                                          double gm = constants::gm_earth);
// Method 1 of the thesis: C times da/dt fitted to the past nodes' Δa (rad/s from m/s).
inline double king_hele_inclination_rate(double ratio_c, double sma_rate) { return ratio_c * sma_rate; }

}  // namespace sk::leo
