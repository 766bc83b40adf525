// Simulated-dynamics Monte Carlo against the exact 2D integral (Foster) where the short-term
// assumptions hold: data.dat events 1-3 (Pc 0.04-0.14) and CDMExample1 with a 10 m radius
// (Pc 5.7e-8, reached with 5e5 samples only by the importance sampling).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sk/conjunction/assess.hpp"
#include "sk/conjunction/probability2d.hpp"
#include "sk/conjunction/sdmc.hpp"
#include "sk/io/cdm.hpp"

namespace sk::conjunction {
namespace {

std::vector<std::vector<double>> rows(int count) {
  const std::string path = std::string(SK_SHARED_DATA_DIR) + "/conjunctions/data.dat";
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) throw std::runtime_error("cannot read " + path);
  std::vector<std::vector<double>> out;
  while (static_cast<int>(out.size()) < count && std::getline(in, line)) {
    std::vector<double> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(std::stod(cell));
    if (f.size() < 26) throw std::runtime_error(path + ": short row");
    out.push_back(f);
  }
  if (static_cast<int>(out.size()) != count) throw std::runtime_error(path + ": too few rows");
  return out;
}

// 3 standard errors (99.7 % two-sided): four comparisons, so a correct estimator fails one with a
// probability of about 1 %.
TEST(ConjunctionSdmc, AgreesWithFosterOnFastEncounters) {
  for (const auto& f : rows(3)) {
    auto rtn = [](const double* c) -> Mat3d {
      Mat3d m;
      m << c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2];
      return m * 1e6;
    };
    ObjectState p, s;
    p.state << f[2], f[3], f[4], f[5], f[6], f[7];
    s.state << f[14], f[15], f[16], f[17], f[18], f[19];
    p.state *= 1e3;
    s.state *= 1e3;
    p.covariance.setZero();
    s.covariance.setZero();
    p.covariance.topLeftCorner<3, 3>() = covariance_rtn_to_inertial(rtn(&f[8]), p.state.head<3>(), p.state.tail<3>());
    s.covariance.topLeftCorner<3, 3>() = covariance_rtn_to_inertial(rtn(&f[20]), s.state.head<3>(), s.state.tail<3>());
    ConjunctionGeometry g{p.state.head<3>(), p.state.tail<3>(), s.state.head<3>(), s.state.tail<3>(),
                          rtn(&f[8]), rtn(&f[20]), f[1] * 1e3};
    const double foster = pc_foster(project_encounter(g).encounter);
    SdmcOptions o;
    o.max_samples = 200000;
    o.seed = 3000 + static_cast<std::uint64_t>(f[0]);
    o.span_s = std::make_pair(-2.0, 2.0);  // the encounter lasts < 0.5 s (Hall's linear bounds)
    const SdmcResult r = pc_sdmc(p, s, f[1] * 1e3, o);
    std::printf("event %d: Foster %.6e  SDMC %.6e [%.6e, %.6e] se %.2e (%zu hits%s)\n", static_cast<int>(f[0]), foster,
                r.pc, r.lower, r.upper, r.standard_error, r.hits, r.importance_sampling ? ", IS" : "");
    EXPECT_LE(std::abs(r.pc - foster), 3.0 * r.standard_error) << f[0];
  }
}

TEST(ConjunctionSdmc, ReachesPcOfOrder1eMinus7WithImportanceSampling) {
  const Cdm cdm = io::read_cdm_file(std::string(SK_SHARED_DATA_DIR) + "/ccsds/cdm/CDMExample1.txt");
  AssessmentOptions ao;
  ao.methods = {"foster", "hall3d"};
  ao.hard_body_radius_m = 10.0;
  const Assessment a = assess(cdm, ao);
  std::vector<std::string> w;
  const ObjectState p = cdm_object_state(cdm, 0, w), s = cdm_object_state(cdm, 1, w);
  SdmcOptions o;
  o.max_samples = 500000;
  o.span_s = std::make_pair(a.hall3d->start_s, a.hall3d->end_s);
  const SdmcResult r = pc_sdmc(p, s, 10.0, o);
  std::printf("CDMExample1, HBR 10 m: Foster %.6e  hall3d %.6e  SDMC %.6e [%.6e, %.6e] (%zu hits of %zu)\n",
              a.pc.at("foster"), a.pc.at("hall3d"), r.pc, r.lower, r.upper, r.hits, r.samples);
  EXPECT_TRUE(r.importance_sampling);
  EXPECT_GT(r.hits, 1000u);  // plain sampling would expect 0.03 hits
  // The short-term check holds here (a fast LEO encounter): Foster is the truth.
  EXPECT_LE(std::abs(r.pc - a.pc.at("foster")), 3.0 * r.standard_error);
  EXPECT_LT(0.5 * (r.upper - r.lower), 0.1 * r.pc);
}

}  // namespace
}  // namespace sk::conjunction
