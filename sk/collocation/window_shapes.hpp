// Tolerance windows beyond circles (de Bruijn 2017 §3.5, §5.2): the image of two circular relative
// e/i windows in rational space, the "egg" whose boundary (3.61) parametrises; a rectangle in
// rational space (3.62)–(3.63) realised as annular sectors in relative e and i (3.64)–(3.74); and
// each sector convexified for the follower's convex problem by replacing its inner arc with the
// chord tangent to it at the sector's centre (Fig. 3.16): three half-planes (5.9)/(5.10) plus a
// 2-norm bound about the origin (the outer arc).
//
// Conventions: relative vectors are follower − leader; δω = ϖ̃ − Ω by (3.58) (the phase of Δe minus
// the phase of Δi). de Bruijn 2017 prints (3.73) as δω_c = δϖ̃_c + δΩ_c; with (3.58) it is
// δϖ̃_c − δΩ_c, which the same section also writes (under (3.61)) and which is implemented.
#pragma once

#include <array>
#include <vector>

#include "sk/collocation/relative_geometry.hpp"
#include "sk/core/types.hpp"

namespace sk::collocation {

// normal · x ≤ offset.
struct HalfPlane {
  Vec2d normal = Vec2d::Zero();
  double offset = 0.0;
};

// An annular sector about the origin: ‖x‖ ∈ [radius_min, radius_max] and the phase of x within
// phase_centre ± phase_half_width (rad).
struct AnnularSector {
  double radius_min = 0.0, radius_max = 0.0;
  double phase_centre = 0.0, phase_half_width = 0.0;
  double radius_centre() const { return 0.5 * (radius_min + radius_max); }
};

// Throws InputError (naming `what`) unless 0 < radius_min < radius_max, 0 < half-width < 90° and
// the chord's ends lie inside the outer arc (radius_min / cos(half-width) ≤ radius_max).
void check_sector(const AnnularSector& s, const char* what);

// The three half-planes of the convexified sector: the two radial sides (through the origin) and
// the chord tangent to the inner arc at the centre phase.
std::array<HalfPlane, 3> convexified_sector_half_planes(const AnnularSector& s);

// Inside the convexified sector: the three half-planes and ‖x‖ ≤ radius_max.
bool in_convexified_sector(const AnnularSector& s, const Vec2d& x);
// Inside the (non-convex) annular sector itself.
bool in_annular_sector(const AnnularSector& s, const Vec2d& x);

// Closed form of the convexified sector's area: the wedge of the outer circle, Δ r_max², less the
// triangle between the origin and the chord, r_min² tan Δ.
double convexified_sector_area(const AnnularSector& s);

// Points on the convexified sector's boundary (outer arc, both radial sides, the chord), about
// `per_edge` on each of the four edges.
std::vector<Vec2d> convexified_sector_boundary(const AnnularSector& s, int per_edge);

// The sector with its radial and phase tolerances scaled about its centre (Table 5.6's
// "0.5-annular sector" of the final node: factor 0.5).
AnnularSector scaled_sector(const AnnularSector& s, double factor);

// How far x is from the annular sector, normalised (≤ 1 inside): the larger of
// |‖x‖ − r_c|/Δr and |phase − phase_c|/Δphase.
double sector_excursion(const AnnularSector& s, const Vec2d& x);

// A rectangle in rational space (3.62)–(3.63).
struct RationalRectangle {
  double phi_i_min = 0.0, phi_i_max = 0.0;
  double delta_omega_min = 0.0, delta_omega_max = 0.0;  // rad
};

struct SectorWindows {
  AnnularSector e, i;
};

// (3.64)–(3.74): the annular sectors realising a rational rectangle with φ_i ≥ phi_i_min and
// δω ∈ [delta_omega_min, delta_omega_max], given the smallest relative e magnitude δe_min, the radial
// half-widths Δδe = Δδi (the constraint of Table 3.3, Option 2), the centre phase of the i sector
// δΩ_c, and the share of the phase tolerance Δδω given to e (Δδϖ̃ = share Δδω, ΔδΩ = (1 − share) Δδω,
// (3.72)); δϖ̃_c = δω_c + δΩ_c by (3.58). φ_i,max then follows from (3.74).
SectorWindows sectors_for_rational_rectangle(double phi_i_min, double delta_omega_min, double delta_omega_max,
                                             double delta_e_min, double radial_half_width, double node_centre,
                                             double e_phase_share = 0.5);

// The rational rectangle (3.72)–(3.74) that two annular sectors realise.
RationalRectangle rational_rectangle_of_sectors(const SectorWindows& w);

// (3.61): points (φ_i, δω) on the boundary of the image of circular windows S_e, S_i in rational
// space (the "egg"), θ on `samples` points of [0, 2π); the windows must leave out the origin
// (Assumption 3.11). δω is unwrapped about the centres' δω_c.
std::vector<Vec2d> rational_egg(const CircularWindow& e_window, const CircularWindow& i_window, int samples);

// The rational elements (φ_i, δω) (3.58)–(3.59) of one pair Δe, Δi.
Vec2d rational_point(const Vec2d& delta_e, const Vec2d& delta_i);

}  // namespace sk::collocation
