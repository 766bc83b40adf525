#include "sk/geo/long_period_offsets.hpp"

#include <algorithm>
#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/geo/conventional_planner.hpp"

namespace sk::geo {

namespace {

// Rates of the synchronous elements for an RTN acceleration at the slot centre, eq. (2.11); the
// A x term (Δn feeding ΔL) is added by the integrator.
Vec6d gauss_rates(double alpha, const Vec3d& u) {
  const double k = 1.0 / geostationary_speed();
  const double n = constants::earth_sidereal_rate;
  const double c = std::cos(alpha), s = std::sin(alpha);
  Vec6d x;
  x << k * (-3.0 * n * u.y()), k * (s * u.x() + 2.0 * c * u.y()), k * (-c * u.x() + 2.0 * s * u.y()),
      k * c * u.z(), k * s * u.z(), k * (-2.0 * u.x());
  return x;
}

// Least-squares polynomial fit (degree `degree`, time scaled to [−1, 1]) of one series.
Eigen::VectorXd polynomial_residual(const Eigen::VectorXd& y, int degree) {
  const Eigen::Index n = y.size();
  Eigen::MatrixXd v(n, degree + 1);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double tau = n > 1 ? -1.0 + 2.0 * static_cast<double>(k) / static_cast<double>(n - 1) : 0.0;
    // Legendre basis keeps the normal matrix well conditioned at degree 8.
    double p_prev = 1.0, p = tau;
    v(k, 0) = 1.0;
    if (degree >= 1) v(k, 1) = tau;
    for (int d = 2; d <= degree; ++d) {
      const double p_next = ((2.0 * d - 1.0) * tau * p - (d - 1.0) * p_prev) / d;
      p_prev = p;
      p = p_next;
      v(k, d) = p;
    }
  }
  const Eigen::VectorXd coefficients = v.colPivHouseholderQr().solve(y);
  return y - v * coefficients;
}

}  // namespace

LongPeriodOffsets::LongPeriodOffsets(
    const std::function<Vec3d(const Epoch&)>& perturbing_acceleration_rtn,
    const std::function<double(const Epoch&)>& slot_right_ascension, const Epoch& begin,
    const Epoch& end) {
  const double span = end - begin;
  if (!(span > 2.0 * 86400.0)) throw InputError("long-period offsets need a span of over two days");
  const int per_day = 48;
  const double sidereal_day = constants::two_pi / constants::earth_sidereal_rate;
  step_ = sidereal_day / per_day;
  begin_ = begin;
  const auto samples = static_cast<Eigen::Index>(std::floor(span / step_)) + 1;

  // Trapezoidal integration of ẋ = A x + B(α) u (A only couples Δn into ΔL).
  std::vector<Vec6d> x(static_cast<std::size_t>(samples));
  Vec6d state = Vec6d::Zero();
  Vec6d rate_prev = gauss_rates(slot_right_ascension(begin), perturbing_acceleration_rtn(begin));
  x[0] = state;
  for (Eigen::Index k = 1; k < samples; ++k) {
    const Epoch t = begin + static_cast<double>(k) * step_;
    const Vec6d rate = gauss_rates(slot_right_ascension(t), perturbing_acceleration_rtn(t));
    const double dn_prev = state(0);
    state += 0.5 * step_ * (rate_prev + rate);
    state(5) += 0.5 * step_ * (dn_prev + state(0));
    rate_prev = rate;
    x[static_cast<std::size_t>(k)] = state;
    check_finite_all(state, "long-period offset integration");
  }

  // One-day moving average (centred; exact removal of daily harmonics on this grid), valid for
  // samples at least half a day from both ends; the ends take the nearest valid average.
  const Eigen::Index half = per_day / 2;
  if (samples <= 2 * half) throw InputError("long-period offsets need a span of over one day");
  Eigen::MatrixXd averaged(samples, 6);
  for (Eigen::Index k = 0; k < samples; ++k) {
    const Eigen::Index c = std::clamp(k, half, samples - 1 - half);
    Vec6d sum = 0.5 * (x[static_cast<std::size_t>(c - half)] + x[static_cast<std::size_t>(c + half)]);
    for (Eigen::Index j = c - half + 1; j < c + half; ++j) sum += x[static_cast<std::size_t>(j)];
    averaged.row(k) = (sum / per_day).transpose();
  }

  // Table 2.1: affine fit for Δn, e_x, e_y, i_x, i_y; 8th-order polynomial for ΔL.
  Eigen::MatrixXd residual(samples, 6);
  for (int e = 0; e < 6; ++e) residual.col(e) = polynomial_residual(averaged.col(e), e == 5 ? 8 : 1);
  offsets_.resize(static_cast<std::size_t>(samples));
  for (Eigen::Index k = 0; k < samples; ++k) offsets_[static_cast<std::size_t>(k)] = residual.row(k).transpose();
}

orbit::SynchronousElements LongPeriodOffsets::offset(const Epoch& t) const {
  if (offsets_.empty()) return {};
  const double u = (t - begin_) / step_;
  if (u < 0.0 || u > static_cast<double>(offsets_.size() - 1)) return {};
  const auto k = std::min(static_cast<std::size_t>(u), offsets_.size() - 2);
  const double f = u - static_cast<double>(k);
  return orbit::synchronous_from_vector((1.0 - f) * offsets_[k] + f * offsets_[k + 1]);
}

orbit::SynchronousElements LongPeriodOffsets::max_abs_offset() const {
  Vec6d m = Vec6d::Zero();
  for (const Vec6d& o : offsets_) m = m.cwiseMax(o.cwiseAbs());
  return orbit::synchronous_from_vector(m);
}

}  // namespace sk::geo
