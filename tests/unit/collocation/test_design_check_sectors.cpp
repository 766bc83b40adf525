// The design check with annular-sector windows (de Bruijn 2017 §3.7, Table 3.3 Option 2: the
// rational rectangle φ_i ≥ 0.9, δω ∈ [−154.7°, −126.1°], δe_min = 3.5e-4, Δδe = Δδi = 5e-5,
// δΩ_c = 40°). Outside truths: §3.7's "rational ρ ≥ 0.34", i.e. ρ ≥ 0.34 a δe_min = 5.0 km; a random
// search over the two convexified sectors (never below the check's minimum less its grid
// resolution); the enclosing circle of a sector against the circle through its three farthest
// corners computed by hand; and the reader's messages. The cones are
// validation_collocation_design_option_2's (a few seconds).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "design_example.hpp"
#include "sk/collocation/design_check.hpp"
#include "sk/collocation/window_shapes.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/io/collocation_design.hpp"

namespace {

using namespace sk::collocation;

using sk::constants::deg;

using test::find;

CollocationDesign option_2() {
  CollocationDesign d = test::option_1(0.175e-3);
  d.leader_sensors.clear();
  const SectorWindows w = sectors_for_rational_rectangle(0.9, -154.7 * deg, -126.1 * deg, 3.5e-4, 5e-5, 40.0 * deg);
  d.followers[0].e_sector = w.e;
  d.followers[0].i_sector = w.i;
  return d;
}

TEST(DesignCheckSectors, Option2KeepsTheRadialNormalDistanceAndARandomSearchFindsNoCloserPair) {
  const CollocationDesign d = option_2();
  const auto checks = check_design(d);
  const DesignCheck& c2 = find(checks, "C2 L–F1");
  // §3.7: ρ/(a δe) ≥ 0.34 over the rectangle, δe ≥ 3.5e-4: at least 5.0 km.
  EXPECT_GE(c2.value, 0.34 * d.a * 3.5e-4);
  EXPECT_TRUE(c2.met());
  // Random pairs on the convexified sectors' boundaries (where the minimum of Problem 3.1 lies for
  // circles, E7) and inside: none closer than the check's minimum less the grid's resolution
  // (180 points per edge: spacing ≤ 2.6e-7 in e and i, ≤ a · 2.6e-7 · √2 ≈ 16 m).
  const AnnularSector& e = *d.followers[0].e_sector;
  const AnnularSector& i = *d.followers[0].i_sector;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto inside = [&](const AnnularSector& s) {
    for (;;) {
      const double r = s.radius_min + (s.radius_max - s.radius_min) * u(rng);
      const double ph = s.phase_centre + s.phase_half_width * (2.0 * u(rng) - 1.0);
      const Vec2d x(r * std::cos(ph), r * std::sin(ph));
      if (in_convexified_sector(s, x)) return x;
    }
  };
  double random_min = 1e30;
  for (int k = 0; k < 100000; ++k) random_min = std::min(random_min, min_radial_normal_distance_soop(d.a, inside(e), inside(i)));
  // Points on the outer arcs and chords at random phases.
  auto edge_point = [&](const AnnularSector& s) {
    const double f = 2.0 * u(rng) - 1.0;
    const Vec2d uc(std::cos(s.phase_centre), std::sin(s.phase_centre)), ut(-uc.y(), uc.x());
    if (u(rng) < 0.5) return Vec2d(s.radius_max * Vec2d(std::cos(s.phase_centre + f * s.phase_half_width), std::sin(s.phase_centre + f * s.phase_half_width)));
    return Vec2d(s.radius_min * uc + f * s.radius_min * std::tan(s.phase_half_width) * ut);
  };
  for (int k = 0; k < 100000; ++k) random_min = std::min(random_min, min_radial_normal_distance_soop(d.a, edge_point(e), edge_point(i)));
  EXPECT_GE(random_min, c2.value - 16.0);
  EXPECT_LT(random_min - c2.value, 100.0);  // and the random search comes close (it is not a loose bound)
}

TEST(DesignCheckSectors, TheSlotBudgetEnclosesTheSector) {
  // The smallest circle enclosing the origin (the leader) and the e sector: the sector's far corners
  // and the origin, all three on it (an acute triangle of the far corners and origin: its circumcircle).
  CollocationDesign d = option_2();
  const AnnularSector& e = *d.followers[0].e_sector;
  const auto checks = check_design(d);
  // Origin O, far corners A, B at r_max, phases c ± Δ: the isosceles triangle's circumradius
  // R = r_max / (2 cos Δ) (angle at O is 2Δ; R = |AB| / (2 sin 2Δ) = r_max sin Δ / sin 2Δ).
  const double r = e.radius_max / (2.0 * std::cos(e.phase_half_width));
  const double e_max = d.leader.eccentricity + r;
  const double i_r = d.followers[0].i_sector->radius_max / (2.0 * std::cos(d.followers[0].i_sector->phase_half_width));
  const DesignCheck& lon = find(checks, "C1 longitude");
  EXPECT_NEAR(lon.value, 4.0 * e_max + d.leader.mean_longitude + 0.35e-3, 1e-9);
  EXPECT_NEAR(find(checks, "C1 latitude").value, d.leader.inclination + i_r, 1e-9);
}

TEST(DesignCheckSectors, RefusesSectorsWithMoreThanOneFollower) {
  CollocationDesign d = option_2();
  FollowerDesign g = d.followers[0];
  g.name = "F2";
  d.followers.push_back(g);
  try {
    check_design(d);
    FAIL() << "accepted";
  } catch (const sk::InputError& err) {
    EXPECT_EQ(std::string(err.what()),
              "collocation design: annular-sector windows are checked for a leader and one follower only (de Bruijn "
              "2017 §3.7: follower–follower sectors need a numerical analysis)");
  }
}

// The reader: the sector keys, each refusal with the file, line and key.
const std::string base = R"(min_distance_km = 5.0
[slot]
half_width_longitude_deg = 0.1
half_width_latitude_deg = 0.1
[leader]
e = 3.45e-4
i_rad = 1.06e-3
dl_rad = 7.25e-4
[[follower]]
name = "F1"
e_sector = [3.5e-4, 4.5e-4]
e_sector_phase_deg = [-107.55, -93.25]
i_sector_rad = [4.05e-4, 5.05e-4]
i_sector_phase_deg = [32.85, 47.15]
dl_window_rad = [-3.25e-4, 1.75e-4]
[[follower.sensor]]
name = "C3-earth"
boresight_rtn = [-1.0, 0.0, 0.0]
half_angle_deg = 9.0
)";

std::string message(const std::string& from, const std::string& to) {
  std::string text = base;
  const auto pos = text.find(from);
  if (pos == std::string::npos) return "no '" + from + "' in the base";
  text.replace(pos, from.size(), to);
  try {
    sk::io::parse_collocation_design(text, "d.toml");
  } catch (const sk::InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(DesignCheckSectors, ReadsSectorsAndFollowerSensorsAndRefusesBadOnes) {
  const CollocationDesign d = sk::io::parse_collocation_design(base, "d.toml");
  ASSERT_TRUE(d.followers[0].e_sector.has_value());
  EXPECT_NEAR(d.followers[0].e_sector->phase_centre, -100.4 * deg, 1e-12);
  EXPECT_NEAR(d.followers[0].i_sector->phase_half_width, 7.15 * deg, 1e-12);
  ASSERT_EQ(d.followers[0].sensors.size(), 1u);
  EXPECT_EQ(d.followers[0].sensors[0].name, "C3-earth");
  EXPECT_EQ(message("e_sector = [3.5e-4, 4.5e-4]", "e_sector = [4.5e-4, 3.5e-4]"),
            "d.toml:11: key 'follower[0].e_sector': needs [smallest, largest] with 0 < smallest < largest <= 0.01");
  EXPECT_EQ(message("e_sector = [3.5e-4, 4.5e-4]", "e_sector = [3.5e-4, nan]"),
            "d.toml:11: key 'follower[0].e_sector': must be finite");
  EXPECT_EQ(message("e_sector = [3.5e-4, 4.5e-4]", "e_sector = [3.5e-4, 1e300]"),
            "d.toml:11: key 'follower[0].e_sector': needs [smallest, largest] with 0 < smallest < largest <= 0.01");
  EXPECT_EQ(message("e_sector = [3.5e-4, 4.5e-4]", "e_sector = \"wide\""),
            "d.toml:11: key 'follower[0].e_sector': must be an array of two numbers");
  EXPECT_EQ(message("e_sector_phase_deg = [-107.55, -93.25]\n", ""),
            "d.toml:11: key 'follower[0].e_sector': needs e_sector_phase_deg as well");
  EXPECT_EQ(message("e_sector_phase_deg = [-107.55, -93.25]", "e_sector_phase_deg = [-107.55, 93.25]"),
            "d.toml:12: key 'follower[0].e_sector_phase_deg': needs [lowest, highest] in degrees within ±360°, lowest < "
            "highest, less than 180° apart");
  EXPECT_EQ(message("e_sector = [3.5e-4, 4.5e-4]", "e_sector = [4.47e-4, 4.5e-4]"),
            "d.toml:11: key 'follower[0].e_sector': the chord replacing the inner arc leaves the outer arc: widen the "
            "radii or narrow the phases");
  EXPECT_EQ(message("i_sector_rad = [4.05e-4, 5.05e-4]", "i_sector_rad = [4.05e-4, 5.05e-4]\ni_radius_rad = 5e-5"),
            "d.toml:14: key 'follower[0].i_radius_rad': give i_sector_rad or a circle (i_centre_rad, i_radius_rad), not both");
  EXPECT_EQ(message("half_angle_deg = 9.0", "half_angle_deg = 95.0"),
            "d.toml:19: key 'follower[0].sensor[0].half_angle_deg': value 95 outside (0, 90)");
}

}  // namespace
