#include "sk/dynamics/ephemeris_cache.hpp"

#include <cmath>

#include "sk/core/error.hpp"

namespace sk {

namespace {
constexpr int points = 8;  // Lagrange points; the interval used is the middle one of the eight
}

CachedSunMoonEphemeris::CachedSunMoonEphemeris(std::shared_ptr<const SunMoonEphemeris> source,
                                               const Epoch& begin, const Epoch& end,
                                               double node_spacing)
    : source_(std::move(source)), spacing_(node_spacing) {
  if (!source_) throw InputError("CachedSunMoonEphemeris: no ephemeris to cache");
  if (!(node_spacing > 0.0) || !std::isfinite(node_spacing)) {
    throw InputError("CachedSunMoonEphemeris: node spacing must be positive");
  }
  const Epoch lo = end < begin ? end : begin;
  const double span = std::abs(end - begin);
  first_ = lo - points / 2 * spacing_;
  const int n = static_cast<int>(std::ceil(span / spacing_)) + points + 1;
  sun_.reserve(n);
  moon_.reserve(n);
  for (int k = 0; k < n; ++k) {
    const Epoch t = first_ + k * spacing_;
    sun_.push_back(source_->sun(t));
    moon_.push_back(source_->moon(t));
  }
}

bool CachedSunMoonEphemeris::interpolate(const std::vector<Vec3d>& nodes, const Epoch& t,
                                         Vec3d* out) const {
  const double u = (t - first_) / spacing_;
  const int k = static_cast<int>(std::floor(u));
  const int k0 = k - (points / 2 - 1);
  if (k0 < 0 || k0 + points > static_cast<int>(nodes.size())) return false;
  const double x = u - k0;  // position in node units from node k0
  // Lagrange weights w_i = Π_{j≠i}(x − j) / Π_{j≠i}(i − j): numerators from prefix and suffix
  // products (no division in the hot path), denominators (−1)^(n−1−i) i! (n−1−i)! precomputed.
  static constexpr double inv_denominator[points] = {-1.0 / 5040.0, 1.0 / 720.0, -1.0 / 240.0, 1.0 / 144.0,
                                                     -1.0 / 144.0, 1.0 / 240.0, -1.0 / 720.0, 1.0 / 5040.0};
  double prefix[points], suffix[points];
  prefix[0] = 1.0;
  for (int i = 1; i < points; ++i) prefix[i] = prefix[i - 1] * (x - (i - 1));
  suffix[points - 1] = 1.0;
  for (int i = points - 2; i >= 0; --i) suffix[i] = suffix[i + 1] * (x - (i + 1));
  Vec3d sum = Vec3d::Zero();
  for (int i = 0; i < points; ++i) sum += (prefix[i] * suffix[i] * inv_denominator[i]) * nodes[k0 + i];
  *out = sum;
  return true;
}

Vec3d CachedSunMoonEphemeris::sun(const Epoch& t) const {
  Vec3d r;
  return interpolate(sun_, t, &r) ? r : source_->sun(t);
}

Vec3d CachedSunMoonEphemeris::moon(const Epoch& t) const {
  Vec3d r;
  return interpolate(moon_, t, &r) ? r : source_->moon(t);
}

}  // namespace sk
