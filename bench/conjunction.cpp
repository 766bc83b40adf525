// Conjunction assessment speed: Foster 2D per event, the whole data.dat screening (projection,
// Mahalanobis distance, Foster, Chan, Alfano, Alfriend max), the equal-strip Alfano series of the
// data set's "Pc" column, Monte Carlo with 1e6 samples and Coppola's 3D integral. Figures go to
// docs/PERFORMANCE.md (docs/notes/conjunction.md).
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sk/conjunction/encounter.hpp"
#include "sk/conjunction/monte_carlo.hpp"
#include "sk/conjunction/probability2d.hpp"
#include "sk/conjunction/probability3d.hpp"

namespace {

using namespace sk;
using namespace sk::conjunction;

std::vector<ConjunctionGeometry> load() {
  std::ifstream in(std::string(SK_SHARED_DATA_DIR) + "/conjunctions/data.dat");
  std::string line;
  std::getline(in, line);
  std::vector<ConjunctionGeometry> out;
  auto rtn = [](const double* c) -> Mat3d {
    Mat3d m;
    m << c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2];
    return m * 1e6;
  };
  while (std::getline(in, line)) {
    std::vector<double> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(std::stod(cell));
    out.push_back({Vec3d(f[2], f[3], f[4]) * 1e3, Vec3d(f[5], f[6], f[7]) * 1e3,
                   Vec3d(f[14], f[15], f[16]) * 1e3, Vec3d(f[17], f[18], f[19]) * 1e3, rtn(&f[8]),
                   rtn(&f[20]), f[1] * 1e3});
  }
  return out;
}

const std::vector<ConjunctionGeometry>& events() {
  static const auto e = load();
  return e;
}

void BM_Foster2D_Event1(benchmark::State& state) {
  const Encounter2D e = project_encounter(events().front()).encounter;
  for (auto _ : state) benchmark::DoNotOptimize(pc_foster(e));
}
BENCHMARK(BM_Foster2D_Event1);

// Foster on every event in turn (the per-event cost over the real mix of geometries).
void BM_Foster2D_AllEventsEach(benchmark::State& state) {
  std::vector<Encounter2D> enc;
  for (const auto& g : events()) enc.push_back(project_encounter(g).encounter);
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& e : enc) sum += pc_foster(e);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(enc.size()));
}
BENCHMARK(BM_Foster2D_AllEventsEach)->Unit(benchmark::kMillisecond);

// The equal-strip Alfano series (n = 100, the data set's "Pc" column) on every event.
void BM_AlfanoStrips_AllEventsEach(benchmark::State& state) {
  std::vector<Encounter2D> enc;
  for (const auto& g : events()) enc.push_back(project_encounter(g).encounter);
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& e : enc) sum += pc_alfano_strips(e, alfano_strips_dataset);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(enc.size()));
}
BENCHMARK(BM_AlfanoStrips_AllEventsEach)->Unit(benchmark::kMillisecond);

// The full screening of 2,170 events from states and RTN covariances.
void BM_ScreenAllEvents(benchmark::State& state) {
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& g : events()) {
      const ProjectedEncounter p = project_encounter(g);
      sum += mahalanobis_sq(p.encounter) + pc_foster(p.encounter) + pc_chan(p.encounter) +
             pc_alfano_2005(p.encounter) + pc_max_alfriend(p.encounter);
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_ScreenAllEvents)->Unit(benchmark::kMillisecond);

ObjectState object(const Vec3d& r, const Vec3d& v, const Mat3d& c_rtn) {
  ObjectState s;
  s.state << r, v;
  s.covariance.setZero();
  s.covariance.topLeftCorner<3, 3>() = covariance_rtn_to_inertial(c_rtn, r, v);
  return s;
}

void BM_MonteCarlo_1e6_Event1(benchmark::State& state) {
  const auto& g = events().front();
  const ObjectState p = object(g.r_primary, g.v_primary, g.covariance_primary_rtn);
  const ObjectState s = object(g.r_secondary, g.v_secondary, g.covariance_secondary_rtn);
  MonteCarloOptions o;
  o.samples = 1000000;
  for (auto _ : state) benchmark::DoNotOptimize(pc_monte_carlo(p, s, g.hard_body_radius, o).pc);
}
BENCHMARK(BM_MonteCarlo_1e6_Event1)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Coppola3D_Event1(benchmark::State& state) {
  const auto& g = events().front();
  const ObjectState p = object(g.r_primary, g.v_primary, g.covariance_primary_rtn);
  const ObjectState s = object(g.r_secondary, g.v_secondary, g.covariance_secondary_rtn);
  for (auto _ : state) benchmark::DoNotOptimize(pc_coppola_3d(p, s, g.hard_body_radius));
}
BENCHMARK(BM_Coppola3D_Event1)->Unit(benchmark::kMillisecond);

}  // namespace
