#include "sk/conjunction/screening.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/orbit/local_frames.hpp"
#include "sk/propagate/events.hpp"

namespace sk::conjunction {
namespace {

struct Sample {
  double t = 0.0;  // s after options.start
  Vec6d p, s;      // primary, secondary
};

// Step of the central difference of the range (see range_rate_from_positions): its truncation error
// ρ⃛δ²/6 is below 1e-6 m/s for the relative jerks near an approach (≈ n²·|ρ̇| ≤ 1e-2 m/s³ in LEO).
constexpr double difference_step_s = 0.01;
double range(const Vec6d& p, const Vec6d& s) { return (s.head<3>() - p.head<3>()).norm(); }
double relative_speed(const Vec6d& p, const Vec6d& s) { return (s.tail<3>() - p.tail<3>()).norm(); }

struct PairScreen {
  const Trajectory& primary;
  const Trajectory& secondary;
  const ScreeningOptions& o;
  double bound_radius;       // D
  double acceleration_bound;  // A
  std::size_t index;
  ScreeningStatistics& stats;
  std::vector<CloseApproach>& events;
  bool candidates = false;

  // ρ·ρ̇ with ρ̇ the central difference of the positions over ±difference_step_s: the time of the
  // range minimum as the positions give it. SGP4's velocity is not the exact derivative of its
  // position (its short-period terms are differentiated approximately); in a slow encounter
  // (3 m/s, 1 km) the root of ρ·(v_s − v_p) is 0.15 s away from the range minimum.
  double range_rate_from_positions(double t) {
    stats.state_evaluations += 3;
    const Epoch e = o.start + t;
    const Vec3d rho = secondary.state(e).head<3>() - primary.state(e).head<3>();
    // One-sided at the span's ends (a dense ephemeris ends there).
    const double t1 = std::min(t + difference_step_s, o.end - o.start), t0 = std::max(t - difference_step_s, 0.0);
    const Vec3d rho1 = secondary.state(o.start + t1).head<3>() - primary.state(o.start + t1).head<3>();
    const Vec3d rho0 = secondary.state(o.start + t0).head<3>() - primary.state(o.start + t0).head<3>();
    return rho.dot(rho1 - rho0) / (t1 - t0);
  }

  Sample sample(double t) {
    ++stats.state_evaluations;
    const Epoch e = o.start + t;
    return {t, primary.state(e), secondary.state(e)};
  }

  void interval(const Sample& a, const Sample& b, bool coarse) {
    const double h = b.t - a.t;
    const double v = std::max(relative_speed(a.p, a.s), relative_speed(b.p, b.s)) + acceleration_bound * h / 2.0;
    const double lower = (range(a.p, a.s) + range(b.p, b.s) - v * h) / 2.0;
    if (lower > bound_radius) return;
    if (coarse) ++stats.coarse_intervals_kept;
    if (h > o.fine_step_s) {
      const Sample m = sample(a.t + h / 2.0);
      interval(a, m, false);
      interval(m, b, false);
      return;
    }
    ++stats.fine_intervals;
    candidates = true;
    const auto g = [&](double t) { return range_rate_from_positions(t); };
    const double ga = g(a.t), gb = g(b.t);
    if (!(ga < 0.0 && gb >= 0.0)) return;
    ++stats.root_finds;
    const double t = gb == 0.0 ? b.t : propagate::find_root_brent(g, a.t, b.t, ga, gb, o.tca_tolerance_s / 2.0);
    CloseApproach c;
    c.secondary = index;
    c.tca = o.start + t;
    c.primary_state = primary.state(c.tca);
    c.secondary_state = secondary.state(c.tca);
    const Vec3d rho = c.secondary_state.head<3>() - c.primary_state.head<3>();
    c.miss_rtn_m = orbit::rtn_rotation(c.primary_state.head<3>(), c.primary_state.tail<3>()) * rho;
    c.miss_distance_m = rho.norm();
    c.relative_speed_mps = relative_speed(c.primary_state, c.secondary_state);
    if (o.volume.contains(c.miss_rtn_m)) events.push_back(c);
  }
};

// The smallest radius used in the acceleration bound: a decayed or hyperbolic bound is clipped to
// 0.9 Earth radii (SGP4 stops at one).
double clip_radius(double r) { return std::max(r, 0.9 * constants::earth_radius); }

}  // namespace

bool ScreeningVolume::contains(const Vec3d& m) const {
  if (shape == VolumeShape::box)
    return std::abs(m.x()) <= radial_m && std::abs(m.y()) <= in_track_m && std::abs(m.z()) <= cross_track_m;
  const double x = m.x() / radial_m, y = m.y() / in_track_m, z = m.z() / cross_track_m;
  return x * x + y * y + z * z <= 1.0;
}

double ScreeningVolume::bounding_radius() const {
  if (shape == VolumeShape::box) return std::sqrt(radial_m * radial_m + in_track_m * in_track_m + cross_track_m * cross_track_m);
  return std::max({radial_m, in_track_m, cross_track_m});
}

void check_screening_options(const ScreeningOptions& o) {
  const double span = o.end - o.start;
  if (!(span > 0.0)) throw InputError("screening: the span must end after it starts");
  if (!(o.coarse_step_s > 0.0 && std::isfinite(o.coarse_step_s)))
    throw InputError("screening: the coarse step must be a positive number of seconds");
  if (!(o.fine_step_s > 0.0 && o.fine_step_s <= o.coarse_step_s))
    throw InputError("screening: the fine step must be positive and at most the coarse step");
  if (!(o.tca_tolerance_s > 0.0 && o.tca_tolerance_s < o.fine_step_s))
    throw InputError("screening: the TCA tolerance must be positive and below the fine step");
  for (double x : {o.volume.radial_m, o.volume.in_track_m, o.volume.cross_track_m})
    if (!(x > 0.0 && std::isfinite(x) && x <= 1e8))
      throw InputError("screening: each screening volume size must be positive and at most 1e8 m");
}

ScreeningResult screen(const ScreeningObject& primary, const std::vector<ScreeningObject>& catalogue,
                       const ScreeningOptions& o) {
  check_screening_options(o);
  if (!primary.trajectory) throw InputError("screening: no primary trajectory");
  ScreeningResult result;
  ScreeningStatistics& stats = result.statistics;
  stats.objects = catalogue.size();
  const double span = o.end - o.start;
  const double d = o.volume.bounding_radius();
  const auto [p_lo, p_hi] = primary.trajectory->radius_bounds(o.start, o.end);

  // The grid, shared by every pair: n intervals of at most the coarse step.
  const int n = std::max(1, static_cast<int>(std::ceil(span / o.coarse_step_s - 1e-9)));
  std::vector<double> grid(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) grid[static_cast<std::size_t>(k)] = span * k / n;
  std::vector<Vec6d> primary_grid;
  primary_grid.reserve(grid.size());
  for (double t : grid) primary_grid.push_back(primary.trajectory->state(o.start + t));

  for (std::size_t i = 0; i < catalogue.size(); ++i) {
    const ScreeningObject& obj = catalogue[i];
    if (!obj.trajectory) throw InputError("screening: catalogue object " + obj.name + " has no trajectory");
    const auto [s_lo, s_hi] = obj.trajectory->radius_bounds(o.start, o.end);
    if (o.apogee_perigee_filter && (std::max(p_lo, s_lo) - std::min(p_hi, s_hi) > d)) {
      if (o.progress) o.progress(static_cast<double>(i + 1) / static_cast<double>(catalogue.size()));  // report (issue #18)
      continue;
    }
    ++stats.passed_apogee_perigee;
    const double mu = constants::gm_earth;
    const double a_bound = 1.01 * (mu / std::pow(clip_radius(p_lo), 2) + mu / std::pow(clip_radius(s_lo), 2));
    PairScreen pair{*primary.trajectory, *obj.trajectory, o, d, a_bound, i, stats, result.events};
    Sample previous{grid[0], primary_grid[0], obj.trajectory->state(o.start)};
    ++stats.state_evaluations;
    for (std::size_t k = 1; k < grid.size(); ++k) {
      ++stats.state_evaluations;
      Sample next{grid[k], primary_grid[k], obj.trajectory->state(o.start + grid[k])};
      ++stats.coarse_intervals;
      pair.interval(previous, next, true);
      previous = next;
    }
    if (pair.candidates) ++stats.pairs_with_candidates;
    if (o.progress) o.progress(static_cast<double>(i + 1) / static_cast<double>(catalogue.size()));  // report (issue #18)
  }
  std::sort(result.events.begin(), result.events.end(),
            [](const CloseApproach& a, const CloseApproach& b) { return a.tca < b.tca; });
  return result;
}

}  // namespace sk::conjunction
