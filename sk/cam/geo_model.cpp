#include "sk/cam/geo_model.hpp"

#include <cmath>

#include "sk/cam/eoe.hpp"
#include "sk/cam/gauss.hpp"  // AutoDiffScalar and its constant_part
#include "sk/conjunction/encounter.hpp"
#include "sk/core/error.hpp"
#include "sk/core/frames.hpp"
#include "sk/orbit/scalar.hpp"

namespace sk::cam {

double GeoModel::length_unit() const { return std::cbrt(mu / (earth_rate * earth_rate)); }

double GeoModel::mu_normalised() const {
  const double l = length_unit();
  return mu * time_unit() * time_unit() / (l * l * l);
}

GeoTargetConstants GeoModel::target_constants() const {
  GeoTargetConstants c;
  c.a_sync_m = length_unit();
  c.earth_rate = earth_rate;
  c.earth_radius_m = earth_radius_m;
  c.j22 = j22;
  c.lambda22_rad = lambda22_rad;
  return c;
}

Vec3d geo_perturbation(const GeoModel& m, const Vec3d& r_inertial, double t) {
  const Mat3d rot = rotation_z(m.theta(t));  // inertial → model Earth-fixed
  const Vec3d r = rot * r_inertial;
  const double mu = m.mu_normalised();
  const double re = m.earth_radius_m / m.length_unit();
  const double x = r(0), y = r(1), z = r(2);
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  const double r5 = r2 * r2 * rn, r7 = r5 * r2;
  // U20 = K20 (3z² − r²)/r⁵ with K20 = −μ R² J2 / 2.
  const double k20 = -0.5 * mu * re * re * m.j2;
  const double n20 = 3.0 * z * z - r2;
  const Vec3d g20(-2.0 * x, -2.0 * y, 4.0 * z);
  // U22 = K22 (C22 (x² − y²) + 2 S22 x y)/r⁵ with K22 = 3 μ R².
  const double c22 = m.j22 * std::cos(2.0 * m.lambda22_rad), s22 = m.j22 * std::sin(2.0 * m.lambda22_rad);
  const double k22 = 3.0 * mu * re * re;
  const double n22 = c22 * (x * x - y * y) + 2.0 * s22 * x * y;
  const Vec3d g22(2.0 * c22 * x + 2.0 * s22 * y, -2.0 * c22 * y + 2.0 * s22 * x, 0.0);
  const Vec3d a = k20 * (g20 / r5 - 5.0 * n20 * r / r7) + k22 * (g22 / r5 - 5.0 * n22 * r / r7);
  return rot.transpose() * a;
}

Mat6d eoe_jacobian(const GeoModel& m, const Vec6d& rv, double t) {
  using AD = Eigen::AutoDiffScalar<Vec6d>;
  Vec6T<AD> z;
  for (int i = 0; i < 6; ++i) z(i) = AD(rv(i), 6, i);
  const Vec6T<AD> x = cartesian_to_eoe<AD>(z, m.theta(t), m.mu_normalised());
  Mat6d j;
  for (int i = 0; i < 6; ++i) j.row(i) = x(i).derivatives().transpose();
  return j;
}

namespace {

Vec6d keplerian_rates(const GeoModel& m, const Vec6d& x) {
  Vec6d k = Vec6d::Zero();
  k(5) = std::sqrt(m.mu_normalised() / (x(0) * x(0) * x(0))) - 1.0;
  return k;
}

void check_state(const Vec6d& x) {
  if (!x.allFinite() || !(x(0) > 0.5 && x(0) < 2.0) || !(x(1) * x(1) + x(2) * x(2) < 0.25)) {
    throw NumericalError("GEO EOE model: the state left the near-synchronous domain of the model");
  }
}

// ∂x/∂v · a_geo: the geopotential part of f_l.
Vec6d geopotential_rates(const GeoModel& m, const Vec6d& x, double t) {
  const Vec6d rv = eoe_to_cartesian<double>(x, m.theta(t), m.mu_normalised());
  const Mat6d j = eoe_jacobian(m, rv, t);
  return j.rightCols<3>() * geo_perturbation(m, rv.head<3>(), t);
}

}  // namespace

Vec6d eoe_rates(const GeoModel& m, const Vec6d& x, double t, const Vec3d& a_rtn) {
  check_state(x);
  const Vec6d rv = eoe_to_cartesian<double>(x, m.theta(t), m.mu_normalised());
  const Mat6d j = eoe_jacobian(m, rv, t);
  const Vec3d r = rv.head<3>(), v = rv.tail<3>();
  const Vec3d a = geo_perturbation(m, r, t) + conjunction::rtn_to_inertial(r, v) * a_rtn;
  return keplerian_rates(m, x) + j.rightCols<3>() * a;
}

Mat63d eoe_input_matrix(const GeoModel& m, const Vec6d& x, double t) {
  check_state(x);
  const Vec6d rv = eoe_to_cartesian<double>(x, m.theta(t), m.mu_normalised());
  const Mat6d j = eoe_jacobian(m, rv, t);
  return j.rightCols<3>() * conjunction::rtn_to_inertial(rv.head<3>(), rv.tail<3>());
}

GeoLinearModel geo_linear_model(const GeoModel& m, const Vec6d& x_sk, double t) {
  check_state(x_sk);
  GeoLinearModel lm;
  lm.d = keplerian_rates(m, x_sk) + geopotential_rates(m, x_sk, t);
  lm.b = eoe_input_matrix(m, x_sk, t);
  lm.a(5, 0) = -1.5 * std::sqrt(m.mu_normalised() / std::pow(x_sk(0), 5));
  const double h = 1e-5;
  for (int j = 0; j < 6; ++j) {
    Vec6d xp = x_sk, xm = x_sk;
    xp(j) += h;
    xm(j) -= h;
    lm.a.col(j) += (geopotential_rates(m, xp, t) - geopotential_rates(m, xm, t)) / (2.0 * h);
  }
  return lm;
}

Vec6d eoe_difference(const Vec6d& x, const Vec6d& x_sk) {
  Vec6d d = x - x_sk;
  d(5) = orbit::wrap_angle(d(5));
  return d;
}

namespace {

using GeoAug = Eigen::Matrix<double, 13, 1>;
using GeoAugStm = Eigen::Matrix<double, 13 + 144, 1>;
using GeoStm = Eigen::Matrix<double, 144, 1>;

Vec12d linear_rhs(const GeoLinearModel& lm, const Vec12d& y, double* control_norm) {
  Vec12d d;
  const Vec6d lam = y.tail<6>();
  const Vec3d u = -lm.b.transpose() * lam;
  d.head<6>() = lm.a * y.head<6>() + lm.b * u + lm.d;
  d.tail<6>() = -lm.a.transpose() * lam;
  if (control_norm) *control_norm = u.norm();
  return d;
}

Mat12d stm_matrix(const GeoLinearModel& lm) {
  Mat12d s = Mat12d::Zero();
  s.topLeftCorner<6, 6>() = lm.a;
  s.topRightCorner<6, 6>() = -lm.b * lm.b.transpose();
  s.bottomRightCorner<6, 6>() = -lm.a.transpose();
  return s;
}

propagate::AdaptiveSettings geo_settings(int components) {
  propagate::AdaptiveSettings s = cam_integration_settings();
  s.error_components = components;
  s.max_step = 0.5;  // TU: at least 13 steps per sidereal day, which A(t), B(t) follow
  return s;
}

}  // namespace

GeoArc propagate_geo_arc(const GeoModel& m, const Vec6d& x_sk, const Vec12d& y0, double t0, double t1,
                         bool with_stm) {
  GeoArc out;
  const double dir = t1 >= t0 ? 1.0 : -1.0;
  if (!with_stm) {
    GeoAug z0;
    z0 << y0, 0.0;
    const auto f = [&](double t, const GeoAug& z) {
      GeoAug d;
      double un = 0.0;
      d.head<12>() = linear_rhs(geo_linear_model(m, x_sk, t), z.head<12>(), &un);
      d(12) = dir * un;
      return d;
    };
    const GeoAug z = integrate<GeoAug>(f, t0, z0, t1, geo_settings(13));
    out.y = z.head<12>();
    out.dv = z(12);
    return out;
  }
  GeoAugStm z0;
  z0.head<12>() = y0;
  z0(12) = 0.0;
  Eigen::Map<Mat12d>(z0.data() + 13).setIdentity();
  const auto f = [&](double t, const GeoAugStm& z) {
    GeoAugStm d;
    const GeoLinearModel lm = geo_linear_model(m, x_sk, t);
    double un = 0.0;
    d.head<12>() = linear_rhs(lm, z.head<12>(), &un);
    d(12) = dir * un;
    Eigen::Map<Mat12d>(d.data() + 13) = stm_matrix(lm) * Eigen::Map<const Mat12d>(z.data() + 13);
    return d;
  };
  const GeoAugStm z = integrate<GeoAugStm>(f, t0, z0, t1, geo_settings(0));
  out.y = z.head<12>();
  out.dv = z(12);
  out.stm = Eigen::Map<const Mat12d>(z.data() + 13);
  return out;
}

std::vector<Vec12d> sample_geo_arc(const GeoModel& m, const Vec6d& x_sk, const Vec12d& y0, double t0, double t1,
                                   const std::vector<double>& times) {
  auto f = [&](double t, const Vec12d& y) { return linear_rhs(geo_linear_model(m, x_sk, t), y, nullptr); };
  propagate::Rkf78Stepper<Vec12d, decltype(f)> stepper(f, t0, y0, geo_settings(12));
  std::vector<Vec12d> out;
  out.reserve(times.size());
  const double dir = t1 >= t0 ? 1.0 : -1.0;
  for (double t : times) {
    if (dir * (t - t0) < -1e-12 || dir * (t - t1) > 1e-12) throw InternalError("sample_geo_arc: time outside the arc");
    while (dir * (stepper.t() - t) < 0.0) stepper.step(t1);
    out.push_back(stepper.state_at(t));
  }
  return out;
}

std::vector<Mat12d> geo_stm_at(const GeoModel& m, const Vec6d& x_sk, double t0, const std::vector<double>& times) {
  std::vector<Mat12d> out;
  if (times.empty()) return out;
  const double t1 = times.back();
  const double dir = t1 >= t0 ? 1.0 : -1.0;
  auto f = [&](double t, const GeoStm& z) {
    GeoStm d;
    Eigen::Map<Mat12d>(d.data()) = stm_matrix(geo_linear_model(m, x_sk, t)) * Eigen::Map<const Mat12d>(z.data());
    return d;
  };
  GeoStm z0;
  Eigen::Map<Mat12d>(z0.data()).setIdentity();
  propagate::Rkf78Stepper<GeoStm, decltype(f)> stepper(f, t0, z0, geo_settings(0));
  for (double t : times) {
    if (dir * (t - t0) < 0.0 || dir * (t - t1) > 0.0) throw InternalError("geo_stm_at: times not ordered");
    while (dir * (stepper.t() - t) < 0.0) stepper.step(t1);
    const GeoStm z = stepper.state_at(t);
    out.push_back(Eigen::Map<const Mat12d>(z.data()));
  }
  return out;
}

Vec6d propagate_eoe(const GeoModel& m, const Vec6d& x0, double t0, double t1,
                    const std::function<Vec3d(double, const Vec6d&)>& a_rtn) {
  const auto f = [&](double t, const Vec6d& x) { return eoe_rates(m, x, t, a_rtn ? a_rtn(t, x) : Vec3d::Zero()); };
  propagate::AdaptiveSettings s = geo_settings(6);
  return integrate<Vec6d>(f, t0, x0, t1, s);
}

Eigen::Vector2d eoe_longitude_latitude(const GeoModel& m, const Vec6d& x, double t) {
  const Vec6d rv = eoe_to_cartesian<double>(x, m.theta(t), m.mu_normalised());
  const Vec3d r = rotation_z(m.theta(t)) * rv.head<3>();
  return Eigen::Vector2d(std::atan2(r(1), r(0)), std::asin(r(2) / r.norm()));
}

}  // namespace sk::cam
