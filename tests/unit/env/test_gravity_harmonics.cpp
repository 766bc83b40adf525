// SphericalHarmonicGravity against independent evaluations: the unnormalised textbook formula
// (degree ≤ 10), a latitude-recursion evaluation (degree 70), closed forms (central term, J2, polar
// axis), finite differences (gradient, potential) and Laplace's equation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/env/gravity.hpp"
#include "test_gravity_reference.hpp"

namespace sk {
namespace {

Vec3d from_spherical(double r, double lat_deg, double lon_deg) {
  const double phi = lat_deg * constants::deg, lam = lon_deg * constants::deg;
  return r * Vec3d(std::cos(phi) * std::cos(lam), std::cos(phi) * std::sin(lam), std::sin(phi));
}

// LEO, GEO and mid/high-latitude points in both hemispheres (not on the axis: the spherical
// references are singular there).
std::vector<Vec3d> sample_points() {
  return {from_spherical(6700e3, 0.0, 0.0),      from_spherical(6700e3, 33.3, -71.2),
          from_spherical(6878e3, -62.5, 140.0),  from_spherical(7200e3, 88.9, 12.0),
          from_spherical(42164.12e3, 0.1, 75.0), from_spherical(42164.12e3, -5.0, -105.0),
          from_spherical(6378.2e3, 45.0, 200.0), from_spherical(26560e3, -54.7, 300.0)};
}

// A field whose every coefficient up to degree 10 has the same magnitude (≈1e-6), so that an error
// in any single (n, m) term shows at the 1e-12 level instead of hiding under J2.
GravityModel uniform_random_field(int degree, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1e-6, 1e-6);
  GravityModel model("random", constants::gm_earth, constants::earth_radius, "unknown", degree,
                     degree);
  for (int n = 1; n <= degree; ++n)
    for (int m = 0; m <= n; ++m) model.set(n, m, uniform(generator), uniform(generator));
  return model;
}

GravityModel jgm3() {
  return read_gravity_model(std::string(SK_SHARED_DATA_DIR) + "/gravity/JGM3.cof.gz");
}

double relative_difference(const Vec3d& a, const Vec3d& reference) {
  return (a - reference).norm() / reference.norm();
}

// Tolerance 1e-12 (relative, on the non-central part): the long-double references carry ~1e-18; our
// double sums lose a few ulp per term over ~70 terms; 1e-12 leaves margin yet fails for any wrong
// normalisation factor or sign (those give O(1) errors in one term, ≥1e-3 overall).
TEST(GravityHarmonics, MatchesUnnormalisedReferenceForEveryCoefficientToDegree10) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const GravityModel model = uniform_random_field(10, seed);
    const SphericalHarmonicGravity field(model, 10, 10);
    for (const Vec3d& r : sample_points()) {
      const Vec3d reference = test::unnormalised_reference(model, 10, 10, r);
      EXPECT_LT(relative_difference(field.perturbation_acceleration(r), reference), 1e-12)
          << "seed " << seed << " r = " << r.transpose();
    }
  }
}

TEST(GravityHarmonics, MatchesUnnormalisedReferenceForEgm96AndJgm3) {
  for (const GravityModel& model : {default_gravity_model(), jgm3()}) {
    const SphericalHarmonicGravity field(model, 10, 10);
    for (const Vec3d& r : sample_points()) {
      const Vec3d reference = test::unnormalised_reference(model, 10, 10, r);
      EXPECT_LT(relative_difference(field.perturbation_acceleration(r), reference), 1e-12)
          << model.name << " r = " << r.transpose();
      // The total includes −GM r/r³ exactly as the textbook point mass.
      const Vec3d total_reference = reference - model.gm / std::pow(r.norm(), 3) * r;
      EXPECT_LT(relative_difference(field.acceleration(r), total_reference), 1e-15);
    }
  }
}

TEST(GravityHarmonics, TruncatedOrderMatchesReference) {
  const GravityModel model = uniform_random_field(10, 7);
  for (int order : {0, 1, 3, 8}) {
    const SphericalHarmonicGravity field(model, 8, order);
    for (const Vec3d& r : sample_points()) {
      const Vec3d reference = test::unnormalised_reference(model, 8, order, r);
      EXPECT_LT(relative_difference(field.perturbation_acceleration(r), reference), 1e-12)
          << "order " << order;
    }
  }
}

TEST(GravityHarmonics, DegreeZeroIsThePointMass) {
  const SphericalHarmonicGravity field(default_gravity_model(), 0, 0);
  for (const Vec3d& r : sample_points()) {
    const Vec3d point_mass = -constants::gm_earth / std::pow(r.norm(), 3) * r;
    // Both sides round independently (norm, cube, products): a few ulp each.
    EXPECT_LT(relative_difference(field.acceleration(r), point_mass), 1e-15);
    EXPECT_EQ(field.perturbation_acceleration(r).norm(), 0.0);
  }
}

// Closed-form J2 acceleration (Vallado Eq. 8-30 / M&G 3.6 with J2 = −√5 C̄20).
TEST(GravityHarmonics, J2MatchesClosedForm) {
  GravityModel model("J2", constants::gm_earth, constants::earth_radius, "unknown", 2, 0);
  const double c20 = -4.84165371736e-4;
  model.set(2, 0, c20, 0.0);
  const double j2 = -std::sqrt(5.0) * c20;
  const SphericalHarmonicGravity field(model, 2, 0);
  for (const Vec3d& r : sample_points()) {
    const double rn = r.norm(), z2 = r(2) * r(2) / (rn * rn);
    const double k = -1.5 * j2 * constants::gm_earth * constants::earth_radius *
                     constants::earth_radius / std::pow(rn, 5);
    const Vec3d closed(k * r(0) * (1 - 5 * z2), k * r(1) * (1 - 5 * z2), k * r(2) * (3 - 5 * z2));
    EXPECT_LT(relative_difference(field.perturbation_acceleration(r), closed), 1e-14);
  }
}

// Degree 70: the unnormalised formula overflows/cancels long before; the latitude recursion in long
// double is the independent truth. Same 1e-12 tolerance and reasoning as at degree 10 (the sum now
// has ~2500 terms of decreasing size; measured agreement is ~1e-14).
TEST(GravityHarmonics, Degree70MatchesLatitudeRecursionAtLeo) {
  const GravityModel model = jgm3();
  ASSERT_EQ(model.max_degree, 70);
  const SphericalHarmonicGravity field(model, 70, 70);
  for (const Vec3d& r : sample_points()) {
    const Vec3d a = field.acceleration(r);
    ASSERT_TRUE(a.allFinite());
    const Vec3d reference = test::normalised_reference(model, 70, 70, r);
    EXPECT_LT(relative_difference(field.perturbation_acceleration(r), reference), 1e-12)
        << r.transpose();
  }
  // At low degree both references agree with each other and with the field (cross-check of the
  // degree-70 reference itself).
  const SphericalHarmonicGravity field10(model, 10, 10);
  const Vec3d r = from_spherical(6700e3, 21.0, 47.0);
  const Vec3d unnormalised = test::unnormalised_reference(model, 10, 10, r);
  EXPECT_LT(relative_difference(test::normalised_reference(model, 10, 10, r), unnormalised), 1e-15);
  EXPECT_LT(relative_difference(field10.perturbation_acceleration(r), unnormalised), 1e-12);
}

// On the polar axis only zonal terms contribute to a_z: a_z = ∓GM/r² Σ (n+1)(R/r)^n C_n0 (±1)^n
// with C_n0 = √(2n+1) C̄_n0. Points exactly on the axis must give finite values, continuous with
// nearby points (a 1 µm offset changes a by ≤ |∂a/∂r|·1e-6 m ≈ 3e-12 m/s²).
TEST(GravityHarmonics, PolarAxisIsFiniteAndMatchesZonalClosedForm) {
  const GravityModel model = jgm3();
  const SphericalHarmonicGravity field(model, 70, 70);
  for (double sign : {1.0, -1.0}) {
    const double r = 7000e3;
    const Vec3d on_axis(0.0, 0.0, sign * r);
    Mat3d gradient;
    const Vec3d a = field.acceleration(on_axis, &gradient);
    ASSERT_TRUE(a.allFinite());
    ASSERT_TRUE(gradient.allFinite());

    long double az = 0;
    for (int n = 0; n <= 70; ++n) {
      const long double c = std::sqrt(2.0L * n + 1) * model.c(n, 0);
      const long double parity = (sign < 0 && n % 2 == 1) ? -1.0L : 1.0L;
      az += (n + 1) * std::pow((long double)model.radius / r, n) * c * parity;
    }
    az *= -sign * model.gm / (r * r);
    EXPECT_NEAR(a(2), static_cast<double>(az), 1e-15 * std::abs(a(2)));

    const Vec3d nearby = field.acceleration(Vec3d(1e-6, 0.0, sign * r));
    EXPECT_LT((nearby - a).norm(), 1e-11);
  }
}

// Fourth-order central difference of the acceleration with h = 50 m: truncation (h/r)^4 ≈ 3e-21
// relative, round-off ≈ ε|a|/h ≈ 2e-17 /s² against |∂a/∂r| ≈ 3e-6 /s² at LEO → 1e-9 relative is
// safe.
Mat3d finite_difference_gradient(const SphericalHarmonicGravity& field, const Vec3d& r,
                                 bool perturbation_only) {
  const double h = 50.0;
  const auto accel = [&](const Vec3d& p) {
    return perturbation_only ? field.perturbation_acceleration(p) : field.acceleration(p);
  };
  Mat3d g;
  for (int j = 0; j < 3; ++j) {
    Vec3d e = Vec3d::Zero();
    e(j) = h;
    g.col(j) =
        (8.0 * (accel(r + e) - accel(r - e)) - (accel(r + 2 * e) - accel(r - 2 * e))) / (12.0 * h);
  }
  return g;
}

TEST(GravityHarmonics, GradientMatchesFiniteDifferenceAndLaplace) {
  const std::pair<int, int> degree_order[] = {{2, 2}, {10, 10}, {8, 3}, {10, 0}, {70, 70}};
  for (const auto& [degree, order] : degree_order) {
    const GravityModel model = degree <= 10 ? uniform_random_field(10, 11) : jgm3();
    const SphericalHarmonicGravity field(model, degree, order);
    for (const Vec3d& r : sample_points()) {
      Mat3d gradient;
      const Vec3d a = field.acceleration(r, &gradient);
      EXPECT_LT(relative_difference(a, field.acceleration(r)), 1e-15);

      const Mat3d fd = finite_difference_gradient(field, r, false);
      EXPECT_LT((gradient - fd).norm() / gradient.norm(), 1e-9) << "degree " << degree;

      // Non-central part alone (2e-7 relative: same absolute FD error, 1e3–1e4 smaller matrix).
      const double rn = r.norm();
      const Mat3d central = constants::gm_earth / std::pow(rn, 3) *
                            (3.0 * r * r.transpose() / (rn * rn) - Mat3d::Identity());
      const Mat3d fd_pert = finite_difference_gradient(field, r, true);
      EXPECT_LT((gradient - central - fd_pert).norm() / fd_pert.norm(), 2e-7)
          << "degree " << degree;

      // Laplace: ∇·a = 0 outside the masses; round-off only.
      EXPECT_LT(std::abs(gradient.trace()), 1e-14 * gradient.norm());
      EXPECT_LT((gradient - gradient.transpose()).norm(), 1e-15 * gradient.norm());
    }
  }
}

// a = ∇U: fourth-order difference of the potential, h = 10 m; round-off ε U/h ≈ 6e-10 m/s² against
// |a| ≥ 0.2 m/s² → 1e-8 relative.
TEST(GravityHarmonics, AccelerationIsGradientOfPotential) {
  const SphericalHarmonicGravity field(jgm3(), 20, 20);
  for (const Vec3d& r : sample_points()) {
    const double h = 10.0;
    const auto u = [&](const Vec3d& p) { return field.potential(p); };
    Vec3d grad;
    for (int j = 0; j < 3; ++j) {
      Vec3d e = Vec3d::Zero();
      e(j) = h;
      grad(j) = (8.0 * (u(r + e) - u(r - e)) - (u(r + 2 * e) - u(r - 2 * e))) / (12.0 * h);
    }
    EXPECT_LT(relative_difference(field.acceleration(r), grad), 1e-8);
  }
}

TEST(GravityHarmonics, RejectsBadDegreeAndPosition) {
  const GravityModel model = default_gravity_model();
  EXPECT_THROW(SphericalHarmonicGravity(model, 11, 11), InputError);
  EXPECT_THROW(SphericalHarmonicGravity(model, 4, 5), InputError);
  EXPECT_THROW(SphericalHarmonicGravity(model, -1, 0), InputError);
  const SphericalHarmonicGravity field(model, 10, 10);
  EXPECT_THROW(field.acceleration(Vec3d(0.0, 0.0, 0.0)), NumericalError);
  Mat3d g;
  EXPECT_THROW(field.acceleration(Vec3d(NAN, 1.0, 0.0), &g), NumericalError);
}

}  // namespace
}  // namespace sk
