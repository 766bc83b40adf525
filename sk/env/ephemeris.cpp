// Analytic Sun and Moon series (Montenbruck & Gill 2000 §3.3.2; Meeus 1998 ch. 25, 47, App. III)
// and the SunMoonEphemeris adapters.
#include "sk/env/ephemeris.hpp"

#include <erfa.h>
#include <erfam.h>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "sk/core/error.hpp"
#include "sk/env/jpl_ephemeris.hpp"

namespace sk {

namespace {

constexpr double deg = constants::deg;

// ---- Meeus table 47.A: arguments D, M, M′, F; Σl coefficient (1e-6 deg), Σr coefficient (1e-3 km)
struct MoonLongitudeDistanceTerm {
  int d, m, mp, f;
  double sigma_l, sigma_r;
};
constexpr std::array<MoonLongitudeDistanceTerm, 60> meeus_table_47a = {{
    {0, 0, 1, 0, 6288774, -20905355},
    {2, 0, -1, 0, 1274027, -3699111},
    {2, 0, 0, 0, 658314, -2955968},
    {0, 0, 2, 0, 213618, -569925},
    {0, 1, 0, 0, -185116, 48888},
    {0, 0, 0, 2, -114332, -3149},
    {2, 0, -2, 0, 58793, 246158},
    {2, -1, -1, 0, 57066, -152138},
    {2, 0, 1, 0, 53322, -170733},
    {2, -1, 0, 0, 45758, -204586},
    {0, 1, -1, 0, -40923, -129620},
    {1, 0, 0, 0, -34720, 108743},
    {0, 1, 1, 0, -30383, 104755},
    {2, 0, 0, -2, 15327, 10321},
    {0, 0, 1, 2, -12528, 0},
    {0, 0, 1, -2, 10980, 79661},
    {4, 0, -1, 0, 10675, -34782},
    {0, 0, 3, 0, 10034, -23210},
    {4, 0, -2, 0, 8548, -21636},
    {2, 1, -1, 0, -7888, 24208},
    {2, 1, 0, 0, -6766, 30824},
    {1, 0, -1, 0, -5163, -8379},
    {1, 1, 0, 0, 4987, -16675},
    {2, -1, 1, 0, 4036, -12831},
    {2, 0, 2, 0, 3994, -10445},
    {4, 0, 0, 0, 3861, -11650},
    {2, 0, -3, 0, 3665, 14403},
    {0, 1, -2, 0, -2689, -7003},
    {2, 0, -1, 2, -2602, 0},
    {2, -1, -2, 0, 2390, 10056},
    {1, 0, 1, 0, -2348, 6322},
    {2, -2, 0, 0, 2236, -9884},
    {0, 1, 2, 0, -2120, 5751},
    {0, 2, 0, 0, -2069, 0},
    {2, -2, -1, 0, 2048, -4950},
    {2, 0, 1, -2, -1773, 4130},
    {2, 0, 0, 2, -1595, 0},
    {4, -1, -1, 0, 1215, -3958},
    {0, 0, 2, 2, -1110, 0},
    {3, 0, -1, 0, -892, 3258},
    {2, 1, 1, 0, -810, 2616},
    {4, -1, -2, 0, 759, -1897},
    {0, 2, -1, 0, -713, -2117},
    {2, 2, -1, 0, -700, 2354},
    {2, 1, -2, 0, 691, 0},
    {2, -1, 0, -2, 596, 0},
    {4, 0, 1, 0, 549, -1423},
    {0, 0, 4, 0, 537, -1117},
    {4, -1, 0, 0, 520, -1571},
    {1, 0, -2, 0, -487, -1739},
    {2, 1, 0, -2, -399, 0},
    {0, 0, 2, -2, -381, -4421},
    {1, 1, 1, 0, 351, 0},
    {3, 0, -2, 0, -340, 0},
    {4, 0, -3, 0, 330, 0},
    {2, -1, 2, 0, 327, 0},
    {0, 2, 1, 0, -323, 1165},
    {1, 1, -1, 0, 299, 0},
    {2, 0, 3, 0, 294, 0},
    {2, 0, -1, -2, 0, 8752},
}};

// ---- Meeus table 47.B: arguments D, M, M′, F; Σb coefficient (1e-6 deg)
struct MoonLatitudeTerm {
  int d, m, mp, f;
  double sigma_b;
};
constexpr std::array<MoonLatitudeTerm, 60> meeus_table_47b = {{
    {0, 0, 0, 1, 5128122}, {0, 0, 1, 1, 280602},  {0, 0, 1, -1, 277693}, {2, 0, 0, -1, 173237},
    {2, 0, -1, 1, 55413},  {2, 0, -1, -1, 46271}, {2, 0, 0, 1, 32573},   {0, 0, 2, 1, 17198},
    {2, 0, 1, -1, 9266},   {0, 0, 2, -1, 8822},   {2, -1, 0, -1, 8216},  {2, 0, -2, -1, 4324},
    {2, 0, 1, 1, 4200},    {2, 1, 0, -1, -3359},  {2, -1, -1, 1, 2463},  {2, -1, 0, 1, 2211},
    {2, -1, -1, -1, 2065}, {0, 1, -1, -1, -1870}, {4, 0, -1, -1, 1828},  {0, 1, 0, 1, -1794},
    {0, 0, 0, 3, -1749},   {0, 1, -1, 1, -1565},  {1, 0, 0, 1, -1491},   {0, 1, 1, 1, -1475},
    {0, 1, 1, -1, -1410},  {0, 1, 0, -1, -1344},  {1, 0, 0, -1, -1335},  {0, 0, 3, 1, 1107},
    {4, 0, 0, -1, 1021},   {4, 0, -1, 1, 833},    {0, 0, 1, -3, 777},    {4, 0, -2, 1, 671},
    {2, 0, 0, -3, 607},    {2, 0, 2, -1, 596},    {2, -1, 1, -1, 491},   {2, 0, -2, 1, -451},
    {0, 0, 3, -1, 439},    {2, 0, 2, 1, 422},     {2, 0, -3, -1, 421},   {2, 1, -1, 1, -366},
    {2, 1, 0, 1, -351},    {4, 0, 0, 1, 331},     {2, -1, 1, 1, 315},    {2, -2, 0, -1, 302},
    {0, 0, 1, 3, -283},    {2, 1, 1, -1, -229},   {1, 1, 0, -1, 223},    {1, 1, 0, 1, 223},
    {0, 1, -2, -1, -220},  {2, 1, -1, -1, -220},  {1, 0, 1, 1, -185},    {2, -1, -2, -1, 181},
    {0, 1, 2, 1, -177},    {4, 0, -2, -1, 176},   {4, -1, -1, -1, 166},  {1, 0, 1, -1, -164},
    {4, 0, 1, -1, 132},    {1, 0, -1, -1, -119},  {4, -1, 0, -1, 115},   {2, -2, 0, 1, 107},
}};

// ---- Meeus Appendix III, Earth: truncated VSOP87D terms A cos(B + C τ), τ in Julian millennia.
struct VsopTerm {
  double a, b, c;
};
constexpr VsopTerm earth_l0[] = {
    {175347046.0, 0.0, 0.0},
    {3341656.0, 4.6692568, 6283.0758500},
    {34894.0, 4.62610, 12566.15170},
    {3497.0, 2.7441, 5753.3849},
    {3418.0, 2.8289, 3.5231},
    {3136.0, 3.6277, 77713.7715},
    {2676.0, 4.4181, 7860.4194},
    {2343.0, 6.1352, 3930.2097},
    {1324.0, 0.7425, 11506.7698},
    {1273.0, 2.0371, 529.6910},
    {1199.0, 1.1096, 1577.3435},
    {990.0, 5.233, 5884.927},
    {902.0, 2.045, 26.298},
    {857.0, 3.508, 398.149},
    {780.0, 1.179, 5223.694},
    {753.0, 2.533, 5507.553},
    {505.0, 4.583, 18849.228},
    {492.0, 4.205, 775.523},
    {357.0, 2.920, 0.067},
    {317.0, 5.849, 11790.629},
    {284.0, 1.899, 796.298},
    {271.0, 0.315, 10977.079},
    {243.0, 0.345, 5486.778},
    {206.0, 4.806, 2544.314},
    {205.0, 1.869, 5573.143},
    {202.0, 2.458, 6069.777},
    {156.0, 0.833, 213.299},
    {132.0, 3.411, 2942.463},
    {126.0, 1.083, 20.775},
    {115.0, 0.645, 0.980},
    {103.0, 0.636, 4694.003},
    {102.0, 0.976, 15720.839},
    {102.0, 4.267, 7.114},
    {99.0, 6.21, 2146.17},
    {98.0, 0.68, 155.42},
    {86.0, 5.98, 161000.69},
    {85.0, 1.30, 6275.96},
    {85.0, 3.67, 71430.70},
    {80.0, 1.81, 17260.15},
    {79.0, 3.04, 12036.46},
    {75.0, 1.76, 5088.63},
    {74.0, 3.50, 3154.69},
    {74.0, 4.68, 801.82},
    {70.0, 0.83, 9437.76},
    {62.0, 3.98, 8827.39},
    {61.0, 1.82, 7084.90},
    {57.0, 2.78, 6286.60},
    {56.0, 4.39, 14143.50},
    {56.0, 3.47, 6279.55},
    {52.0, 0.19, 12139.55},
    {52.0, 1.33, 1748.02},
    {51.0, 0.28, 5856.48},
    {49.0, 0.49, 1194.45},
    {41.0, 5.37, 8429.24},
    {41.0, 2.40, 19651.05},
    {39.0, 6.17, 10447.39},
    {37.0, 6.04, 10213.29},
    {37.0, 2.57, 1059.38},
    {36.0, 1.71, 2352.87},
    {36.0, 1.78, 6812.77},
    {33.0, 0.59, 17789.85},
    {30.0, 0.44, 83996.85},
    {30.0, 2.74, 1349.87},
    {25.0, 3.16, 4690.48},
};
constexpr VsopTerm earth_l1[] = {
    {628331966747.0, 0.0, 0.0},   {206059.0, 2.678235, 6283.075850},
    {4303.0, 2.6351, 12566.1517}, {425.0, 1.590, 3.523},
    {119.0, 5.796, 26.298},       {109.0, 2.966, 1577.344},
    {93.0, 2.59, 18849.23},       {72.0, 1.14, 529.69},
    {68.0, 1.87, 398.15},         {67.0, 4.41, 5507.55},
    {59.0, 2.89, 5223.69},        {56.0, 2.17, 155.42},
    {45.0, 0.40, 796.30},         {36.0, 0.47, 775.52},
    {29.0, 2.65, 7.11},           {21.0, 5.34, 0.98},
    {19.0, 1.85, 5486.78},        {19.0, 4.97, 213.30},
    {17.0, 2.99, 6275.96},        {16.0, 0.03, 2544.31},
    {16.0, 1.43, 2146.17},        {15.0, 1.21, 10977.08},
    {12.0, 2.83, 1748.02},        {12.0, 3.26, 5088.63},
    {12.0, 5.27, 1194.45},        {12.0, 2.08, 4694.00},
    {11.0, 0.77, 553.57},         {10.0, 1.30, 6286.60},
    {10.0, 4.24, 1349.87},        {9.0, 2.70, 242.73},
    {9.0, 5.64, 951.72},          {8.0, 5.30, 2352.87},
    {6.0, 2.65, 9437.76},         {6.0, 4.67, 4690.48},
};
constexpr VsopTerm earth_l2[] = {
    {52919.0, 0.0, 0.0},    {8720.0, 1.0721, 6283.0758}, {309.0, 0.867, 12566.152},
    {27.0, 0.05, 3.52},     {16.0, 5.19, 26.30},         {16.0, 3.68, 155.42},
    {10.0, 0.76, 18849.23}, {9.0, 2.06, 77713.77},       {7.0, 0.83, 775.52},
    {5.0, 4.66, 1577.34},   {4.0, 1.03, 7.11},           {4.0, 3.44, 5573.14},
    {3.0, 5.14, 796.30},    {3.0, 6.05, 5507.55},        {3.0, 1.19, 242.73},
    {3.0, 6.12, 529.69},    {3.0, 0.31, 398.15},         {3.0, 2.28, 553.57},
    {2.0, 4.38, 5223.69},   {2.0, 3.75, 0.98},
};
constexpr VsopTerm earth_l3[] = {
    {289.0, 5.844, 6283.076}, {35.0, 0.0, 0.0},      {17.0, 5.49, 12566.15}, {3.0, 5.20, 155.42},
    {1.0, 4.72, 3.52},        {1.0, 5.30, 18849.23}, {1.0, 5.97, 242.73},
};
constexpr VsopTerm earth_l4[] = {{114.0, 3.142, 0.0}, {8.0, 4.13, 6283.08}, {1.0, 3.84, 12566.15}};
constexpr VsopTerm earth_l5[] = {{1.0, 3.14, 0.0}};
constexpr VsopTerm earth_b0[] = {
    {280.0, 3.199, 84334.662}, {102.0, 5.422, 5507.553}, {80.0, 3.88, 5223.69},
    {44.0, 3.70, 2352.87},     {32.0, 4.00, 1577.34},
};
constexpr VsopTerm earth_b1[] = {{9.0, 3.90, 5507.55}, {6.0, 1.73, 5223.69}};
constexpr VsopTerm earth_r0[] = {
    {100013989.0, 0.0, 0.0},
    {1670700.0, 3.0984635, 6283.0758500},
    {13956.0, 3.05525, 12566.15170},
    {3084.0, 5.1985, 77713.7715},
    {1628.0, 1.1739, 5753.3849},
    {1576.0, 2.8469, 7860.4194},
    {925.0, 5.453, 11506.770},
    {542.0, 4.564, 3930.210},
    {472.0, 3.661, 5884.927},
    {346.0, 0.964, 5507.553},
    {329.0, 5.900, 5223.694},
    {307.0, 0.299, 5573.143},
    {243.0, 4.273, 11790.629},
    {212.0, 5.847, 1577.344},
    {186.0, 5.022, 10977.079},
    {175.0, 3.012, 18849.228},
    {110.0, 5.055, 5486.778},
    {98.0, 0.89, 6069.78},
    {86.0, 5.69, 15720.84},
    {86.0, 1.27, 161000.69},
    {65.0, 0.27, 17260.15},
    {63.0, 0.92, 529.69},
    {57.0, 2.01, 83996.85},
    {56.0, 5.24, 71430.70},
    {49.0, 3.25, 2544.31},
    {47.0, 2.58, 775.52},
    {45.0, 5.54, 9437.76},
    {43.0, 6.01, 6275.96},
    {39.0, 5.36, 4694.00},
    {38.0, 2.39, 8827.39},
    {37.0, 0.83, 19651.05},
    {37.0, 4.90, 12139.55},
    {36.0, 1.67, 12036.46},
    {35.0, 1.84, 2942.46},
    {33.0, 0.24, 7084.90},
    {32.0, 0.18, 5088.63},
    {32.0, 1.78, 398.15},
    {28.0, 1.21, 6286.60},
    {28.0, 1.90, 6279.55},
    {26.0, 4.59, 10447.39},
};
constexpr VsopTerm earth_r1[] = {
    {103019.0, 1.107490, 6283.075850},
    {1721.0, 1.0644, 12566.1517},
    {702.0, 3.142, 0.0},
    {32.0, 1.02, 18849.23},
    {31.0, 2.84, 5507.55},
    {25.0, 1.32, 5223.69},
    {18.0, 1.42, 1577.34},
    {10.0, 5.91, 10977.08},
    {9.0, 1.42, 6275.96},
    {9.0, 0.27, 5486.78},
};
constexpr VsopTerm earth_r2[] = {
    {4359.0, 5.7846, 6283.0758}, {124.0, 5.579, 12566.152}, {12.0, 3.14, 0.0},
    {9.0, 3.63, 77713.77},       {6.0, 1.87, 5573.14},      {3.0, 5.47, 18849.23},
};
constexpr VsopTerm earth_r3[] = {{145.0, 4.273, 6283.076}, {7.0, 3.92, 12566.15}};
constexpr VsopTerm earth_r4[] = {{4.0, 2.56, 6283.08}};

template <std::size_t N>
double vsop_sum(const VsopTerm (&terms)[N], double tau) {
  double s = 0.0;
  for (const VsopTerm& t : terms) s += t.a * std::cos(t.b + t.c * tau);
  return s;
}

double polynomial(double t, std::initializer_list<double> coefficients) {
  // Horner from the highest power; coefficients are given lowest power first.
  double value = 0.0;
  for (auto it = coefficients.end(); it != coefficients.begin();) value = value * t + *--it;
  return value;
}

Vec3d ecliptic_of_date_to_gcrf(const EclipticPosition& p, double jde_tt) {
  const double cb = std::cos(p.latitude);
  const Vec3d ecliptic(p.distance * cb * std::cos(p.longitude),
                       p.distance * cb * std::sin(p.longitude), p.distance * std::sin(p.latitude));
  // eraEcm06 returns the GCRS → mean-ecliptic-of-date matrix; its transpose takes us back.
  double rm[3][3];
  eraEcm06(ERFA_DJ00, jde_tt - ERFA_DJ00, rm);
  Mat3d gcrf_to_ecliptic;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) gcrf_to_ecliptic(i, j) = rm[i][j];
  return gcrf_to_ecliptic.transpose() * ecliptic;
}

double jde_tt_of(const Epoch& t) {
  const auto [jd1, jd2] = t.jd(TimeScale::TT);
  return jd1 + jd2;
}

Vec3d checked(const Vec3d& v, const char* what) { return check_finite_all(v, what); }

}  // namespace

Vec3d sun_position_low_precision(const Epoch& t) {
  return checked(sun_position_low_precision_series(t.julian_centuries_tt()),
                 "sun_position_low_precision");
}

Vec3d moon_position_low_precision(const Epoch& t) {
  return checked(moon_position_low_precision_series(t.julian_centuries_tt()),
                 "moon_position_low_precision");
}

EclipticPosition moon_ecliptic_meeus(double jde_tt) {
  const double tc = (jde_tt - constants::jd_j2000) / 36525.0;
  // Mean arguments, Meeus eqs. 47.1–47.5 (degrees).
  const double lp = polynomial(tc, {218.3164477, 481267.88123421, -0.0015786, 1.0 / 538841.0,
                                    -1.0 / 65194000.0}) *
                    deg;
  const double d = polynomial(tc, {297.8501921, 445267.1114034, -0.0018819, 1.0 / 545868.0,
                                   -1.0 / 113065000.0}) *
                   deg;
  const double m = polynomial(tc, {357.5291092, 35999.0502909, -0.0001536, 1.0 / 24490000.0}) * deg;
  const double mp =
      polynomial(tc, {134.9633964, 477198.8675055, 0.0087414, 1.0 / 69699.0, -1.0 / 14712000.0}) *
      deg;
  const double f = polynomial(tc, {93.2720950, 483202.0175233, -0.0036539, -1.0 / 3526000.0,
                                   1.0 / 863310000.0}) *
                   deg;
  const double a1 = (119.75 + 131.849 * tc) * deg;
  const double a2 = (53.09 + 479264.290 * tc) * deg;
  const double a3 = (313.45 + 481266.484 * tc) * deg;
  // Eccentricity of the Earth's orbit decreases: terms with M carry E, with 2M carry E² (eq. 47.6).
  const double e = 1.0 - tc * (0.002516 + 0.0000074 * tc);
  const double e_power[3] = {1.0, e, e * e};

  double sum_l = 0.0;
  double sum_r = 0.0;
  for (const auto& t : meeus_table_47a) {
    const double argument = t.d * d + t.m * m + t.mp * mp + t.f * f;
    const double factor = e_power[std::abs(t.m)];
    sum_l += t.sigma_l * factor * std::sin(argument);
    sum_r += t.sigma_r * factor * std::cos(argument);
  }
  double sum_b = 0.0;
  for (const auto& t : meeus_table_47b) {
    const double argument = t.d * d + t.m * m + t.mp * mp + t.f * f;
    sum_b += t.sigma_b * e_power[std::abs(t.m)] * std::sin(argument);
  }
  // Additive terms: Venus (A1), Jupiter (A2) and the flattening of the Earth (L′ − F).
  sum_l += 3958.0 * std::sin(a1) + 1962.0 * std::sin(lp - f) + 318.0 * std::sin(a2);
  sum_b += -2235.0 * std::sin(lp) + 382.0 * std::sin(a3) + 175.0 * std::sin(a1 - f) +
           175.0 * std::sin(a1 + f) + 127.0 * std::sin(lp - mp) - 115.0 * std::sin(lp + mp);

  EclipticPosition p;
  p.longitude = std::fmod(lp + sum_l * 1e-6 * deg, constants::two_pi);
  if (p.longitude < 0.0) p.longitude += constants::two_pi;
  p.latitude = sum_b * 1e-6 * deg;
  p.distance = (385000.56 + sum_r * 1e-3) * 1e3;
  return p;
}

EclipticPosition sun_ecliptic_meeus(double jde_tt) {
  const double tau = (jde_tt - constants::jd_j2000) / 365250.0;
  const double l =
      polynomial(tau, {vsop_sum(earth_l0, tau), vsop_sum(earth_l1, tau), vsop_sum(earth_l2, tau),
                       vsop_sum(earth_l3, tau), vsop_sum(earth_l4, tau), vsop_sum(earth_l5, tau)}) *
      1e-8;
  const double b = polynomial(tau, {vsop_sum(earth_b0, tau), vsop_sum(earth_b1, tau)}) * 1e-8;
  const double r =
      polynomial(tau, {vsop_sum(earth_r0, tau), vsop_sum(earth_r1, tau), vsop_sum(earth_r2, tau),
                       vsop_sum(earth_r3, tau), vsop_sum(earth_r4, tau)}) *
      1e-8;
  // Geocentric Sun = heliocentric Earth reversed.
  double longitude = l + constants::pi;
  double latitude = -b;
  // VSOP87 (dynamical ecliptic and equinox of date) → FK5, Meeus eq. 25.9.
  const double tc = 10.0 * tau;
  const double lambda_prime = longitude - (1.397 * tc + 0.00031 * tc * tc) * deg;
  longitude += (-0.09033 +
                0.03916 * (std::cos(lambda_prime) + std::sin(lambda_prime)) * std::tan(latitude)) *
               constants::arcsec;
  latitude += 0.03916 * (std::cos(lambda_prime) - std::sin(lambda_prime)) * constants::arcsec;

  EclipticPosition p;
  p.longitude = std::remainder(longitude, constants::two_pi);
  if (p.longitude < 0.0) p.longitude += constants::two_pi;
  p.latitude = latitude;
  p.distance = r * constants::astronomical_unit;
  return p;
}

Vec3d sun_position_meeus(const Epoch& t) {
  const double jde = jde_tt_of(t);
  return checked(ecliptic_of_date_to_gcrf(sun_ecliptic_meeus(jde), jde), "sun_position_meeus");
}

Vec3d moon_position_meeus(const Epoch& t) {
  const double jde = jde_tt_of(t);
  return checked(ecliptic_of_date_to_gcrf(moon_ecliptic_meeus(jde), jde), "moon_position_meeus");
}

SunMoonEphemeris::~SunMoonEphemeris() = default;

namespace {

class LowPrecisionEphemeris final : public SunMoonEphemeris {
 public:
  Vec3d sun(const Epoch& t) const override { return sun_position_low_precision(t); }
  Vec3d moon(const Epoch& t) const override { return moon_position_low_precision(t); }
};

class MeeusEphemeris final : public SunMoonEphemeris {
 public:
  Vec3d sun(const Epoch& t) const override { return sun_position_meeus(t); }
  Vec3d moon(const Epoch& t) const override { return moon_position_meeus(t); }
};

// The DE adapter. Epoch → TDB through eraDtdb (~800 periodic terms) costs ~25 times the Chebyshev
// evaluation, so TDB − TT is tabulated once, every 2 days over the file, and interpolated with
// 4-point Lagrange polynomials. Measured against eraDtdb at every epoch: ≤ 0.17 mm in the
// geocentric Sun, ≤ 6 µm in the Moon (a 4-day grid gave 0.8 mm). Building the table costs ~8 µs
// per node (1.6 s for a complete 1100-year DE440; read a sub-span for less).
class JplSunMoonEphemeris final : public SunMoonEphemeris {
 public:
  explicit JplSunMoonEphemeris(JplEphemeris de) : de_(std::move(de)) {
    const auto [s1, s2] = de_.start().jd(TimeScale::TT);
    const auto [e1, e2] = de_.end().jd(TimeScale::TT);
    grid_start_ = std::floor(s1 + s2) - 2.0 * grid_step_days_;
    const double grid_end = e1 + e2 + 2.0 * grid_step_days_;
    for (double jd = grid_start_; jd <= grid_end + grid_step_days_; jd += grid_step_days_) {
      const Epoch node = Epoch::from_jd(jd, 0.0, TimeScale::TT);
      const auto [t1, t2] = node.jd(TimeScale::TT);
      const auto [b1, b2] = node.jd(TimeScale::TDB);
      tdb_minus_tt_.push_back(((b1 - t1) + (b2 - t2)) * constants::seconds_per_day);
    }
  }
  Vec3d sun(const Epoch& t) const override {
    const auto [jd1, jd2] = tdb_jd(t);
    return de_.state(Body::Sun, Body::Earth, jd1, jd2).head<3>();
  }
  Vec3d moon(const Epoch& t) const override {
    const auto [jd1, jd2] = tdb_jd(t);
    return de_.state(Body::Moon, Body::Earth, jd1, jd2).head<3>();
  }

 private:
  std::pair<double, double> tdb_jd(const Epoch& t) const {
    const auto [jd1, jd2] = t.jd(TimeScale::TT);
    const double x = ((jd1 - grid_start_) + jd2) / grid_step_days_;
    const auto n = static_cast<std::ptrdiff_t>(tdb_minus_tt_.size());
    const auto i = static_cast<std::ptrdiff_t>(std::floor(x)) - 1;
    if (i < 0 || i + 3 >= n) return t.jd(TimeScale::TDB);  // outside the file: DE will say so
    const double u = x - static_cast<double>(i);           // in [1, 2)
    const double* y = &tdb_minus_tt_[static_cast<std::size_t>(i)];
    const double dt = -(u - 1) * (u - 2) * (u - 3) / 6.0 * y[0] +
                      u * (u - 2) * (u - 3) / 2.0 * y[1] - u * (u - 1) * (u - 3) / 2.0 * y[2] +
                      u * (u - 1) * (u - 2) / 6.0 * y[3];
    return {jd1, jd2 + dt / constants::seconds_per_day};
  }

  JplEphemeris de_;
  static constexpr double grid_step_days_ = 2.0;
  double grid_start_ = 0.0;           // TT Julian date of the first node
  std::vector<double> tdb_minus_tt_;  // seconds, at the nodes
};

}  // namespace

std::unique_ptr<SunMoonEphemeris> make_low_precision_ephemeris() {
  return std::make_unique<LowPrecisionEphemeris>();
}
std::unique_ptr<SunMoonEphemeris> make_meeus_ephemeris() {
  return std::make_unique<MeeusEphemeris>();
}
std::unique_ptr<SunMoonEphemeris> make_jpl_ephemeris(const std::string& path) {
  return std::make_unique<JplSunMoonEphemeris>(JplEphemeris::read(path));
}

}  // namespace sk
