// stationkeep propagate SCENARIO.toml [--output DIR]: propagates the scenario's spacecraft and writes
// DIR/ephemeris.oem (CCSDS OEM, GCRF, UTC) and DIR/longitude_latitude.csv (epoch, Earth-fixed
// longitude and geocentric latitude in ITRF with the scenario's EOP, radius).
#include <fmt/core.h>
#include <fmt/os.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "apps/commands.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/core/frames.hpp"
#include "sk/io/atomic_file.hpp"
#include "sk/io/oem.hpp"
#include "sk/io/propagation_scenario.hpp"
#include "sk/propagate/propagator.hpp"

namespace sk::app {

namespace {

struct PropagateOptions {
  std::string scenario;
  std::string output = ".";
};

void write_longitude_latitude_csv(const std::string& path, const io::PropagationSetup& setup,
                                  const std::vector<propagate::SampledState>& samples) {
  std::string csv = "epoch,longitude_deg,latitude_deg,radius_m\n";
  for (const auto& s : samples) {
    const FrameRotation rot = frame_rotation(Frame::GCRF, Frame::ITRF, s.epoch, io::eop_at(setup, s.epoch));
    const Vec3d r = rot.rotation * s.state.head<3>();
    const double lon = std::atan2(r.y(), r.x()) / constants::deg;
    const double lat = std::asin(r.z() / r.norm()) / constants::deg;
    csv += fmt::format("{},{:.9f},{:.9f},{:.4f}\n", s.epoch.to_iso(TimeScale::UTC, 3), lon, lat, r.norm());
  }
  io::write_file_atomically(path, csv);
}

void run_propagate(const PropagateOptions& o) {
  const auto wall0 = std::chrono::steady_clock::now();
  const io::PropagationScenario scenario = io::read_propagation_scenario(o.scenario);
  const io::PropagationSetup setup = io::build_propagation(scenario);
  const auto wall1 = std::chrono::steady_clock::now();
  const propagate::PropagationResult result =
      propagate::propagate(setup.dynamics, scenario.integrator, setup.request);
  const auto wall2 = std::chrono::steady_clock::now();

  std::filesystem::create_directories(o.output);
  io::Oem oem;
  io::OemSegment seg;
  seg.metadata.object_name = scenario.output.object_name;
  seg.metadata.object_id = scenario.output.object_id;
  seg.metadata.center_name = "EARTH";
  seg.metadata.ref_frame = "GCRF";
  seg.metadata.time_system = "UTC";
  seg.metadata.start_time = result.samples.front().epoch;
  seg.metadata.stop_time = result.samples.back().epoch;
  seg.comments.push_back("stationkeep propagate " + std::filesystem::path(o.scenario).filename().string());
  for (const auto& s : result.samples) seg.states.push_back({s.epoch, s.state, std::nullopt});
  oem.segments.push_back(std::move(seg));
  const std::string oem_path = (std::filesystem::path(o.output) / "ephemeris.oem").string();
  const std::string csv_path = (std::filesystem::path(o.output) / "longitude_latitude.csv").string();
  io::write_oem(oem_path, oem);
  write_longitude_latitude_csv(csv_path, setup, result.samples);

  const auto& f = result.final_state;
  const FrameRotation rot = frame_rotation(Frame::GCRF, Frame::ITRF, f.epoch, io::eop_at(setup, f.epoch));
  const Vec3d r_itrf = rot.rotation * f.state.head<3>();
  fmt::print("scenario        {}\n", scenario.name);
  fmt::print("final epoch     {} UTC\n", f.epoch.to_iso(TimeScale::UTC, 3));
  fmt::print("final GCRF r    {:.3f} {:.3f} {:.3f} m\n", f.state[0], f.state[1], f.state[2]);
  fmt::print("final GCRF v    {:.6f} {:.6f} {:.6f} m/s\n", f.state[3], f.state[4], f.state[5]);
  fmt::print("final longitude {:.6f} deg\n", std::atan2(r_itrf.y(), r_itrf.x()) / constants::deg);
  fmt::print("final latitude  {:.6f} deg\n", std::asin(r_itrf.z() / r_itrf.norm()) / constants::deg);
  fmt::print("steps {}  evaluations {}  setup {:.3f} s  propagation {:.3f} s\n", result.steps,
             result.evaluations, std::chrono::duration<double>(wall1 - wall0).count(),
             std::chrono::duration<double>(wall2 - wall1).count());
  fmt::print("wrote {} and {}\n", oem_path, csv_path);
}

}  // namespace

void register_propagate(CLI::App& app) {
  auto options = std::make_shared<PropagateOptions>();
  auto* sub = app.add_subcommand("propagate", "propagate a scenario's spacecraft; writes an OEM and a longitude/latitude CSV");
  sub->add_option("scenario", options->scenario, "scenario TOML file")->required();
  sub->add_option("--output,-o", options->output, "output directory (default: current directory)");
  sub->callback([options] { run_propagate(*options); });
}

}  // namespace sk::app
