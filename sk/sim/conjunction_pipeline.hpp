// The conjunction pipeline of the closed loop (issue #17 part 4; scenario section [conjunctions],
// sk/sim/scenario.hpp ConjunctionSettings): at each planning epoch, the satellite's predicted
// trajectory — its orbit-determination estimate and the burns just planned, propagated with the
// planning force model — is screened over the look-ahead against the catalogue
// (sk/conjunction/screening); each close approach is assessed from what the operator knows that day:
//  - the satellite's covariance at TCA: its orbit-determination covariance (RTN, at the planning
//    epoch) propagated to TCA with the two-body state-transition matrix of the estimate (central
//    differences of sk/conjunction/two_body, ±1 m and ±1 mm/s); two-body motion carries the in-track
//    growth from the semi-major-axis uncertainty that dominates over days, and the perturbations it
//    leaves out change the covariance by far less than its own uncertainty;
//  - the object's covariance: its element set's default model or its ephemeris's covariance
//    (sk/conjunction/catalogue.hpp);
//  - the 2D probability of the combined covariance in the encounter plane (Foster 1992 by default;
//    Chan 1997, Alfano 2005, Patera 2001 selectable; sk/conjunction/probability2d), with the
//    combined hard-body radius of the settings.
// An element set whose epoch lies after the planning epoch is not yet known to the operator and is
// left out of that screening (house rule 5: a planner sees only what is known on the planning day).
// Internal to sk/sim.
#pragma once

#include <string>
#include <vector>

#include "sk/conjunction/catalogue.hpp"
#include "sk/conjunction/encounter.hpp"
#include "sk/conjunction/screening.hpp"
#include "sk/maneuver/planner.hpp"
#include "sk/propagate/propagator.hpp"
#include "sk/sim/results.hpp"
#include "sk/sim/scenario.hpp"

namespace sk::sim::detail {

// A maneuver::TrajectoryPrediction as a screening trajectory: radius bounds from samples of the
// prediction every bound_step_s, widened by conjunction::ephemeris_radius_margin_m.
class PredictionTrajectory final : public conjunction::Trajectory {
 public:
  explicit PredictionTrajectory(std::shared_ptr<const maneuver::TrajectoryPrediction> prediction,
                                double bound_step_s = 300.0);
  Vec6d state(const Epoch& t) const override { return prediction_->state(t); }
  Epoch start() const override { return prediction_->begin(); }
  Epoch end() const override { return prediction_->end(); }
  std::pair<double, double> radius_bounds(const Epoch& from, const Epoch& to) const override;

 private:
  std::shared_ptr<const maneuver::TrajectoryPrediction> prediction_;
  double bound_step_;
};

// The satellite's covariance at `t`: `covariance_rtn_0` (RTN at `epoch_0`, about `state_0`)
// propagated by the two-body state-transition matrix, returned in the RTN axes of `state_t`.
Mat6d propagate_covariance_rtn(const Mat6d& covariance_rtn_0, const Vec6d& state_0, const Epoch& epoch_0,
                               const Vec6d& state_t, const Epoch& t);

// The 2D probability by `method` (foster, chan, alfano, patera) and the squared Mahalanobis
// distance of the encounter.
struct EncounterProbability {
  double pc = 0.0;
  double mahalanobis_sq = 0.0;
  std::vector<std::string> warnings;  // covariance repairs
};
EncounterProbability encounter_probability(const conjunction::ConjunctionGeometry& geometry, const std::string& method);

// Screens and assesses one satellite's prediction over [epoch, epoch + look_ahead] (clipped to the
// prediction and, per object, to its trajectory's span).
std::vector<ConjunctionRecord> screen_prediction(const ConjunctionSettings& settings, const std::string& satellite,
                                                 const std::string& satellite_id, const Epoch& epoch,
                                                 std::shared_ptr<const maneuver::TrajectoryPrediction> prediction,
                                                 const Vec6d& estimate, const Mat6d& covariance_rtn);

// Issue #17 item 4: fleet members screened against each other.
// A satellite of the fleet as its last screening saw it: the prediction screened then (estimate,
// planned burns and pending avoidances, planning force model), the estimate and its covariance.
struct FleetMember {
  std::string name, id;
  Epoch epoch;  // its last screening (planning epoch)
  std::shared_ptr<const maneuver::TrajectoryPrediction> prediction;
  Vec6d estimate = Vec6d::Zero();
  Mat6d covariance_rtn = Mat6d::Zero();  // at `epoch`
};

// The pair (a, b) over [epoch, epoch + look_ahead] (clipped to both predictions): the catalogue
// screening (sk/conjunction/screening: its conservative time sieve and TCA by root finding on the
// range rate) with a sphere of settings.fleet_screening_distance as the volume — the prefilter that
// keeps a collocated pair, which sits inside the catalogue volume most of the time, from being
// assessed at every close pass of its separation design — then each approach inside it assessed by
// Hall's 3D-Nc method (Hall 2021; sk/conjunction/probability_hall3d) with both satellites'
// orbit-determination covariances propagated to TCA (propagate_covariance_rtn). Records are a's,
// with b as the object (object_source "fleet", fleet_satellite = index_b, method "hall3d"), and
// pc = min(Nc, 1).
std::vector<ConjunctionRecord> screen_fleet_pair(const ConjunctionSettings& settings, const Epoch& epoch,
                                                 const FleetMember& a, int index_b, const FleetMember& b);

}  // namespace sk::sim::detail

namespace sk::sim::detail {

// The truth's closest approach to `object` within ±window_s of `tca`: from `start`, an exact truth
// state at or before tca − window_s (a metric sample of the truth run, or its state at the start of
// the advance), propagated with the planning force model and the burns the truth executed (the
// truth's own force model differs from it only by the SRP modelling error, < 2e-8 m/s² in GEO: < 1 cm
// over the ≤ 600 s + window of this propagation); the range sampled every second and its minimum
// refined by golden-section search to 1 ms. False when the object's trajectory does not cover the
// search.
bool truth_closest_approach(const propagate::SampledState& start, const maneuver::Predictor& predictor,
                            const std::vector<maneuver::Burn>& executed, const conjunction::Trajectory& object,
                            const Epoch& tca, double window_s, double& miss_distance, Epoch& when);

}  // namespace sk::sim::detail
