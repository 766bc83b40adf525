// Sensor-cone avoidance between collocated GEO satellites, de Bruijn 2017 §3.4 (eqs. 3.44–3.53,
// Problems 3.3–3.6) in the rational relative elements of §2.5 (see relative_geometry.hpp for the
// convention). A sensor on the primary (the carrier) has a cone K_s(b̂, β) = {ρ : ρ·b̂ ≥ ‖ρ‖ cos β}
// (3.44) in the primary's RTN frame (R, T, N); the secondary must stay outside it (3.45).
//
// In rational form the secondary's relative position over one orbit is
//   ρ/(aδe) = (φ_a − cos δM, φ_L + 2 sin δM, φ_i sin(δM + δω))                    (2.47)
// so for given (φ_a, φ_i, δω) the relative orbit is a fixed ellipse shifted along T by φ_L: the
// "open end" is the smallest shift |φ_L| (in each direction) that brings some point of the orbit
// into the cone (Problems 3.5/3.6).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sk/collocation/relative_geometry.hpp"
#include "sk/core/types.hpp"

namespace sk::collocation {

struct SensorCone {
  Vec3d boresight = Vec3d(-1.0, 0.0, 0.0);  // unit vector in the carrier's RTN frame
  double half_angle = 0.0;                   // β_s, rad, in (0, π/2)
};

// The sensors of de Bruijn 2017 Table 3.1: C3, the Earth-pointing payload (boresight −R, 9°), and C4,
// the star sensor pointing North-East (boresight (0, cos 30°, sin 30°), 26°).
SensorCone earth_sensor_table_3_1();
SensorCone star_sensor_table_3_1();

// (3.50): with ΔL = 0 and Δn = 0 the relative orbit is a centred ellipse in the plane normal to
// δh_φ (2.48); it avoids the cone for the whole orbit iff |δh_φ·b̂| ≥ ‖δh_φ‖ sin β_s.
bool orbit_plane_clears_cone(const RationalElements& r, const SensorCone& cone);

// The open ends of Problems 3.5 (fixed φ_a) and 3.6 (φ_a over a range): the smallest φ_L ≥ 0 and the
// largest φ_L ≤ 0 at which some δM puts the secondary inside the cone. +∞ / −∞ when no shift in
// that direction violates; 0 when the orbit violates already at φ_L = 0.
struct ConeOpenEnds {
  double positive = 0.0;  // smallest violating φ_L ≥ 0
  double negative = 0.0;  // largest violating φ_L ≤ 0
};
ConeOpenEnds cone_open_ends(double phi_a, double phi_i, double delta_omega, const SensorCone& cone,
                            int anomaly_grid = 3600);
ConeOpenEnds cone_open_ends(double phi_a_min, double phi_a_max, double phi_i, double delta_omega,
                            const SensorCone& cone, int phi_a_grid = 21, int anomaly_grid = 3600);

// Problem 3.4 on circular windows (in metres of mean longitude: ΔL in rad): the open ends in ΔL over
// every Δe ∈ S_e, Δi ∈ S_i on the windows' boundaries (3.61) and |φ_a| ≤ phi_a_max, i.e. the
// smallest ΔL ≥ 0 and the largest ΔL ≤ 0 that a violating configuration needs. `boundary_grid`
// points per circle.
ConeOpenEnds cone_open_ends_over_windows(const CircularWindow& e_window, const CircularWindow& i_window,
                                         double phi_a_max, const SensorCone& cone, int boundary_grid = 72,
                                         int anomaly_grid = 720);

// Problem 3.4 over any windows given as points (their boundaries, and interior points if wanted):
// the open ends in ΔL over every pair (Δe, Δi) of the two point sets and |φ_a| ≤ phi_a_max. No
// point may be the origin (Assumption 3.11). (fleet, issue #14 item 4: the sectors of §3.5.)
ConeOpenEnds cone_open_ends_over_points(const std::vector<Vec2d>& e_points, const std::vector<Vec2d>& i_points,
                                        double phi_a_max, const SensorCone& cone, int anomaly_grid = 720);

}  // namespace sk::collocation
