// Mixed-slot derivation from the out-of-plane slots (Cavallari 2019 §5.2; digest §8 item 16), on
// synthetic Sun geometries whose γ± are known in closed form, and γ_max.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/leo/mixed_slots.hpp"

namespace {

using namespace sk;
using namespace sk::leo;
constexpr double deg = constants::deg;
const double n_motion = constants::two_pi / 6000.0;  // a 6000 s orbit: 3° of α = 50 s

const Epoch t0 = Epoch::from_calendar(2026, 3, 20, 0, 0, 0.0, TimeScale::TAI);

std::vector<ManeuverSlot> three_slots() {
  return {{t0, 1200.0, SlotType::out_of_plane, 0.0, 0.0},
          {t0 + 1000.0, 600.0, SlotType::in_plane, 0.0, 0.0},
          {t0 + 3000.0, 1200.0, SlotType::out_of_plane, 0.0, 0.0}};
}

// A Sun in the TN plane at γ_s(t) from N toward T: the forbidden interval is γ_s ± 30.1°, so
// γ+ = min(γ_max, γ_s − 30.1°) when γ_s ∈ (30.1°, 180°].
GlareGeometry sun_in_plane(double gamma_at_start, double rate_deg_per_s, const Epoch& start) {
  return [=](const Epoch& t) {
    const double g = gamma_at_start + rate_deg_per_s * deg * (t - start);
    GlareSample s;
    s.sun_rtn = Vec3d(0.0, std::sin(g), std::cos(g));
    return s;
  };
}

TEST(MixedGammaMax, IsTheRatioAnglePlusTwoDegreesCappedAt45) {
  EXPECT_NEAR(mixed_gamma_max(0.05, 0.5), std::atan(0.1) + 2.0 * deg, 1e-15);
  EXPECT_DOUBLE_EQ(mixed_gamma_max(3.0, 0.1), 45.0 * deg);
  EXPECT_DOUBLE_EQ(mixed_gamma_max(0.0, 0.1), 2.0 * deg);
  EXPECT_THROW(mixed_gamma_max(0.1, 0.0), InputError);
  EXPECT_THROW(mixed_gamma_max(-0.1, 1.0), InputError);
  EXPECT_THROW(mixed_gamma_max(std::nan(""), 1.0), InputError);
}

TEST(MixedSlots, FarSunGivesOneFullTiltSlotPerOutOfPlaneSlot) {
  MixedSlotSettings st;
  st.gamma_max = 30.0 * deg;
  const auto far = [](const Epoch&) { return GlareSample{Vec3d::UnitX(), false}; };
  const auto mixed = derive_mixed_slots(three_slots(), n_motion, far, st);
  ASSERT_EQ(mixed.size(), 2u);  // the in-plane slot is not a source
  EXPECT_EQ(mixed[0].start - t0, 0.0);
  EXPECT_EQ(mixed[0].duration, 1200.0);
  EXPECT_EQ(mixed[1].start - t0, 3000.0);
  for (const ManeuverSlot& m : mixed) {
    EXPECT_EQ(m.type, SlotType::mixed);
    EXPECT_DOUBLE_EQ(m.gamma_plus, 30.0 * deg);
    EXPECT_DOUBLE_EQ(m.gamma_minus, 30.0 * deg);
  }
}

TEST(MixedSlots, TakeTheMinimumOverTheSamples) {
  // γ_s from 70° to 64° over the slot: γ+ from 39.9° to 33.9°, a variation of 6° (no split), and
  // the minimum at the end (a sample falls on it). γ− (tilt from −N) stays 45°: the cone is far.
  MixedSlotSettings st;
  const auto g = sun_in_plane(70.0 * deg, -6.0 / 1200.0, t0);
  const auto mixed = derive_mixed_slots({three_slots().data(), 1}, n_motion, g, st);
  ASSERT_EQ(mixed.size(), 1u);
  EXPECT_NEAR(mixed[0].gamma_plus, (64.0 - 30.1) * deg, 1e-9);
  EXPECT_DOUBLE_EQ(mixed[0].gamma_minus, 45.0 * deg);
}

TEST(MixedSlots, SplitInTwoWhenTheTiltVariesByMoreThanTenDegrees) {
  // γ_s from 40.1° to 58.1°: γ+ rises linearly from 10° to 28°, a variation of 18° > 10°; γ− stays
  // at 45° (the cone ends at 88.2°). Cuts at c keep both parts within 10° for c ∈ [0.444, 0.556] L;
  // the score Σ length·(γ+ + γ−) = 55 L + 18 c (L − c)/L is largest at c = L/2, a sample (600 s).
  MixedSlotSettings st;
  const double L = 1200.0;
  const auto g = sun_in_plane(40.1 * deg, 18.0 / L, t0);
  const auto mixed = derive_mixed_slots({three_slots().data(), 1}, n_motion, g, st);
  ASSERT_EQ(mixed.size(), 2u);
  EXPECT_EQ(mixed[0].start - t0, 0.0);
  EXPECT_NEAR(mixed[0].duration, 600.0, 1e-9);
  EXPECT_NEAR(mixed[1].start - t0, 600.0, 1e-9);
  EXPECT_NEAR(mixed[1].duration, 600.0, 1e-9);
  EXPECT_NEAR(mixed[0].gamma_plus, 10.0 * deg, 1e-9);
  EXPECT_NEAR(mixed[1].gamma_plus, 19.0 * deg, 1e-9);
  for (const ManeuverSlot& m : mixed) EXPECT_DOUBLE_EQ(m.gamma_minus, 45.0 * deg);
}

TEST(MixedSlots, SplitInThirdsWhenNoCutInTwoSuffices) {
  // γ_s from 30.2° to 180°: γ+ from 0.1° through 45° — and γ− from 45° down to 0 (the cone reaches
  // −N): neither cut in two brings both tilts within 10°, so the slot is cut in thirds.
  MixedSlotSettings st;
  const double L = 1200.0;
  const auto g = sun_in_plane(30.2 * deg, (180.0 - 30.2) / L, t0);
  const auto mixed = derive_mixed_slots({three_slots().data(), 1}, n_motion, g, st);
  ASSERT_EQ(mixed.size(), 3u);
  for (const ManeuverSlot& m : mixed) EXPECT_NEAR(m.duration, L / 3.0, 1e-9);
  EXPECT_NEAR(mixed[0].gamma_plus, 0.1 * deg, 1e-9);
  EXPECT_NEAR(mixed[2].gamma_minus, 0.0, 1e-12);
}

TEST(MixedSlots, NoSplitWhenGammaMaxIsBelowTheThreshold) {
  // γ± ∈ [0, γ_max]: with γ_max < 10° they cannot vary by more than 10° (Cavallari 2019 Table 5.1:
  // missions A1, A2, B1 have as many mixed as out-of-plane slots).
  MixedSlotSettings st;
  st.gamma_max = 7.916 * deg;
  const auto g = sun_in_plane(30.2 * deg, (180.0 - 30.2) / 1200.0, t0);
  EXPECT_EQ(derive_mixed_slots(three_slots(), n_motion, g, st).size(), 2u);
}

TEST(MixedSlots, RefusesBadSettings) {
  MixedSlotSettings st;
  const auto far = [](const Epoch&) { return GlareSample{Vec3d::UnitX(), false}; };
  EXPECT_THROW(derive_mixed_slots(three_slots(), 0.0, far, st), InputError);
  st.sample_step_alpha = 0.0;
  EXPECT_THROW(derive_mixed_slots(three_slots(), n_motion, far, st), InputError);
  st = {};
  st.min_split_fraction = 0.7;
  EXPECT_THROW(derive_mixed_slots(three_slots(), n_motion, far, st), InputError);
}

}  // namespace
