#include "sk/geo/long_period_offsets.hpp"

#include <algorithm>
#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/geo/conventional_planner.hpp"
#include "sk/geo/linearised_gauss.hpp"

namespace sk::geo {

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
  Vec6d rate_prev =
      slot_centre_gauss_rates(slot_right_ascension(begin), perturbing_acceleration_rtn(begin));
  x[0] = state;
  for (Eigen::Index k = 1; k < samples; ++k) {
    const Epoch t = begin + static_cast<double>(k) * step_;
    const Vec6d rate =
        slot_centre_gauss_rates(slot_right_ascension(t), perturbing_acceleration_rtn(t));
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
