// The 15-point Gauss–Kronrod rule with its embedded 7-point Gauss rule (abscissae and weights from
// QUADPACK, Piessens et al. 1983), on one panel: the Kronrod value and |Kronrod − Gauss| as its
// error estimate. Shared by the adaptive integrals of the 2D (Foster) and 3D (Hall) probabilities.
#pragma once

#include <array>
#include <cmath>

namespace sk::conjunction {

// 15-point Gauss–Kronrod rule (abscissae and weights from QUADPACK).
constexpr std::array<double, 8> gk_x = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> gk_w = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> g7_w = {0.129484966168869693270611432679082,
                                        0.279705391489276667901467771423780,
                                        0.381830050505118944950369775488975,
                                        0.417959183673469387755102040816327};

struct KronrodPanel {
  double a, b, value, error;
  bool operator<(const KronrodPanel& o) const { return error < o.error; }
};

template <class F>
inline KronrodPanel gauss_kronrod(const F& f, double a, double b) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = f(c);
  double kronrod = fc * gk_w[7];
  double gauss = fc * g7_w[3];
  for (int i = 0; i < 7; ++i) {
    const double fsum = f(c - h * gk_x[i]) + f(c + h * gk_x[i]);
    kronrod += gk_w[i] * fsum;
    if (i % 2 == 1) gauss += g7_w[i / 2] * fsum;
  }
  return {a, b, kronrod * h, std::abs((kronrod - gauss) * h)};
}

}  // namespace sk::conjunction
