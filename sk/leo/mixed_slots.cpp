#include "sk/leo/mixed_slots.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "sk/core/error.hpp"
#include "sk/core/frames.hpp"
#include "sk/env/ephemeris.hpp"
#include "sk/env/shadow.hpp"

namespace sk::leo {

double mixed_gamma_max(double dv_t_max, double dv_n_min) {
  if (!std::isfinite(dv_t_max) || !std::isfinite(dv_n_min) || dv_t_max < 0.0 || !(dv_n_min > 0.0))
    throw InputError("mixed slots: γ_max needs a finite in-plane ΔV ≥ 0 and out-of-plane ΔV > 0");
  return std::min(max_mixed_tilt, std::atan(dv_t_max / dv_n_min) + 2.0 * constants::deg);
}

GlareGeometry reference_glare_geometry(const ReferenceOrbit& reference, const Epoch& reference_epoch) {
  struct Cache {
    bool valid = false;
    Epoch at;
    Mat3d rotation;
  };
  auto cache = std::make_shared<Cache>();
  return [&reference, reference_epoch, cache](const Epoch& t) {
    if (!cache->valid || std::abs(t - cache->at) > 86400.0) {
      cache->rotation = frame_rotation(Frame::GCRF, Frame::CIRF, t).rotation;
      cache->at = t;
      cache->valid = true;
    }
    const Vec6d x = reference.state(t - reference_epoch);
    const Vec3d sun = cache->rotation * sun_position_meeus(t);
    GlareSample s;
    s.sun_rtn = sun_direction_rtn(x, sun);
    s.eclipse = shadow_fraction_cylindrical(x.head<3>(), sun) == 0.0;
    return s;
  };
}

namespace {

struct Sample {
  double t;  // s after the slot start
  MixedTilts g;
};

struct Piece {
  double begin, end;
  double plus, minus;         // minima
  double plus_var, minus_var; // max − min
};

Piece piece(const std::vector<Sample>& s, std::size_t i0, std::size_t i1) {
  Piece p{s[i0].t, s[i1].t, 1e9, 1e9, 0.0, 0.0};
  double pmax = -1e9, mmax = -1e9;
  for (std::size_t k = i0; k <= i1; ++k) {
    p.plus = std::min(p.plus, s[k].g.plus);
    p.minus = std::min(p.minus, s[k].g.minus);
    pmax = std::max(pmax, s[k].g.plus);
    mmax = std::max(mmax, s[k].g.minus);
  }
  p.plus_var = pmax - p.plus;
  p.minus_var = mmax - p.minus;
  return p;
}

}  // namespace

std::vector<ManeuverSlot> derive_mixed_slots(std::span<const ManeuverSlot> slots, double mean_motion,
                                             const GlareGeometry& geometry, const MixedSlotSettings& st) {
  if (!(mean_motion > 0.0) || !std::isfinite(mean_motion)) throw InputError("mixed slots: the mean motion must be positive");
  if (!(st.sample_step_alpha > 0.0 && st.sample_step_alpha <= constants::pi))
    throw InputError("mixed slots: the sampling step must lie in (0, 180] deg of argument of latitude");
  if (!(st.split_threshold > 0.0) || !(st.min_split_fraction > 0.0 && st.min_split_fraction <= 0.5))
    throw InputError("mixed slots: the split threshold must be positive and the minimum fraction in (0, 1/2]");
  const double dt = st.sample_step_alpha / mean_motion;
  std::vector<ManeuverSlot> out;
  for (const ManeuverSlot& slot : slots) {
    if (slot.type != SlotType::out_of_plane) continue;
    const double L = slot.duration;
    // Sample every Δt, at the end, and at the thirds (the cuts of a three-way split).
    std::vector<double> times;
    for (double t = 0.0; t < L; t += dt) times.push_back(t);
    times.push_back(L);
    times.push_back(st.min_split_fraction * L);
    times.push_back((1.0 - st.min_split_fraction) * L);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
                times.end());
    std::vector<Sample> s;
    s.reserve(times.size());
    for (double t : times) {
      const GlareSample g = geometry(slot.start + t);
      s.push_back({t, mixed_tilts(g.sun_rtn, g.eclipse, st.gamma_max, st.cone)});
    }
    const std::size_t last = s.size() - 1;
    std::vector<Piece> pieces;
    const Piece whole = piece(s, 0, last);
    auto within = [&](const Piece& p) { return p.plus_var <= st.split_threshold && p.minus_var <= st.split_threshold; };
    const double min_len = st.min_split_fraction * L - 1e-9;
    if (within(whole)) {
      pieces.push_back(whole);
    } else {
      double best = -1.0;
      for (std::size_t j = 1; j < last; ++j) {
        if (s[j].t < min_len || L - s[j].t < min_len) continue;
        const Piece a = piece(s, 0, j), b = piece(s, j, last);
        if (!within(a) || !within(b)) continue;
        const double score = (a.end - a.begin) * (a.plus + a.minus) + (b.end - b.begin) * (b.plus + b.minus);
        if (score > best) {
          best = score;
          pieces = {a, b};
        }
      }
      if (pieces.empty()) {
        std::size_t j1 = 0, j2 = 0;
        for (std::size_t j = 0; j <= last; ++j) {
          if (std::abs(s[j].t - st.min_split_fraction * L) < 1e-9) j1 = j;
          if (std::abs(s[j].t - (1.0 - st.min_split_fraction) * L) < 1e-9) j2 = j;
        }
        pieces = {piece(s, 0, j1), piece(s, j1, j2), piece(s, j2, last)};
      }
    }
    for (const Piece& p : pieces) {
      ManeuverSlot m;
      m.start = slot.start + p.begin;
      m.duration = p.end - p.begin;
      m.type = SlotType::mixed;
      m.gamma_plus = p.plus;
      m.gamma_minus = p.minus;
      out.push_back(m);
    }
  }
  return out;
}

std::vector<ManeuverSlot> node_slots(const ReferenceOrbit& reference, const Epoch& reference_epoch, double t_begin,
                                     double t_end, double half_width_alpha) {
  if (!(half_width_alpha > 0.0 && half_width_alpha < 0.5 * constants::pi))
    throw InputError("node slots: the half width must lie in (0, 90) deg of argument of latitude");
  const double T = reference.nodal_period(), half = half_width_alpha / constants::two_pi * T;
  std::vector<ManeuverSlot> out;
  const long k0 = static_cast<long>(std::ceil((t_begin + half) / (0.5 * T)));
  for (long k = k0;; ++k) {
    const double centre = 0.5 * T * static_cast<double>(k);
    if (centre + half > t_end) break;
    ManeuverSlot s;
    s.start = reference_epoch + (centre - half);
    s.duration = 2.0 * half;
    s.type = SlotType::out_of_plane;
    out.push_back(s);
  }
  return out;
}

}  // namespace sk::leo
