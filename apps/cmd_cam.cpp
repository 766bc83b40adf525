// stationkeep cam design FILE.cdm: the low-thrust collision-avoidance manoeuvre of Dani 2022
// (energy-optimal PTPM or PTOM over a grid of start and return spans, the minimum-Δv choice) for the
// conjunction of a CCSDS CDM, written to --output DIR: maneuvers.csv, thrust.csv (the acceleration
// profile and the manoeuvred trajectory), grid.csv and summary.json with pc_before, pc_after (at
// the TCA recomputed from the re-propagated trajectory), smd_after, dv_total_mps, tca_utc_after,
// method.
#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "sk/cam/fuel_optimal.hpp"  // [fop] issue #15 item 5
#include "sk/cam/grid.hpp"
#include "sk/cam/truth.hpp"
#include "sk/conjunction/assess.hpp"
#include "sk/conjunction/probability2d.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/epoch.hpp"
#include "sk/core/error.hpp"
#include "sk/core/input_file.hpp"
#include "sk/io/cdm.hpp"
#include "sk/io/results_directory.hpp"

namespace sk::app {
namespace {

struct CamArgs {
  std::string file;
  std::string method = "ptpm";
  std::string objective = "energy";  // [fop] or "fuel": the fuel-optimal manoeuvre at the grid's minimum
  std::string pc_limit = "1e-6";
  std::string a_max = "1.5e-5";  // Dani 2022 §3.3, LEO
  std::string linearisations = "1";
  std::string dtheta1 = "0.25:3:0.25";
  std::string dtheta2 = "0.25:1:0.25";
  std::optional<std::string> hbr_m;
  std::string output;
};

// A finite number in (lo, hi], the whole text, else an InputError naming the option.
double parse_number(const std::string& text, const char* option, double lo, double hi, const char* what) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v) || !(v > lo) ||
      !(v <= hi)) {
    throw InputError(fmt::format("option {} '{}': {}", option, printable(text, 80), what));
  }
  return v;
}

// "first:last:step" in revolutions (or one value), each span in (0, 20] revolutions, at most 200 values.
std::vector<double> parse_spans(const std::string& text, const char* option) {
  const char* what = "expected FIRST:LAST:STEP or one value, in revolutions, each in (0, 20], at most 200 values";
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t c = text.find(':', start);
    parts.push_back(text.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  std::vector<double> out;
  if (parts.size() == 1) {
    out.push_back(parse_number(parts[0], option, 0.0, 20.0, what));
  } else if (parts.size() == 3) {
    const double first = parse_number(parts[0], option, 0.0, 20.0, what);
    const double last = parse_number(parts[1], option, 0.0, 20.0, what);
    const double step = parse_number(parts[2], option, 0.0, 20.0, what);
    if (last < first || (last - first) / step > 199.0 + 1e-9) {
      throw InputError(fmt::format("option {} '{}': {}", option, printable(text, 80), what));
    }
    for (double r = first; r <= last + 1e-9 * step; r += step) out.push_back(r);
  } else {
    throw InputError(fmt::format("option {} '{}': {}", option, printable(text, 80), what));
  }
  for (double& r : out) r *= constants::two_pi;
  return out;
}

// Inertial states at TCA in SI, as sk/conjunction/assess builds them (an Earth-fixed frame made
// inertial by adding ω⊕×r); assess() has already refused unusable messages.
conjunction::ConjunctionGeometry geometry_of(const conjunction::Cdm& cdm, double hbr_m) {
  conjunction::ConjunctionGeometry g;
  Vec6d x[2];
  for (int n = 0; n < 2; ++n) {
    x[n] = cdm.objects[n].state_km * 1e3;
    if (conjunction::is_earth_fixed_frame(cdm.objects[n].ref_frame())) {
      x[n].tail<3>() += Vec3d(0.0, 0.0, constants::earth_rotation_rate).cross(Vec3d(x[n].head<3>()));
    }
  }
  g.r_primary = x[0].head<3>();
  g.v_primary = x[0].tail<3>();
  g.r_secondary = x[1].head<3>();
  g.v_secondary = x[1].tail<3>();
  g.covariance_primary_rtn = cdm.objects[0].covariance_rtn.topLeftCorner<3, 3>();
  g.covariance_secondary_rtn = cdm.objects[1].covariance_rtn.topLeftCorner<3, 3>();
  g.hard_body_radius = hbr_m;
  return g;
}

Epoch tca_of(const conjunction::Cdm& cdm) {
  const conjunction::CdmField* f = cdm.relative.find("TCA");
  try {
    return Epoch::parse(cdm.tca_text());
  } catch (const InputError& e) {
    throw InputError(cdm.source, f ? f->line : 0, "TCA", e.message());
  }
}

void run_design(const CamArgs& a) {
  // Options first: a bad option costs no computation.
  if (a.method != "ptpm" && a.method != "ptom") {
    throw InputError(fmt::format("option --method '{}': choose ptpm or ptom", printable(a.method, 80)));
  }
  // [fop] issue #15 item 5
  if (a.objective != "energy" && a.objective != "fuel") {
    throw InputError(fmt::format("option --objective '{}': choose energy or fuel", printable(a.objective, 80)));
  }
  if (a.objective == "fuel" && a.method != "ptpm") {
    throw InputError("option --objective 'fuel': the fuel-optimal manoeuvre needs --method ptpm");
  }
  // [/fop]
  const double pc_limit = parse_number(a.pc_limit, "--pc-limit", 0.0, 0.5, "expected a probability in (0, 0.5]");
  const double a_max = parse_number(a.a_max, "--a-max", 0.0, 1.0, "expected an acceleration in (0, 1] m/s^2");
  const double nlin = parse_number(a.linearisations, "--linearisations", 0.0, 10.0, "expected a whole number 1 to 10");
  if (nlin != std::floor(nlin)) {
    throw InputError(fmt::format("option --linearisations '{}': expected a whole number 1 to 10",
                                 printable(a.linearisations, 80)));
  }
  cam::GridOptions grid_options;
  grid_options.method = a.method;
  grid_options.ptpm.linearisations = static_cast<int>(nlin);
  grid_options.dtheta1 = parse_spans(a.dtheta1, "--dtheta1");
  grid_options.dtheta2 = parse_spans(a.dtheta2, "--dtheta2");
  if (grid_options.dtheta1.size() * grid_options.dtheta2.size() > 2000) {
    throw InputError("options --dtheta1 and --dtheta2: more than 2000 grid points");
  }
  conjunction::AssessmentOptions ao;
  ao.methods = {"foster", "chan"};
  if (a.hbr_m) {
    ao.hard_body_radius_m = parse_number(*a.hbr_m, "--hbr", 0.0, conjunction::max_hard_body_radius_m,
                                         "expected a radius in m, above 0 and at most 10000");
  }
  io::ResultsDirectory out(a.output);
  out.prepare();

  const conjunction::Cdm cdm = io::read_cdm_file(a.file);
  const conjunction::Assessment before = conjunction::assess(cdm, ao);
  const Epoch tca = tca_of(cdm);
  const cam::CamProblem problem = cam::make_problem(geometry_of(cdm, before.hard_body_radius_m), pc_limit);
  if (problem.smd_before >= problem.smd_target) {
    throw InputError(cdm.source, 0, "COLLISION_PROBABILITY",
                     fmt::format("no manoeuvre needed: the squared Mahalanobis distance {:.4g} is already above the "
                                 "{:.4g} of the {:g} limit",
                                 problem.smd_before, problem.smd_target, pc_limit));
  }
  const cam::GridResult grid = cam::run_grid(problem, grid_options);
  if (grid.best < 0) throw NumericalError("cam design: no grid point met the constraint");
  const cam::EnergyOptimalSolution& best = grid.points[grid.best];
  // [fop] issue #15 item 5: with --objective fuel the fuel-optimal manoeuvre (Dani 2022 §3.3) seeded
  // by the energy-optimal one at the grid's minimum replaces it in every output.
  std::optional<cam::FuelOptimalSolution> fop;
  if (a.objective == "fuel") {
    cam::FuelOptimalOptions fo;
    fo.a_max_mps2 = a_max;
    fop = cam::solve_fuel_optimal_ptpm(problem, best, fo);
    if (!fop->constraint_met) throw NumericalError("cam design: the fuel-optimal manoeuvre did not converge");
  }
  const Vec6d state_tca = fop ? fop->state_tca : best.state_tca;
  const double dv_total = fop ? fop->dv_mps : best.dv_mps;
  const double reentry_error = fop ? fop->reentry_position_error_m : best.reentry_position_error_m;
  // [/fop]
  const cam::AfterAssessment after = cam::assess_after(problem, state_tca);
  const std::vector<cam::ThrustSample> thrust =
      fop ? cam::sample_thrust_fuel_optimal(problem, *fop, 1001) : cam::sample_thrust(problem, best, 1001);
  double peak = 0.0;
  for (const auto& s : thrust) peak = std::max(peak, s.a_inertial.norm());

  std::string grid_csv =
      "dtheta1_deg,dtheta2_deg,t1_s,t2_s,dv_mps,smd_tca,pc_chan_tca,bplane_xi_m,bplane_zeta_m,reentry_error_m,"
      "theta_delay_rad,constraint_met,real_roots,linearisations,cpu_ms\n";
  for (const auto& s : grid.points) {
    grid_csv += fmt::format("{:.6g},{:.6g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6e},{:.6f},{:.6f},{:.6g},{:.6g},{},{},{},{:.4f}\n",
                            s.timing.dtheta1 / constants::deg, s.timing.dtheta2 / constants::deg, s.timing.t1_s,
                            s.timing.t2_s, s.dv_mps, s.smd_tca,
                            conjunction::pc_chan(problem.chan_u, s.smd_tca, conjunction::chan_terms_seed003),
                            s.bplane_m(0), s.bplane_m(1), s.reentry_position_error_m, s.theta_delay_rad,
                            s.constraint_met ? 1 : 0, s.real_roots, s.linearisations, s.cpu_s * 1e3);
  }
  std::string thrust_csv = "t_from_tca_s,utc,ax_mps2,ay_mps2,az_mps2,ar_mps2,at_mps2,an_mps2,a_norm_mps2,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n";
  for (const auto& s : thrust) {
    thrust_csv += fmt::format("{:.6f},{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.6f},{:.6f},{:.6f},{:.9f},{:.9f},{:.9f}\n",
                              s.t_s, (tca + s.t_s).to_iso(TimeScale::UTC, 3), s.a_inertial(0), s.a_inertial(1),
                              s.a_inertial(2), s.a_rtn(0), s.a_rtn(1), s.a_rtn(2), s.a_inertial.norm(), s.r(0), s.r(1),
                              s.r(2), s.v(0), s.v(1), s.v(2));
  }
  const Epoch start = tca - best.timing.t1_s, end = tca + best.timing.t2_s;
  std::string maneuvers_csv = "start_utc,end_utc,duration_s,dv_mps,method,dtheta1_deg,dtheta2_deg,peak_acceleration_mps2\n";
  maneuvers_csv += fmt::format("{},{},{:.6f},{:.9g},{},{:.6g},{:.6g},{:.6e}\n", start.to_iso(), end.to_iso(),
                               best.timing.t1_s + best.timing.t2_s, dv_total, best.method,
                               best.timing.dtheta1 / constants::deg, best.timing.dtheta2 / constants::deg, peak);

  nlohmann::json j;
  j["method"] = best.method;
  j["source"] = cdm.source;
  j["tca_utc_before"] = tca.to_iso(TimeScale::UTC, 6);
  j["tca_utc_after"] = (tca + after.tca_shift_s).to_iso(TimeScale::UTC, 6);
  j["tca_shift_s"] = after.tca_shift_s;
  j["pc_limit"] = pc_limit;
  j["smd_target"] = problem.smd_target;
  j["smd_before"] = problem.smd_before;
  j["pc_before"] = before.pc.at("chan");
  j["pc_before_foster"] = before.pc.at("foster");
  j["smd_after"] = after.smd;
  j["pc_after"] = after.pc_chan;
  j["pc_after_foster"] = after.pc_foster;
  j["pc_method"] = "chan (Dani 2022 Eq. 2.10, m = 3)";
  j["miss_distance_after_m"] = after.miss_m;
  j["smd_design_fixed_bplane"] = best.smd_tca;
  j["dv_total_mps"] = dv_total;
  j["objective"] = a.objective;  // [fop]
  j["dv_energy_optimal_mps"] = best.dv_mps;  // [fop]
  j["dtheta1_deg"] = best.timing.dtheta1 / constants::deg;
  j["dtheta2_deg"] = best.timing.dtheta2 / constants::deg;
  j["maneuver_start_utc"] = start.to_iso();
  j["maneuver_end_utc"] = end.to_iso();
  j["reentry_error_m"] = reentry_error;
  j["linearisations"] = best.linearisations;
  j["peak_acceleration_mps2"] = peak;
  j["a_max_mps2"] = a_max;
  j["peak_exceeds_a_max"] = peak > a_max;
  // Dani 2022 Eq. 3.33 (corrected): the bang-bang burn time of the same Δv at a_max.
  j["burn_time_at_a_max_s"] = best.dv_mps / a_max;
  j["grid_points"] = grid.points.size();
  // Issue #15 item 8: the same manoeuvre flown in the project's force models.
  const cam::TruthCheck truth =
      fop ? cam::truth_check_fuel_optimal(problem, *fop, tca) : cam::truth_check(problem, best, tca);
  if (fop) {  // [fop]
    j["fuel_optimal"] = {{"a_max_mps2", fop->a_max_mps2},
                         {"burn_time_s", fop->burn_time_s},
                         {"switch_times_from_tca_s", fop->switch_times_s},
                         {"eop_burn_time_target_s", fop->eop_burn_time_s},
                         {"rho_final", fop->rho},
                         {"continuation_steps", fop->continuation_steps},
                         {"mesh_intervals", fop->mesh_intervals},
                         {"dv_smoothed_mps", fop->dv_smoothed_mps},
                         {"smoothing_error_m", fop->smoothing_error_m},
                         {"refined", fop->refined_converged},
                         {"smd_design_fixed_bplane", fop->smd_tca},
                         {"cpu_smoothed_s", fop->cpu_smoothed_s},
                         {"cpu_refine_s", fop->cpu_refine_s}};
  }
  j["truth"] = {{"model", truth.model},
                {"state_gap_at_tca_m", truth.state_gap_tca_m},
                {"reentry_gap_m", truth.reentry_gap_m},
                {"tca_utc_after", (tca + truth.after.tca_shift_s).to_iso(TimeScale::UTC, 6)},
                {"smd_after", truth.after.smd},
                {"pc_after", truth.after.pc_chan},
                {"pc_after_foster", truth.after.pc_foster}};
  j["warnings"] = before.warnings;
  out.write_file("grid.csv", grid_csv);
  out.write_file("thrust.csv", thrust_csv);
  out.write_file("maneuvers.csv", maneuvers_csv);
  out.write_file("summary.json", j.dump(2) + "\n");
  out.commit();
  fmt::print("{}: {} dv {:.4f} m/s over {:.0f} s, Pc {:.3e} -> {:.3e} (SMD {:.3f} -> {:.3f}); results written to {}\n",
             cdm.source, best.method, dv_total, best.timing.t1_s + best.timing.t2_s, before.pc.at("chan"),
             after.pc_chan, problem.smd_before, after.smd, a.output);
}

}  // namespace

void register_cam(CLI::App& app) {
  auto* sub = app.add_subcommand("cam", "low-thrust collision-avoidance manoeuvre design (Dani 2022)");
  sub->require_subcommand(1);
  auto* design = sub->add_subcommand("design", "energy-optimal avoidance manoeuvre for one CDM, over a grid of spans");
  auto args = std::make_shared<CamArgs>();
  design->add_option("file", args->file, "CDM file (KVN or XML)")->required();
  design->add_option("--method", args->method, "ptpm (back to the nominal state) or ptom (back to the nominal orbit)")
      ->capture_default_str();
  design->add_option("--objective", args->objective,
                     "energy (Dani 2022's analytic EOP) or fuel (bang-bang at --a-max, PTPM, at the grid's minimum)")
      ->capture_default_str();  // [fop]
  design->add_option("--pc-limit", args->pc_limit, "probability to reach at TCA (Chan, m = 3)")->capture_default_str();
  design->add_option("--a-max", args->a_max, "thruster acceleration in m/s^2 (reported against the profile)")
      ->capture_default_str();
  design->add_option("--linearisations", args->linearisations, "PTPM successive linearisations, 1 to 10")
      ->capture_default_str();
  design->add_option("--dtheta1", args->dtheta1, "spans before TCA, revolutions: FIRST:LAST:STEP or one value")
      ->capture_default_str();
  design->add_option("--dtheta2", args->dtheta2, "spans after TCA, revolutions: FIRST:LAST:STEP or one value")
      ->capture_default_str();
  design->add_option("--hbr", args->hbr_m, "combined hard-body radius in m (overrides the message)");
  design->add_option("-o,--output", args->output, "output directory")->required();
  design->callback([args] { run_design(*args); });
}

}  // namespace sk::app
