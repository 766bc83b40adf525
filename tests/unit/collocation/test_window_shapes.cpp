// Windows beyond circles (de Bruijn 2017 §3.5, (3.61)–(3.74), (5.9)/(5.10)), checked against closed
// forms that do not use the code under test: areas of the convexified and of the true annular
// sector (wedge minus triangle; wedge minus the circular segment), counted on a grid whose error is
// bounded by perimeter × cell diagonal; the rational rectangle of Table 3.3 Option 2 (δi_c = 4.55e-4,
// erratum E3) reached by sampled points of the sectors; the extremes of φ_i over two discs
// ((δi_c ∓ r_i)/(δe_c ± r_e), the triangle inequality) and of δω (asin of r/δ, the tangents).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "sk/collocation/window_shapes.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace {

using namespace sk::collocation;

using sk::constants::deg;
using sk::constants::pi;

// Table 3.3 Option 2: φ_i,min = 0.9, δω ∈ [−154.7°, −126.1°], δe_min = 3.5e-4, Δδe = Δδi = 5e-5,
// δΩ_c = 40°, the phase tolerance shared equally.
SectorWindows option_2() {
  return sectors_for_rational_rectangle(0.9, -154.7 * deg, -126.1 * deg, 3.5e-4, 5e-5, 40.0 * deg);
}

// Grid count of a region inside the box [x0, x1] × [y0, y1]: area and the count's error bound
// (every miscounted cell touches the boundary: perimeter × √2 h).
template <class Inside>
double grid_area(Inside inside, double x0, double x1, double y0, double y1, int n) {
  const double hx = (x1 - x0) / n, hy = (y1 - y0) / n;
  long count = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      if (inside(Vec2d(x0 + (a + 0.5) * hx, y0 + (b + 0.5) * hy))) ++count;
  return static_cast<double>(count) * hx * hy;
}

TEST(WindowShapes, ConvexifiedSectorAreaIsWedgeLessTriangle) {
  for (const AnnularSector& s : {option_2().e, option_2().i, AnnularSector{1.0, 2.0, 0.3, 40.0 * deg}}) {
    const double r = s.radius_max;
    const int n = 1500;
    const double h = 2.0 * r / n;
    const double perimeter = 2.0 * s.phase_half_width * r + 2.0 * r + 2.0 * s.radius_min * std::tan(s.phase_half_width);
    const double bound = perimeter * std::sqrt(2.0) * h;
    const double convex = grid_area([&](const Vec2d& x) { return in_convexified_sector(s, x); }, -r, r, -r, r, n);
    EXPECT_NEAR(convex, s.phase_half_width * r * r - s.radius_min * s.radius_min * std::tan(s.phase_half_width), bound);
    EXPECT_NEAR(convexified_sector_area(s), convex, bound);
    // The true annular sector, Δ (r_max² − r_min²); the convexified one lies inside it and lacks
    // exactly the segment between arc and chord, r_min² (tan Δ − Δ).
    const double annular = grid_area([&](const Vec2d& x) { return in_annular_sector(s, x); }, -r, r, -r, r, n);
    EXPECT_NEAR(annular, s.phase_half_width * (r * r - s.radius_min * s.radius_min), bound);
    EXPECT_NEAR(annular - convex, s.radius_min * s.radius_min * (std::tan(s.phase_half_width) - s.phase_half_width), 2.0 * bound);
  }
}

TEST(WindowShapes, ConvexifiedSectorLiesInsideTheAnnularSectorAndItsBoundaryOnTheHalfPlanes) {
  const AnnularSector s = option_2().e;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-s.radius_max, s.radius_max);
  int inside = 0;
  for (int k = 0; k < 200000; ++k) {
    const Vec2d x(u(rng), u(rng));
    if (!in_convexified_sector(s, x)) continue;
    ++inside;
    ASSERT_TRUE(in_annular_sector(s, x)) << x.transpose();
    EXPECT_LE(sector_excursion(s, x), 1.0 + 1e-12);
  }
  EXPECT_GT(inside, 100);
  // Every boundary point is on one edge: the largest of the four constraint values is 0.
  for (const Vec2d& p : convexified_sector_boundary(s, 50)) {
    double worst = p.norm() - s.radius_max;
    for (const HalfPlane& h : convexified_sector_half_planes(s)) worst = std::max(worst, h.normal.dot(p) - h.offset);
    EXPECT_NEAR(worst, 0.0, 1e-15);
  }
}

TEST(WindowShapes, Option2SectorsRealiseTheRationalRectangle) {
  const SectorWindows w = option_2();
  // (3.64)–(3.74) and erratum E3: δe ∈ [3.5, 4.5]e-4, δi ∈ [4.05, 5.05]e-4 (δi_c = 4.55e-4).
  EXPECT_NEAR(w.e.radius_max, 4.5e-4, 1e-18);
  EXPECT_NEAR(w.i.radius_centre(), 4.55e-4, 1e-18);
  EXPECT_NEAR(w.i.phase_centre, 40.0 * deg, 1e-15);
  EXPECT_NEAR(w.e.phase_centre, -140.4 * deg + 40.0 * deg, 1e-12);  // δϖ̃_c = δω_c + δΩ_c
  const RationalRectangle r = rational_rectangle_of_sectors(w);
  EXPECT_NEAR(r.phi_i_min, 0.9, 1e-12);
  EXPECT_NEAR(r.phi_i_max, 5.05 / 3.5, 1e-12);
  EXPECT_NEAR(r.delta_omega_min, -154.7 * deg, 1e-12);
  EXPECT_NEAR(r.delta_omega_max, -126.1 * deg, 1e-12);
  // Points of the true sectors map into the rectangle, and their extremes reach its sides.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto sample = [&](const AnnularSector& s) {
    const double rr = s.radius_min + (s.radius_max - s.radius_min) * u(rng);
    const double ph = s.phase_centre + s.phase_half_width * (2.0 * u(rng) - 1.0);
    return Vec2d(rr * std::cos(ph), rr * std::sin(ph));
  };
  double lo = 10, hi = -10, wlo = 10, whi = -10;
  for (int k = 0; k < 200000; ++k) {
    const Vec2d p = rational_point(sample(w.e), sample(w.i));
    ASSERT_GE(p.x(), r.phi_i_min - 1e-12);
    ASSERT_LE(p.x(), r.phi_i_max + 1e-12);
    ASSERT_GE(p.y(), r.delta_omega_min - 1e-12);
    ASSERT_LE(p.y(), r.delta_omega_max + 1e-12);
    lo = std::min(lo, p.x()), hi = std::max(hi, p.x()), wlo = std::min(wlo, p.y()), whi = std::max(whi, p.y());
  }
  EXPECT_NEAR(lo, r.phi_i_min, 0.01);
  EXPECT_NEAR(hi, r.phi_i_max, 0.01);
  EXPECT_NEAR(wlo, r.delta_omega_min, 0.3 * deg);
  EXPECT_NEAR(whi, r.delta_omega_max, 0.3 * deg);
}

TEST(WindowShapes, EggOfOption1ReachesTheExactPhiIExtremesAndFallsShortInDeltaOmegaByAsinLessAtan) {
  // §3.7 Option 1: δe_c = δi_c = 4e-4, r = 5e-5, δω_c = 140.5°, δΩ_c = 0.
  const CircularWindow e{4e-4 * Vec2d(std::cos(140.5 * deg), std::sin(140.5 * deg)), 5e-5};
  const CircularWindow i{Vec2d(4e-4, 0.0), 5e-5};
  const auto egg = rational_egg(e, i, 3600);
  double lo = 10, hi = -10, wlo = 10, whi = -10;
  for (const Vec2d& p : egg)
    lo = std::min(lo, p.x()), hi = std::max(hi, p.x()), wlo = std::min(wlo, p.y()), whi = std::max(whi, p.y());
  EXPECT_NEAR(lo, 3.5 / 4.5, 1e-12);  // (δi_c − r_i)/(δe_c + r_e), θ = 0
  EXPECT_NEAR(hi, 4.5 / 3.5, 1e-12);  // θ = π
  // The set S_φ (3.60) itself, by sampling both discs: δω_c ± (asin(r_e/δe_c) + asin(r_i/δi_c)).
  const double true_half = 2.0 * std::asin(5e-5 / 4e-4), curve_half = 2.0 * std::atan(5e-5 / 4e-4);
  // The phase extremes lie on the circles: a 1000 × 1000 grid of their angles (spacing 6.3 mrad, so
  // the grid misses a phase extreme by at most (r/δ) Δθ²/2 ≈ 2.5e-6 rad per circle).
  double sampled = -10.0;
  for (int a = 0; a < 1000; ++a)
    for (int b = 0; b < 1000; ++b) {
      const double ta = 2.0 * pi * a / 1000, tb = 2.0 * pi * b / 1000;
      const Vec2d de = e.centre + e.radius * Vec2d(std::cos(ta), std::sin(ta));
      const Vec2d di = i.centre + i.radius * Vec2d(std::cos(tb), std::sin(tb));
      sampled = std::max(sampled, rational_point(de, di).y() - 140.5 * deg);
    }
  EXPECT_NEAR(sampled, true_half, 1e-5);
  EXPECT_LT(sampled, true_half + 1e-12);
  // The (3.61) curve pairs the points of the two circles by one θ, so its δω extent is atan, not
  // asin: it lies inside S_φ by 2 (asin − atan)(r/δ = 1/8) = 0.11°.
  EXPECT_NEAR(whi - 140.5 * deg, curve_half, 1e-6);
  EXPECT_NEAR(140.5 * deg - wlo, curve_half, 1e-6);
  EXPECT_NEAR(true_half - curve_half, 0.111 * deg, 0.002 * deg);
}

TEST(WindowShapes, RefusesSectorsThatAreNotOnes) {
  auto message = [](const AnnularSector& s) {
    try {
      check_sector(s, "e sector");
    } catch (const sk::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({3e-4, 2e-4, 0.0, 0.1}), "e sector: an annular sector needs 0 < smallest radius < largest radius");
  EXPECT_EQ(message({std::nan(""), 2e-4, 0.0, 0.1}), "e sector: an annular sector needs 0 < smallest radius < largest radius");
  EXPECT_EQ(message({1e-4, 2e-4, 0.0, 0.0}), "e sector: an annular sector needs a phase width in (0°, 180°)");
  EXPECT_EQ(message({1e-4, 2e-4, 0.0, 2.0}), "e sector: an annular sector needs a phase width in (0°, 180°)");
  EXPECT_EQ(message({1.9e-4, 2e-4, 0.0, 1.0}),
            "e sector: the chord replacing the inner arc leaves the outer arc (smallest radius / cos(half phase width) > "
            "largest radius); widen the radii or narrow the phases");
  EXPECT_EQ(message(option_2().e), "accepted");
  EXPECT_THROW(sectors_for_rational_rectangle(0.0, -1.0, 1.0, 1e-4, 1e-5, 0.0), sk::InputError);
  EXPECT_THROW(sectors_for_rational_rectangle(0.9, 1.0, -1.0, 1e-4, 1e-5, 0.0), sk::InputError);
}

}  // namespace
