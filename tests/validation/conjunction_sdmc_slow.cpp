// Hall's 3D-Nc against the simulated-dynamics Monte Carlo (1e6 samples; label slow) on slow and
// long encounters where the 2D methods fail: Alfano 2009 (AAS 09-233) cases 1, 2, 4 and 5 (GEO
// and LEO, relative speeds 0.014-0.52 m/s; CDMs in tests/validation/conjunction_alfano2009, as
// distributed by NASA CARA and Orekit) and a GEO-collocation-like pass at 0.2 m/s. Both methods
// start from the same Gaussians at TCA and the same two-body dynamics; their numerics are
// independent (a time integral of the sphere flux against sampled closest approaches). The
// criterion is the issue's: Hall 3D inside the SDMC 95 % interval.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "sk/conjunction/assess.hpp"
#include "sk/conjunction/probability2d.hpp"
#include "sk/conjunction/probability_hall3d.hpp"
#include "sk/conjunction/sdmc.hpp"
#include "sk/io/cdm.hpp"

namespace sk::conjunction {
namespace {

void compare(const char* name, const ObjectState& p, const ObjectState& s, double hbr, double foster) {
  const Hall3dResult h = pc_hall_3d(p, s, hbr);
  SdmcOptions o;
  o.max_samples = 1'000'000;
  o.span_s = std::make_pair(h.start_s, h.end_s);
  const SdmcResult r = pc_sdmc(p, s, hbr, o);
  std::printf("%s: 2D Foster %.6e  hall3d %.6e  SDMC %.6e [%.6e, %.6e] (%zu hits of %zu%s)\n", name, foster, h.pc, r.pc,
              r.lower, r.upper, r.hits, r.samples, r.importance_sampling ? ", IS" : "");
  EXPECT_GE(h.pc, r.lower) << name;
  EXPECT_LE(h.pc, r.upper) << name;
}

TEST(ConjunctionHall3DvsSdmc, AlfanoCases) {
  for (int n : {1, 2, 4, 5}) {
    char file[128];
    std::snprintf(file, sizeof file, "%s/tests/validation/conjunction_alfano2009/AlfanoTestCase%02d.cdm", SK_SOURCE_DIR, n);
    const Cdm cdm = io::read_cdm_file(file);
    AssessmentOptions ao;
    ao.methods = {"foster"};
    const Assessment a = assess(cdm, ao);
    std::vector<std::string> w;
    const ObjectState p = cdm_object_state(cdm, 0, w), s = cdm_object_state(cdm, 1, w);
    char name[32];
    std::snprintf(name, sizeof name, "Alfano case %d", n);
    EXPECT_TRUE(a.usage.pc2d_assumptions_fail) << name;
    compare(name, p, s, a.hard_body_radius_m, a.pc.at("foster"));
  }
}

// Alfano case 8 (0.0009 m/s) raises the 3D usage flag (the rate has not decayed at ±P/2): Nc
// counts re-entries and is only an upper bound of the probability, so the check is Nc ≥ the
// SDMC lower bound (measured: Nc 0.03644, SDMC 1e6 samples 0.03614 [0.03569, 0.03660]).
TEST(ConjunctionHall3DvsSdmc, AlfanoCase8NcBoundsTheProbability) {
  const Cdm cdm = io::read_cdm_file(std::string(SK_SOURCE_DIR) + "/tests/validation/conjunction_alfano2009/AlfanoTestCase08.cdm");
  std::vector<std::string> w;
  const ObjectState p = cdm_object_state(cdm, 0, w), s = cdm_object_state(cdm, 1, w);
  const Hall3dResult h = pc_hall_3d(p, s, 4.0);
  SdmcOptions o;
  o.max_samples = 1'000'000;
  o.span_s = std::make_pair(h.start_s, h.end_s);
  const SdmcResult r = pc_sdmc(p, s, 4.0, o);
  std::printf("Alfano case 8: hall3d Nc %.6e  SDMC %.6e [%.6e, %.6e]\n", h.nc, r.pc, r.lower, r.upper);
  EXPECT_TRUE(h.span_limited_by_period);
  EXPECT_GE(h.nc, r.lower);
}

TEST(ConjunctionHall3DvsSdmc, SlowGeoCollocationPass) {
  ObjectState p, s;
  const double r = 42164.17e3, v = std::sqrt(3.986004415e14 / r);
  p.state << r, 0.0, 0.0, 0.0, v, 0.0;
  s.state = p.state;
  s.state.head<3>() += Vec3d(8.0, 0.0, -6.0);
  s.state.tail<3>() += Vec3d(0.0, 0.16, 0.12);
  p.covariance.setZero();
  s.covariance.setZero();
  p.covariance.topLeftCorner<3, 3>() = Mat3d::Identity() * 20.0 * 20.0;
  s.covariance.topLeftCorner<3, 3>() = Mat3d::Identity() * 22.0 * 22.0;
  p.covariance.bottomRightCorner<3, 3>() = Mat3d::Identity() * 0.15 * 0.15;
  s.covariance.bottomRightCorner<3, 3>() = Mat3d::Identity() * 0.2 * 0.2;
  ConjunctionGeometry g{p.state.head<3>(), p.state.tail<3>(), s.state.head<3>(), s.state.tail<3>(),
                        Mat3d::Identity() * 400.0, Mat3d::Identity() * 484.0, 10.0};
  compare("GEO collocation pass", p, s, 10.0, pc_foster(project_encounter(g).encounter));
}

}  // namespace
}  // namespace sk::conjunction
