// Root of a smooth scalar function by the secant method from the two starting points a and b,
// iterated until the step falls below `tolerance` (at most 60 iterations). Test reference only:
// the eclipse-contact tests use it as an independent check of the bisection in the tables.
#pragma once

#include <cmath>

namespace sk::test {

template <class F>
double secant_root(F&& g, double a, double b, double tolerance = 1e-9) {
  double fa = g(a), fb = g(b);
  for (int i = 0; i < 60 && std::abs(b - a) > tolerance; ++i) {
    const double c = b - fb * (b - a) / (fb - fa);
    a = b;
    fa = fb;
    b = c;
    fb = g(b);
  }
  return b;
}

}  // namespace sk::test
