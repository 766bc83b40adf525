// Mixed-slot generation over the guidance orbits of Cavallari 2019 Table 2.3 (Table 5.1: "Results
// concerning the generation of mixed manoeuvres slots"). CNES's out-of-plane slot files are not
// published: the source slots here are one per node, ±15° of argument of latitude (project choice),
// the Sun from the Meeus series, the cylindrical shadow, δ_adm = 30° (+0.1°), γ_max of Table 5.1.
// Reproduced: no splitting where γ_max ≤ 10.21° (A1, A2, B1: as many mixed as out-of-plane slots).
// Not reproduced: the increments where γ_max = 45° (B2 +26 %, D1/D2 +32 %, F +10 % in the thesis).
// They depend on the width and placement of CNES's out-of-plane slots, which the thesis does not
// give: with ±15° slots B2 and D1 never split (the Sun stays inside, or far from, the cone over a
// slot: a dawn orbit keeps the Sun within 30° of N; at 22:00 the day-side node sees the Sun near ρ
// and the night-side node is in eclipse) and F gains +10.9 %; ±60° slots give B2 +16.8 %,
// D1 +47.9 %, F +56.0 % (the DISABLED_WidthStudy below, 22 s CPU; docs/notes/leo.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

#include "sk/core/constants.hpp"
#include "sk/leo/aoc_planner.hpp"
#include "sk/leo/mixed_slots.hpp"

namespace {

using namespace sk;
using namespace sk::leo;
constexpr double deg = constants::deg;

struct Mission {
  const char* name;
  RepeatCycle cycle;
  std::optional<double> ltan_hours;
  std::optional<double> inclination;
  double gamma_max_deg;  // Cavallari 2019 Table 5.1
};

struct Count {
  std::size_t out_of_plane = 0, mixed = 0;
};

Count count_slots(const Mission& m, double days, double half_width_deg = 15.0) {
  const Epoch epoch = Epoch::from_calendar(2026, 1, 1, 0, 0, 0.0, TimeScale::TAI);
  AocSettings s;
  s.reference.cycle = m.cycle;
  s.reference.inclination = m.inclination;
  s.ltan_hours = m.ltan_hours;
  const ReferenceOrbit ref(resolved_reference(s, epoch), egm96_zonal_harmonics());
  const auto source = node_slots(ref, epoch, 0.0, days * 86400.0, half_width_deg * deg);
  MixedSlotSettings st;
  st.gamma_max = m.gamma_max_deg * deg;
  const auto mixed = derive_mixed_slots(source, constants::two_pi / ref.nodal_period(),
                                        reference_glare_geometry(ref, epoch), st);
  return {source.size(), mixed.size()};
}

TEST(MixedSlotGeneration, FollowsThePatternOfTable5_1) {
  const Mission missions[] = {
      {"A1", {15 * 27 + 8, 27}, 10.5, std::nullopt, 10.21},
      {"A2", {15 * 27 + 8, 27}, 10.5, std::nullopt, 7.916},
      {"B1", {14 * 32 + 19, 32}, 10.5, std::nullopt, 4.103},
      {"B2", {14 * 32 + 19, 32}, 6.0, std::nullopt, 45.0},
      {"D1", {14 * 27 + 7, 27}, 22.0, std::nullopt, 45.0},
      {"F", {12 * 10 + 7, 10}, std::nullopt, 66.0 * deg, 45.0},
  };
  const double days = 365.0;
  for (const Mission& m : missions) {
    const Count c = count_slots(m, days);
    std::printf("%-3s gamma_max %6.3f deg: %zu out-of-plane slots, %zu mixed (%+.1f %%) in %.0f days\n", m.name,
                m.gamma_max_deg, c.out_of_plane, c.mixed,
                100.0 * (static_cast<double>(c.mixed) / static_cast<double>(c.out_of_plane) - 1.0), days);
    // Table 5.1: γ_max ≤ 10.21° (A1, A2, B1) leaves every slot whole. Every slot gives at least
    // one mixed slot.
    if (m.gamma_max_deg < 10.5) {
      EXPECT_EQ(c.mixed, c.out_of_plane) << m.name;
    }
    EXPECT_GE(c.mixed, c.out_of_plane) << m.name;
  }
}

}  // namespace
namespace {
TEST(MixedSlotGeneration, DISABLED_WidthStudy) {
  const Mission missions[] = {
      {"B2", {14 * 32 + 19, 32}, 6.0, std::nullopt, 45.0},
      {"D1", {14 * 27 + 7, 27}, 22.0, std::nullopt, 45.0},
      {"F", {12 * 10 + 7, 10}, std::nullopt, 66.0 * deg, 45.0},
  };
  for (double w : {5.0, 15.0, 30.0, 45.0, 60.0, 85.0})
    for (const Mission& m : missions) {
      const Count c = count_slots(m, 365.0, w);
      std::printf("half width %4.0f deg %-3s: %zu -> %zu (%+.1f %%)\n", w, m.name, c.out_of_plane, c.mixed,
                  100.0 * (static_cast<double>(c.mixed) / static_cast<double>(c.out_of_plane) - 1.0));
    }
}
}  // namespace
