// Conjunction screening: every close approach of a primary trajectory with the objects of a
// catalogue over a span, inside a screening volume in the primary's RTN frame. Three stages,
// each conservative (it never drops a pair or an interval that can hold an approach inside the
// volume):
//  1. apogee/perigee filter (Hoots, Crawford and Roehrich 1984, "An analytic method to determine
//     future close approaches between satellites", Celest. Mech. 33, §2): a pair whose radius
//     ranges, widened by the volume's bounding radius D, do not overlap can never come within D;
//  2. time filter: a sieve over a coarse grid (step h₀) refined by bisection: on [a, b] the range
//     d(t) = |r_s − r_p| satisfies d(t) ≥ d(a) − V(t − a) and d(t) ≥ d(b) − V(b − t), with V a bound
//     on the relative speed over the interval (the larger end-point relative speed plus A·(b − a)/2,
//     A a bound on the relative acceleration: 1.01·(μ/r²_p,min + μ/r²_s,min), point mass plus 1 % for
//     J2 and the smaller forces). So min d ≥ (d(a) + d(b) − V(b − a))/2; an interval whose bound
//     exceeds D is dropped, the others are halved until they are shorter than the fine step;
//  3. TCA: a minimum of the range is a root of the range rate, i.e. of g(t) = ρ·ρ̇ (ρ = r_s − r_p)
//     going from negative to non-negative; on each fine interval where g changes sign so, Brent's
//     method (Brent 1973) on the trajectories' dense output finds it to tca_tolerance_s. ρ̇ is the
//     central difference of the positions over ±0.01 s, not the trajectories' velocities: SGP4's
//     velocity is not the exact derivative of its position, which moves the root by 0.15 s in a
//     3 m/s encounter.
// The orbit-path (geometric) filter of Hoots et al. 1984 is not implemented: the sieve alone gives
// the figures of bench/screening.cpp (docs/PERFORMANCE.md).
// A minimum inside a fine interval that is not the only extremum of g there (two approaches closer
// than the fine step, e.g. 20 s) would be missed; the default step is far below the shortest period
// of relative motion (half an orbit, ≈ 45 min in LEO). Impulsive velocity changes in a dense
// ephemeris break the speed bound within one interval; the fine step bounds what is missed then.
#pragma once

#include <functional>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "sk/conjunction/trajectory.hpp"
#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"

namespace sk::conjunction {

enum class VolumeShape { ellipsoid, box };

// Semi-axes (ellipsoid) or half-widths (box) along the primary's R, T and N axes, m.
struct ScreeningVolume {
  VolumeShape shape = VolumeShape::ellipsoid;
  double radial_m = 2e3;
  double in_track_m = 25e3;
  double cross_track_m = 25e3;
  bool contains(const Vec3d& miss_rtn) const;
  // The radius of the smallest sphere about the primary that holds the volume.
  double bounding_radius() const;
};

struct ScreeningObject {
  std::string name;
  std::string id;  // catalogue number or designator
  std::shared_ptr<const Trajectory> trajectory;
};

struct ScreeningOptions {
  Epoch start, end;
  ScreeningVolume volume;
  double coarse_step_s = 600.0;
  double fine_step_s = 20.0;
  double tca_tolerance_s = 1e-6;
  bool apogee_perigee_filter = true;
  // report (issue #18): called with the fraction of the catalogue screened (0 … 1), for a progress bar.
  std::function<void(double)> progress;
};

struct CloseApproach {
  std::size_t secondary = 0;  // index in the catalogue
  Epoch tca;
  Vec6d primary_state = Vec6d::Zero();    // GCRF at TCA
  Vec6d secondary_state = Vec6d::Zero();  // GCRF at TCA
  Vec3d miss_rtn_m = Vec3d::Zero();       // r_s − r_p in the primary's RTN axes
  double miss_distance_m = 0.0;
  double relative_speed_mps = 0.0;
};

struct ScreeningStatistics {
  std::size_t objects = 0;
  std::size_t passed_apogee_perigee = 0;  // pairs left after stage 1
  std::size_t pairs_with_candidates = 0;  // pairs with at least one fine interval after stage 2
  std::size_t coarse_intervals = 0;       // examined over all pairs
  std::size_t coarse_intervals_kept = 0;  // not dropped at the coarse level
  std::size_t fine_intervals = 0;         // reaching the fine step
  std::size_t root_finds = 0;
  std::size_t state_evaluations = 0;      // secondary states computed
};

struct ScreeningResult {
  std::vector<CloseApproach> events;  // inside the volume, by TCA
  ScreeningStatistics statistics;
};

// Checks the options (span, steps, volume positive and finite) and screens. Throws InputError on a
// bad option, Error when a trajectory does not cover the span or fails (SGP4 decay, ...).
ScreeningResult screen(const ScreeningObject& primary, const std::vector<ScreeningObject>& catalogue,
                       const ScreeningOptions& options);

void check_screening_options(const ScreeningOptions& options);

}  // namespace sk::conjunction
