// NRLMSISE-00 against the model's published reference outputs: the 17 test cases of the NRL
// distribution (Picone, Hedin & Drob; the test driver of the Fortran nrlmsise00_driver.for and of
// D. Brodowski's C release 20041227, whose DOCUMENTATION file, section "Testing Output", prints
// them — the same numbers in both). Inputs: day 172, 29000 s UT, 400 km, 60° N, 70° W, local solar
// time 16 h, F10.7A = F10.7 = 150, Ap = 4, with one of them varied per case; cases 16–17 use the
// 3-hour ap history (switches[9] = −1) with every ap = 100. Output in the driver's cgs units
// (cm⁻³, g/cm³, K), printed with C's %E (7 significant digits).
//
// Tolerance: every printed value must be reproduced to its printed digits — our value formatted
// with %E equals the printed text (the distribution's own rounding of the same double-precision
// algorithm; an error of a few ulp could only show at an exact rounding boundary).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sk/env/nrlmsise00.hpp"

namespace sk {
namespace {

struct Case {
  int doy;
  double sec, alt, lat, lon, lst, f107a, f107, ap;
  bool ap_history;
  // He, O, N2, O2, Ar, mass, H, N, anomalous O, T_inf, T
  const char* expected[11];
};

const Case cases[17] = {
    {172, 29000, 400, 60, -70, 16, 150, 150, 4, false,
     {"6.665177E+05", "1.138806E+08", "1.998211E+07", "4.022764E+05", "3.557465E+03", "4.074714E-15",
      "3.475312E+04", "4.095913E+06", "2.667273E+04", "1.250540E+03", "1.241416E+03"}},
    {81, 29000, 400, 60, -70, 16, 150, 150, 4, false,
     {"3.407293E+06", "1.586333E+08", "1.391117E+07", "3.262560E+05", "1.559618E+03", "5.001846E-15",
      "4.854208E+04", "4.380967E+06", "6.956682E+03", "1.166754E+03", "1.161710E+03"}},
    {172, 75000, 1000, 60, -70, 16, 150, 150, 4, false,
     {"1.123767E+05", "6.934130E+04", "4.247105E+01", "1.322750E-01", "2.618848E-05", "2.756772E-18",
      "2.016750E+04", "5.741256E+03", "2.374394E+04", "1.239892E+03", "1.239891E+03"}},
    {172, 29000, 100, 60, -70, 16, 150, 150, 4, false,
     {"5.411554E+07", "1.918893E+11", "6.115826E+12", "1.225201E+12", "6.023212E+10", "3.584426E-10",
      "1.059880E+07", "2.615737E+05", "2.819879E-42", "1.027318E+03", "2.068878E+02"}},
    {172, 29000, 400, 0, -70, 16, 150, 150, 4, false,
     {"1.851122E+06", "1.476555E+08", "1.579356E+07", "2.633795E+05", "1.588781E+03", "4.809630E-15",
      "5.816167E+04", "5.478984E+06", "1.264446E+03", "1.212396E+03", "1.208135E+03"}},
    {172, 29000, 400, 60, 0, 16, 150, 150, 4, false,
     {"8.673095E+05", "1.278862E+08", "1.822577E+07", "2.922214E+05", "2.402962E+03", "4.355866E-15",
      "3.686389E+04", "3.897276E+06", "2.667273E+04", "1.220146E+03", "1.212712E+03"}},
    {172, 29000, 400, 60, -70, 4, 150, 150, 4, false,
     {"5.776251E+05", "6.979139E+07", "1.236814E+07", "2.492868E+05", "1.405739E+03", "2.470651E-15",
      "5.291986E+04", "1.069814E+06", "2.667273E+04", "1.116385E+03", "1.112999E+03"}},
    {172, 29000, 400, 60, -70, 16, 70, 150, 4, false,
     {"3.740304E+05", "4.782720E+07", "5.240380E+06", "1.759875E+05", "5.501649E+02", "1.571889E-15",
      "8.896776E+04", "1.979741E+06", "9.121815E+03", "1.031247E+03", "1.024848E+03"}},
    {172, 29000, 400, 60, -70, 16, 150, 180, 4, false,
     {"6.748339E+05", "1.245315E+08", "2.369010E+07", "4.911583E+05", "4.578781E+03", "4.564420E-15",
      "3.244595E+04", "5.370833E+06", "2.667273E+04", "1.306052E+03", "1.293374E+03"}},
    {172, 29000, 400, 60, -70, 16, 150, 150, 40, false,
     {"5.528601E+05", "1.198041E+08", "3.495798E+07", "9.339618E+05", "1.096255E+04", "4.974543E-15",
      "2.686428E+04", "4.889974E+06", "2.805445E+04", "1.361868E+03", "1.347389E+03"}},
    {172, 29000, 0, 60, -70, 16, 150, 150, 4, false,
     {"1.375488E+14", "0.000000E+00", "2.049687E+19", "5.498695E+18", "2.451733E+17", "1.261066E-03",
      "0.000000E+00", "0.000000E+00", "0.000000E+00", "1.027318E+03", "2.814648E+02"}},
    {172, 29000, 10, 60, -70, 16, 150, 150, 4, false,
     {"4.427443E+13", "0.000000E+00", "6.597567E+18", "1.769929E+18", "7.891680E+16", "4.059139E-04",
      "0.000000E+00", "0.000000E+00", "0.000000E+00", "1.027318E+03", "2.274180E+02"}},
    {172, 29000, 30, 60, -70, 16, 150, 150, 4, false,
     {"2.127829E+12", "0.000000E+00", "3.170791E+17", "8.506280E+16", "3.792741E+15", "1.950822E-05",
      "0.000000E+00", "0.000000E+00", "0.000000E+00", "1.027318E+03", "2.374389E+02"}},
    {172, 29000, 50, 60, -70, 16, 150, 150, 4, false,
     {"1.412184E+11", "0.000000E+00", "2.104370E+16", "5.645392E+15", "2.517142E+14", "1.294709E-06",
      "0.000000E+00", "0.000000E+00", "0.000000E+00", "1.027318E+03", "2.795551E+02"}},
    {172, 29000, 70, 60, -70, 16, 150, 150, 4, false,
     {"1.254884E+10", "0.000000E+00", "1.874533E+15", "4.923051E+14", "2.239685E+13", "1.147668E-07",
      "0.000000E+00", "0.000000E+00", "0.000000E+00", "1.027318E+03", "2.190732E+02"}},
    {172, 29000, 400, 60, -70, 16, 150, 150, 4, true,
     {"5.196477E+05", "1.274494E+08", "4.850450E+07", "1.720838E+06", "2.354487E+04", "5.881940E-15",
      "2.500078E+04", "6.279210E+06", "2.667273E+04", "1.426412E+03", "1.408608E+03"}},
    {172, 29000, 100, 60, -70, 16, 150, 150, 4, true,
     {"4.260860E+07", "1.241342E+11", "4.929562E+12", "1.048407E+12", "4.993465E+10", "2.914304E-10",
      "8.831229E+06", "2.252516E+05", "2.415246E-42", "1.027318E+03", "1.934071E+02"}},
};

std::string printed(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%E", v);
  return b;
}

TEST(Nrlmsise00, ReproducesThe17ReferenceCasesOfTheNrlDistribution) {
  const char* names[11] = {"He", "O", "N2", "O2", "Ar", "mass density", "H", "N", "anomalous O", "T_inf", "T"};
  for (int i = 0; i < 17; ++i) {
    const Case& c = cases[i];
    Nrlmsise00Input in;
    in.day_of_year = c.doy;
    in.seconds_of_day = c.sec;
    in.altitude_km = c.alt;
    in.latitude_deg = c.lat;
    in.longitude_deg = c.lon;
    in.local_solar_time_h = c.lst;
    in.f107a = c.f107a;
    in.f107 = c.f107;
    in.ap = c.ap;
    in.ap_history.fill(100.0);
    const Nrlmsise00Output o =
        nrlmsise00(in, c.ap_history ? Nrlmsise00Switches::ap_history() : Nrlmsise00Switches::standard());
    // Back to the driver's units: m⁻³ → cm⁻³, kg/m³ → g/cm³.
    const double got[11] = {o.he * 1e-6, o.o * 1e-6, o.n2 * 1e-6, o.o2 * 1e-6, o.ar * 1e-6, o.mass_density * 1e-3,
                            o.h * 1e-6,  o.n * 1e-6, o.anomalous_o * 1e-6, o.exospheric_temperature, o.temperature};
    for (int j = 0; j < 11; ++j)
      EXPECT_EQ(printed(got[j]), c.expected[j]) << "case " << i + 1 << " " << names[j];
  }
}

// GTD7D (the drag density) adds the anomalous oxygen at 16 amu to GTD7's mass density.
TEST(Nrlmsise00, DragDensityAddsTheAnomalousOxygen) {
  Nrlmsise00Input in;
  in.day_of_year = 172;
  in.seconds_of_day = 75000;
  in.altitude_km = 1000;
  in.latitude_deg = 60;
  in.longitude_deg = -70;
  in.local_solar_time_h = 16;
  const Nrlmsise00Output o = nrlmsise00(in);
  // 1000 km: 2.756772e-18 g/cm³ without, and 16 × 1.66e-24 g × 2.374394e4 cm⁻³ = 6.31e-19 more.
  EXPECT_NEAR(o.mass_density_with_anomalous_o - o.mass_density, 16.0 * 1.66e-27 * o.anomalous_o,
              1e-12 * o.mass_density);
  EXPECT_GT(o.mass_density_with_anomalous_o / o.mass_density, 1.2);
}

}  // namespace
}  // namespace sk
