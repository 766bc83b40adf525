// Hall's 3D-Nc probability (Hall 2021) against outside truth:
//  - Alfano 2009 (AAS 09-233) test cases, the CDMs as distributed by NASA CARA and Orekit
//    (tests/validation/conjunction_alfano2009/), against CARA's published 3D-Nc values
//    (CARA_Analysis_Tools, Pc3D_Hall_Utils/Output_AlfanoTestCases_Pc3D/
//    A09TestCases_01_12_Distributed.csv, column CARA_Pc3D) and Alfano's 1e8-sample Monte Carlo;
//  - fast, short LEO encounters of data.dat, where the 3D integral must equal the exact 2D one.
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
#include "sk/conjunction/probability_hall3d.hpp"
#include "sk/io/cdm.hpp"

namespace sk::conjunction {
namespace {

struct AlfanoCase {
  int number;
  double cara_pc3d;    // CARA_Pc3D
  double cara_pc2d;    // CARA_Pc2D
  double alfano_mc;    // A09_PcMC1e8
};
// From A09TestCases_01_12_Distributed.csv (cases whose CDMs are published; 10 and 12 are not).
// Case 2 (case 1 with HBR 4 m) is left out of this comparison: here Nc = 0.01446 against CARA's
// 0.01557 (−7.1 %), but a Monte Carlo from the same Cartesian Gaussians at TCA gives 0.01466
// [0.01393, 0.01542] (1e5 samples) while CARA's Monte Carlo gives 0.01555: the difference is the
// state PDF (CARA: Gaussian in equinoctial elements), not the integral. Case 2 is checked against
// the simulated-dynamics Monte Carlo of the same Gaussians instead (conjunction_sdmc_slow).
const std::vector<AlfanoCase> alfano_cases = {
    {1, 0.216808362760001, 0.146749500506248, 0.21746714},
    {4, 0.0736404193831196, 0.0493220745447709, 0.07308953},
    {5, 0.0444898133497832, 0.044492344523551, 0.044498913},
};

std::string alfano_file(int n) {
  char name[64];
  std::snprintf(name, sizeof name, "/tests/validation/conjunction_alfano2009/AlfanoTestCase%02d.cdm", n);
  return std::string(SK_SOURCE_DIR) + name;
}

TEST(ConjunctionHall3D, AlfanoCasesAgreeWithCaraPc3D) {
  for (const AlfanoCase& c : alfano_cases) {
    const Cdm cdm = io::read_cdm_file(alfano_file(c.number));
    std::vector<std::string> warnings;
    const ObjectState p = cdm_object_state(cdm, 0, warnings), s = cdm_object_state(cdm, 1, warnings);
    const Hall3dResult h = pc_hall_3d(p, s, *cdm.hard_body_radius_m);
    std::printf("Alfano case %d: hall3d Nc %.6e (1-exp(-Nc) %.6e) over [%.0f, %.0f] s, %d rates; CARA 3D %.6e, "
                "CARA 2D %.6e, Alfano MC %.6e\n",
                c.number, h.nc, h.pc_poisson, h.start_s, h.end_s, h.rate_evaluations, c.cara_pc3d, c.cara_pc2d,
                c.alfano_mc);
    EXPECT_TRUE(h.converged) << c.number;
    // CARA's value re-linearises about the peak overlap of the two PDFs and uses equinoctial
    // Gaussians; this implementation linearises about the means in Cartesian space. 3 % covers
    // that difference on these cases (measured: see docs/notes/conjunction.md); the 2D values
    // differ from CARA 3D by 32-60 % on cases 1, 2 and 4, so the test separates the two.
    EXPECT_NEAR(h.pc / c.cara_pc3d, 1.0, 0.03) << c.number;
  }
}

// Alfano case 8 (MEO, 0.0009 m/s): the rate has not decayed at ±half an orbital period, so the
// encounter is not isolated and Nc counts re-entries: the 3D usage flag must be raised (CARA 3D
// 0.03525, 2D 0.03695; here Nc 0.03644).
TEST(ConjunctionHall3D, FlagsTheNonIsolatedAlfanoCase8) {
  const Cdm cdm = io::read_cdm_file(alfano_file(8));
  AssessmentOptions ao;
  ao.methods = {"foster", "hall3d"};
  const Assessment a = assess(cdm, ao);
  std::printf("Alfano case 8: foster %.6e hall3d %.6e, flags 2D %d 3D %d repaired %d\n", a.pc.at("foster"),
              a.pc.at("hall3d"), a.usage.pc2d_assumptions_fail, a.usage.pc3d_assumptions_fail,
              a.usage.covariance_repaired);
  EXPECT_TRUE(a.usage.pc2d_assumptions_fail);
  EXPECT_TRUE(a.usage.pc3d_assumptions_fail);
  EXPECT_TRUE(a.hall3d->span_limited_by_period);
}

// The fast data.dat events raise no flag (the 2D methods apply), CDMExample1's indefinite 6×6
// covariance is reported as repaired.
TEST(ConjunctionHall3D, UsageFlagsOnFastEncounters) {
  const Cdm cdm = io::read_cdm_file(std::string(SK_SHARED_DATA_DIR) + "/ccsds/cdm/CDMExample1.txt");
  AssessmentOptions ao;
  ao.methods = {"foster", "hall3d"};
  ao.hard_body_radius_m = 10.0;
  const Assessment a = assess(cdm, ao);
  EXPECT_FALSE(a.usage.pc2d_assumptions_fail);
  EXPECT_FALSE(a.usage.pc3d_assumptions_fail);
  EXPECT_TRUE(a.usage.covariance_repaired);  // object 1: smallest eigenvalue −6.1e-3
  EXPECT_LT(a.usage.conjunction_duration_s, 0.05 * a.usage.orbital_period_s);
}

// data.dat rows → states with position-only covariances (the 2D assumption).
struct Event {
  int id;
  ObjectState p, s;
  ConjunctionGeometry g;
};
std::vector<Event> events(int count) {
  const std::string path = std::string(SK_SHARED_DATA_DIR) + "/conjunctions/data.dat";
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) throw std::runtime_error("cannot read " + path);
  auto rtn = [](const double* c) -> Mat3d {
    Mat3d m;
    m << c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2];
    return m * 1e6;
  };
  std::vector<Event> out;
  while (static_cast<int>(out.size()) < count && std::getline(in, line)) {
    std::vector<double> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(std::stod(cell));
    if (f.size() < 26) throw std::runtime_error(path + ": short row");
    Event e;
    e.id = static_cast<int>(f[0]);
    e.p.state << f[2], f[3], f[4], f[5], f[6], f[7];
    e.s.state << f[14], f[15], f[16], f[17], f[18], f[19];
    e.p.state *= 1e3;
    e.s.state *= 1e3;
    e.p.covariance.setZero();
    e.s.covariance.setZero();
    e.p.covariance.topLeftCorner<3, 3>() = covariance_rtn_to_inertial(rtn(&f[8]), e.p.state.head<3>(), e.p.state.tail<3>());
    e.s.covariance.topLeftCorner<3, 3>() = covariance_rtn_to_inertial(rtn(&f[20]), e.s.state.head<3>(), e.s.state.tail<3>());
    e.g = {e.p.state.head<3>(), e.p.state.tail<3>(), e.s.state.head<3>(), e.s.state.tail<3>(), rtn(&f[8]), rtn(&f[20]),
           f[1] * 1e3};
    out.push_back(e);
  }
  if (static_cast<int>(out.size()) != count) throw std::runtime_error(path + ": too few events");
  return out;
}

TEST(ConjunctionHall3D, EqualsThe2DIntegralOnFastShortEncounters) {
  for (const Event& e : events(8)) {
    const double foster = pc_foster(project_encounter(e.g).encounter);
    const Hall3dResult h = pc_hall_3d(e.p, e.s, e.g.hard_body_radius);
    std::printf("event %d: Foster %.9e  hall3d %.9e  (%d rates, span [%.3g, %.3g] s)\n", e.id, foster, h.pc,
                h.rate_evaluations, h.start_s, h.end_s);
    // Rectilinear motion over < 1 s and no velocity uncertainty: the same integral. 1e-5 relative
    // is the time quadrature's tolerance; the sphere rule is the one the Coppola test checks to 1e-6.
    EXPECT_NEAR(h.pc / foster, 1.0, 2e-5) << e.id;
    EXPECT_TRUE(h.converged) << e.id;
  }
}

}  // namespace
}  // namespace sk::conjunction
