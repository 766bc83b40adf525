// Long-period offsets (seed-002 §2.4, Table 2.1). Truth: for a perturbation whose Gauss-equation
// integral is known in closed form, the offset must equal the long-period part of that integral
// minus its least-squares affine fit (computed here independently, on the same sample grid).
#include <gtest/gtest.h>

#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/geo/conventional_planner.hpp"
#include "sk/geo/long_period_offsets.hpp"

namespace sk::geo {
namespace {

TEST(LongPeriodOffsets, RecoverTheLongPeriodPartOfAKnownInclinationForcing) {
  const double n = constants::earth_sidereal_rate;
  const Epoch t0 = Epoch::from_calendar(2010, 3, 1, 10, 0, 0.0);
  const double span = 120.0 * 86400.0;
  const double omega = constants::two_pi / (13.66 * 86400.0);  // lunar fortnightly term
  const double amplitude = 1e-6;                               // m/s², normal acceleration
  auto alpha = [&](const Epoch& t) { return 0.3 + n * (t - t0); };
  // u_n = A cos α cos ωt ⇒ di_x/dt = (A / (n a)) ½(1 + cos 2α) cos ωt: long-period part
  // i_x = A sin(ωt) / (2 n a ω); the cos 2α part is a daily term.
  auto accel = [&](const Epoch& t) {
    return Vec3d(0.0, 0.0, amplitude * std::cos(alpha(t)) * std::cos(omega * (t - t0)));
  };
  const LongPeriodOffsets offsets(accel, alpha, t0, t0 + span);

  // Expected: the one-day box average of k sin(ωt), i.e. k sinc(ωD/2) sin(ωt) with D one sidereal
  // day, minus its affine least-squares fit over the samples.
  const double half_day_phase = 0.5 * omega * constants::two_pi / n;
  const double k = amplitude / (2.0 * geostationary_speed() * omega) * std::sin(half_day_phase) / half_day_phase;
  const double step = constants::two_pi / n / 48.0;
  const int samples = static_cast<int>(std::floor(span / step)) + 1;
  double st = 0, stt = 0, sy = 0, sty = 0;
  for (int j = 0; j < samples; ++j) {
    const double t = j * step, y = k * std::sin(omega * t);
    st += t; stt += t * t; sy += y; sty += t * y;
  }
  const double slope = (samples * sty - st * sy) / (samples * stt - st * st);
  const double intercept = (sy - slope * st) / samples;
  double worst = 0.0;
  for (double days = 2.0; days < 118.0; days += 0.77) {
    const double t = days * 86400.0;
    const double expected = k * std::sin(omega * t) - (intercept + slope * t);
    worst = std::max(worst, std::abs(offsets.offset(t0 + t).ix - expected));
  }
  // k = 2.4e-5 rad. The daily term cos 2α cos ωt is amplitude-modulated, so a one-day average
  // leaks a fraction (ω/2n)² = 1.3e-3 of k into the long-period part; tolerance 3e-3 k covers that
  // plus the trapezoid rule and linear interpolation (< 1e-4 k).
  EXPECT_LT(worst, 3e-3 * k);
  EXPECT_GT(offsets.max_abs_offset().ix, 0.9 * k);
  // nothing long-period drives e, Δn or i_y (i_y sees the same modulated-daily leakage, < 2e-3 k)
  EXPECT_LT(offsets.max_abs_offset().iy, 2e-3 * k);
  EXPECT_LT(offsets.max_abs_offset().ex, 1e-3 * k);
  // outside the span: zero
  EXPECT_EQ(offsets.offset(t0 - 86400.0).ix, 0.0);
}

}  // namespace
}  // namespace sk::geo
