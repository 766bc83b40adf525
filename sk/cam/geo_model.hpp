// The GEO equinoctial-element model of Dani 2022 §2.6 and §4.1 (after Gazzino 2017; control matrix
// of Losa et al. 2006): the nonlinear rates ẋ = f_l(x, t) + f_g(x, t) a_c of the EOE of
// sk/cam/eoe.hpp under the Earth's geopotential to degree and order 2 (J2 and the tesseral J22 that
// drives the longitude drift; Sun, Moon and SRP excluded as in Dani 2022), and its linearisation
// about the station-keeping point x_sk = [a_sk, 0, 0, 0, 0, l_sk] (Dani 2022 Eqs. 2.21–2.24):
//   δẋ = A(t) δx + D(t) + B(t) a_c,  A = ∂f_l/∂x|x_sk,  D = f_l(x_sk, t),  B = f_g(x_sk, t),
// periodic with the sidereal day. Its energy-optimal state–costate flow (a_c = −Bᵀλ, λ̇ = −Aᵀλ) has
// the 12×12 STM of Dani 2022 Eq. 4.14 in the corrected form of the digest's App. A item 10:
// [[A, −BBᵀ], [0₆ₓ₆, −Aᵀ]].
//
// How the rates are formed: f_g = ∂x/∂v (the Gauss variational equations in their exact form,
// ∂x/∂v by forward automatic differentiation of cartesian_to_eoe), rotated to RTN columns; f_l is
// the Keplerian ṅ-free part [0, 0, 0, 0, 0, √(μ/a³) − ω⊕] plus ∂x/∂v · a_geo(r, t). A is the
// Keplerian ∂l̇/∂a = −(3/2) n/a plus central differences of the geopotential part (step 1e-5 in
// normalised units: truncation ~1e-10 of a term that is itself 1e-5 of the Keplerian one).
//
// Units (normalised): length DU = (μ/ω⊕²)^(1/3) (the Keplerian synchronous radius), time TU = 1/ω⊕,
// so that μ = 1 and ω⊕ = 1 (the sidereal day is 2π TU); t = 0 at TCA. Θ(t) = Θ_tca + t: the model's
// Earth-fixed frame is the inertial frame turned about its z-axis (no precession, nutation or polar
// motion within the manoeuvre; Θ_tca is fitted to the Earth-fixed frame at TCA by the caller).
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "sk/cam/flow.hpp"
#include "sk/cam/geo_target.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/types.hpp"

namespace sk::cam {

using Mat63d = Eigen::Matrix<double, 6, 3>;

struct GeoModel {
  // The digest's §2.8 project defaults [D] (Dani 2022 states no constants); J2 of EGM96
  // (−√5 C̄20), J22 and λ22 as in sk/cam/geo_target.
  double mu = 3.986004418e14;  // m³/s²
  double earth_radius_m = 6378.137e3;
  double earth_rate = 7.2921159e-5;  // rad/s
  double j2 = 1.0826267e-3;
  double j22 = 1.8155e-6;
  double lambda22_rad = -14.93 * constants::pi / 180.0;
  double theta_tca = 0.0;  // Θ at TCA, rad

  double length_unit() const;  // m per DU
  double time_unit() const { return 1.0 / earth_rate; }
  double velocity_unit() const { return length_unit() / time_unit(); }
  double acceleration_unit() const { return length_unit() / (time_unit() * time_unit()); }
  double mu_normalised() const;  // 1 up to the rounding of the constants
  double theta(double t) const { return theta_tca + t; }  // t in TU from TCA
  GeoTargetConstants target_constants() const;  // the same constants for geo_analytical_target
};

// Degree-2 perturbing acceleration (J2, C22, S22 with C22 = J22 cos 2λ22, S22 = J22 sin 2λ22,
// unnormalised) at the inertial position r (DU) and time t (TU), normalised units.
Vec3d geo_perturbation(const GeoModel& m, const Vec3d& r, double t);

// ∂x/∂[r, v] at a Cartesian state (normalised), exact (AutoDiff of cartesian_to_eoe).
Mat6d eoe_jacobian(const GeoModel& m, const Vec6d& rv, double t);

// The nonlinear EOE rates with an RTN control acceleration a_rtn (normalised; radial, along-track,
// normal), Dani 2022 Eq. 2.20.
Vec6d eoe_rates(const GeoModel& m, const Vec6d& x, double t, const Vec3d& a_rtn);
// f_g(x, t): the rates per unit RTN acceleration.
Mat63d eoe_input_matrix(const GeoModel& m, const Vec6d& x, double t);

// The linear model at time t about the station-keeping point (a_sk in DU, l_sk in rad).
struct GeoLinearModel {
  Mat6d a = Mat6d::Zero();
  Mat63d b = Mat63d::Zero();
  Vec6d d = Vec6d::Zero();
};
GeoLinearModel geo_linear_model(const GeoModel& m, const Vec6d& x_sk, double t);

// δx wrapped: x − x_sk with the longitude difference in (−π, π].
Vec6d eoe_difference(const Vec6d& x, const Vec6d& x_sk);

// The linear state–costate flow y = [δx, λ] over [t0, t1] (either direction): final y, ∫|Bᵀλ| dt
// (≥ 0) and, when wanted, the 12×12 STM of the homogeneous part (Dani 2022 Eq. 4.13–4.14).
struct GeoArc {
  Vec12d y = Vec12d::Zero();
  double dv = 0.0;
  Mat12d stm = Mat12d::Identity();
};
GeoArc propagate_geo_arc(const GeoModel& m, const Vec6d& x_sk, const Vec12d& y0, double t0, double t1,
                         bool with_stm);
// Samples of y at increasing (or, for t1 < t0, decreasing) times inside [t0, t1].
std::vector<Vec12d> sample_geo_arc(const GeoModel& m, const Vec6d& x_sk, const Vec12d& y0, double t0,
                                   double t1, const std::vector<double>& times);
// The STM Φ(t_k, t0) at each of the given times (ordered along the integration), one integration.
std::vector<Mat12d> geo_stm_at(const GeoModel& m, const Vec6d& x_sk, double t0, const std::vector<double>& times);

// The nonlinear EOE model over [t0, t1] with the RTN control a_rtn(t, x) (normalised).
Vec6d propagate_eoe(const GeoModel& m, const Vec6d& x0, double t0, double t1,
                    const std::function<Vec3d(double, const Vec6d&)>& a_rtn);

// Model longitude and latitude (rad) of an EOE state: of its position in the model's Earth-fixed frame.
Eigen::Vector2d eoe_longitude_latitude(const GeoModel& m, const Vec6d& x, double t);

}  // namespace sk::cam
