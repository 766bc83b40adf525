// Encounter geometry: RTN frame, encounter-plane frame, covariance repair, and the assessment of
// the shared example CDMs checked against the numbers the messages themselves state (miss
// distance, relative speed, relative position in the primary's RTN frame).
#include <gtest/gtest.h>

#include <string>

#include "sk/conjunction/assess.hpp"
#include "sk/conjunction/encounter.hpp"
#include "sk/core/error.hpp"
#include "sk/io/cdm.hpp"

namespace sk::conjunction {
namespace {

TEST(Encounter, RtnFrameIsOrthonormalAndRadialAlongR) {
  const Vec3d r(7000e3, 1000e3, -300e3), v(-1000.0, 7400.0, 1200.0);
  const Mat3d m = rtn_to_inertial(r, v);
  EXPECT_LT((m.transpose() * m - Mat3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
  EXPECT_LT((m.col(0) * r.norm() - r).norm(), 1e-8);
  EXPECT_NEAR(m.col(2).dot(v), 0.0, 1e-9);   // velocity has no normal component
  EXPECT_GT(m.col(1).dot(v), 0.0);           // and a positive transverse one
}

TEST(Encounter, FrameFollowsSeed003Conventions) {
  const Vec3d rp(0.0, 0.0, 7000e3), vp(-7400.0, 0.0, 0.0), vs(7300.0, -1100.0, -200.0);
  const EncounterFrame f = encounter_frame(rp, vp, vs);
  EXPECT_LT((f.u_eta - (vp - vs).normalized()).norm(), 1e-15);
  EXPECT_LT((f.u_xi - vs.cross(vp).normalized()).norm(), 1e-15);
  EXPECT_LT((f.u_zeta - f.u_xi.cross(f.u_eta)).norm(), 1e-15);
  // Parallel velocities (co-moving pair) still give an orthonormal plane normal to v_rel.
  const EncounterFrame g = encounter_frame(rp, vp, 0.5 * vp);
  EXPECT_NEAR(g.u_xi.dot(g.u_eta), 0.0, 1e-15);
  EXPECT_NEAR(g.u_zeta.dot(g.u_eta), 0.0, 1e-15);
  EXPECT_NEAR(g.u_xi.norm(), 1.0, 1e-15);
}

TEST(Encounter, IndefiniteCovarianceIsRepairedWithWarning) {
  Mat3d c;
  c << 100.0, 0.0, 0.0, 0.0, 50.0, 80.0, 0.0, 80.0, 50.0;  // eigenvalues 100, 130, −30
  const RepairedCovariance r = repair_covariance(c);
  EXPECT_TRUE(r.repaired);
  EXPECT_NEAR(r.smallest_eigenvalue, -30.0, 1e-12);
  Eigen::SelfAdjointEigenSolver<MatXd> eig(r.matrix);
  EXPECT_GT(eig.eigenvalues()(0), 0.0);
  // The positive part is untouched: same eigenvalues 100 and 130.
  EXPECT_NEAR(eig.eigenvalues()(1), 100.0, 1e-9);
  EXPECT_NEAR(eig.eigenvalues()(2), 130.0, 1e-9);
  ConjunctionGeometry g{Vec3d(7000e3, 0, 0), Vec3d(0, 7500, 0), Vec3d(7000e3, 10, 0),
                        Vec3d(0, 0, 7500), c, Mat3d::Identity(), 5.0};
  EXPECT_EQ(project_encounter(g).warnings.size(), 1u);
  EXPECT_FALSE(repair_covariance(Mat3d::Identity()).repaired);
}

std::string data(const std::string& name) {
  return std::string(SK_SHARED_DATA_DIR) + "/ccsds/cdm/" + name;
}

TEST(Assess, RealMessageAgreesWithItsOwnStatedGeometry) {
  // A real CSpOC CDM (ITRF states): MISS_DISTANCE and RELATIVE_SPEED are printed to 1 m and
  // 1 m/s, RELATIVE_POSITION (secondary − primary in the primary's RTN axes) to 0.1 m.
  const Cdm cdm = io::read_cdm_file(data("ION_SCV8_vs_STARLINK_1233.txt"));
  AssessmentOptions o;
  o.hard_body_radius_m = 10.0;
  const Assessment a = assess(cdm, o);
  EXPECT_NEAR(a.miss_distance_m, cdm.miss_distance_m, 1.0);
  EXPECT_NEAR(a.relative_speed_mps, *cdm.relative_speed_mps, 1.0);
  const Vec3d rp = cdm.objects[0].state_km.head<3>() * 1e3;
  const Vec3d vp = cdm.objects[0].state_km.tail<3>() * 1e3 + Vec3d(0, 0, 7.292115e-5).cross(rp);
  const Vec3d rs = cdm.objects[1].state_km.head<3>() * 1e3;
  const Vec3d rel = rtn_to_inertial(rp, vp).transpose() * (rs - rp);
  EXPECT_LT((rel - *cdm.relative_position_rtn_m).cwiseAbs().maxCoeff(), 0.06) << rel.transpose();
  EXPECT_NEAR(a.pc.at("alfano") / a.pc.at("foster"), 1.0, 1e-3);
}

TEST(Assess, BlueBookSamplesMissDistanceAndInconsistentSampleWarned) {
  // The CCSDS 508.0-B-1 samples reuse illustrative numbers: examples 1, 2 and 4 have states that
  // reproduce MISS_DISTANCE and RELATIVE_SPEED to their 1 m, 1 m/s rounding (their
  // RELATIVE_POSITION_T is 23 m off the states); example 3 (GALAXY 15) puts the objects 42 000 km
  // apart for a 104.92 m miss, which the assessment must flag.
  AssessmentOptions o;
  o.hard_body_radius_m = 10.0;
  for (const char* name : {"CDMExample1.txt", "CDMExample1.xml", "CDMExample2.txt", "CDMExample4.txt"}) {
    SCOPED_TRACE(name);
    const Cdm cdm = io::read_cdm_file(data(name));
    const Assessment a = assess(cdm, o);
    EXPECT_NEAR(a.miss_distance_m, cdm.miss_distance_m, 1.0);
    if (cdm.relative_speed_mps) {
      EXPECT_NEAR(a.relative_speed_mps, *cdm.relative_speed_mps, 1.0);
    }
  }
  const Assessment three = assess(io::read_cdm_file(data("CDMExample3.txt")), o);
  bool warned = false;
  for (const auto& w : three.warnings) warned = warned || w.find("MISS_DISTANCE") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(Assess, HardBodyRadiusFromCommentAndErrors) {
  const Cdm cdm = io::read_cdm_file(data("CDMExample1.txt"));
  EXPECT_THROW(assess(cdm), InputError);  // no HBR anywhere in this message
  Cdm with_hbr = cdm;
  with_hbr.hard_body_radius_m = 20.0;
  EXPECT_EQ(assess(with_hbr).hard_body_radius_source, "COMMENT HBR");
  Cdm bad = with_hbr;
  bad.objects[1].state_km(0) = std::nan("");
  EXPECT_THROW(assess(bad), InputError);
  AssessmentOptions unknown;
  unknown.methods = {"guess"};
  EXPECT_THROW(assess(with_hbr, unknown), InputError);
}

}  // namespace
}  // namespace sk::conjunction
