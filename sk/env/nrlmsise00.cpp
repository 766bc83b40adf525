// NRLMSISE-00 (see nrlmsise00.hpp). Written from the model's description (Hedin 1987 Appendix,
// Hedin 1991, Picone et al. 2002) with the structure of the NRL reference code kept where it fixes
// the numbers: the model's own rounded constants (degrees to radians 1.74533e-2, day to radians
// 1.72142e-2, hours to radians 0.2618, R = 831.4 in its cgs units), the order in which the G(L)
// expansions update the magnetic-activity terms shared with the lower-atmosphere expansions, and
// the altitude limits of each correction. Internally the model works in its native units (km,
// cm⁻³, g/cm³); the output is converted to SI at the end.

#include "sk/env/nrlmsise00.hpp"

#include <erfa.h>
#include <erfam.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sk/core/error.hpp"
#include "sk/env/nrlmsise00_coefficients.hpp"

namespace sk {

namespace {

namespace c = nrlmsise00_coefficients;

// The model's constants, with the precision the model was fitted with.
constexpr double deg_to_rad = 1.74533e-2;
constexpr double day_to_rad = 1.72142e-2;   // 2π / 365.
constexpr double hour_to_rad = 0.2618;      // 2π / 24 h.
constexpr double second_to_rad = 7.2722e-5; // 2π / 86400 s.
constexpr double gas_constant = 831.4;      // R in the model's units (km, g, K, cm/s²).
constexpr double amu_g = 1.66e-24;          // the model's atomic mass unit, g.

// Node altitudes (km) of the three spline regions: lower thermosphere (the first node is the
// junction with the Bates profile, set from pdl), mesosphere/stratosphere, troposphere.
constexpr double zn2[4] = {72.5, 55.0, 45.0, 32.5};
constexpr double zn3[5] = {32.5, 20.0, 15.0, 10.0, 0.0};
constexpr double mixing_altitude = 62.5;  // below it the lower atmosphere is fully mixed

// Switches as tselec sets them: sw is on only for 1, swc (the cross terms) for any positive value;
// index 9 keeps its sign (−1: the ap history).
struct Switches {
  double sw[24];
  double swc[24];
  explicit Switches(const Nrlmsise00Switches& s) {
    for (int i = 0; i < 24; ++i) {
      const int v = s.value[static_cast<std::size_t>(i)];
      if (i == 9) {
        sw[i] = swc[i] = v;
      } else {
        sw[i] = v == 1 ? 1.0 : 0.0;
        swc[i] = v > 0 ? 1.0 : 0.0;
      }
    }
  }
};

// A natural cubic spline (Press et al., Numerical Recipes §3.3) on at most 5 nodes, with the end
// slopes given, its interpolation and its integral from the first node.
struct Spline {
  int n = 0;
  double x[5]{}, y[5]{}, y2[5]{};

  void fit(double yp1, double ypn) {
    double u[5];
    y2[0] = -0.5;
    u[0] = (3.0 / (x[1] - x[0])) * ((y[1] - y[0]) / (x[1] - x[0]) - yp1);
    for (int i = 1; i < n - 1; ++i) {
      const double sig = (x[i] - x[i - 1]) / (x[i + 1] - x[i - 1]);
      const double p = sig * y2[i - 1] + 2.0;
      y2[i] = (sig - 1.0) / p;
      u[i] = (6.0 * ((y[i + 1] - y[i]) / (x[i + 1] - x[i]) - (y[i] - y[i - 1]) / (x[i] - x[i - 1])) /
                  (x[i + 1] - x[i - 1]) -
              sig * u[i - 1]) /
             p;
    }
    const double qn = 0.5;
    const double un = (3.0 / (x[n - 1] - x[n - 2])) * (ypn - (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]));
    y2[n - 1] = (un - qn * u[n - 2]) / (qn * y2[n - 2] + 1.0);
    for (int k = n - 2; k >= 0; --k) y2[k] = y2[k] * y2[k + 1] + u[k];
  }

  double value(double xv) const {
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      const int k = (hi + lo) / 2;
      (x[k] > xv ? hi : lo) = k;
    }
    const double h = x[hi] - x[lo];
    const double a = (x[hi] - xv) / h, b = (xv - x[lo]) / h;
    return a * y[lo] + b * y[hi] + ((a * a * a - a) * y2[lo] + (b * b * b - b) * y2[hi]) * h * h / 6.0;
  }

  double integral(double xv) const {
    double sum = 0.0;
    for (int lo = 0, hi = 1; xv > x[lo] && hi < n; ++lo, ++hi) {
      const double xx = hi < n - 1 ? std::min(xv, x[hi]) : xv;
      const double h = x[hi] - x[lo];
      const double a = (x[hi] - xx) / h, b = (xx - x[lo]) / h;
      const double a2 = a * a, b2 = b * b;
      sum += ((1.0 - a2) * y[lo] / 2.0 + b2 * y[hi] / 2.0 +
              ((-(1.0 + a2 * a2) / 4.0 + a2 / 2.0) * y2[lo] + (b2 * b2 / 4.0 - b2 / 2.0) * y2[hi]) * h * h / 6.0) *
             h;
    }
    return sum;
  }
};

// Chemistry/dissociation correction exp(r / (1 + e^((z − zh)/h))) and its two-scale form.
double chemistry_correction(double z, double r, double h1, double zh) {
  const double e = (z - zh) / h1;
  if (e > 70.0) return 1.0;
  if (e < -70.0) return std::exp(r);
  return std::exp(r / (1.0 + std::exp(e)));
}

double chemistry_correction2(double z, double r, double h1, double zh, double h2) {
  const double e1 = (z - zh) / h1, e2 = (z - zh) / h2;
  if (e1 > 70.0 || e2 > 70.0) return 1.0;
  if (e1 < -70.0 && e2 < -70.0) return std::exp(r);
  return std::exp(r / (1.0 + 0.5 * (std::exp(e1) + std::exp(e2))));
}

// Turbopause blending of the diffusive density dd and the fully mixed density dm (Hedin 1987
// eq. A13): (dd^A + dm^A)^(1/A) with A = zhm / (M_mixed − M_species).
double blend_diffusive_and_mixed(double dd, double dm, double zhm, double xmm, double xm) {
  double a = zhm / (xmm - xm);
  if (!(dm > 0.0 && dd > 0.0)) {
    if (dd == 0.0 && dm == 0.0) dd = 1.0;
    if (dm == 0.0) return dd;
    if (dd == 0.0) return dm;
  }
  const double ylog = a * std::log(dm / dd);
  if (ylog < -10.0) return dd;
  if (ylog > 10.0) return dm;
  return dd * std::pow(1.0 + std::exp(ylog), 1.0 / a);
}

// The 3-hour magnetic activity functions of Hedin 1987 eqs. A24a–d.
double ap_function(double a, const double* p) {
  const double k = std::fabs(p[24]);
  return a - 4.0 + (p[25] - 1.0) * (a - 4.0 + (std::exp(-k * (a - 4.0)) - 1.0) / k);
}

double ap_history_weight_sum(double ex) { return 1.0 + (1.0 - std::pow(ex, 19.0)) / (1.0 - ex) * std::sqrt(ex); }

double ap_history_function(double ex, const double* p, const std::array<double, 7>& ap) {
  return (ap_function(ap[1], p) +
          (ap_function(ap[2], p) * ex + ap_function(ap[3], p) * ex * ex + ap_function(ap[4], p) * ex * ex * ex +
           (ap_function(ap[5], p) * std::pow(ex, 4.0) + ap_function(ap[6], p) * std::pow(ex, 12.0)) *
               (1.0 - std::pow(ex, 8.0)) / (1.0 - ex))) /
         ap_history_weight_sum(ex);
}

// One evaluation of the model: its inputs, the Legendre functions and local-time harmonics shared
// by every expansion, and the state the expansions pass on (the magnetic-activity terms apdf and
// apt of the last thermospheric expansion, the lower-thermosphere and middle-atmosphere nodes).
class Evaluation {
 public:
  Evaluation(const Nrlmsise00Input& in, const Nrlmsise00Switches& s) : in_(in), f_(s) {
    const double lat = f_.sw[2] == 0.0 ? 45.0 : in.latitude_deg;
    const double c2 = std::cos(2.0 * deg_to_rad * lat);
    gsurf_ = 980.616 * (1.0 - 0.0026373 * c2);                       // g at the surface, cm/s²
    re_ = 2.0 * gsurf_ / (3.085462e-6 + 2.27e-9 * c2) * 1.0e-5;       // effective radius, km
    legendre();
    const double tloc = in.local_solar_time_h;
    stloc_ = std::sin(hour_to_rad * tloc);
    ctloc_ = std::cos(hour_to_rad * tloc);
    s2tloc_ = std::sin(2.0 * hour_to_rad * tloc);
    c2tloc_ = std::cos(2.0 * hour_to_rad * tloc);
    s3tloc_ = std::sin(3.0 * hour_to_rad * tloc);
    c3tloc_ = std::cos(3.0 * hour_to_rad * tloc);
    dfa_ = in.f107a - 150.0;
  }

  // GTD7: the whole atmosphere, in cgs (densities [0..8] He O N2 O2 Ar mass H N hot-O).
  void atmosphere(double d[9], double t[2]);

 private:
  void legendre();
  double zeta(double zz, double zl) const { return (zz - zl) * (re_ + zl) / (re_ + zz); }
  double thermosphere_expansion(const double* p);  // GLOBE7
  double lower_expansion(const double* p) const;   // GLOB7S
  void thermosphere(double alt, double d[9], double t[2]);  // GTS7
  double bates_profile(double alt, double dlb, double tinf, double tlb, double xm, double alpha,
                       double* tz, double zlb, double s2);  // DENSU
  double middle_profile(double alt, double d0, double xm, double* tz) const;  // DENSM

  const Nrlmsise00Input& in_;
  Switches f_;
  double gsurf_ = 0.0, re_ = 0.0;
  double plg_[4][9]{};
  double stloc_ = 0.0, ctloc_ = 0.0, s2tloc_ = 0.0, c2tloc_ = 0.0, s3tloc_ = 0.0, c3tloc_ = 0.0;
  double dfa_ = 0.0;
  double apdf_ = 0.0, apt_ = 0.0;
  double dm28_ = 0.0;
  // Spline nodes: lower thermosphere (zn1), middle atmosphere (zn2), troposphere (zn3).
  double zn1_[5] = {120.0, 110.0, 100.0, 90.0, 72.5};
  double tn1_[5]{}, tgn1_[2]{}, tn2_[4]{}, tgn2_[2]{}, tn3_[5]{}, tgn3_[2]{};
};

void Evaluation::legendre() {
  const double c = std::sin(in_.latitude_deg * deg_to_rad);
  const double s = std::cos(in_.latitude_deg * deg_to_rad);
  const double c2 = c * c, c4 = c2 * c2, s2 = s * s;
  auto& p = plg_;
  p[0][1] = c;
  p[0][2] = 0.5 * (3.0 * c2 - 1.0);
  p[0][3] = 0.5 * (5.0 * c * c2 - 3.0 * c);
  p[0][4] = (35.0 * c4 - 30.0 * c2 + 3.0) / 8.0;
  p[0][5] = (63.0 * c2 * c2 * c - 70.0 * c2 * c + 15.0 * c) / 8.0;
  p[0][6] = (11.0 * c * p[0][5] - 5.0 * p[0][4]) / 6.0;
  p[1][1] = s;
  p[1][2] = 3.0 * c * s;
  p[1][3] = 1.5 * (5.0 * c2 - 1.0) * s;
  p[1][4] = 2.5 * (7.0 * c2 * c - 3.0 * c) * s;
  p[1][5] = 1.875 * (21.0 * c4 - 14.0 * c2 + 1.0) * s;
  p[1][6] = (11.0 * c * p[1][5] - 6.0 * p[1][4]) / 5.0;
  p[2][2] = 3.0 * s2;
  p[2][3] = 15.0 * s2 * c;
  p[2][4] = 7.5 * (7.0 * c2 - 1.0) * s2;
  p[2][5] = 3.0 * c * p[2][4] - 2.0 * p[2][3];
  p[2][6] = (11.0 * c * p[2][5] - 7.0 * p[2][4]) / 4.0;
  p[2][7] = (13.0 * c * p[2][6] - 8.0 * p[2][5]) / 5.0;
  p[3][3] = 15.0 * s2 * s;
  p[3][4] = 105.0 * s2 * s * c;
  p[3][5] = (9.0 * c * p[3][4] - 7.0 * p[3][3]) / 2.0;
  p[3][6] = (11.0 * c * p[3][5] - 8.0 * p[3][4]) / 3.0;
}

// The G(L) expansion of the upper thermosphere (Hedin 1987 eq. A22): F10.7, time-independent,
// annual and semiannual, diurnal, semidiurnal, terdiurnal, magnetic activity, longitude and UT
// terms. Returns G(L); updates the magnetic terms (apdf with daily Ap, apt with the ap history) that
// the lower-atmosphere expansions use.
double Evaluation::thermosphere_expansion(const double* p) {
  const Switches& f = f_;
  const auto& plg = plg_;
  double t[15] = {};
  const double doy = in_.day_of_year;
  const double cd32 = std::cos(day_to_rad * (doy - p[31]));
  const double cd18 = std::cos(2.0 * day_to_rad * (doy - p[17]));
  const double cd14 = std::cos(day_to_rad * (doy - p[13]));
  const double cd39 = std::cos(2.0 * day_to_rad * (doy - p[38]));

  // F10.7
  const double df = in_.f107 - in_.f107a;
  const double dfa = dfa_;
  t[0] = p[19] * df * (1.0 + p[59] * dfa) + p[20] * df * df + p[21] * dfa + p[29] * dfa * dfa;
  const double f1 = 1.0 + (p[47] * dfa + p[19] * df + p[20] * df * df) * f.swc[1];
  const double f2 = 1.0 + (p[49] * dfa + p[19] * df + p[20] * df * df) * f.swc[1];
  // Time independent
  t[1] = (p[1] * plg[0][2] + p[2] * plg[0][4] + p[22] * plg[0][6]) + (p[14] * plg[0][2]) * dfa * f.swc[1] +
         p[26] * plg[0][1];
  // Symmetrical annual and semiannual, asymmetrical annual and semiannual
  t[2] = p[18] * cd32;
  t[3] = (p[15] + p[16] * plg[0][2]) * cd18;
  t[4] = f1 * (p[9] * plg[0][1] + p[10] * plg[0][3]) * cd14;
  t[5] = p[37] * plg[0][1] * cd39;
  // Diurnal
  if (f.sw[7] != 0.0) {
    const double t71 = (p[11] * plg[1][2]) * cd14 * f.swc[5];
    const double t72 = (p[12] * plg[1][2]) * cd14 * f.swc[5];
    t[6] = f2 * ((p[3] * plg[1][1] + p[4] * plg[1][3] + p[27] * plg[1][5] + t71) * ctloc_ +
                 (p[6] * plg[1][1] + p[7] * plg[1][3] + p[28] * plg[1][5] + t72) * stloc_);
  }
  // Semidiurnal
  if (f.sw[8] != 0.0) {
    const double t81 = (p[23] * plg[2][3] + p[35] * plg[2][5]) * cd14 * f.swc[5];
    const double t82 = (p[33] * plg[2][3] + p[36] * plg[2][5]) * cd14 * f.swc[5];
    t[7] = f2 * ((p[5] * plg[2][2] + p[41] * plg[2][4] + t81) * c2tloc_ +
                 (p[8] * plg[2][2] + p[42] * plg[2][4] + t82) * s2tloc_);
  }
  // Terdiurnal
  if (f.sw[14] != 0.0) {
    t[13] = f2 * ((p[39] * plg[3][3] + (p[93] * plg[3][4] + p[46] * plg[3][6]) * cd14 * f.swc[5]) * s3tloc_ +
                  (p[40] * plg[3][3] + (p[94] * plg[3][4] + p[48] * plg[3][6]) * cd14 * f.swc[5]) * c3tloc_);
  }
  // Magnetic activity: the 3-hour ap history (eq. A24) or the daily Ap (eq. A23)
  const double tloc = in_.local_solar_time_h;
  if (f.sw[9] == -1.0) {
    if (p[51] != 0.0) {
      double ex = std::exp(-10800.0 * std::fabs(p[51]) / (1.0 + p[138] * (45.0 - std::fabs(in_.latitude_deg))));
      ex = std::min(ex, 0.99999);
      // The reference code raises p[24] to 1e-4 here; every table's p[24] is 8.67e-2.
      apt_ = ap_history_function(ex, p, in_.ap_history);
      t[8] = apt_ * (p[50] + p[96] * plg[0][2] + p[54] * plg[0][4] +
                     (p[125] * plg[0][1] + p[126] * plg[0][3] + p[127] * plg[0][5]) * cd14 * f.swc[5] +
                     (p[128] * plg[1][1] + p[129] * plg[1][3] + p[130] * plg[1][5]) * f.swc[7] *
                         std::cos(hour_to_rad * (tloc - p[131])));
    }
  } else {
    const double apd = in_.ap - 4.0;
    const double p44 = p[43] < 0.0 ? 1.0e-5 : p[43];
    const double p45 = p[44];
    apdf_ = apd + (p45 - 1.0) * (apd + (std::exp(-p44 * apd) - 1.0) / p44);
    if (f.sw[9] != 0.0) {
      t[8] = apdf_ * (p[32] + p[45] * plg[0][2] + p[34] * plg[0][4] +
                      (p[100] * plg[0][1] + p[101] * plg[0][3] + p[102] * plg[0][5]) * cd14 * f.swc[5] +
                      (p[121] * plg[1][1] + p[122] * plg[1][3] + p[123] * plg[1][5]) * f.swc[7] *
                          std::cos(hour_to_rad * (tloc - p[124])));
    }
  }
  if (f.sw[10] != 0.0 && in_.longitude_deg > -1000.0) {
    const double lon = deg_to_rad * in_.longitude_deg;
    const double sec = in_.seconds_of_day;
    // Longitudinal
    if (f.sw[11] != 0.0) {
      t[10] = (1.0 + p[80] * dfa * f.swc[1]) *
              ((p[64] * plg[1][2] + p[65] * plg[1][4] + p[66] * plg[1][6] + p[103] * plg[1][1] + p[104] * plg[1][3] +
                p[105] * plg[1][5] + f.swc[5] * (p[109] * plg[1][1] + p[110] * plg[1][3] + p[111] * plg[1][5]) * cd14) *
                   std::cos(lon) +
               (p[90] * plg[1][2] + p[91] * plg[1][4] + p[92] * plg[1][6] + p[106] * plg[1][1] + p[107] * plg[1][3] +
                p[108] * plg[1][5] + f.swc[5] * (p[112] * plg[1][1] + p[113] * plg[1][3] + p[114] * plg[1][5]) * cd14) *
                   std::sin(lon));
    }
    // UT and mixed UT/longitude
    if (f.sw[12] != 0.0) {
      t[11] = (1.0 + p[95] * plg[0][1]) * (1.0 + p[81] * dfa * f.swc[1]) *
              (1.0 + p[119] * plg[0][1] * f.swc[5] * cd14) *
              ((p[68] * plg[0][1] + p[69] * plg[0][3] + p[70] * plg[0][5]) * std::cos(second_to_rad * (sec - p[71])));
      t[11] += f.swc[11] * (p[76] * plg[2][3] + p[77] * plg[2][5] + p[78] * plg[2][7]) *
               std::cos(second_to_rad * (sec - p[79]) + 2.0 * lon) * (1.0 + p[137] * dfa * f.swc[1]);
    }
    // UT/longitude magnetic activity
    if (f.sw[13] != 0.0) {
      if (f.sw[9] == -1.0) {
        if (p[51] != 0.0) {
          t[12] = apt_ * f.swc[11] * (1.0 + p[132] * plg[0][1]) *
                      ((p[52] * plg[1][2] + p[98] * plg[1][4] + p[67] * plg[1][6]) *
                       std::cos(deg_to_rad * (in_.longitude_deg - p[97]))) +
                  apt_ * f.swc[11] * f.swc[5] * (p[133] * plg[1][1] + p[134] * plg[1][3] + p[135] * plg[1][5]) * cd14 *
                      std::cos(deg_to_rad * (in_.longitude_deg - p[136])) +
                  apt_ * f.swc[12] * (p[55] * plg[0][1] + p[56] * plg[0][3] + p[57] * plg[0][5]) *
                      std::cos(second_to_rad * (sec - p[58]));
        }
      } else {
        t[12] = apdf_ * f.swc[11] * (1.0 + p[120] * plg[0][1]) *
                    ((p[60] * plg[1][2] + p[61] * plg[1][4] + p[62] * plg[1][6]) *
                     std::cos(deg_to_rad * (in_.longitude_deg - p[63]))) +
                apdf_ * f.swc[11] * f.swc[5] * (p[115] * plg[1][1] + p[116] * plg[1][3] + p[117] * plg[1][5]) * cd14 *
                    std::cos(deg_to_rad * (in_.longitude_deg - p[118])) +
                apdf_ * f.swc[12] * (p[83] * plg[0][1] + p[84] * plg[0][3] + p[85] * plg[0][5]) *
                    std::cos(second_to_rad * (sec - p[75]));
      }
    }
  }
  double g = p[30];
  for (int i = 0; i < 14; ++i) g += std::fabs(f.sw[i + 1]) * t[i];
  return g;
}

// The shorter expansion of the lower thermosphere and middle atmosphere (MSISE-90's GLOB7S).
double Evaluation::lower_expansion(const double* p) const {
  const Switches& f = f_;
  const auto& plg = plg_;
  double t[14] = {};
  const double doy = in_.day_of_year;
  const double cd32 = std::cos(day_to_rad * (doy - p[31]));
  const double cd18 = std::cos(2.0 * day_to_rad * (doy - p[17]));
  const double cd14 = std::cos(day_to_rad * (doy - p[13]));
  const double cd39 = std::cos(2.0 * day_to_rad * (doy - p[38]));
  t[0] = p[21] * dfa_;
  t[1] = p[1] * plg[0][2] + p[2] * plg[0][4] + p[22] * plg[0][6] + p[26] * plg[0][1] + p[14] * plg[0][3] +
         p[59] * plg[0][5];
  t[2] = (p[18] + p[47] * plg[0][2] + p[29] * plg[0][4]) * cd32;
  t[3] = (p[15] + p[16] * plg[0][2] + p[30] * plg[0][4]) * cd18;
  t[4] = (p[9] * plg[0][1] + p[10] * plg[0][3] + p[20] * plg[0][5]) * cd14;
  t[5] = (p[37] * plg[0][1]) * cd39;
  if (f.sw[7] != 0.0) {
    const double t71 = p[11] * plg[1][2] * cd14 * f.swc[5];
    const double t72 = p[12] * plg[1][2] * cd14 * f.swc[5];
    t[6] = (p[3] * plg[1][1] + p[4] * plg[1][3] + t71) * ctloc_ + (p[6] * plg[1][1] + p[7] * plg[1][3] + t72) * stloc_;
  }
  if (f.sw[8] != 0.0) {
    const double t81 = (p[23] * plg[2][3] + p[35] * plg[2][5]) * cd14 * f.swc[5];
    const double t82 = (p[33] * plg[2][3] + p[36] * plg[2][5]) * cd14 * f.swc[5];
    t[7] = (p[5] * plg[2][2] + p[41] * plg[2][4] + t81) * c2tloc_ + (p[8] * plg[2][2] + p[42] * plg[2][4] + t82) * s2tloc_;
  }
  if (f.sw[14] != 0.0) t[13] = p[39] * plg[3][3] * s3tloc_ + p[40] * plg[3][3] * c3tloc_;
  if (f.sw[9] == 1.0) t[8] = apdf_ * (p[32] + p[45] * plg[0][2] * f.swc[2]);
  if (f.sw[9] == -1.0) t[8] = p[50] * apt_ + p[96] * plg[0][2] * apt_ * f.swc[2];
  if (!(f.sw[10] == 0.0 || f.sw[11] == 0.0 || in_.longitude_deg <= -1000.0)) {
    const double lon = deg_to_rad * in_.longitude_deg;
    t[10] = (1.0 +
             plg[0][1] * (p[80] * f.swc[5] * std::cos(day_to_rad * (doy - p[81])) +
                          p[85] * f.swc[6] * std::cos(2.0 * day_to_rad * (doy - p[86]))) +
             p[83] * f.swc[3] * std::cos(day_to_rad * (doy - p[84])) +
             p[87] * f.swc[4] * std::cos(2.0 * day_to_rad * (doy - p[88]))) *
            ((p[64] * plg[1][2] + p[65] * plg[1][4] + p[66] * plg[1][6] + p[74] * plg[1][1] + p[75] * plg[1][3] +
              p[76] * plg[1][5]) *
                 std::cos(lon) +
             (p[90] * plg[1][2] + p[91] * plg[1][4] + p[92] * plg[1][6] + p[77] * plg[1][1] + p[78] * plg[1][3] +
              p[79] * plg[1][5]) *
                 std::sin(lon));
  }
  double g = 0.0;
  for (int i = 0; i < 14; ++i) g += std::fabs(f.sw[i + 1]) * t[i];
  return g;
}

// Temperature and density above the lower-thermosphere nodes: the Bates–Walker profile
// T(z) = T∞ − (T∞ − T_lb) e^(−s ζ) (Hedin 1987 eq. A1) with its diffusive-equilibrium density
// (eq. A2), and below the junction ZA the spline of 1/T through the nodes zn1 and its integral.
// Returns the density (or, for xm = 0, the temperature); *tz receives the temperature.
double Evaluation::bates_profile(double alt, double dlb, double tinf, double tlb, double xm, double alpha,
                                 double* tz, double zlb, double s2) {
  const double za = zn1_[0];
  const double z = std::max(alt, za);
  const double zg2 = zeta(z, zlb);
  const double tt = tinf - (tinf - tlb) * std::exp(-s2 * zg2);
  *tz = tt;
  double result = tt;
  Spline sp;
  double x = 0.0, z1 = 0.0, t1 = 0.0, zgdif = 0.0;
  if (alt < za) {
    // Temperature gradient at ZA from the Bates profile, the first node of the spline.
    const double ratio = (re_ + zlb) / (re_ + za);
    tgn1_[0] = (tinf - tt) * s2 * ratio * ratio;
    tn1_[0] = tt;
    const int mn = 5;
    const double zs = std::max(alt, zn1_[mn - 1]);
    z1 = zn1_[0];
    const double z2 = zn1_[mn - 1];
    t1 = tn1_[0];
    const double t2 = tn1_[mn - 1];
    const double zg = zeta(zs, z1);
    zgdif = zeta(z2, z1);
    sp.n = mn;
    for (int k = 0; k < mn; ++k) {
      sp.x[k] = zeta(zn1_[k], z1) / zgdif;
      sp.y[k] = 1.0 / tn1_[k];
    }
    const double r21 = (re_ + z2) / (re_ + z1);
    sp.fit(-tgn1_[0] / (t1 * t1) * zgdif, -tgn1_[1] / (t2 * t2) * zgdif * r21 * r21);
    x = zg / zgdif;
    *tz = 1.0 / sp.value(x);
    result = *tz;
  }
  if (xm == 0.0) return result;

  // Density above ZA (diffusive equilibrium with the Bates profile).
  const double rlb = 1.0 + zlb / re_;
  const double glb = gsurf_ / (rlb * rlb);
  const double gamma = xm * glb / (s2 * gas_constant * tinf);
  double expl = std::exp(-s2 * gamma * zg2);
  if (expl > 50.0 || tt <= 0.0) expl = 50.0;
  const double densa = dlb * std::pow(tlb / tt, 1.0 + alpha + gamma) * expl;
  if (alt >= za) return densa;

  // Below ZA: integrate the spline of 1/T.
  const double r1 = 1.0 + z1 / re_;
  const double gamm = xm * (gsurf_ / (r1 * r1)) * zgdif / gas_constant;
  expl = gamm * sp.integral(x);
  if (expl > 50.0 || *tz <= 0.0) expl = 50.0;
  return densa * std::pow(t1 / *tz, 1.0 + alpha) * std::exp(-expl);
}

// Temperature and density of the middle and lower atmosphere (below zn2[0] = 72.5 km): splines of
// 1/T through the nodes zn2 (mesosphere/stratosphere) and zn3 (troposphere), hydrostatic density
// from their integrals (Hedin 1991). For xm = 0 returns the temperature.
double Evaluation::middle_profile(double alt, double d0, double xm, double* tz) const {
  double result = d0;
  if (alt > zn2[0]) return xm == 0.0 ? *tz : d0;

  const auto region = [&](const double* zn, const double* tn, const double* tgn, int mn, double z) {
    const double z1 = zn[0], z2 = zn[mn - 1], t1 = tn[0], t2 = tn[mn - 1];
    const double zg = zeta(z, z1), zgdif = zeta(z2, z1);
    Spline sp;
    sp.n = mn;
    for (int k = 0; k < mn; ++k) {
      sp.x[k] = zeta(zn[k], z1) / zgdif;
      sp.y[k] = 1.0 / tn[k];
    }
    const double r21 = (re_ + z2) / (re_ + z1);
    sp.fit(-tgn[0] / (t1 * t1) * zgdif, -tgn[1] / (t2 * t2) * zgdif * r21 * r21);
    const double x = zg / zgdif;
    *tz = 1.0 / sp.value(x);
    if (xm != 0.0) {
      const double r1 = 1.0 + z1 / re_;
      const double gamm = xm * (gsurf_ / (r1 * r1)) * zgdif / gas_constant;
      const double expl = std::min(gamm * sp.integral(x), 50.0);
      result = result * (t1 / *tz) * std::exp(-expl);
    }
  };
  region(zn2, tn2_, tgn2_, 4, std::max(alt, zn2[3]));
  if (alt > zn3[0]) return xm == 0.0 ? *tz : result;
  region(zn3, tn3_, tgn3_, 5, alt);
  return xm == 0.0 ? *tz : result;
}

// GTS7: the thermosphere (alt ≥ 72.5 km). Densities in cm⁻³, mass density in g/cm³ without the
// anomalous oxygen, t[0] exospheric and t[1] local temperature.
void Evaluation::thermosphere(double alt, double d[9], double t[2]) {
  const Switches& f = f_;
  constexpr double alpha[9] = {-0.38, 0.0, 0.0, 0.0, 0.17, 0.0, -0.38, 0.0, 0.0};  // thermal diffusion
  constexpr double altl[8] = {200.0, 300.0, 160.0, 250.0, 240.0, 450.0, 320.0, 450.0};
  const double* const pt = c::pt;
  const double* const ps = c::ps;
  const double* const* pd = c::pd;
  const double* const* pdl = c::pdl;
  const double* const ptm = c::ptm;
  const double* const* pdm = c::pdm;
  const double* const* ptl = c::ptl;
  const double* const* pma = c::pma;

  const double za = pdl[1][15];
  zn1_[0] = za;
  for (int j = 0; j < 9; ++j) d[j] = 0.0;

  // Exospheric temperature (its variations do not matter below ZA), the temperature gradient at
  // the lower boundary (not below zn1[4]) and the lower-boundary temperature.
  const double tinf = alt > zn1_[0] ? ptm[0] * pt[0] * (1.0 + f.sw[16] * thermosphere_expansion(pt)) : ptm[0] * pt[0];
  t[0] = tinf;
  const double g0 = alt > zn1_[4] ? ptm[3] * ps[0] * (1.0 + f.sw[19] * thermosphere_expansion(ps)) : ptm[3] * ps[0];
  const double tlb = ptm[1] * (1.0 + f.sw[17] * thermosphere_expansion(pd[3])) * pd[3][0];
  const double s = g0 / (tinf - tlb);

  // Lower-thermosphere node temperatures (their variations do not matter for density above 300 km).
  if (alt < 300.0) {
    tn1_[1] = ptm[6] * ptl[0][0] / (1.0 - f.sw[18] * lower_expansion(ptl[0]));
    tn1_[2] = ptm[2] * ptl[1][0] / (1.0 - f.sw[18] * lower_expansion(ptl[1]));
    tn1_[3] = ptm[7] * ptl[2][0] / (1.0 - f.sw[18] * lower_expansion(ptl[2]));
    tn1_[4] = ptm[4] * ptl[3][0] / (1.0 - f.sw[18] * f.sw[20] * lower_expansion(ptl[3]));
    tgn1_[1] = ptm[8] * pma[8][0] * (1.0 + f.sw[18] * f.sw[20] * lower_expansion(pma[8])) * tn1_[4] * tn1_[4] /
               std::pow(ptm[4] * ptl[3][0], 2.0);
  } else {
    tn1_[1] = ptm[6] * ptl[0][0];
    tn1_[2] = ptm[2] * ptl[1][0];
    tn1_[3] = ptm[7] * ptl[2][0];
    tn1_[4] = ptm[4] * ptl[3][0];
    tgn1_[1] = ptm[8] * pma[8][0] * tn1_[4] * tn1_[4] / std::pow(ptm[4] * ptl[3][0], 2.0);
  }

  const double z = alt;
  const double zlb = ptm[5];
  double tz = 0.0;  // temperatures of the intermediate profiles, not used
  const auto profile = [&](double zz, double dlb, double ti, double tl, double xm, double a) {
    return bates_profile(zz, dlb, ti, tl, xm, a, &tz, zlb, s);
  };

  // N2: diffusive density at the lower boundary and at the altitude, the turbopause height varying
  // with latitude and season, the mixed density and the blend.
  const double g28 = f.sw[21] * thermosphere_expansion(pd[2]);
  const double zhf = pdl[1][24] * (1.0 + f.sw[5] * pdl[0][24] * std::sin(deg_to_rad * in_.latitude_deg) *
                                             std::cos(day_to_rad * (in_.day_of_year - pt[13])));
  const double xmm = pdm[2][4];
  const double db28 = pdm[2][0] * std::exp(g28) * pd[2][0];
  d[2] = profile(z, db28, tinf, tlb, 28.0, alpha[2]);
  const double zh28 = pdm[2][2] * zhf;
  const double zhm28 = pdm[2][3] * pdl[1][5];
  const double b28 = profile(zh28, db28, tinf, tlb, 28.0 - xmm, alpha[2] - 1.0);
  if (f.sw[15] != 0.0 && z <= altl[2]) {
    dm28_ = profile(z, b28, tinf, tlb, xmm, alpha[2]);
    d[2] = blend_diffusive_and_mixed(d[2], dm28_, zhm28, xmm, 28.0);
  }

  // A mixed species: diffusive density, then below its limit altitude the blend with the mixed
  // density through the turbopause. Returns the mixed density at the turbopause (for the
  // ground-mixing-ratio corrections).
  struct Mixed {
    double density;
    double turbopause_density;
  };
  const auto mixed_species = [&](const double* p_species, const double* p_boundary, double mass, double a,
                                 bool below_limit) {
    const double g = f.sw[21] * thermosphere_expansion(p_species);
    const double db = p_boundary[0] * std::exp(g) * p_species[0];
    Mixed m{profile(z, db, tinf, tlb, mass, a), 0.0};
    if (f.sw[15] != 0.0 && below_limit) {
      m.turbopause_density = profile(p_boundary[2], db, tinf, tlb, mass - xmm, a - 1.0);
      const double dm = profile(z, m.turbopause_density, tinf, tlb, xmm, 0.0);
      m.density = blend_diffusive_and_mixed(m.density, dm, zhm28, xmm, mass);
    }
    return m;
  };

  // He, with the correction to its ground mixing ratio.
  {
    const bool below = z < altl[0];
    const Mixed m = mixed_species(pd[0], pdm[0], 4.0, alpha[0], below);
    d[0] = m.density;
    if (f.sw[15] != 0.0 && below) {
      const double rl = std::log(b28 * pdm[0][1] / m.turbopause_density);
      d[0] *= chemistry_correction(z, rl, pdm[0][5] * pdl[1][1], pdm[0][4] * pdl[1][0]);
    }
  }
  // O, with the mixing-ratio and chemistry corrections.
  {
    const bool below = z <= altl[1];
    const Mixed m = mixed_species(pd[1], pdm[1], 16.0, alpha[1], below);
    d[1] = m.density;
    if (f.sw[15] != 0.0 && below) {
      const double rl = pdm[1][1] * pdl[1][16] * (1.0 + f.sw[1] * pdl[0][23] * (in_.f107a - 150.0));
      d[1] *= chemistry_correction2(z, rl, pdm[1][5] * pdl[1][3], pdm[1][4] * pdl[1][2], pdm[1][5] * pdl[1][4]);
      d[1] *= chemistry_correction(z, pdm[1][3] * pdl[1][14], pdm[1][7] * pdl[1][13], pdm[1][6] * pdl[1][12]);
    }
  }
  // O2, with the correction for the departure from diffusive equilibrium above the lower boundary.
  {
    const bool below = z <= altl[3];
    const Mixed m = mixed_species(pd[4], pdm[3], 32.0, alpha[3], below);
    d[3] = m.density;
    if (f.sw[15] != 0.0) {
      if (below) {
        const double rl = std::log(b28 * pdm[3][1] / m.turbopause_density);
        d[3] *= chemistry_correction(z, rl, pdm[3][5] * pdl[1][7], pdm[3][4] * pdl[1][6]);
      }
      const double rc32 = pdm[3][3] * pdl[1][23] * (1.0 + f.sw[1] * pdl[0][23] * (in_.f107a - 150.0));
      d[3] *= chemistry_correction2(z, rc32, pdm[3][7] * pdl[1][22], pdm[3][6] * pdl[1][21], pdm[3][7] * pdl[0][22]);
    }
  }
  // Ar.
  {
    const bool below = z <= altl[4];
    const Mixed m = mixed_species(pd[5], pdm[4], 40.0, alpha[4], below);
    d[4] = m.density;
    if (f.sw[15] != 0.0 && below) {
      const double rl = std::log(b28 * pdm[4][1] / m.turbopause_density);
      d[4] *= chemistry_correction(z, rl, pdm[4][5] * pdl[1][9], pdm[4][4] * pdl[1][8]);
    }
  }
  // H.
  {
    const bool below = z <= altl[6];
    const Mixed m = mixed_species(pd[6], pdm[5], 1.0, alpha[6], below);
    d[6] = m.density;
    if (f.sw[15] != 0.0 && below) {
      const double rl = std::log(b28 * pdm[5][1] * std::fabs(pdl[1][17]) / m.turbopause_density);
      d[6] *= chemistry_correction(z, rl, pdm[5][5] * pdl[1][11], pdm[5][4] * pdl[1][10]);
      d[6] *= chemistry_correction(z, pdm[5][3] * pdl[1][20], pdm[5][7] * pdl[1][19], pdm[5][6] * pdl[1][18]);
    }
  }
  // N.
  {
    const bool below = z <= altl[7];
    const Mixed m = mixed_species(pd[7], pdm[6], 14.0, alpha[7], below);
    d[7] = m.density;
    if (f.sw[15] != 0.0 && below) {
      const double rl = std::log(b28 * pdm[6][1] * std::fabs(pdl[0][2]) / m.turbopause_density);
      d[7] *= chemistry_correction(z, rl, pdm[6][5] * pdl[0][1], pdm[6][4] * pdl[0][0]);
      d[7] *= chemistry_correction(z, pdm[6][3] * pdl[0][5], pdm[6][7] * pdl[0][4], pdm[6][6] * pdl[0][3]);
    }
  }
  // Anomalous oxygen (Picone et al. 2002 §2.2): an isothermal hot-O population at T = tho whose
  // scale height grows above zmho.
  {
    const double g16h = f.sw[21] * thermosphere_expansion(pd[8]);
    const double db16h = pdm[7][0] * std::exp(g16h) * pd[8][0];
    const double tho = pdm[7][9] * pdl[0][6];
    const double dd = profile(z, db16h, tho, tho, 16.0, alpha[8]);
    const double zsht = pdm[7][5];
    const double zmho = pdm[7][4];
    const double rz = 1.0 + zmho / re_;
    const double zsho = gas_constant * tho / (gsurf_ / (rz * rz) * 16.0);  // scale height at zmho
    d[8] = dd * std::exp(-zsht / zsho * (std::exp(-(z - zmho) / zsht) - 1.0));
  }

  d[5] = amu_g * (4.0 * d[0] + 16.0 * d[1] + 28.0 * d[2] + 32.0 * d[3] + 40.0 * d[4] + d[6] + 14.0 * d[7]);
  // Temperature at the altitude.
  bates_profile(std::fabs(alt), 1.0, tinf, tlb, 0.0, 0.0, &t[1], zlb, s);
}

// GTD7: the thermosphere down to 72.5 km, and below it the middle and lower atmosphere.
void Evaluation::atmosphere(double d[9], double t[2]) {
  const Switches& f = f_;
  const double* const* pma = c::pma;
  const double* const pavgm = c::pavgm;
  const double* const* pdm = c::pdm;
  const double alt = in_.altitude_km;
  const double xmm = pdm[2][4];

  double ds[9], ts[2];
  thermosphere(std::max(alt, zn2[0]), ds, ts);
  t[0] = ts[0];
  t[1] = ts[1];
  if (alt >= zn2[0]) {
    for (int i = 0; i < 9; ++i) d[i] = ds[i];
    return;
  }

  // Lower mesosphere and upper stratosphere: node temperatures and end gradients, the inverse
  // temperature a linear function of the expansion.
  tgn2_[0] = tgn1_[1];
  tn2_[0] = tn1_[4];
  tn2_[1] = pma[0][0] * pavgm[0] / (1.0 - f.sw[20] * lower_expansion(pma[0]));
  tn2_[2] = pma[1][0] * pavgm[1] / (1.0 - f.sw[20] * lower_expansion(pma[1]));
  tn2_[3] = pma[2][0] * pavgm[2] / (1.0 - f.sw[20] * f.sw[22] * lower_expansion(pma[2]));
  tgn2_[1] = pavgm[8] * pma[9][0] * (1.0 + f.sw[20] * f.sw[22] * lower_expansion(pma[9])) * tn2_[3] * tn2_[3] /
             std::pow(pma[2][0] * pavgm[2], 2.0);
  tn3_[0] = tn2_[3];
  // Lower stratosphere and troposphere.
  if (alt <= zn3[0]) {
    tgn3_[0] = tgn2_[1];
    tn3_[1] = pma[3][0] * pavgm[3] / (1.0 - f.sw[22] * lower_expansion(pma[3]));
    tn3_[2] = pma[4][0] * pavgm[4] / (1.0 - f.sw[22] * lower_expansion(pma[4]));
    tn3_[3] = pma[5][0] * pavgm[5] / (1.0 - f.sw[22] * lower_expansion(pma[5]));
    tn3_[4] = pma[6][0] * pavgm[6] / (1.0 - f.sw[22] * lower_expansion(pma[6]));
    tgn3_[1] = pma[7][0] * pavgm[7] * (1.0 + f.sw[22] * lower_expansion(pma[7])) * tn3_[4] * tn3_[4] /
               std::pow(pma[6][0] * pavgm[6], 2.0);
  }

  // Linear transition to full mixing below 72.5 km: N2 from the mixed profile, the other species
  // in their 72.5 km ratios to N2, fading to the ground mixing ratios at 62.5 km.
  const double dmc = alt > mixing_altitude ? 1.0 - (zn2[0] - alt) / (zn2[0] - mixing_altitude) : 0.0;
  const double dz28 = ds[2];
  double tz = 0.0;
  double dmr = ds[2] / dm28_ - 1.0;
  d[2] = middle_profile(alt, dm28_, xmm, &tz) * (1.0 + dmr * dmc);
  dmr = ds[0] / (dz28 * pdm[0][1]) - 1.0;
  d[0] = d[2] * pdm[0][1] * (1.0 + dmr * dmc);
  d[1] = 0.0;
  d[8] = 0.0;
  dmr = ds[3] / (dz28 * pdm[3][1]) - 1.0;
  d[3] = d[2] * pdm[3][1] * (1.0 + dmr * dmc);
  dmr = ds[4] / (dz28 * pdm[4][1]) - 1.0;
  d[4] = d[2] * pdm[4][1] * (1.0 + dmr * dmc);
  d[6] = 0.0;
  d[7] = 0.0;
  d[5] = amu_g * (4.0 * d[0] + 16.0 * d[1] + 28.0 * d[2] + 32.0 * d[3] + 40.0 * d[4] + d[6] + 14.0 * d[7]);
  middle_profile(alt, 1.0, 0.0, &tz);
  t[1] = tz;
}

void check_input(const Nrlmsise00Input& in) {
  const auto finite = [](double x, const char* what) {
    if (!std::isfinite(x)) throw NumericalError(std::string("NRLMSISE-00: non-finite ") + what);
  };
  finite(in.seconds_of_day, "seconds of day");
  finite(in.altitude_km, "altitude");
  finite(in.latitude_deg, "latitude");
  finite(in.longitude_deg, "longitude");
  finite(in.local_solar_time_h, "local solar time");
  finite(in.f107a, "F10.7 average");
  finite(in.f107, "F10.7");
  finite(in.ap, "Ap");
  for (double a : in.ap_history) finite(a, "ap history");
  if (in.altitude_km < 0.0)
    throw NumericalError("NRLMSISE-00: altitude " + std::to_string(in.altitude_km) + " km is below the ground");
  if (in.day_of_year < 1 || in.day_of_year > 366)
    throw NumericalError("NRLMSISE-00: day of year " + std::to_string(in.day_of_year) + " is outside 1-366");
  if (!(in.f107 > 0.0 && in.f107a > 0.0)) throw NumericalError("NRLMSISE-00: F10.7 must be positive");
}

}  // namespace

Nrlmsise00Switches Nrlmsise00Switches::standard() {
  Nrlmsise00Switches s;
  s.value.fill(1);
  return s;
}

Nrlmsise00Switches Nrlmsise00Switches::ap_history() {
  Nrlmsise00Switches s = standard();
  s.value[9] = -1;
  return s;
}

Nrlmsise00Output nrlmsise00(const Nrlmsise00Input& input, const Nrlmsise00Switches& switches) {
  check_input(input);
  Evaluation e(input, switches);
  double d[9], t[2];
  e.atmosphere(d, t);
  // cm⁻³ → m⁻³ and g/cm³ → kg/m³.
  Nrlmsise00Output out;
  out.he = d[0] * 1e6;
  out.o = d[1] * 1e6;
  out.n2 = d[2] * 1e6;
  out.o2 = d[3] * 1e6;
  out.ar = d[4] * 1e6;
  out.h = d[6] * 1e6;
  out.n = d[7] * 1e6;
  out.anomalous_o = d[8] * 1e6;
  out.mass_density = d[5] * 1e3;
  out.mass_density_with_anomalous_o = (d[5] + amu_g * 16.0 * d[8]) * 1e3;
  out.exospheric_temperature = t[0];
  out.temperature = t[1];
  return out;
}

Nrlmsise00Atmosphere::Nrlmsise00Atmosphere(std::shared_ptr<const SpaceWeatherTable> weather)
    : weather_(std::move(weather)) {
  if (!weather_) throw InternalError("Nrlmsise00Atmosphere: no space-weather table");
}

Nrlmsise00Atmosphere Nrlmsise00Atmosphere::frozen_at(std::shared_ptr<const SpaceWeatherTable> weather,
                                                    const Epoch& planning_day) {
  Nrlmsise00Atmosphere a(std::move(weather));
  a.frozen_weather_ = a.weather_->planning_inputs(planning_day);
  a.frozen_ = true;
  return a;
}

Nrlmsise00Input Nrlmsise00Atmosphere::input_at(const Epoch& t, const Vec3d& r_itrf) const {
  double lon = 0.0, lat = 0.0, h = 0.0;
  double xyz[3] = {r_itrf.x(), r_itrf.y(), r_itrf.z()};
  if (!std::isfinite(xyz[0] + xyz[1] + xyz[2]) || eraGc2gd(ERFA_WGS84, xyz, &lon, &lat, &h) != 0)
    throw NumericalError("NRLMSISE-00: cannot convert the position to geodetic coordinates");
  const Nrlmsise00SpaceWeather w = frozen_ ? frozen_weather_ : weather_->nrlmsise00_inputs(t);
  Nrlmsise00Input in;
  const double mjd = t.mjd(TimeScale::UTC);
  const double day = std::floor(mjd);
  in.seconds_of_day = (mjd - day) * 86400.0;
  // Day of year from the MJD (days since 1858-11-17): civil date by H. Hinnant's algorithm.
  {
    const long z = static_cast<long>(day) - 40587 + 719468;  // days since 0000-03-01
    const long era = (z >= 0 ? z : z - 146096) / 146097;
    const long doe = z - era * 146097;
    const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const long doy_march = doe - (365 * yoe + yoe / 4 - yoe / 100);  // 0 = 1 March
    const long year = yoe + era * 400 + (doy_march >= 306 ? 1 : 0);
    const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    in.day_of_year = static_cast<int>(doy_march >= 306 ? doy_march - 306 + 1 : doy_march + 59 + (leap ? 1 : 0) + 1);
  }
  constexpr double rad_to_deg = 180.0 / 3.14159265358979323846;
  in.altitude_km = h * 1e-3;
  in.latitude_deg = lat * rad_to_deg;
  in.longitude_deg = lon * rad_to_deg;
  in.local_solar_time_h = std::fmod(in.seconds_of_day / 3600.0 + in.longitude_deg / 15.0 + 48.0, 24.0);
  in.f107 = w.f107;
  in.f107a = w.f107a;
  in.ap = w.ap[0];
  in.ap_history = w.ap;
  return in;
}

double Nrlmsise00Atmosphere::density(const Epoch& t, const Vec3d& r_itrf) const {
  static const Nrlmsise00Switches switches = Nrlmsise00Switches::ap_history();
  return nrlmsise00(input_at(t, r_itrf), switches).mass_density_with_anomalous_o;
}

}  // namespace sk
