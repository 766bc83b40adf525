// A check of a collocation design against the constraints of de Bruijn 2017 Table 3.1 (§3.6, step 7
// of the design process): given the leader's independent contributors (Table 3.2), each follower's
// circular windows of relative e and i and its relative ΔL window (Table 3.3, Option 1), and the
// leader's sensors,
//   C1  the slot: 4 e_max + ΔL_tot ≤ the longitude width (3.75) and i_max ≤ the latitude half-width,
//       e_max and i_max being the independent sums plus the radius of the smallest circle enclosing
//       every satellite's window (for a pair: ½δe_c + ½r, as §3.7 writes it);
//   C2  the minimum radial–normal distance of every pair over its windows (Problem 3.1, exact
//       boundary search, erratum E7) against the safety distance;
//   C3/C4  every follower's ΔL window inside the open ends of each leader sensor's cone over the
//       follower's windows with |φ_a| ≤ φ_a,max (Problem 3.4);
// each with its margin. `stationkeep collocation design FILE` prints them.
//
// Windows beyond circles (fleet, issue #14 item 4): a follower's e or i window may be an annular
// sector about the leader (a rational rectangle, §3.5, Table 3.3 Option 2), checked as its
// convexified set (window_shapes.hpp): C1 takes the smallest circle enclosing the sector, C2 and
// C3/C4 search its boundary and an interior grid. With sectors the fleet must be a leader and one
// follower (de Bruijn 2017 §3.7: follower–follower sector windows "can only be approached
// numerically"). Sensors may sit on followers too: the other satellites' windows are then taken
// relative to that follower (negated for the leader; centre differences and summed radii between
// followers), and so is the ΔL window.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sk/collocation/relative_geometry.hpp"
#include "sk/collocation/sensor_cones.hpp"
#include "sk/collocation/window_shapes.hpp"

namespace sk::collocation {

// The leader's contributors independent of the fleet's configuration (Table 3.2 sums): its own
// control window, the osculating-to-mean amplitude and the uncertainty margin.
struct IndependentContributors {
  double eccentricity = 0.0;    // e radius
  double inclination = 0.0;     // rad, i radius
  double mean_longitude = 0.0;  // rad, full ΔL range
};

struct NamedCone {
  std::string name;
  SensorCone cone;
};

struct FollowerDesign {
  std::string name;
  CircularWindow e, i;           // relative to the leader (follower − leader)
  double dl_lower = 0.0, dl_upper = 0.0;  // relative ΔL window, rad
  std::optional<AnnularSector> e_sector, i_sector;  // when set, in place of the circle
  std::vector<NamedCone> sensors;                   // sensors this follower carries
};

struct CollocationDesign {
  double a = 42164.17e3;                    // m (the a of erratum E7's searches)
  double slot_half_longitude = 0.0;         // rad
  double slot_half_latitude = 0.0;          // rad
  IndependentContributors leader;
  std::vector<NamedCone> leader_sensors;
  std::vector<FollowerDesign> followers;
  double min_distance = 5e3;  // m (C2)
  double phi_a_max = 0.1;     // |φ_a| bound of the cone checks (§3.7)
};

struct DesignCheck {
  std::string constraint;  // "C1 longitude", "C2 L–F1", "C3-earth F1 +ΔL", ...
  double value = 0.0;      // what the design reaches (rad or m)
  double limit = 0.0;      // what the constraint allows
  double margin = 0.0;     // limit − value for upper bounds, value − limit for lower bounds (> 0: met)
  std::string unit;        // "mrad", "km"
  bool met() const { return margin > 0.0; }
};

// Throws InputError for a design that makes no sense (negative radii, empty names, sectors with more
// than one follower, ...).
std::vector<DesignCheck> check_design(const CollocationDesign& design);

// The radius of the smallest circle enclosing the discs (centre c_k, radius r_k).
double enclosing_circle_radius(const std::vector<CircularWindow>& discs);

}  // namespace sk::collocation
