// GEO station keeping with collision avoidance (Dani 2022 ch. 4, issue #15) on the reconstructed
// GMV case of examples/cam-geo-dani2022.cdm: the 12×12 EOE state–costate STM over one sidereal day,
// one SK+CAM grid point, the default 4×4 grid of `stationkeep cam design --method geo` (target:
// GEO SK+CAM under 10 s), the numerical target and the planner hook.
#include <benchmark/benchmark.h>

#include "../tests/unit/cam/geo_case.hpp"
#include "sk/cam/avoidance.hpp"
#include "sk/cam/eoe.hpp"
#include "sk/cam/geo_cam.hpp"
#include "sk/core/constants.hpp"

namespace {

using namespace sk;
using namespace sk::cam;

GeoModel model() {
  GeoModel m;
  Vec6d rv;
  rv << test::geo_r_primary() / m.length_unit(), test::geo_v_primary() / m.velocity_unit();
  m.theta_tca = cartesian_to_eoe<double>(rv, 0.0, m.mu_normalised())(5) - 358.66 * constants::deg;
  return m;
}

const GeoCamCase& geo_case() {
  static const GeoCamCase c = make_geo_case(make_problem(test::geo_case_geometry(), 1e-6), model(), 358.61 * constants::deg);
  return c;
}

std::vector<double> spans() {
  return {0.5 * constants::two_pi, constants::two_pi, 1.5 * constants::two_pi, 2.0 * constants::two_pi};
}

void BM_GeoEoeStmOneDay(benchmark::State& state) {
  Vec6d x_sk;
  x_sk << 1.0, 0, 0, 0, 0, 358.61 * constants::deg;
  for (auto _ : state) benchmark::DoNotOptimize(geo_stm_at(geo_case().model, x_sk, 0.0, {constants::two_pi}));
}
BENCHMARK(BM_GeoEoeStmOneDay)->Unit(benchmark::kMillisecond);

void BM_GeoSkCamPoint(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(solve_geo_cam(geo_case(), constants::two_pi, constants::two_pi));
}
BENCHMARK(BM_GeoSkCamPoint)->Unit(benchmark::kMillisecond);

void BM_GeoSkCamGrid4x4(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(run_geo_grid(geo_case(), spans(), spans()));
}
BENCHMARK(BM_GeoSkCamGrid4x4)->Unit(benchmark::kMillisecond);

void BM_GeoNumericalTarget(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(geo_numerical_target(geo_case()));
}
BENCHMARK(BM_GeoNumericalTarget)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_DesignAvoidanceGeo(benchmark::State& state) {
  AvoidanceRequest q;
  q.tca = Epoch::parse("2026-12-20T21:18:36.000");
  q.geometry = test::geo_case_geometry();
  q.slot_longitude_rad = 358.61 * constants::deg;
  q.sidereal_angle_tca = geo_case().model.theta_tca;
  for (auto _ : state) benchmark::DoNotOptimize(design_avoidance(q));
}
BENCHMARK(BM_DesignAvoidanceGeo)->Unit(benchmark::kMillisecond);

}  // namespace
