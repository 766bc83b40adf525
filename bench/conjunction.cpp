// Conjunction assessment speed: Foster 2D per event, the whole data.dat screening (projection,
// Mahalanobis distance, Foster, Chan, Alfano, Alfriend max), the equal-strip Alfano series of the
// data set's "Pc" column, Monte Carlo with 1e6 samples and Coppola's 3D integral. Figures go to
// docs/PERFORMANCE.md (docs/notes/conjunction.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sk/conjunction/encounter.hpp"
#include "sk/conjunction/monte_carlo.hpp"
#include "sk/conjunction/probability2d.hpp"
#include "sk/conjunction/probability3d.hpp"
#include "sk/conjunction/probability_hall3d.hpp"
#include "sk/conjunction/sdmc.hpp"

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

// Issue #17: Coppola 3D on event 1 with the largest accepted hard-body radius, 10 km.
void BM_Coppola3D_Event1_Hbr10km(benchmark::State& state) {
  const auto& g = events().front();
  const ObjectState p = object(g.r_primary, g.v_primary, g.covariance_primary_rtn);
  const ObjectState s = object(g.r_secondary, g.v_secondary, g.covariance_secondary_rtn);
  for (auto _ : state) benchmark::DoNotOptimize(pc_coppola_3d(p, s, 10000.0));
}
BENCHMARK(BM_Coppola3D_Event1_Hbr10km)->Unit(benchmark::kMillisecond)->Iterations(1);

// The data.dat event on which the old Coppola panel rule asked for the most panels,
// (16σ_c + 4R)/min(σ_c, R) (σ_c the along-track σ conditioned on the cross-track coordinates).
std::size_t slowest_coppola_event() {
  std::size_t best = 0;
  double most = 0.0;
  for (std::size_t i = 0; i < events().size(); ++i) {
    const auto& g = events()[i];
    const ObjectState p = object(g.r_primary, g.v_primary, g.covariance_primary_rtn);
    const ObjectState s = object(g.r_secondary, g.v_secondary, g.covariance_secondary_rtn);
    const Vec3d u = (g.v_primary - g.v_secondary).normalized();
    const Mat3d c = p.covariance.topLeftCorner<3, 3>() + s.covariance.topLeftCorner<3, 3>();
    const double sigma_c = 1.0 / std::sqrt(u.dot(c.ldlt().solve(u)));
    const double panels = (16.0 * sigma_c + 4.0 * g.hard_body_radius) / std::min(sigma_c, g.hard_body_radius);
    if (panels > most) {
      most = panels;
      best = i;
    }
  }
  return best;
}

void BM_Coppola3D_SlowestEvent(benchmark::State& state) {
  const auto& g = events()[slowest_coppola_event()];
  const ObjectState p = object(g.r_primary, g.v_primary, g.covariance_primary_rtn);
  const ObjectState s = object(g.r_secondary, g.v_secondary, g.covariance_secondary_rtn);
  for (auto _ : state) benchmark::DoNotOptimize(pc_coppola_3d(p, s, g.hard_body_radius));
  state.SetLabel("data.dat event " + std::to_string(slowest_coppola_event() + 1));
}
BENCHMARK(BM_Coppola3D_SlowestEvent)->Unit(benchmark::kMillisecond);

// Hall 3D on a typical LEO event (data.dat event 1, 14.8 km/s) and on Alfano 2009 case 1 (GEO,
// 0.014 m/s; states and covariances from tests/validation/conjunction_alfano2009).
void BM_Hall3D_LeoEvent1(benchmark::State& state) {
  const auto& g = events().front();
  const ObjectState p = object(g.r_primary, g.v_primary, g.covariance_primary_rtn);
  const ObjectState s = object(g.r_secondary, g.v_secondary, g.covariance_secondary_rtn);
  for (auto _ : state) benchmark::DoNotOptimize(pc_hall_3d(p, s, g.hard_body_radius).pc);
}
BENCHMARK(BM_Hall3D_LeoEvent1)->Unit(benchmark::kMillisecond);

// Alfano 2009 case 1 (AAS 09-233) as distributed in CARA's and Orekit's AlfanoTestCase01.cdm,
// converted by sk::conjunction::cdm_object_state (EME2000, RTN → inertial, clipped to PD).
void alfano_case1(ObjectState& p, ObjectState& s) {
  auto make = [](const Vec6d& km, const double* lower) {
    ObjectState o;
    o.state = km * 1e3;
    Mat6d c;
    int k = 0;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j <= i; ++j) c(i, j) = c(j, i) = lower[k++];
    o.covariance = covariance_rtn_to_inertial(c, o.state.head<3>(), o.state.tail<3>());
    const RepairedCovariance rc = repair_covariance(o.covariance, 1e-12);
    o.covariance = rc.matrix;
    return o;
  };
  const double c1[21] = {1.988970273925819e+01, -3.524140813027809e+02, 6.496749385722737e+03, 0, 0,
                         1.205039522307600e+00, 2.675448519614438e-02, -4.943011253984911e-01, 0,
                         3.761358714147070e-05, -1.027762112958557e-03, 1.780445954821163e-02, 0,
                         -1.349905611451490e-06, 5.376164545080801e-08, 0, 0, -6.070876344492500e-05, 0, 0,
                         3.390390010767800e-09};
  const double c2[21] = {1.989074842319444e+01, -3.524310089952797e+02, 6.496894829253188e+03, -9.767348673026151e-21,
                         6.463165376425425e-19, 1.204674647143796e+00, 2.675573872452930e-02, -4.943115446971844e-01,
                         -1.054655281005110e-22, 3.761433292802947e-05, -1.027907518900499e-03, 1.780719276302711e-02,
                         2.016252743098005e-24, -1.350111723313400e-06, 5.377343757879955e-08, -6.046657966019955e-23,
                         6.318580118652501e-22, -6.071534561359923e-05, -8.386681333817634e-27, 2.258381275085438e-27,
                         3.392080345234430e-09};
  Vec6d x1, x2;
  x1 << 153.446765, 41874.155870, 0.0, 3.066874761, -0.011373615, 0.0;
  x2 << 153.447264, 41874.156370, 0.005, 3.066864761, -0.011363615, -0.000000001;
  p = make(x1, c1);
  s = make(x2, c2);
}

void BM_Hall3D_GeoAlfanoCase1(benchmark::State& state) {
  ObjectState p, s;
  alfano_case1(p, s);
  for (auto _ : state) benchmark::DoNotOptimize(pc_hall_3d(p, s, 15.0).pc);
}
BENCHMARK(BM_Hall3D_GeoAlfanoCase1)->Unit(benchmark::kMillisecond);

// SDMC, 1e7 samples on two threads: data.dat event 1 (window ±2 s) and Alfano case 1 (Hall's span).
void BM_Sdmc_1e7_TwoThreads_LeoEvent1(benchmark::State& state) {
  const auto& g = events().front();
  const ObjectState p = object(g.r_primary, g.v_primary, g.covariance_primary_rtn);
  const ObjectState s = object(g.r_secondary, g.v_secondary, g.covariance_secondary_rtn);
  SdmcOptions o;
  o.max_samples = 10'000'000;
  o.threads = 2;
  o.span_s = std::make_pair(-2.0, 2.0);
  for (auto _ : state) benchmark::DoNotOptimize(pc_sdmc(p, s, g.hard_body_radius, o).pc);
}
BENCHMARK(BM_Sdmc_1e7_TwoThreads_LeoEvent1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_Sdmc_1e7_TwoThreads_GeoAlfanoCase1(benchmark::State& state) {
  ObjectState p, s;
  alfano_case1(p, s);
  SdmcOptions o;
  o.max_samples = 10'000'000;
  o.threads = 2;
  const Hall3dResult h = pc_hall_3d(p, s, 15.0);
  o.span_s = std::make_pair(h.start_s, h.end_s);
  for (auto _ : state) benchmark::DoNotOptimize(pc_sdmc(p, s, 15.0, o).pc);
}
BENCHMARK(BM_Sdmc_1e7_TwoThreads_GeoAlfanoCase1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
