// The glare cone of mixed manoeuvres (Cavallari 2019 §5.2): a thrust direction within δ_admissible
// (+ a 0.1° margin) of the satellite→Sun direction s is forbidden (a star tracker looks along the
// thrust; δ_admissible ≈ 30°). A mixed burn points in the TN plane at γ from N toward T; its angular
// distance from s is
//     δ_dist(γ) = arccos(cos γ cos b + sin γ sin b cos β)                      (eq. 5.1, corrected)
// with b = ∠(N, s) and β the angle between the TN and sN planes. Its extrema are at
// γ̂ = arctan(tan b cos β) and γ̂ + π; the forbidden set {δ_dist < δ_lim} is an interval (γ1, γ2)
// around the minimum whose ends are found by Newton's method (as in the thesis). From it:
//  - γ+, the largest tilt from +N (γ = 0) toward +T that stays outside, ≤ γ_max; 0 when the
//    interval covers +N;
//  - γ−, the same from −N (γ = π) toward +T (decreasing γ); 0 when the interval covers −N;
//  - γ+ = γ− = γ_max when the cone misses the TN plane or the satellite is in eclipse.
// (The digest's §3.8 reading of the garbled γ± text; only the +T half-plane is used.)
#pragma once

#include "sk/core/constants.hpp"
#include "sk/core/types.hpp"

namespace sk::leo {

struct GlareCone {
  double admissible_angle = 30.0 * constants::deg;  // δ_admissible (project default: a star tracker)
  double margin = 0.1 * constants::deg;             // Cavallari 2019 §5.2
  double limit() const { return admissible_angle + margin; }
};

// The satellite→Sun unit vector in the satellite frame ρTN (T along the velocity, N along r × v,
// ρ = T × N), from a state (r, v) and the Sun's position in the same frame (m). Parallax included.
Vec3d sun_direction_rtn(const Vec6d& state, const Vec3d& sun_position);

// b = ∠(N, s) ∈ [0, π] and β ∈ [0, π], the angle between the TN plane and the sN plane (from T).
struct GlareAngles {
  double b = 0.0, beta = 0.0;
};
GlareAngles glare_angles(const Vec3d& sun_rtn);

// δ_dist(γ) = arccos(cos γ cos b + sin γ sin b cos β), rad.
double glare_distance(double gamma, double b, double beta);
// The direction of least distance, γ̂ = atan2(sin b cos β, cos b) ∈ (−π, π].
double glare_closest_tilt(double b, double beta);

// The forbidden interval (γ1, γ2) = (γ̂ − w, γ̂ + w), γ1 < γ2, or none.
struct GlareInterval {
  bool exists = false;
  double lower = 0.0, upper = 0.0;  // γ1, γ2 (rad; γ1 may be negative, γ2 may exceed π)
  int newton_iterations = 0;
};
// The roots of δ_dist(γ) − δ_lim by Newton's method on γ ∈ [γ̂, γ̂ + π/2] (safeguarded by
// bisection, to 1e-13 rad); the lower one by symmetry about γ̂. InputError for a limit outside
// (0, 90°) or a non-finite angle.
GlareInterval glare_forbidden_interval(double b, double beta, double limit);

struct MixedTilts {
  double plus = 0.0, minus = 0.0;  // γ+, γ−, rad
};
// γ+ and γ− for one instant. InputError for γ_max outside [0, 45°] or a non-unit Sun direction.
MixedTilts mixed_tilts(const Vec3d& sun_rtn, bool eclipse, double gamma_max, const GlareCone& cone = {});

}  // namespace sk::leo
