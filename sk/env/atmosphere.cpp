// Exponential (Vallado Table 8-4) and Harris–Priester (M&G §3.5.2, Table 3.8) densities.
#include "sk/env/atmosphere.hpp"

#include <erfa.h>
#include <erfam.h>

#include <array>
#include <cmath>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk {

namespace {

constexpr double km = 1e3;
constexpr double g_per_km3 = 1e-12;  // kg/m³ in one g/km³

// Vallado (2013) Table 8-4: h0 [km], ρ0 [kg/m³], H [km].
constexpr std::array<ExponentialBand, 28> vallado_table_8_4 = {{
    {0 * km, 1.225, 7.249 * km},        {25 * km, 3.899e-2, 6.349 * km},
    {30 * km, 1.774e-2, 6.682 * km},    {40 * km, 3.972e-3, 7.554 * km},
    {50 * km, 1.057e-3, 8.382 * km},    {60 * km, 3.206e-4, 7.714 * km},
    {70 * km, 8.770e-5, 6.549 * km},    {80 * km, 1.905e-5, 5.799 * km},
    {90 * km, 3.396e-6, 5.382 * km},    {100 * km, 5.297e-7, 5.877 * km},
    {110 * km, 9.661e-8, 7.263 * km},   {120 * km, 2.438e-8, 9.473 * km},
    {130 * km, 8.484e-9, 12.636 * km},  {140 * km, 3.845e-9, 16.149 * km},
    {150 * km, 2.070e-9, 22.523 * km},  {180 * km, 5.464e-10, 29.740 * km},
    {200 * km, 2.789e-10, 37.105 * km}, {250 * km, 7.248e-11, 45.546 * km},
    {300 * km, 2.418e-11, 53.628 * km}, {350 * km, 9.518e-12, 53.298 * km},
    {400 * km, 3.725e-12, 58.515 * km}, {450 * km, 1.585e-12, 60.828 * km},
    {500 * km, 6.967e-13, 63.822 * km}, {600 * km, 1.454e-13, 71.835 * km},
    {700 * km, 3.614e-14, 88.667 * km}, {800 * km, 1.170e-14, 124.64 * km},
    {900 * km, 5.245e-15, 181.05 * km}, {1000 * km, 3.019e-15, 268.00 * km},
}};

// Montenbruck & Gill Table 3.8 (mean solar activity, F10.7 ≈ 150): h [km], ρ_min, ρ_max [g/km³].
constexpr std::array<HarrisPriesterNode, 50> harris_priester_table_3_8 = {{
    {100 * km, 497400.0 * g_per_km3, 497400.0 * g_per_km3},
    {120 * km, 24900.0 * g_per_km3, 24900.0 * g_per_km3},
    {130 * km, 8377.0 * g_per_km3, 8710.0 * g_per_km3},
    {140 * km, 3899.0 * g_per_km3, 4059.0 * g_per_km3},
    {150 * km, 2122.0 * g_per_km3, 2215.0 * g_per_km3},
    {160 * km, 1263.0 * g_per_km3, 1344.0 * g_per_km3},
    {170 * km, 800.8 * g_per_km3, 875.8 * g_per_km3},
    {180 * km, 528.3 * g_per_km3, 601.0 * g_per_km3},
    {190 * km, 361.7 * g_per_km3, 429.7 * g_per_km3},
    {200 * km, 255.7 * g_per_km3, 316.2 * g_per_km3},
    {210 * km, 183.9 * g_per_km3, 239.6 * g_per_km3},
    {220 * km, 134.1 * g_per_km3, 185.3 * g_per_km3},
    {230 * km, 99.49 * g_per_km3, 145.5 * g_per_km3},
    {240 * km, 74.88 * g_per_km3, 115.7 * g_per_km3},
    {250 * km, 57.09 * g_per_km3, 93.08 * g_per_km3},
    {260 * km, 44.03 * g_per_km3, 75.55 * g_per_km3},
    {270 * km, 34.30 * g_per_km3, 61.82 * g_per_km3},
    {280 * km, 26.97 * g_per_km3, 50.95 * g_per_km3},
    {290 * km, 21.39 * g_per_km3, 42.26 * g_per_km3},
    {300 * km, 17.08 * g_per_km3, 35.26 * g_per_km3},
    {320 * km, 10.99 * g_per_km3, 25.11 * g_per_km3},
    {340 * km, 7.214 * g_per_km3, 18.19 * g_per_km3},
    {360 * km, 4.824 * g_per_km3, 13.37 * g_per_km3},
    {380 * km, 3.274 * g_per_km3, 9.955 * g_per_km3},
    {400 * km, 2.249 * g_per_km3, 7.492 * g_per_km3},
    {420 * km, 1.558 * g_per_km3, 5.684 * g_per_km3},
    {440 * km, 1.091 * g_per_km3, 4.355 * g_per_km3},
    {460 * km, 0.7701 * g_per_km3, 3.362 * g_per_km3},
    {480 * km, 0.5474 * g_per_km3, 2.612 * g_per_km3},
    {500 * km, 0.3916 * g_per_km3, 2.042 * g_per_km3},
    {520 * km, 0.2819 * g_per_km3, 1.605 * g_per_km3},
    {540 * km, 0.2042 * g_per_km3, 1.267 * g_per_km3},
    {560 * km, 0.1488 * g_per_km3, 1.005 * g_per_km3},
    {580 * km, 0.1092 * g_per_km3, 0.7997 * g_per_km3},
    {600 * km, 0.08070 * g_per_km3, 0.6390 * g_per_km3},
    {620 * km, 0.06012 * g_per_km3, 0.5123 * g_per_km3},
    {640 * km, 0.04519 * g_per_km3, 0.4121 * g_per_km3},
    {660 * km, 0.03430 * g_per_km3, 0.3325 * g_per_km3},
    {680 * km, 0.02632 * g_per_km3, 0.2691 * g_per_km3},
    {700 * km, 0.02043 * g_per_km3, 0.2185 * g_per_km3},
    {720 * km, 0.01607 * g_per_km3, 0.1779 * g_per_km3},
    {740 * km, 0.01281 * g_per_km3, 0.1452 * g_per_km3},
    {760 * km, 0.01036 * g_per_km3, 0.1190 * g_per_km3},
    {780 * km, 0.008496 * g_per_km3, 0.09776 * g_per_km3},
    {800 * km, 0.007069 * g_per_km3, 0.08059 * g_per_km3},
    {840 * km, 0.004680 * g_per_km3, 0.05741 * g_per_km3},
    {880 * km, 0.003200 * g_per_km3, 0.04210 * g_per_km3},
    {920 * km, 0.002210 * g_per_km3, 0.03130 * g_per_km3},
    {960 * km, 0.001560 * g_per_km3, 0.02360 * g_per_km3},
    {1000 * km, 0.001150 * g_per_km3, 0.01810 * g_per_km3},
}};

constexpr double bulge_lag = 30.0 * constants::deg;  // apex trails the Sun in right ascension

}  // namespace

double geodetic_height(const Vec3d& r) {
  check_finite_all(r, "geodetic_height");
  double xyz[3] = {r.x(), r.y(), r.z()};
  double longitude = 0.0;
  double latitude = 0.0;
  double height = 0.0;
  if (eraGc2gd(ERFA_WGS84, xyz, &longitude, &latitude, &height) != 0)
    throw NumericalError("geodetic_height: ERFA eraGc2gd failed");
  return height;
}

double exponential_density(double height) {
  if (!std::isfinite(height) || height < 0.0)
    throw NumericalError("exponential_density: height " + std::to_string(height) +
                         " m outside the model (≥ 0)");
  std::size_t i = vallado_table_8_4.size() - 1;
  while (height < vallado_table_8_4[i].base_height) --i;
  const ExponentialBand& b = vallado_table_8_4[i];
  return b.base_density * std::exp(-(height - b.base_height) / b.scale_height);
}

double exponential_density_at(const Vec3d& r) { return exponential_density(geodetic_height(r)); }

double harris_priester_density(double height, double cos_psi, double cos_power_n) {
  const auto& t = harris_priester_table_3_8;
  if (!std::isfinite(height) || !std::isfinite(cos_psi) || !std::isfinite(cos_power_n))
    throw NumericalError("harris_priester_density: non-finite input");
  if (height < t.front().height)
    throw NumericalError("harris_priester_density: height " + std::to_string(height) +
                         " m below the Harris-Priester table (100 km)");
  if (height > t.back().height) return 0.0;
  std::size_t i = 0;
  while (i + 2 < t.size() && height >= t[i + 1].height) ++i;
  // Exponential interpolation with the scale heights of the bracketing nodes (M&G eq. 3.101).
  const double dh = height - t[i].height;
  const double span = t[i + 1].height - t[i].height;
  const double rho_min = t[i].rho_min * std::pow(t[i + 1].rho_min / t[i].rho_min, dh / span);
  const double rho_max = t[i].rho_max * std::pow(t[i + 1].rho_max / t[i].rho_max, dh / span);
  // cos^n(ψ/2) = ((1 + cos ψ)/2)^(n/2)
  const double half_angle_factor =
      std::pow(std::max(0.0, 0.5 * (1.0 + std::clamp(cos_psi, -1.0, 1.0))), 0.5 * cos_power_n);
  return rho_min + (rho_max - rho_min) * half_angle_factor;
}

double harris_priester_density(const Vec3d& r, const Vec3d& r_sun, double cos_power_n) {
  check_finite_all(r_sun, "harris_priester_density: r_sun");
  const double height = geodetic_height(r);
  const double sun_ra = std::atan2(r_sun.y(), r_sun.x());
  const double sun_dec = std::atan2(r_sun.z(), std::hypot(r_sun.x(), r_sun.y()));
  const Vec3d bulge_apex(std::cos(sun_dec) * std::cos(sun_ra + bulge_lag),
                         std::cos(sun_dec) * std::sin(sun_ra + bulge_lag), std::sin(sun_dec));
  const double cos_psi = r.normalized().dot(bulge_apex);
  return harris_priester_density(height, cos_psi, cos_power_n);
}

const HarrisPriesterNode* harris_priester_table(int* count) {
  *count = static_cast<int>(harris_priester_table_3_8.size());
  return harris_priester_table_3_8.data();
}

const ExponentialBand* exponential_atmosphere_table(int* count) {
  *count = static_cast<int>(vallado_table_8_4.size());
  return vallado_table_8_4.data();
}

}  // namespace sk
