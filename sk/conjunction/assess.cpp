#include "sk/conjunction/assess.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "sk/conjunction/probability2d.hpp"
#include "sk/conjunction/collision_rate.hpp"
#include "sk/conjunction/probability3d.hpp"
#include "sk/conjunction/two_body.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/core/input_file.hpp"

namespace sk::conjunction {
namespace {

bool earth_fixed(const std::string& frame) { return is_earth_fixed_frame(frame); }

// The first NaN entry of the position block (lower triangle), for a message naming key and line.
const CdmField* first_nan_position_entry(const CdmObject& o) {
  static const char* keys[6] = {"CR_R", "CT_R", "CT_T", "CN_R", "CN_T", "CN_N"};
  for (const char* k : keys) {
    const CdmField* f = o.covariance.find(k);
    if (f && !(std::abs(std::strtod(f->value.c_str(), nullptr)) < HUGE_VAL)) return f;
  }
  return nullptr;
}

// The computed method that corresponds to the message's COLLISION_PROBABILITY_METHOD (the CCSDS
// SANA names: FOSTER-1992, CHAN-1997, ALFANO-2005, PATERA-2001, ALFRIEND-1999, MAXIMUM, …).
std::string method_of_message(const std::string& cdm_method) {
  std::string m;
  for (char c : cdm_method) m += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (m.rfind("FOSTER", 0) == 0) return "foster";
  if (m.rfind("CHAN", 0) == 0) return "chan";
  if (m.rfind("ALFANO", 0) == 0) return "alfano";
  if (m.rfind("PATERA", 0) == 0) return "patera";
  if (m.rfind("ALFRIEND", 0) == 0) return "alfriend";
  if (m.rfind("MAX", 0) == 0) return "max";
  if (m.rfind("HALL", 0) == 0) return "hall3d";
  if (m.rfind("SDMC", 0) == 0) return "sdmc";
  if (m.rfind("MONTE", 0) == 0 || m.rfind("MC", 0) == 0) return "montecarlo";
  return "";
}

}  // namespace

ObjectState cdm_object_state(const Cdm& cdm, int n, std::vector<std::string>& warnings, bool* repaired) {
  const CdmObject& o = cdm.objects[n];
  const std::string who = n == 0 ? "OBJECT1" : "OBJECT2";
  if (!o.state_km.allFinite()) throw InputError(cdm.source, o.line, "X", who + " state vector contains NaN");
  const Eigen::Matrix<double, 6, 6> c = o.covariance_rtn.topLeftCorner<6, 6>();
  if (!c.topLeftCorner<3, 3>().allFinite()) {
    const CdmField* f = first_nan_position_entry(o);
    throw InputError(cdm.source, f ? f->line : o.line, f ? f->keyword : "CR_R",
                     who + " position covariance entry is NaN: the 2D probability needs the position block");
  }
  ObjectState s;
  s.state = encounter_state_si(o);
  // A NaN velocity block (allowed by the reader) is treated as unknown: zero velocity uncertainty.
  Mat6d c6 = c;
  if (!c6.allFinite()) {
    c6.bottomRows<3>().setZero();
    c6.rightCols<3>().setZero();
  }
  // Real 6×6 CDM covariances are often slightly indefinite; the Monte Carlo needs a square root.
  const RepairedCovariance rc = repair_covariance(c6, 1e-12);
  if (repaired) *repaired = rc.repaired;
  if (rc.repaired) {
    warnings.push_back(fmt::format("{} 6x6 covariance not positive definite (smallest eigenvalue "
                                   "{:.3g}); eigenvalues clipped",
                                   who, rc.smallest_eigenvalue));
  }
  s.covariance = covariance_rtn_to_inertial(Mat6d(rc.matrix), s.state.head<3>(), s.state.tail<3>());
  return s;
}


const std::vector<std::string>& known_methods() {
  static const std::vector<std::string> m = {"foster", "chan",       "alfano",    "alfano_strips", "patera",
                                             "alfriend", "max",      "max_scaled", "coppola3d",    "montecarlo",
                                             "hall3d",   "sdmc"};
  return m;
}

void check_options(const AssessmentOptions& o) {
  if (o.methods.empty()) throw InputError("no probability method given (choose from " + method_list() + ")");
  for (const std::string& m : o.methods) {
    if (std::find(known_methods().begin(), known_methods().end(), m) == known_methods().end()) {
      throw InputError("unknown method '" + printable(m, 40) + "' (" + method_list() + ")");
    }
  }
  if (o.hard_body_radius_m && !(*o.hard_body_radius_m > 0.0 && *o.hard_body_radius_m <= max_hard_body_radius_m)) {
    throw InputError(fmt::format("hard-body radius {} m: give a positive length of at most {:g} m", *o.hard_body_radius_m,
                                 max_hard_body_radius_m));
  }
  if (o.chan_terms < 1 || o.chan_terms > 1000) {
    throw InputError(fmt::format("{} terms of Chan's series: give 1 to 1000", o.chan_terms));
  }
  if (o.monte_carlo_samples < 1 || o.monte_carlo_samples > max_monte_carlo_samples) {
    throw InputError(fmt::format("{} Monte Carlo samples: give 1 to {}", o.monte_carlo_samples, max_monte_carlo_samples));
  }
  if (o.sdmc_max_samples < 1 || o.sdmc_max_samples > sdmc_max_samples) {
    throw InputError(fmt::format("{} SDMC samples: give 1 to {}", o.sdmc_max_samples, sdmc_max_samples));
  }
  if (!(o.sdmc_rel_accuracy >= 0.0 && o.sdmc_rel_accuracy < 1.0)) {
    throw InputError(fmt::format("SDMC relative accuracy {}: give a number in [0, 1)", o.sdmc_rel_accuracy));
  }
}

std::string method_list() {
  std::string s;
  for (const std::string& m : known_methods()) s += (s.empty() ? "" : ", ") + m;
  return s;
}

static void check_probabilities(Assessment& a, const Cdm& cdm) {
  for (auto& [method, pc] : a.pc) {
    if (std::isnan(pc)) {
      throw NumericalError(fmt::format("{}: the {} probability is NaN", cdm.source, method));
    }
    if (pc > 1.0) {
      // Every method estimates a probability; above 1 is the approximation's own failure (max: its
      // bound HBR²/(e·σx·σy) is then void; chan, alfriend: series or small-HBR approximations).
      a.warnings.push_back(fmt::format(
          "{}: value {:.3g} exceeds 1 (the method's approximation fails for this HBR and covariance); "
          "reported as 1",
          method, pc));
      a.clamped.push_back(method);
      pc = 1.0;
    } else if (pc < 0.0) {
      a.warnings.push_back(fmt::format("{}: value {:.3g} below 0 (rounding); reported as 0", method, pc));
      a.clamped.push_back(method);
      pc = 0.0;
    }
  }
  // Message against computation. A factor of 10 is far beyond the differences of the 2D methods
  // between themselves on a short-term encounter (< 1 % on the Dani 2022 data set, Dani 2022 Table
  // 4.2) and beyond the usual HBR conventions (a factor 2 in radius is 4 in Pc): above it, the
  // message and this assessment do not describe the same encounter (HBR, covariance scaling or
  // frame differ).
  if (!a.cdm_pc || a.pc.empty()) return;
  std::string method = method_of_message(a.cdm_pc_method);
  if (!a.pc.count(method)) method = a.pc.count("foster") ? "foster" : a.pc.begin()->first;
  const double computed = a.pc.at(method), stated = *a.cdm_pc;
  const double ratio = std::max(computed, stated) / std::min(computed, stated);
  if (!(ratio <= pc_consistency_factor)) {  // also when one of them is 0
    a.warnings.push_back(fmt::format(
        "COLLISION_PROBABILITY {:.3e} in the message differs from the computed {} {:.3e} by more than a "
        "factor {:g}: check the hard-body radius ({}, {:g} m), the covariance and the frame",
        stated, method, computed, pc_consistency_factor, a.hard_body_radius_source, a.hard_body_radius_m));
  }
}

ShortTermCheck short_term_check(const ObjectState& primary, const ObjectState& secondary,
                                const Encounter2D& encounter) {
  ShortTermCheck out;
  const Vec3d dr0 = primary.state.head<3>() - secondary.state.head<3>();
  const Vec3d dv0 = primary.state.tail<3>() - secondary.state.tail<3>();
  const double speed = dv0.norm();
  const Vec3d u = dv0 / speed;
  const Mat3d c = primary.covariance.topLeftCorner<3, 3>() + secondary.covariance.topLeftCorner<3, 3>();
  const double sigma_along = std::sqrt(std::max(0.0, u.dot(c * u)));
  const double half = (5.0 * sigma_along + encounter.hard_body_radius) / speed;
  out.encounter_duration_s = 2.0 * half;
  const double one_sigma_crossing = (sigma_along + encounter.hard_body_radius) / speed;
  Eigen::SelfAdjointEigenSolver<Mat2d> eig(encounter.covariance);
  out.smallest_scale_m = std::min(encounter.hard_body_radius, std::sqrt(std::max(0.0, eig.eigenvalues()(0))));
  // Departure of the two-body relative motion from the straight line, sampled over the encounter.
  for (int i = -8; i <= 8; ++i) {
    const double t = half * i / 8.0;
    const Vec6d p = propagate_two_body(primary.state, t);
    const Vec6d s = propagate_two_body(secondary.state, t);
    const Vec3d dr = p.head<3>() - s.head<3>();
    out.path_curvature_m = std::max(out.path_curvature_m, (dr - (dr0 + dv0 * t)).norm());
  }
  // Velocity uncertainty moves the miss vector in the encounter plane by σ_v·t; measured over the
  // 1σ crossing time, the time over which most of the probability is collected.
  const Mat3d cv = primary.covariance.bottomRightCorner<3, 3>() + secondary.covariance.bottomRightCorner<3, 3>();
  const EncounterFrame frame = encounter_frame(primary.state.head<3>(), primary.state.tail<3>(),
                                               secondary.state.tail<3>());
  const Mat2d cv_plane = frame.projection() * cv * frame.projection().transpose();
  Eigen::SelfAdjointEigenSolver<Mat2d> evp(cv_plane);
  out.velocity_spread_m = std::sqrt(std::max(0.0, evp.eigenvalues()(1))) * one_sigma_crossing;
  // [D] project choice: the 2D result is not trusted when either effect reaches 10 % of the
  // smallest length of the problem (HBR or encounter-plane σ).
  out.holds = out.path_curvature_m <= 0.1 * out.smallest_scale_m &&
              out.velocity_spread_m <= 0.1 * out.smallest_scale_m;
  return out;
}

Assessment assess(const Cdm& cdm, const AssessmentOptions& options) {
  Assessment a;
  a.source = cdm.source;
  a.tca = cdm.tca_text();
  a.primary = cdm.objects[0].name();
  a.secondary = cdm.objects[1].name();
  a.cdm_pc = cdm.collision_probability;
  a.cdm_pc_method = cdm.collision_probability_method();
  if (cdm.objects[0].ref_frame() != cdm.objects[1].ref_frame()) {
    const CdmField* f = cdm.objects[1].metadata.find("REF_FRAME");
    throw InputError(cdm.source, f ? f->line : cdm.objects[1].line, "REF_FRAME",
                     "OBJECT2's frame " + printable(cdm.objects[1].ref_frame(), 40) + " differs from OBJECT1's " +
                         printable(cdm.objects[0].ref_frame(), 40));
  }
  check_options(options);
  if (options.hard_body_radius_m) {
    a.hard_body_radius_m = *options.hard_body_radius_m;
    a.hard_body_radius_source = "command line";
  } else if (cdm.hard_body_radius_m) {
    a.hard_body_radius_m = *cdm.hard_body_radius_m;
    a.hard_body_radius_source = "COMMENT HBR";
  } else if (cdm.objects[0].area_pc_m2() && cdm.objects[1].area_pc_m2()) {
    // Each object a sphere of the same cross-section as AREA_PC.
    a.hard_body_radius_m = std::sqrt(*cdm.objects[0].area_pc_m2() / constants::pi) +
                           std::sqrt(*cdm.objects[1].area_pc_m2() / constants::pi);
    a.hard_body_radius_source = "AREA_PC of both objects";
  } else {
    throw InputError(cdm.source, 0, "HBR",
                     "no hard-body radius: give --hbr, a 'COMMENT HBR = <m>' or AREA_PC for both objects");
  }
  if (!(a.hard_body_radius_m > 0.0 && a.hard_body_radius_m <= max_hard_body_radius_m)) {
    // The option is checked above; the comment (positive, finite) by the reader.
    const bool from_comment = a.hard_body_radius_source == "COMMENT HBR";
    const CdmField* area = cdm.objects[0].additional_parameters.find("AREA_PC");
    throw InputError(cdm.source, from_comment || !area ? 0 : area->line, from_comment ? "COMMENT HBR" : "AREA_PC",
                     fmt::format("hard-body radius {} m: it must be positive and at most {:g} m", a.hard_body_radius_m,
                                 max_hard_body_radius_m));
  }
  bool repaired_p = false, repaired_s = false;
  const ObjectState p = cdm_object_state(cdm, 0, a.warnings, &repaired_p);
  const ObjectState s = cdm_object_state(cdm, 1, a.warnings, &repaired_s);
  if (repaired_p || repaired_s) {
    a.usage.covariance_repaired = true;
    a.usage.reasons.push_back(std::string(repaired_p && repaired_s ? "both objects'" : repaired_p ? "OBJECT1's" : "OBJECT2's") +
                              " 6x6 covariance not positive definite: eigenvalues clipped to 1e-12 of the largest");
  }
  // The encounter frame is built on the relative velocity; without one there is no encounter.
  if ((p.state.tail<3>() - s.state.tail<3>()).norm() < 1e-6) {
    throw InputError(cdm.source, cdm.objects[1].line, "X_DOT",
                     "the two objects have the same velocity (relative speed below 1 µm/s): the encounter "
                     "models need the objects to pass each other");
  }
  if (earth_fixed(cdm.objects[0].ref_frame())) {
    a.warnings.push_back("states in " + cdm.objects[0].ref_frame() +
                         ": velocities made inertial by adding omega x r; RTN axes built from the "
                         "inertial state");
  }
  const ConjunctionGeometry g = geometry_at_tca(cdm, a.hard_body_radius_m);
  const ProjectedEncounter pe = project_encounter(g);
  a.encounter = pe.encounter;  // report (issue #18)
  for (const auto& w : pe.warnings) a.warnings.push_back(w);
  a.miss_distance_m = pe.miss_distance;
  a.relative_speed_mps = pe.relative_speed;
  a.mahalanobis_sq = mahalanobis_sq(pe.encounter);
  if (std::isfinite(cdm.miss_distance_m) &&
      std::abs(cdm.miss_distance_m - a.miss_distance_m) > std::max(1.0, 0.01 * cdm.miss_distance_m)) {
    a.warnings.push_back(fmt::format("MISS_DISTANCE {} m differs from the states' {:.1f} m",
                                     cdm.miss_distance_m, a.miss_distance_m));
  }

  a.short_term = short_term_check(p, s, pe.encounter);
  if (!a.short_term.holds) {
    a.warnings.push_back(fmt::format(
        "short-term encounter assumptions fail (curvature {:.3g} m, velocity spread {:.3g} m over "
        "{:.3g} s, against {:.3g} m): do not trust the 2D probabilities; use montecarlo",
        a.short_term.path_curvature_m, a.short_term.velocity_spread_m,
        a.short_term.encounter_duration_s, a.short_term.smallest_scale_m));
  }
  // Usage of the 2D methods: the short-term check and the linear-conjunction duration against the
  // orbital period (see UsageFlags).
  a.usage.orbital_period_s = std::min(orbital_period(p.state), orbital_period(s.state));
  {
    const auto [t0, t1] = linear_conjunction_bounds(p, s, a.hard_body_radius_m, 1e-16);
    a.usage.conjunction_duration_s = t1 - t0;
  }
  if (!a.short_term.holds) {
    a.usage.pc2d_assumptions_fail = true;
    a.usage.reasons.push_back("2D: the short-term check fails (path curvature or velocity spread above 10 % of "
                              "min(HBR, encounter-plane sigma))");
  }
  if (a.usage.conjunction_duration_s > 0.05 * a.usage.orbital_period_s) {
    a.usage.pc2d_assumptions_fail = true;
    a.usage.reasons.push_back(fmt::format("2D: conjunction duration {:.4g} s exceeds 5 % of the orbital period "
                                          "{:.4g} s",
                                          a.usage.conjunction_duration_s, a.usage.orbital_period_s));
  }
  const PrincipalEncounter pa = principal_axes(pe.encounter);
  std::optional<Hall3dResult> hall;
  auto run_hall = [&]() -> const Hall3dResult& {
    if (!hall) hall = pc_hall_3d(p, s, a.hard_body_radius_m);
    return *hall;
  };
  for (const std::string& m : options.methods) {
    if (m == "foster") {
      a.pc["foster"] = pc_foster(pe.encounter);
    } else if (m == "chan") {
      a.pc["chan"] = pc_chan(pe.encounter, options.chan_terms);
      // The truncated series is checked against a longer one: far from the short-term small-HBR
      // regime a few terms are not enough (HBR 1e4 m on CDMExample1: 0.0015 with 4 terms, ~1 in
      // truth).
      const double longer = pc_chan(pe.encounter, options.chan_terms + 40);
      if (std::abs(a.pc["chan"] - longer) > 0.01 * longer) {
        a.warnings.push_back(fmt::format("chan: the {}-term series has not converged here ({:.3g} with {} terms); "
                                         "raise --chan-terms or use foster",
                                         options.chan_terms, longer, options.chan_terms + 40));
      }
      if (pa.sigma_y > 10.0 * pa.sigma_x) {
        a.warnings.push_back("chan: covariance aspect ratio above 10, the equal-area circle is a poor approximation");
      }
    } else if (m == "alfano") {
      a.pc["alfano"] = pc_alfano_2005(pe.encounter);
    } else if (m == "alfano_strips") {
      a.pc["alfano_strips"] = pc_alfano_strips(pe.encounter, alfano_strips_dataset);
    } else if (m == "patera") {
      a.pc["patera"] = pc_patera(pe.encounter);
    } else if (m == "alfriend") {
      a.pc["alfriend"] = pc_alfriend_approx(pe.encounter);
    } else if (m == "max") {
      a.pc["max"] = pc_max_alfriend(pe.encounter);
      if (a.hard_body_radius_m > 0.1 * pa.sigma_x) {
        a.warnings.push_back("max: Alfriend's Eq. 21 assumes HBR much smaller than the covariance; see max_scaled");
      }
    } else if (m == "max_scaled") {
      a.pc["max_scaled"] = pc_max_over_scaling(pe.encounter).pc;
    } else if (m == "coppola3d") {
      a.pc["coppola3d"] = pc_coppola_3d(p, s, a.hard_body_radius_m);
      if (a.usage.pc2d_assumptions_fail) {
        a.warnings.push_back("coppola3d: integrates the linear-conjunction window only and misses the later "
                             "entries of a slow encounter; use hall3d or sdmc");
      }
    } else if (m == "hall3d") {
      const Hall3dResult& r = run_hall();
      a.pc["hall3d"] = r.pc;
      a.hall3d = r;
      if (!r.converged) {
        a.warnings.push_back(fmt::format("hall3d: the time integral did not reach its tolerance within {} rate "
                                         "evaluations; Nc {:.3e} is approximate",
                                         r.rate_evaluations, r.nc));
      }
    } else if (m == "sdmc") {
      SdmcOptions so;
      so.max_samples = options.sdmc_max_samples;
      so.rel_accuracy = options.sdmc_rel_accuracy;
      so.seed = options.monte_carlo_seed;
      so.threads = options.sdmc_threads;
      so.progress = options.sdmc_progress;
      so.span_s = std::make_pair(run_hall().start_s, run_hall().end_s);
      const SdmcResult r = pc_sdmc(p, s, a.hard_body_radius_m, so);
      a.pc["sdmc"] = r.pc;
      a.sdmc = r;
      if (options.sdmc_rel_accuracy > 0.0 && r.pc > 0.0 &&
          0.5 * (r.upper - r.lower) > options.sdmc_rel_accuracy * r.pc) {
        a.warnings.push_back(fmt::format("sdmc: relative accuracy {:g} not reached in {} samples (95 % interval "
                                         "[{:.3e}, {:.3e}])",
                                         options.sdmc_rel_accuracy, r.samples, r.lower, r.upper));
      }
    } else if (m == "montecarlo") {
      MonteCarloOptions mo;
      mo.samples = options.monte_carlo_samples;
      mo.seed = options.monte_carlo_seed;
      const MonteCarloResult r = pc_monte_carlo(p, s, a.hard_body_radius_m, mo);
      a.pc["montecarlo"] = r.pc;
      a.monte_carlo = r;
      if (r.hits == 0) {
        a.warnings.push_back(fmt::format("montecarlo: no hit in {} samples: Pc is below {:.3g} (95 %), not 0; use "
                                         "sdmc (importance sampling) for small probabilities",
                                         r.samples, r.upper));
      }
    }
  }
  if (hall) {
    // Usage of Hall 3D (see UsageFlags).
    const RelativeGaussian g0 = relative_gaussian_at(p, s, hall->start_s), g1 = relative_gaussian_at(p, s, hall->end_s);
    const double sigma = std::sqrt(std::max(g0.covariance.topLeftCorner<3, 3>().trace(),
                                            g1.covariance.topLeftCorner<3, 3>().trace()));
    const double radius = p.state.head<3>().norm();
    if (hall->span_limited_by_period) {
      a.usage.pc3d_assumptions_fail = true;
      a.usage.reasons.push_back("3D: the collision rate has not decayed at +-half an orbital period (not an isolated "
                                "conjunction)");
    }
    if (!hall->converged) {
      a.usage.pc3d_assumptions_fail = true;
      a.usage.reasons.push_back("3D: the time integral did not converge");
    }
    if (sigma > 0.01 * radius) {
      a.usage.pc3d_assumptions_fail = true;
      a.usage.reasons.push_back(fmt::format("3D: combined position sigma {:.3g} m exceeds 1 % of the orbit radius: "
                                            "linearised covariance transport doubtful",
                                            sigma));
    }
  }
  check_probabilities(a, cdm);
  return a;
}

}  // namespace sk::conjunction
