#include "sk/sim/conjunction_pipeline.hpp"

#include <algorithm>
#include <cmath>

#include "sk/conjunction/encounter.hpp"
#include "sk/conjunction/probability2d.hpp"
#include "sk/conjunction/probability_hall3d.hpp"
#include "sk/conjunction/two_body.hpp"
#include "sk/core/error.hpp"
#include "sk/optim/golden_section.hpp"
#include "sk/orbit/local_frames.hpp"

namespace sk::sim::detail {

PredictionTrajectory::PredictionTrajectory(std::shared_ptr<const maneuver::TrajectoryPrediction> prediction,
                                           double bound_step_s)
    : prediction_(std::move(prediction)), bound_step_(bound_step_s) {
  if (!prediction_) throw InternalError("PredictionTrajectory: no prediction");
}

std::pair<double, double> PredictionTrajectory::radius_bounds(const Epoch& from, const Epoch& to) const {
  const Epoch a = std::max(from, start()), b = std::min(to, end());
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  const double span = b - a;
  const int n = std::max(1, static_cast<int>(std::ceil(span / bound_step_)));
  for (int k = 0; k <= n; ++k) {
    const double r = prediction_->state(a + span * k / n).head<3>().norm();
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  return {lo - conjunction::ephemeris_radius_margin_m, hi + conjunction::ephemeris_radius_margin_m};
}

namespace {

Mat6d rtn_block(const Vec6d& state) {
  const Mat3d r = orbit::rtn_rotation(state.head<3>(), state.tail<3>());  // inertial → RTN
  Mat6d j = Mat6d::Zero();
  j.topLeftCorner<3, 3>() = r;
  j.bottomRightCorner<3, 3>() = r;
  return j;
}

// An RTN covariance about `state` in the inertial axes.
Mat6d fleet_inertial_covariance(const Mat6d& rtn, const Vec6d& state) {
  const Mat6d j = rtn_block(state);
  const Mat6d c = j.transpose() * rtn * j;
  return 0.5 * (c + c.transpose());
}

// The encounter at TCA of a record whose approach and RTN covariances are filled in.
conjunction::ConjunctionGeometry tca_geometry(const ConjunctionRecord& r, double hard_body_radius) {
  conjunction::ConjunctionGeometry g;
  g.r_primary = r.approach.primary_state.head<3>();
  g.v_primary = r.approach.primary_state.tail<3>();
  g.r_secondary = r.approach.secondary_state.head<3>();
  g.v_secondary = r.approach.secondary_state.tail<3>();
  g.covariance_primary_rtn = r.satellite_covariance.rtn.topLeftCorner<3, 3>();
  g.covariance_secondary_rtn = r.object_covariance.rtn.topLeftCorner<3, 3>();
  g.hard_body_radius = hard_body_radius;
  return g;
}

}  // namespace

Mat6d propagate_covariance_rtn(const Mat6d& covariance_rtn_0, const Vec6d& state_0, const Epoch& epoch_0,
                               const Vec6d& state_t, const Epoch& t) {
  const double dt = t - epoch_0;
  Mat6d phi;
  for (int k = 0; k < 6; ++k) {
    const double h = k < 3 ? 1.0 : 1e-3;
    Vec6d plus = state_0, minus = state_0;
    plus(k) += h;
    minus(k) -= h;
    phi.col(k) = (conjunction::propagate_two_body(plus, dt) - conjunction::propagate_two_body(minus, dt)) / (2.0 * h);
  }
  const Mat6d to_rtn_0 = rtn_block(state_0);
  const Mat6d inertial_0 = to_rtn_0.transpose() * covariance_rtn_0 * to_rtn_0;
  const Mat6d inertial_t = phi * inertial_0 * phi.transpose();
  const Mat6d to_rtn_t = rtn_block(state_t);
  Mat6d c = to_rtn_t * inertial_t * to_rtn_t.transpose();
  return 0.5 * (c + c.transpose());
}

EncounterProbability encounter_probability(const conjunction::ConjunctionGeometry& g, const std::string& method) {
  const conjunction::ProjectedEncounter pe = conjunction::project_encounter(g);
  EncounterProbability out;
  out.warnings = pe.warnings;
  out.mahalanobis_sq = conjunction::mahalanobis_sq(pe.encounter);
  if (method == "foster") {
    out.pc = conjunction::pc_foster(pe.encounter);
  } else if (method == "chan") {
    out.pc = conjunction::pc_chan(pe.encounter);
  } else if (method == "alfano") {
    out.pc = conjunction::pc_alfano_2005(pe.encounter);
  } else if (method == "patera") {
    out.pc = conjunction::pc_patera(pe.encounter);
  } else {
    throw InternalError("conjunction pipeline: unknown method " + method);
  }
  if (!std::isfinite(out.pc)) throw NumericalError("conjunction pipeline: the " + method + " probability is not finite");
  out.pc = std::clamp(out.pc, 0.0, 1.0);
  return out;
}

std::vector<ConjunctionRecord> screen_prediction(const ConjunctionSettings& settings, const std::string& satellite,
                                                 const std::string& satellite_id, const Epoch& epoch,
                                                 std::shared_ptr<const maneuver::TrajectoryPrediction> prediction,
                                                 const Vec6d& estimate, const Mat6d& covariance_rtn) {
  conjunction::ScreeningObject primary;
  primary.name = satellite;
  primary.id = satellite_id;
  primary.trajectory = std::make_shared<PredictionTrajectory>(prediction);
  conjunction::ScreeningOptions options;
  options.start = std::max(epoch, prediction->begin());
  options.end = std::min(epoch + settings.look_ahead, prediction->end());
  options.volume = settings.volume;
  options.coarse_step_s = settings.coarse_step;
  options.fine_step_s = settings.fine_step;
  std::vector<ConjunctionRecord> out;
  if (!(options.end - options.start > settings.fine_step)) return out;

  // The objects known today, grouped by span: those covering the whole window in one screening,
  // each of the others over its own part of it.
  std::vector<std::size_t> whole;
  std::vector<std::size_t> partial;
  for (std::size_t k = 0; k < settings.catalogue.size(); ++k) {
    const conjunction::CatalogueObject& o = settings.catalogue[k];
    if (o.elements && tle_epoch(*o.elements) > epoch + 1e-6) continue;
    const conjunction::Trajectory& tr = *o.object.trajectory;
    if (tr.start() <= options.start && tr.end() >= options.end) {
      whole.push_back(k);
    } else if (std::min(tr.end(), options.end) - std::max(tr.start(), options.start) > settings.fine_step) {
      partial.push_back(k);
    }
  }
  auto assess = [&](const std::vector<std::size_t>& group, const conjunction::ScreeningOptions& o) {
    std::vector<conjunction::ScreeningObject> objects;
    objects.reserve(group.size());
    for (std::size_t k : group) objects.push_back(settings.catalogue[k].object);
    const conjunction::ScreeningResult result = conjunction::screen(primary, objects, o);
    for (const conjunction::CloseApproach& e : result.events) {
      const conjunction::CatalogueObject& obj = settings.catalogue[group[e.secondary]];
      ConjunctionRecord r;
      r.screened = epoch;
      r.approach = e;
      r.approach.secondary = group[e.secondary];
      r.satellite = satellite;
      r.satellite_id = satellite_id;
      r.object = {obj.object.name, obj.object.id, nullptr};
      r.object_source = obj.source;
      r.satellite_covariance.rtn = propagate_covariance_rtn(covariance_rtn, estimate, epoch, e.primary_state, e.tca);
      r.satellite_covariance.method = "CALCULATED";
      r.satellite_covariance.comment = "orbit-determination covariance of " + epoch.to_iso(TimeScale::UTC, 0) +
                                       " UTC propagated to TCA by the two-body state-transition matrix";
      r.object_covariance = obj.covariance(e.tca, e.secondary_state);
      r.screening = o;
      r.hard_body_radius = settings.hard_body_radius;
      r.method = settings.method;
      const conjunction::ConjunctionGeometry g = tca_geometry(r, settings.hard_body_radius);
      const EncounterProbability p = encounter_probability(g, settings.method);
      r.pc = p.pc;
      r.mahalanobis_sq = p.mahalanobis_sq;
      r.above_threshold = p.pc > settings.pc_threshold;
      r.action = "none";
      out.push_back(std::move(r));
    }
  };
  if (!whole.empty()) assess(whole, options);
  for (std::size_t k : partial) {
    const conjunction::Trajectory& tr = *settings.catalogue[k].object.trajectory;
    conjunction::ScreeningOptions o = options;
    o.start = std::max(tr.start(), options.start);
    o.end = std::min(tr.end(), options.end);
    assess({k}, o);
  }
  std::sort(out.begin(), out.end(), [](const ConjunctionRecord& a, const ConjunctionRecord& b) {
    return a.approach.tca < b.approach.tca;
  });
  return out;
}

// Issue #17 item 4
std::vector<ConjunctionRecord> screen_fleet_pair(const ConjunctionSettings& settings, const Epoch& epoch,
                                                 const FleetMember& a, int index_b, const FleetMember& b) {
  std::vector<ConjunctionRecord> out;
  if (!(settings.fleet_screening_distance > 0.0) || !a.prediction || !b.prediction) return out;
  conjunction::ScreeningObject primary{a.name, a.id, std::make_shared<PredictionTrajectory>(a.prediction)};
  conjunction::ScreeningObject secondary{b.name, b.id, std::make_shared<PredictionTrajectory>(b.prediction)};
  conjunction::ScreeningOptions options;
  options.start = std::max({epoch, a.prediction->begin(), b.prediction->begin()});
  options.end = std::min({epoch + settings.look_ahead, a.prediction->end(), b.prediction->end()});
  options.volume.shape = conjunction::VolumeShape::ellipsoid;
  options.volume.radial_m = options.volume.in_track_m = options.volume.cross_track_m = settings.fleet_screening_distance;
  options.coarse_step_s = settings.coarse_step;
  options.fine_step_s = settings.fine_step;
  if (!(options.end - options.start > settings.fine_step)) return out;
  const conjunction::ScreeningResult result = conjunction::screen(primary, {secondary}, options);
  for (const conjunction::CloseApproach& e : result.events) {
    ConjunctionRecord r;
    r.screened = epoch;
    r.approach = e;
    r.approach.secondary = 0;
    r.satellite = a.name;
    r.satellite_id = a.id;
    r.object = {b.name, b.id, nullptr};
    r.object_source = "fleet";
    r.fleet_satellite = index_b;
    auto covariance = [](const FleetMember& m, const Vec6d& state, const Epoch& tca) {
      conjunction::ObjectCovariance c;
      c.rtn = propagate_covariance_rtn(m.covariance_rtn, m.estimate, m.epoch, state, tca);
      c.method = "CALCULATED";
      c.comment = "orbit-determination covariance of " + m.epoch.to_iso(TimeScale::UTC, 0) +
                  " UTC propagated to TCA by the two-body state-transition matrix";
      return c;
    };
    r.satellite_covariance = covariance(a, e.primary_state, e.tca);
    r.object_covariance = covariance(b, e.secondary_state, e.tca);
    r.screening = options;
    r.hard_body_radius = settings.hard_body_radius;
    r.method = "hall3d";
    const conjunction::ConjunctionGeometry g = tca_geometry(r, settings.hard_body_radius);
    r.mahalanobis_sq = conjunction::mahalanobis_sq(conjunction::project_encounter(g).encounter);
    const conjunction::ObjectState pa{e.primary_state, fleet_inertial_covariance(r.satellite_covariance.rtn, e.primary_state)};
    const conjunction::ObjectState pb{e.secondary_state, fleet_inertial_covariance(r.object_covariance.rtn, e.secondary_state)};
    const conjunction::Hall3dResult h = conjunction::pc_hall_3d(pa, pb, settings.hard_body_radius);
    if (!std::isfinite(h.nc)) throw NumericalError("fleet screening: the Hall 3D-Nc of " + a.name + " and " + b.name + " is not finite");
    r.pc = std::clamp(h.nc, 0.0, 1.0);
    r.above_threshold = r.pc > settings.pc_threshold;
    r.action = r.above_threshold ? "above threshold: fleet pair, reported; no avoidance designed" : "none";
    if (h.span_limited_by_period) r.action += " (hall3d: the rate had not decayed within half an orbital period)";
    if (!h.converged) r.action += " (hall3d: the quadrature did not reach its tolerance)";
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace sk::sim::detail

namespace sk::sim::detail {

bool truth_closest_approach(const propagate::SampledState& start, const maneuver::Predictor& predictor,
                            const std::vector<maneuver::Burn>& executed, const conjunction::Trajectory& object,
                            const Epoch& tca, double window_s, double& miss_distance, Epoch& when) {
  const Epoch from = tca - window_s, to = tca + window_s;
  if (object.start() > from || object.end() < to || start.epoch > from + 1e-6) return false;
  // The burns still to come from `start` on (one under way there: its remainder).
  const std::vector<maneuver::Burn> burns = maneuver::burns_remaining(executed, start.epoch, to);
  const auto truth = predictor.predict(start.epoch, start.state, start.mass, to + 1.0, burns);
  auto range = [&](double dt) {
    const Epoch t = tca + dt;
    return (truth->state(t).head<3>() - object.state(t).head<3>()).norm();
  };
  double best = 0.0, best_range = range(0.0);
  const int n = static_cast<int>(std::ceil(window_s));
  for (int k = -n; k <= n; ++k) {
    const double dt = std::clamp(static_cast<double>(k), -window_s, window_s);
    if (const double d = range(dt); d < best_range) {
      best_range = d;
      best = dt;
    }
  }
  // Golden section on [best − 1, best + 1].
  const optim::GoldenSectionMinimum m = optim::golden_section_minimum(
      range, std::max(best - 1.0, -window_s), std::min(best + 1.0, window_s), 1e-3);
  const double x = m.x;
  miss_distance = std::min(range(x), best_range);
  when = tca + (range(x) <= best_range ? x : best);
  return true;
}

}  // namespace sk::sim::detail
