// Relative tolerance windows of a fleet follower (de Bruijn 2017 §5.2, Problem 5.1): the follower's
// osculating synchronous elements minus the leader's predicted ones at every CER-th node of the
// follower's plan, kept in a circle about the nominal relative e (5.3) and i (5.4) vectors and in a
// band of relative mean longitude (5.5)–(5.8), with a separate, tighter window at the final node.
// The leader is planned first; its predicted trajectory (its orbit-determination estimate and its
// plan, propagated with the planning force model) is the followers' reference, so that the fleet is
// collocated by construction of the windows (de Bruijn 2017 §3.6) rather than by each satellite's
// absolute windows. Relative elements are taken between osculating elements: the luni-solar and
// geopotential short-period terms are common to both and cancel (de Bruijn 2017 §5.2: "no o2m
// transform is needed for relative states").
//
// The windows enter the follower's linear program as a geo::ConvexTerm: the circles as inscribed
// polygons, the band as two rows, each with a hinge slack like the planner's own windows.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/collocation/window_shapes.hpp"
#include "sk/geo/convex_planner.hpp"

namespace sk::collocation {

// What a follower keeps relative to its leader (follower − leader). A radius or half-width of 0
// means no such window.
struct FollowerWindows {
  std::string leader;                                    // the leader's satellite name
  Eigen::Vector2d e_nominal = Eigen::Vector2d::Zero();   // Δe^nom
  double e_radius = 0.0;                                 // r_e (5.3)
  Eigen::Vector2d i_nominal = Eigen::Vector2d::Zero();   // Δi^nom, rad
  double i_radius = 0.0;                                 // r_i (5.4), rad
  double dl_lower = 0.0, dl_upper = 0.0;                 // relative ΔL band (5.5)–(5.8), rad; equal = none;
                                                         // dl_lower = −∞: an upper bound only (Table 5.6)
  // Rational-rectangle windows (de Bruijn 2017 §3.5, Table 5.6): Δe and Δi in convexified annular
  // sectors about the origin, (5.9)/(5.10), instead of (or besides) the circles; the final node keeps
  // the sector with its tolerances scaled by final_sector_scale (Table 5.6: 0.5), 0 = none.
  std::optional<AnnularSector> e_sector, i_sector;
  double final_sector_scale = 0.0;
  // The final node's tighter windows (Table 5.3: half the path radii), 0 = none.
  double final_e_radius = 0.0, final_i_radius = 0.0;
  double final_dl_lower = 0.0, final_dl_upper = 0.0;
  double window_weight = 0.1;  // w_c of the path windows' hinge slacks, as the planner's own windows
  // The final windows take the place of a single satellite's final targets (Table 5.3: the
  // leader's "fixed final e" is the followers' "tolerance on final e"), so their slacks are weighted
  // as targets (W_a): with w_c, an electric follower finds the slack cheaper than the last 2.5e-5 of
  // relative i (0.11 m/s through configuration B's 45° cant) and ends every cycle on the path window.
  double final_window_weight = 1e3;
  int polygon_sides = 32;

  bool has_dl() const { return dl_upper > dl_lower; }
  bool has_final_dl() const { return final_dl_upper > final_dl_lower; }
  bool has_sectors() const { return e_sector.has_value() || i_sector.has_value(); }
};

// The follower's windows about a leader whose osculating synchronous elements (relative to the
// slot, Δn e_x e_y i_x i_y ΔL) at an epoch are `leader_elements(t)`.
class RelativeWindowTerm final : public geo::ConvexTerm {
 public:
  RelativeWindowTerm(FollowerWindows windows, std::function<Vec6d(const Epoch&)> leader_elements);

  std::string name() const override { return "relative windows to " + windows_.leader; }
  void add_to(geo::ConvexFormulationView& lp, const geo::ConvexProblem& problem) const override;

  const FollowerWindows& windows() const { return windows_; }

 private:
  FollowerWindows windows_;
  std::function<Vec6d(const Epoch&)> leader_;
};

// How far relative elements are from the windows, normalised (≤ 1 inside): ‖Δe − Δe^nom‖/r_e,
// ‖Δi − Δi^nom‖/r_i and |ΔL − mid|/half of the band (an upper bound only: max(ΔL, 0)/upper); for a
// sector the larger of its radial and phase excursions (sector_excursion, the true annular sector);
// 0 for a window that is not set.
struct WindowExcursion {
  double e = 0.0, i = 0.0, dl = 0.0;
};
WindowExcursion relative_window_excursion(const FollowerWindows& windows, const Vec6d& relative_elements);

}  // namespace sk::collocation
