// Mixed-manoeuvre slots from the out-of-plane slots (Cavallari 2019 §5.2, offline): each
// out-of-plane slot (already free of eclipse and glare for a pure ±N burn) becomes a mixed slot
// with γ+ and γ− (glare.hpp), the minimum of the values sampled every 3° of argument of latitude
// on the guidance orbit (Δt = 3°/n). When γ+ or γ− varies by more than 10° over the slot, the slot
// is split (sub-slots at least 1/3 of it, as few as possible) so that a small tilt in one part
// does not bind the whole slot. γ_max = arctan(ΔV̂_T,max / ΔV̂_N,min) + 2°, at most 45°, from the
// largest in-plane and smallest out-of-plane ΔV of the mission's plan without mixed manoeuvres.
//
// Splitting rule (the thesis states the thresholds, not the search; project reading): a slot whose
// γ+ and γ− each vary by ≤ 10° is kept whole. Otherwise it is cut in two at the sample that keeps
// both parts ≥ 1/3 of the slot and within 10°, choosing the cut with the largest Σ length·(γ+ + γ−);
// when no such cut exists, it is cut in thirds (the finest split allowed).
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "sk/leo/glare.hpp"
#include "sk/leo/reference_orbit.hpp"
#include "sk/leo/slots.hpp"

namespace sk::leo {

// arctan(dv_t_max/dv_n_min) + 2°, capped at 45° (Cavallari 2019 §5.2). InputError unless both
// are finite, dv_t_max ≥ 0 and dv_n_min > 0.
double mixed_gamma_max(double max_in_plane_dv, double min_out_of_plane_dv);

struct MixedSlotSettings {
  GlareCone cone;
  double gamma_max = max_mixed_tilt;            // rad, from mixed_gamma_max
  double sample_step_alpha = 3.0 * constants::deg;
  double split_threshold = 10.0 * constants::deg;
  double min_split_fraction = 1.0 / 3.0;
};

// What the glare rule needs at an instant: the satellite→Sun unit vector in ρTN and the eclipse.
struct GlareSample {
  Vec3d sun_rtn = Vec3d::UnitZ();
  bool eclipse = false;
};
using GlareGeometry = std::function<GlareSample(const Epoch&)>;

// The guidance orbit's geometry: the reference's osculating state (CIRF), the Sun (Meeus series,
// rotated GCRF → CIRF once per day: the precession–nutation change within a day is < 1e-6 rad) and
// the cylindrical Earth shadow.
GlareGeometry reference_glare_geometry(const ReferenceOrbit& reference, const Epoch& reference_epoch);

// The mixed slots of the out-of-plane slots (other types are ignored), chronological. The mean
// motion sets the 3°-of-α sampling step. InputError for settings out of range.
// (reference_glare_geometry keeps a reference to `reference`, which must outlive it.)
std::vector<ManeuverSlot> derive_mixed_slots(std::span<const ManeuverSlot> slots, double mean_motion,
                                             const GlareGeometry& geometry, const MixedSlotSettings& settings);

// Out-of-plane slots centred on every ascending and descending node of the reference in
// [t_begin, t_end] (s after the reference epoch), ±half_width_alpha of argument of latitude:
// stand-ins for CNES's out-of-plane slot files, which are not published (project choice).
std::vector<ManeuverSlot> node_slots(const ReferenceOrbit& reference, const Epoch& reference_epoch, double t_begin,
                                     double t_end, double half_width_alpha);

}  // namespace sk::leo
