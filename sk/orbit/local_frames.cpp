#include "sk/orbit/local_frames.hpp"

#include "sk/core/error.hpp"
#include "sk/orbit/errors.hpp"

namespace sk::orbit {

namespace {

Mat3d cross_matrix(const Vec3d& w) {
  Mat3d m;
  m << 0.0, -w(2), w(1), w(2), 0.0, -w(0), -w(1), w(0), 0.0;
  return m;
}

// J = [M 0; −M[ω×] M] maps inertial (δr, δv) to local (ρ, ρ̇).
Mat6d forward_jacobian(const Mat3d& M, const Vec3d& omega, LocalVelocity mode) {
  Mat6d J = Mat6d::Zero();
  J.topLeftCorner<3, 3>() = M;
  J.bottomRightCorner<3, 3>() = M;
  if (mode == LocalVelocity::rotating) J.bottomLeftCorner<3, 3>() = -M * cross_matrix(omega);
  return J;
}

// J⁻¹ = [Mᵀ 0; [ω×]Mᵀ Mᵀ]: δr = Mᵀρ, δv = Mᵀρ̇ + ω × δr.
Mat6d inverse_jacobian(const Mat3d& M, const Vec3d& omega, LocalVelocity mode) {
  Mat6d J = Mat6d::Zero();
  J.topLeftCorner<3, 3>() = M.transpose();
  J.bottomRightCorner<3, 3>() = M.transpose();
  if (mode == LocalVelocity::rotating) {
    J.bottomLeftCorner<3, 3>() = cross_matrix(omega) * M.transpose();
  }
  return J;
}

}  // namespace

Mat3d rtn_rotation(const Vec3d& r, const Vec3d& v) {
  check_finite_all(r, "position");
  check_finite_all(v, "velocity");
  const Vec3d h = r.cross(v);
  const double r_norm = r.norm();
  const double h_norm = h.norm();
  if (!(r_norm > 0.0) || !(h_norm > 1e-14 * r_norm * v.norm())) {
    throw_input_error("velocity", "RTN frame undefined: r = 0 or v parallel to r");
  }
  const Vec3d R = r / r_norm;
  const Vec3d N = h / h_norm;
  const Vec3d T = N.cross(R);
  Mat3d M;
  M.row(0) = R.transpose();
  M.row(1) = T.transpose();
  M.row(2) = N.transpose();
  return M;
}

Mat3d lvlh_rotation(const Vec3d& r, const Vec3d& v) {
  const Mat3d rtn = rtn_rotation(r, v);
  Mat3d M;
  M.row(0) = rtn.row(1);
  M.row(1) = -rtn.row(2);
  M.row(2) = -rtn.row(0);
  return M;
}

Vec3d local_frame_angular_velocity(const Vec3d& r, const Vec3d& v) {
  return r.cross(v) / r.squaredNorm();
}

Mat6d inertial_to_rtn_jacobian(const Vec3d& r, const Vec3d& v, LocalVelocity mode) {
  return forward_jacobian(rtn_rotation(r, v), local_frame_angular_velocity(r, v), mode);
}
Mat6d rtn_to_inertial_jacobian(const Vec3d& r, const Vec3d& v, LocalVelocity mode) {
  return inverse_jacobian(rtn_rotation(r, v), local_frame_angular_velocity(r, v), mode);
}
Mat6d inertial_to_lvlh_jacobian(const Vec3d& r, const Vec3d& v, LocalVelocity mode) {
  return forward_jacobian(lvlh_rotation(r, v), local_frame_angular_velocity(r, v), mode);
}
Mat6d lvlh_to_inertial_jacobian(const Vec3d& r, const Vec3d& v, LocalVelocity mode) {
  return inverse_jacobian(lvlh_rotation(r, v), local_frame_angular_velocity(r, v), mode);
}

CartesianState<double> relative_state_rtn(const CartesianState<double>& reference,
                                          const CartesianState<double>& other) {
  const Mat3d M = rtn_rotation(reference.r, reference.v);
  const Vec3d omega = local_frame_angular_velocity(reference.r, reference.v);
  const Vec3d dr = other.r - reference.r;
  const Vec3d dv = other.v - reference.v;
  return {M * dr, M * (dv - omega.cross(dr))};
}

CartesianState<double> state_from_relative_rtn(const CartesianState<double>& reference,
                                               const CartesianState<double>& relative) {
  const Mat3d M = rtn_rotation(reference.r, reference.v);
  const Vec3d omega = local_frame_angular_velocity(reference.r, reference.v);
  const Vec3d dr = M.transpose() * relative.r;
  const Vec3d dv = M.transpose() * relative.v + omega.cross(dr);
  return {reference.r + dr, reference.v + dv};
}

Mat3d rtn_covariance_to_inertial(const Mat3d& cov_rtn, const Vec3d& r, const Vec3d& v) {
  const Mat3d M = rtn_rotation(r, v);
  return M.transpose() * cov_rtn * M;
}
Mat3d inertial_covariance_to_rtn(const Mat3d& cov_inertial, const Vec3d& r, const Vec3d& v) {
  const Mat3d M = rtn_rotation(r, v);
  return M * cov_inertial * M.transpose();
}
Mat6d rtn_covariance_to_inertial(const Mat6d& cov_rtn, const Vec3d& r, const Vec3d& v,
                                 LocalVelocity mode) {
  const Mat6d J = rtn_to_inertial_jacobian(r, v, mode);
  return J * cov_rtn * J.transpose();
}
Mat6d inertial_covariance_to_rtn(const Mat6d& cov_inertial, const Vec3d& r, const Vec3d& v,
                                 LocalVelocity mode) {
  const Mat6d J = inertial_to_rtn_jacobian(r, v, mode);
  return J * cov_inertial * J.transpose();
}
Mat6d lvlh_covariance_to_inertial(const Mat6d& cov_lvlh, const Vec3d& r, const Vec3d& v,
                                  LocalVelocity mode) {
  const Mat6d J = lvlh_to_inertial_jacobian(r, v, mode);
  return J * cov_lvlh * J.transpose();
}
Mat6d inertial_covariance_to_lvlh(const Mat6d& cov_inertial, const Vec3d& r, const Vec3d& v,
                                  LocalVelocity mode) {
  const Mat6d J = inertial_to_lvlh_jacobian(r, v, mode);
  return J * cov_inertial * J.transpose();
}

}  // namespace sk::orbit
