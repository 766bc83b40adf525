#include "sk/geo/ltv_model.hpp"

#include <cmath>

#include "sk/core/error.hpp"

namespace sk::geo {

Mat63d synchronous_input_matrix(double alpha, double n_geo, double a_geo) {
  const double k = 1.0 / (n_geo * a_geo);
  const double c = std::cos(alpha), s = std::sin(alpha);
  Mat63d b = Mat63d::Zero();
  b(0, 1) = -3.0 * n_geo * k;
  b(1, 0) = s * k;
  b(1, 1) = 2.0 * c * k;
  b(2, 0) = -c * k;
  b(2, 1) = 2.0 * s * k;
  b(3, 2) = c * k;
  b(4, 2) = s * k;
  b(5, 0) = -2.0 * k;
  return b;
}

Mat6d ltv_transition(double duration) {
  Mat6d phi = Mat6d::Identity();
  phi(5, 0) = duration;
  return phi;
}

LtvStep ltv_step(double h, const Mat63d& b1, const Mat63d& b2, const Mat63d& b3, const Vec3d& u1,
                 const Vec3d& u2, const Vec3d& u3) {
  // Eq. (2.34) with A² = 0: (Ah²/6 + h/6) B1 + (Ah²/3 + 2h/3) B2 + (h/6) B3. Left-multiplying by
  // A moves row 1 (Δn) into row 6 (ΔL).
  auto with_a = [](const Mat63d& m, double c_a, double c_i) {
    Mat63d out = c_i * m;
    out.row(5) += c_a * m.row(0);
    return out;
  };
  LtvStep s;
  s.input = with_a(b1, h * h / 6.0, h / 6.0) + with_a(b2, h * h / 3.0, 2.0 * h / 3.0) + (h / 6.0) * b3;
  const Vec6d d1 = b1 * u1, d2 = b2 * u2, d3 = b3 * u3;
  s.disturbance = (h / 6.0) * d1 + (2.0 * h / 3.0) * d2 + (h / 6.0) * d3;
  s.disturbance(5) += (h * h / 6.0) * d1(0) + (h * h / 3.0) * d2(0);
  return s;
}

DiscreteLtvModel::DiscreteLtvModel(const SlotCentreEnvironment& env, const Epoch& start, double h,
                                   int steps)
    : start_(start), h_(h) {
  if (!(h > 0.0) || steps <= 0) throw InputError("LTV model: step and number of steps must be positive");
  if (!(env.n_geo > 0.0) || !(env.a_geo > 0.0))
    throw InputError("LTV model: n_geo and a_geo must be positive");
  steps_.reserve(static_cast<std::size_t>(steps));
  auto sample = [&](const Epoch& t, Mat63d& b, Vec3d& u) {
    b = synchronous_input_matrix(env.slot_right_ascension(t), env.n_geo, env.a_geo);
    u = env.perturbing_acceleration_rtn(t);
    check_finite_all(u, "perturbing acceleration at the slot centre");
  };
  Mat63d b_begin, b_mid, b_end;
  Vec3d u_begin, u_mid, u_end;
  sample(start, b_begin, u_begin);
  for (int k = 0; k < steps; ++k) {
    const Epoch t = node_epoch(k);
    sample(t + 0.5 * h, b_mid, u_mid);
    sample(t + h, b_end, u_end);
    steps_.push_back(ltv_step(h, b_begin, b_mid, b_end, u_begin, u_mid, u_end));
    b_begin = b_end;
    u_begin = u_end;
  }
}

std::vector<Vec6d> DiscreteLtvModel::propagate(const Vec6d& x0, const Eigen::Matrix3Xd& control) const {
  if (control.cols() != 0 && control.cols() != steps())
    throw InputError("LTV model: the control needs one column per step");
  const Mat6d phi = ltv_transition(h_);
  std::vector<Vec6d> x;
  x.reserve(steps_.size() + 1);
  x.push_back(x0);
  for (int k = 0; k < steps(); ++k) {
    Vec6d next = phi * x.back() + step(k).disturbance;
    if (control.cols() != 0) next += step(k).input * control.col(k);
    x.push_back(next);
  }
  return x;
}

StackedLtv stacked_form(const DiscreteLtvModel& model, const Eigen::Matrix3Xd& gamma) {
  const int n = model.steps();
  const auto m = gamma.cols();
  StackedLtv s;
  s.F = Eigen::MatrixXd::Zero(6 * n, 6);
  s.H = Eigen::MatrixXd::Zero(6 * n, 3 * n);
  s.J = Eigen::MatrixXd::Zero(6 * n, 6 * n);
  s.gamma_tot = Eigen::MatrixXd::Zero(3 * n, m * n);
  s.d_tot.resize(6 * n);
  const double h = model.step_size();
  for (int i = 1; i <= n; ++i) {
    s.F.block<6, 6>(6 * (i - 1), 0) = ltv_transition(i * h);
    for (int j = 0; j < i; ++j) {
      const Mat6d phi = ltv_transition((i - j - 1) * h);
      s.H.block<6, 3>(6 * (i - 1), 3 * j) = phi * model.step(j).input;
      s.J.block<6, 6>(6 * (i - 1), 6 * j) = phi;
    }
  }
  for (int k = 0; k < n; ++k) {
    s.gamma_tot.block(3 * k, m * k, 3, m) = gamma;
    s.d_tot.segment<6>(6 * k) = model.step(k).disturbance;
  }
  return s;
}

}  // namespace sk::geo
