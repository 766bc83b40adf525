// de Bruijn 2017 §3.7, design example Option 2: a rational rectangle (φ_i ≥ 0.9, δω ∈ [−154.7°,
// −126.1°]) realised as annular sectors (δe ∈ [3.5, 4.5]e-4, δi ∈ [4.05, 5.05]e-4, δΩ_c = 40°,
// (3.64)–(3.74)), checked over its convexified sectors. What the thesis states, as outside truth:
// both open ends point +ΔL, so the upper bound ΔL ≤ 0.175 mrad alone keeps the leader's cones free
// (§3.7); with the same sensors on the follower instead, that upper-bound design violates the cones
// (Ch. 5, Figs. 5.21–5.22) and a symmetric window fixes it. Problem 3.4 over the sectors is a
// sampled search (about 1.5 s CPU per check), hence a validation test.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "../unit/collocation/design_example.hpp"
#include "sk/collocation/design_check.hpp"
#include "sk/collocation/window_shapes.hpp"
#include "sk/core/constants.hpp"

namespace {

using namespace sk::collocation;
using sk::constants::deg;

using test::find;

CollocationDesign option_2(double dl_lower, double dl_upper) {
  CollocationDesign d = test::option_1(0.175e-3);
  const SectorWindows w = sectors_for_rational_rectangle(0.9, -154.7 * deg, -126.1 * deg, 3.5e-4, 5e-5, 40.0 * deg);
  d.followers[0].e_sector = w.e;
  d.followers[0].i_sector = w.i;
  d.followers[0].dl_lower = dl_lower;
  d.followers[0].dl_upper = dl_upper;
  return d;
}

bool has(const std::vector<DesignCheck>& checks, const std::string& prefix) {
  for (const auto& c : checks)
    if (c.constraint.rfind(prefix, 0) == 0) return true;
  return false;
}

TEST(CollocationDesignOption2, BothOpenEndsPointPlusSoAnUpperBoundKeepsTheLeadersConesFree) {
  // The lower end is far below anything the cones could reach (Table 5.6: F1's absolute window is
  // ±0.5 mrad): only the upper bound matters.
  const auto checks = check_design(option_2(-0.5e-3, 0.175e-3));
  EXPECT_FALSE(has(checks, "C3 F1 −ΔL"));  // no violation at any ΔL ≤ 0
  EXPECT_FALSE(has(checks, "C4 F1 −ΔL"));
  const DesignCheck& earth = find(checks, "C3 F1 +ΔL");
  const DesignCheck& star = find(checks, "C4 F1 +ΔL");
  EXPECT_TRUE(earth.met()) << earth.limit;
  EXPECT_TRUE(star.met()) << star.limit;
  // §3.7: "φ_L at violation ≥ 0.5" with δe ≥ 3.5e-4: at least 0.175 mrad.
  EXPECT_GE(earth.limit, 0.5 * 3.5e-4);
  EXPECT_GE(star.limit, 0.5 * 3.5e-4);
  EXPECT_TRUE(find(checks, "C2 L–F1").met());
}

TEST(CollocationDesignOption2, SensorsOnTheFollowerNeedTheSymmetricWindow) {
  // The same sensors on the follower: it sees the leader at −ΔL_F ∈ [−0.175, 0.5] mrad.
  auto design = option_2(-0.5e-3, 0.175e-3);
  design.followers[0].sensors = design.leader_sensors;
  design.leader_sensors.clear();
  const auto one_sided = check_design(design);
  EXPECT_FALSE(find(one_sided, "F1.C3 L +ΔL").met());
  EXPECT_FALSE(find(one_sided, "F1.C4 L +ΔL").met());
  // The symmetric ±0.175 mrad window (§3.7: "use the symmetric window for either option").
  design.followers[0].dl_lower = -0.175e-3;
  const auto symmetric = check_design(design);
  for (const auto& c : symmetric)
    if (c.constraint.rfind("F1.", 0) == 0) {
      EXPECT_TRUE(c.met()) << c.constraint;
    }
}

}  // namespace
