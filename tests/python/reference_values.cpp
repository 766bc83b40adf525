// Reference numbers for the Python binding tests (tests/python/test_*.py): the same library calls
// the bindings wrap, made from C++ on fixed inputs and printed as JSON (nlohmann writes the shortest
// text that reads back as the same double, so Python compares them with ==). Each record holds its
// inputs and outputs; the Python test feeds the inputs to the binding and asserts identical numbers.
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sk/core/epoch.hpp"
#include "sk/core/frames.hpp"
#include "sk/da/da.hpp"
#include "sk/da/map.hpp"
#include "sk/io/collocation_design.hpp"
#include "sk/io/oem.hpp"
#include "sk/orbit/equinoctial.hpp"
#include "sk/orbit/keplerian.hpp"
#include "sk/orbit/synchronous.hpp"

namespace {

using nlohmann::json;
using sk::Vec6d;

json row(const Vec6d& x) { return json::array({x(0), x(1), x(2), x(3), x(4), x(5)}); }
Vec6d vec(double a, double b, double c, double d, double e, double f) {
  Vec6d x;
  x << a, b, c, d, e, f;
  return x;
}
sk::orbit::CartesianState<double> cart(const Vec6d& x) {
  sk::orbit::CartesianState<double> s;
  s.r = x.head<3>();
  s.v = x.tail<3>();
  return s;
}
Vec6d vec(const sk::orbit::CartesianState<double>& s) {
  Vec6d x;
  x << s.r, s.v;
  return x;
}

}  // namespace

// argv[1]: an OEM file to read (its states and the writer's text of what was read are printed).
int main(int argc, char** argv) {
  using namespace sk;
  json out;

  // Keplerian elements [a, e, i, Ω, ω, ν]: GEO, LEO, Molniya, a hyperbola.
  const std::vector<Vec6d> kep = {vec(42164.17e3, 2.1e-4, 0.8e-3, 1.2, 4.0, 2.5),
                                  vec(7000e3, 0.0012, 1.71, 0.3, 1.1, 5.9),
                                  vec(26560e3, 0.72, 1.1065, 4.2, 4.71, 0.3),
                                  vec(24000e3, 0.05, 3.0, 2.0, 0.7, 0.4)};  // retrograde
  json k2c = json::array();
  for (const auto& k : kep) {
    const orbit::Keplerian e{k(0), k(1), k(2), k(3), k(4), k(5)};
    const Vec6d s = vec(orbit::keplerian_to_cartesian(e));
    const orbit::Keplerian back = orbit::cartesian_to_keplerian(cart(s));
    const orbit::Equinoctial q = orbit::keplerian_to_equinoctial(e);
    const Vec6d qv = vec(q.a, q.h, q.k, q.p, q.q, q.mean_longitude);
    const Vec6d qc = vec(orbit::equinoctial_to_cartesian(q));
    const orbit::Equinoctial qb = orbit::cartesian_to_equinoctial(cart(s));
    const orbit::Keplerian kq = orbit::equinoctial_to_keplerian(q);
    k2c.push_back({{"keplerian", row(k)},
                   {"cartesian", row(s)},
                   {"keplerian_back", row(vec(back.a, back.e, back.i, back.raan, back.argp, back.true_anomaly))},
                   {"equinoctial", row(qv)},
                   {"equinoctial_to_cartesian", row(qc)},
                   {"cartesian_to_equinoctial", row(vec(qb.a, qb.h, qb.k, qb.p, qb.q, qb.mean_longitude))},
                   {"equinoctial_to_keplerian", row(vec(kq.a, kq.e, kq.i, kq.raan, kq.argp, kq.true_anomaly))}});
  }
  out["orbit"] = k2c;

  // Synchronous elements of a GEO state at an epoch (GMST 1982 with UT1 = UTC) and back.
  const Epoch t = Epoch::parse("2010-03-01T10:00:00", TimeScale::UTC);
  const double slot = 19.2 * constants::deg;
  const Vec6d geo = vec(orbit::keplerian_to_cartesian(orbit::Keplerian{42166e3, 3e-4, 1e-3, 0.4, 1.0, 2.0}));
  const orbit::SynchronousElements se = orbit::cartesian_to_synchronous(cart(geo), slot, t);
  out["synchronous"] = {{"epoch_utc", "2010-03-01T10:00:00"},
                        {"slot_longitude", slot},
                        {"cartesian", row(geo)},
                        {"synchronous", row(orbit::to_vector(se))},
                        {"back", row(vec(orbit::synchronous_to_cartesian(se, slot, t)))},
                        {"gmst82", orbit::gmst82_ut1_equals_utc(t)}};

  // Frames at three epochs, zero EOP and a set of EOP values.
  const std::vector<std::string> epochs = {"2004-04-06T07:51:28.386009", "2010-03-01T10:00:00", "2016-12-31T23:59:60.5"};
  EopValues eop;
  eop.xp = -0.140682 * constants::arcsec;
  eop.yp = 0.333309 * constants::arcsec;
  eop.dut1 = -0.4399619;
  eop.lod = 0.0015563;
  eop.dx = -0.000205 * constants::arcsec;
  eop.dy = -0.000136 * constants::arcsec;
  json frames = json::array();
  const Vec6d itrf = vec(-1033479.383, 7901295.2754, 6380356.5958, -3225.636520, -2872.451450, 5531.924446);
  for (const auto& e : epochs) {
    const Epoch te = Epoch::parse(e, TimeScale::UTC);
    for (const std::string to : {"GCRF", "EME2000", "TEME", "TOD", "MOD", "CIRF", "TIRF"}) {
      frames.push_back({{"epoch_utc", e}, {"from", "ITRF"}, {"to", to}, {"state", row(itrf)},
                        {"zero_eop", row(transform_state(itrf, Frame::ITRF, parse_frame(to), te))},
                        {"eop", row(transform_state(itrf, Frame::ITRF, parse_frame(to), te, eop))},
                        {"fk5", row(transform_state(itrf, Frame::ITRF, parse_frame(to), te, eop, EarthModel::IAU1976_FK5))}});
    }
  }
  out["eop"] = {eop.xp, eop.yp, eop.dut1, eop.lod, eop.dx, eop.dy};
  out["frames"] = frames;

  // Epochs in every scale.
  json times = json::array();
  for (const auto& e : epochs) {
    const Epoch te = Epoch::parse(e, TimeScale::UTC);
    json scales;
    for (const auto* s : {"UTC", "TAI", "TT", "TDB", "UT1"}) {
      const auto [jd1, jd2] = te.jd(parse_time_scale(s), -0.4399619);
      scales[s] = {{"jd", {jd1, jd2}}, {"mjd", te.mjd(parse_time_scale(s), -0.4399619)},
                   {"iso", te.to_iso(parse_time_scale(s), 6)}, {"doy", te.to_doy(parse_time_scale(s), 6)}};
    }
    times.push_back({{"epoch_utc", e}, {"scales", scales}, {"tai_minus_utc", te.tai_minus_utc()},
                     {"tdb_minus_tt", te.tdb_minus_tt()}, {"tt_seconds_since_j2000", te.tt_seconds_since_j2000()}});
  }
  out["times"] = times;

  // OEM: read, states, and format_oem of what was read.
  if (argc > 1) {
    const io::Oem oem = io::read_oem(argv[1]);
    json segments = json::array();
    for (const auto& seg : oem.segments) {
      json states = json::array();
      json epochs = json::array();
      for (const auto& l : seg.states) {
        states.push_back(row(l.state));
        epochs.push_back(l.epoch.to_iso(TimeScale::UTC, 6));
      }
      segments.push_back({{"object_name", seg.metadata.object_name}, {"ref_frame", seg.metadata.ref_frame},
                          {"states", states}, {"epochs_utc", epochs}, {"covariances", seg.covariances.size()}});
    }
    out["oem"] = {{"path", argv[1]}, {"segments", segments}, {"formatted", io::format_oem(oem)}};
  }

  // DA: one expression in two variables at order 6 (the Python test evaluates the same expression in
  // the same order of operations), its coefficients, an evaluation, a derivative and an integral.
  {
    const auto ctx = da::make_context(6, 2);
    const da::DA x = da::DA::variable(ctx, 0, 0.5), y = da::DA::variable(ctx, 1, -0.3);
    const da::DA f = da::sin(x) * da::exp(y) / (1.0 + x * x) + da::pow(x, 3) - 2.0 / y + da::sqrt(x + 2.0) * da::atan2(y, x) +
                     da::log(1.0 + x * x) * da::cosh(y) - da::pow(x, 2.5);
    Eigen::VectorXd dx(2);
    dx << 0.01, -0.02;
    auto coefficients = [](const da::DA& a) {
      json c = json::array();
      for (double v : a.coefficients()) c.push_back(v);
      return c;
    };
    out["da"] = {{"order", 6}, {"nvars", 2}, {"centre", {0.5, -0.3}}, {"dx", {0.01, -0.02}},
                 {"coefficients", coefficients(f)}, {"value", da::evaluate(f, dx)},
                 {"deriv0", coefficients(da::deriv(f, 0))}, {"integ1", coefficients(da::integ(f, 1))},
                 {"coefficient_2_1", f.coefficient(std::vector<int>{2, 1})}};
  }
  // Collocation design check (de Bruijn 2017 §3.7 Option 1), as collocation_design_check() calls it.
  {
    const std::string path = std::string(SK_SOURCE_DIR) + "/examples/collocation-option-1.toml";
    json checks = json::array();
    for (const auto& c : sk::collocation::check_design(sk::io::read_collocation_design(path)))
      checks.push_back({{"constraint", c.constraint}, {"value", c.value}, {"limit", c.limit}, {"margin", c.margin},
                        {"unit", c.unit}, {"met", c.met()}});
    out["collocation_design"] = {{"path", path}, {"checks", checks}};
  }
  std::cout << out.dump(1) << "\n";
  return 0;
}
