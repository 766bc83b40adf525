// Cost of the frame rotations (both chains) and of the time-scale and EOP look-ups they need.
// Results recorded in docs/notes/timeframes.md.
#include <benchmark/benchmark.h>

#include "sk/core/eop.hpp"
#include "sk/core/frames.hpp"

namespace {

using namespace sk;

EopValues some_eop() {
  EopValues e;
  e.xp = 1e-6;
  e.yp = 1.5e-6;
  e.dut1 = -0.3;
  e.lod = 1e-3;
  e.dx = 1e-9;
  e.dy = -1e-9;
  return e;
}

void rotation(benchmark::State& state, Frame from, Frame to, EarthModel model) {
  Epoch t = Epoch::parse("2004-04-06T07:51:28.386009");
  const EopValues eop = some_eop();
  for (auto _ : state) {
    t += 60.0;  // a new epoch each call, as a propagator would ask
    benchmark::DoNotOptimize(frame_rotation(from, to, t, eop, model));
  }
}
BENCHMARK_CAPTURE(rotation, gcrf_itrf_cio, Frame::GCRF, Frame::ITRF, EarthModel::IAU2006_CIO);
BENCHMARK_CAPTURE(rotation, gcrf_itrf_fk5, Frame::GCRF, Frame::ITRF, EarthModel::IAU1976_FK5);
BENCHMARK_CAPTURE(rotation, eme2000_itrf_fk5, Frame::EME2000, Frame::ITRF, EarthModel::IAU1976_FK5);
BENCHMARK_CAPTURE(rotation, teme_itrf_fk5, Frame::TEME, Frame::ITRF, EarthModel::IAU1976_FK5);
BENCHMARK_CAPTURE(rotation, teme_gcrf_cio, Frame::TEME, Frame::GCRF, EarthModel::IAU2006_CIO);
BENCHMARK_CAPTURE(rotation, gcrf_tod_cio, Frame::GCRF, Frame::TOD, EarthModel::IAU2006_CIO);
BENCHMARK_CAPTURE(rotation, gcrf_eme2000, Frame::GCRF, Frame::EME2000, EarthModel::IAU2006_CIO);

void transform_state_gcrf_itrf(benchmark::State& state) {
  Epoch t = Epoch::parse("2004-04-06T07:51:28.386009");
  const EopValues eop = some_eop();
  Vec6d s;
  s << 42164e3, 0, 0, 0, 3074.7, 0;
  for (auto _ : state) {
    t += 60.0;
    benchmark::DoNotOptimize(transform_state(s, Frame::GCRF, Frame::ITRF, t, eop));
  }
}
BENCHMARK(transform_state_gcrf_itrf);

void epoch_jd_ut1_and_tt(benchmark::State& state) {
  Epoch t = Epoch::parse("2004-04-06T07:51:28.386009");
  for (auto _ : state) {
    t += 60.0;
    benchmark::DoNotOptimize(t.jd(TimeScale::UT1, -0.3));
    benchmark::DoNotOptimize(t.jd(TimeScale::TT));
  }
}
BENCHMARK(epoch_jd_ut1_and_tt);

void epoch_jd_tdb(benchmark::State& state) {
  Epoch t = Epoch::parse("2004-04-06T07:51:28.386009");
  for (auto _ : state) {
    t += 60.0;
    benchmark::DoNotOptimize(t.jd(TimeScale::TDB));
  }
}
BENCHMARK(epoch_jd_tdb);

void eop_table_read_xml(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(
        EopTable::read(std::string(SK_SHARED_DATA_DIR) + "/eop/finals2000A.2002.xml"));
}
BENCHMARK(eop_table_read_xml)->Unit(benchmark::kMillisecond);

void eop_table_at(benchmark::State& state) {
  const EopTable table = EopTable::read(std::string(SK_SHARED_DATA_DIR) + "/eop/eopc04_08_IAU2000.04");
  Epoch t = Epoch::parse("2004-01-02T00:00:00");
  for (auto _ : state) {
    t += 60.0;
    if (!table.covers(t)) t = Epoch::parse("2004-01-02T00:00:00");
    benchmark::DoNotOptimize(table.at(t));
  }
}
BENCHMARK(eop_table_at);

}  // namespace
