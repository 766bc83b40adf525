#include "sk/orbit/relative.hpp"

#include <cmath>

#include "sk/orbit/scalar.hpp"
#include "sk/orbit/synchronous.hpp"

namespace sk::orbit {

SynchronousElements relative_synchronous(const SynchronousElements& follower,
                                         const SynchronousElements& leader) {
  return {follower.dn - leader.dn, follower.ex - leader.ex, follower.ey - leader.ey,
          follower.ix - leader.ix, follower.iy - leader.iy, wrap_angle(follower.dL - leader.dL)};
}

Mat6d synchronous_to_rtn_map(double a, double n, double mean_longitude) {
  const double cL = std::cos(mean_longitude);
  const double sL = std::sin(mean_longitude);
  Mat6d m;
  // clang-format off
  m << -2.0 / (3.0 * n), -cL,          -sL,          0.0,     0.0,     0.0,
        0.0,              2.0 * sL,    -2.0 * cL,    0.0,     0.0,     1.0,
        0.0,              0.0,          0.0,         sL,     -cL,      0.0,
        0.0,              n * sL,      -n * cL,      0.0,     0.0,     0.0,
        1.0,              2.0 * n * cL, 2.0 * n * sL, 0.0,    0.0,     0.0,
        0.0,              0.0,          0.0,         n * cL,  n * sL,  0.0;
  // clang-format on
  return a * m;
}

Mat6d synchronous_to_rtn_map_slot(double slot_right_ascension, double mu, double n_geo) {
  return synchronous_to_rtn_map(geostationary_radius(mu, n_geo), n_geo, slot_right_ascension);
}

CartesianState<double> relative_rtn_from_synchronous(const SynchronousElements& delta, double a,
                                                     double n, double mean_longitude) {
  const Vec6d x = synchronous_to_rtn_map(a, n, mean_longitude) * to_vector(delta);
  return {x.head<3>(), x.tail<3>()};
}

}  // namespace sk::orbit
