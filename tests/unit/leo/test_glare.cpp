// The glare cone of mixed manoeuvres (Cavallari 2019 §5.2; digest §8 item 15). Truths from outside
// the code under test: the angle between two vectors (atan2 of cross and dot products), the
// closed-form half-width of the forbidden interval, cos δ = R cos(γ − γ̂), which Newton's method
// must find, and brute-force scans of the tilt from ±N toward +T.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/leo/glare.hpp"

namespace {

using namespace sk;
using namespace sk::leo;
constexpr double deg = constants::deg;

double angle_between(const Vec3d& a, const Vec3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }
// The thrust direction in ρTN at γ from N toward T.
Vec3d thrust(double gamma) { return {0.0, std::sin(gamma), std::cos(gamma)}; }

Vec3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Vec3d(n(rng), n(rng), n(rng)).normalized();
}

TEST(GlareCone, SunAlongPlusNormalForbidsPlusNAndLeavesMinusN) {
  // The digest's §8 item 15: s = +N and δ_adm = 30° give γ+ = 0 and γ− = γ_max.
  for (double gmax : {45.0 * deg, 10.21 * deg, 4.103 * deg}) {
    const MixedTilts m = mixed_tilts(Vec3d::UnitZ(), false, gmax);
    EXPECT_EQ(m.plus, 0.0);
    EXPECT_DOUBLE_EQ(m.minus, gmax);
    // and the mirror: s = −N.
    const MixedTilts r = mixed_tilts(-Vec3d::UnitZ(), false, gmax);
    EXPECT_DOUBLE_EQ(r.plus, gmax);
    EXPECT_EQ(r.minus, 0.0);
  }
}

TEST(GlareCone, SunFarFromTheTnPlaneLeavesTheFullTilt) {
  // Along ρ, and 30.2° out of the TN plane (beyond δ_adm + 0.1° from every direction in it).
  EXPECT_DOUBLE_EQ(mixed_tilts(Vec3d::UnitX(), false, 45.0 * deg).plus, 45.0 * deg);
  EXPECT_DOUBLE_EQ(mixed_tilts(Vec3d::UnitX(), false, 45.0 * deg).minus, 45.0 * deg);
  const double el = 30.2 * deg;
  const Vec3d s(std::sin(el), 0.0, std::cos(el));  // above N, tilted toward ρ
  EXPECT_FALSE(glare_forbidden_interval(glare_angles(s).b, glare_angles(s).beta, GlareCone{}.limit()).exists);
  const MixedTilts m = mixed_tilts(s, false, 45.0 * deg);
  EXPECT_DOUBLE_EQ(m.plus, 45.0 * deg);
  EXPECT_DOUBLE_EQ(m.minus, 45.0 * deg);
  // 30.0° out of the plane is inside the cone with the 0.1° margin: +N is forbidden.
  const Vec3d s2(std::sin(30.0 * deg), 0.0, std::cos(30.0 * deg));
  EXPECT_EQ(mixed_tilts(s2, false, 45.0 * deg).plus, 0.0);
}

TEST(GlareCone, EclipseLeavesTheFullTilt) {
  const MixedTilts m = mixed_tilts(Vec3d::UnitZ(), true, 20.0 * deg);
  EXPECT_DOUBLE_EQ(m.plus, 20.0 * deg);
  EXPECT_DOUBLE_EQ(m.minus, 20.0 * deg);
}

TEST(GlareCone, DistanceIsTheAngleToTheSun) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 1000; ++k) {
    const Vec3d s = random_unit(rng);
    const GlareAngles a = glare_angles(s);
    const double gamma = std::uniform_real_distribution<double>(0.0, constants::two_pi)(rng);
    EXPECT_NEAR(glare_distance(gamma, a.b, a.beta), angle_between(thrust(gamma), s), 1e-7);
  }
}

TEST(GlareCone, NewtonRootsMatchTheClosedForm) {
  // cos δ_dist(γ) = R cos(γ − γ̂), R = √(s_T² + s_N²): the half-width is arccos(cos δ_lim / R).
  std::mt19937_64 rng(11);
  const double lim = GlareCone{}.limit();
  int with_interval = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3d s = random_unit(rng);
    const GlareAngles a = glare_angles(s);
    const GlareInterval iv = glare_forbidden_interval(a.b, a.beta, lim);
    const double R = std::hypot(s.y(), s.z());
    ASSERT_EQ(iv.exists, R > std::cos(lim)) << k;
    if (!iv.exists) continue;
    ++with_interval;
    const double w = std::acos(std::cos(lim) / R), c = std::atan2(s.y(), s.z());
    EXPECT_NEAR(iv.lower, c - w, 1e-10) << k;
    EXPECT_NEAR(iv.upper, c + w, 1e-10) << k;
    EXPECT_NEAR(angle_between(thrust(iv.upper), s), lim, 1e-9) << k;
    EXPECT_LE(iv.newton_iterations, 60) << k;
  }
  EXPECT_GT(with_interval, 500);
}

TEST(GlareCone, TiltsAgreeWithABruteForceScan) {
  // Scan the tilt from +N (γ = g) and from −N (γ = π − g) toward +T in steps of 1e-4 rad: the first
  // direction within δ_lim of the Sun bounds γ±. Tolerance: the step.
  std::mt19937_64 rng(3);
  const double lim = GlareCone{}.limit(), gmax = 45.0 * deg, step = 1e-4;
  for (int k = 0; k < 200; ++k) {
    const Vec3d s = random_unit(rng);
    auto scan = [&](bool from_minus) {
      for (double g = 0.0; g <= gmax; g += step)
        if (angle_between(thrust(from_minus ? constants::pi - g : g), s) < lim) return g;
      return gmax;
    };
    const MixedTilts m = mixed_tilts(s, false, gmax);
    EXPECT_NEAR(m.plus, scan(false), step) << k;
    EXPECT_NEAR(m.minus, scan(true), step) << k;
  }
}

TEST(GlareCone, SunDirectionInTheSatelliteFrame) {
  // Circular equatorial prograde orbit at (7000 km, 0, 0): T = +y, N = +z, ρ = T × N = +x. A Sun far
  // along +z, +y and +x (from the satellite) appears along N, T and ρ.
  Vec6d x;
  x << 7.0e6, 0.0, 0.0, 0.0, 7.5e3, 0.0;
  const double far = 1.5e11;
  EXPECT_NEAR((sun_direction_rtn(x, Vec3d(7.0e6, 0.0, far)) - Vec3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((sun_direction_rtn(x, Vec3d(7.0e6, far, 0.0)) - Vec3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((sun_direction_rtn(x, Vec3d(far, 0.0, 0.0)) - Vec3d::UnitX()).norm(), 0.0, 1e-12);
}

TEST(GlareCone, RefusesBadInput) {
  EXPECT_THROW(glare_forbidden_interval(0.1, 0.2, 90.0 * deg), InputError);
  EXPECT_THROW(glare_forbidden_interval(0.1, 0.2, 0.0), InputError);
  EXPECT_THROW(glare_forbidden_interval(std::nan(""), 0.2, 0.5), InputError);
  EXPECT_THROW(mixed_tilts(Vec3d::UnitZ(), false, 46.0 * deg), InputError);
  EXPECT_THROW(mixed_tilts(Vec3d(1.0, 1.0, 0.0), false, 10.0 * deg), InputError);
  EXPECT_THROW(mixed_tilts(Vec3d(std::nan(""), 0.0, 1.0), false, 10.0 * deg), InputError);
}

}  // namespace
