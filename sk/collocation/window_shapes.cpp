#include "sk/collocation/window_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sk/core/error.hpp"

namespace sk::collocation {

namespace {

constexpr double pi = 3.14159265358979323846;

Vec2d unit(double phase) { return Vec2d(std::cos(phase), std::sin(phase)); }

// Phase difference wrapped into (−π, π].
double wrapped(double angle) { return std::remainder(angle, 2.0 * pi); }

}  // namespace

void check_sector(const AnnularSector& s, const char* what) {
  const std::string w = what;
  if (!std::isfinite(s.radius_min) || !std::isfinite(s.radius_max) || !(s.radius_min > 0.0) ||
      !(s.radius_max > s.radius_min))
    throw InputError(w + ": an annular sector needs 0 < smallest radius < largest radius");
  if (!std::isfinite(s.phase_centre) || !(s.phase_half_width > 0.0) || !(s.phase_half_width < 0.5 * pi))
    throw InputError(w + ": an annular sector needs a phase width in (0°, 180°)");
  if (s.radius_min / std::cos(s.phase_half_width) > s.radius_max)
    throw InputError(w + ": the chord replacing the inner arc leaves the outer arc (smallest radius / cos(half "
                         "phase width) > largest radius); widen the radii or narrow the phases");
}

std::array<HalfPlane, 3> convexified_sector_half_planes(const AnnularSector& s) {
  const double hi = s.phase_centre + s.phase_half_width, lo = s.phase_centre - s.phase_half_width;
  return {HalfPlane{Vec2d(-std::sin(hi), std::cos(hi)), 0.0},   // phase ≤ hi
          HalfPlane{Vec2d(std::sin(lo), -std::cos(lo)), 0.0},   // phase ≥ lo
          HalfPlane{-unit(s.phase_centre), -s.radius_min}};     // u_c · x ≥ r_min (the chord)
}

bool in_convexified_sector(const AnnularSector& s, const Vec2d& x) {
  for (const HalfPlane& h : convexified_sector_half_planes(s))
    if (h.normal.dot(x) > h.offset) return false;
  return x.norm() <= s.radius_max;
}

bool in_annular_sector(const AnnularSector& s, const Vec2d& x) {
  const double r = x.norm();
  return r >= s.radius_min && r <= s.radius_max &&
         std::abs(wrapped(std::atan2(x.y(), x.x()) - s.phase_centre)) <= s.phase_half_width;
}

double convexified_sector_area(const AnnularSector& s) {
  return s.phase_half_width * s.radius_max * s.radius_max - s.radius_min * s.radius_min * std::tan(s.phase_half_width);
}

std::vector<Vec2d> convexified_sector_boundary(const AnnularSector& s, int per_edge) {
  if (per_edge < 2) throw InputError("convexified_sector_boundary: at least 2 points per edge");
  std::vector<Vec2d> out;
  const double d = s.phase_half_width, c = s.phase_centre;
  const double chord_end = s.radius_min / std::cos(d);  // radius of the chord's ends
  for (int k = 0; k < per_edge; ++k) {
    const double f = static_cast<double>(k) / per_edge;
    out.push_back(s.radius_max * unit(c - d + 2.0 * d * f));                                 // outer arc
    out.push_back((s.radius_max + (chord_end - s.radius_max) * f) * unit(c + d));            // side, out → in
    out.push_back(s.radius_min * unit(c) + s.radius_min * std::tan(d) * (1.0 - 2.0 * f) * unit(c + 0.5 * pi));  // chord
    out.push_back((chord_end + (s.radius_max - chord_end) * f) * unit(c - d));               // side, in → out
  }
  return out;
}

AnnularSector scaled_sector(const AnnularSector& s, double factor) {
  const double rc = s.radius_centre(), dr = 0.5 * (s.radius_max - s.radius_min);
  return {rc - factor * dr, rc + factor * dr, s.phase_centre, factor * s.phase_half_width};
}

double sector_excursion(const AnnularSector& s, const Vec2d& x) {
  const double dr = 0.5 * (s.radius_max - s.radius_min);
  const double radial = std::abs(x.norm() - s.radius_centre()) / dr;
  const double phase = std::abs(wrapped(std::atan2(x.y(), x.x()) - s.phase_centre)) / s.phase_half_width;
  return std::max(radial, phase);
}

SectorWindows sectors_for_rational_rectangle(double phi_i_min, double delta_omega_min, double delta_omega_max,
                                             double delta_e_min, double radial_half_width, double node_centre,
                                             double e_phase_share) {
  for (double v : {phi_i_min, delta_omega_min, delta_omega_max, delta_e_min, radial_half_width, node_centre, e_phase_share})
    if (!std::isfinite(v)) throw InputError("rational rectangle: every parameter must be finite");
  if (!(phi_i_min > 0.0)) throw InputError("rational rectangle: phi_i_min must be positive (Assumption 3.9)");
  if (!(delta_omega_max > delta_omega_min)) throw InputError("rational rectangle: needs delta_omega_min < delta_omega_max");
  if (!(delta_e_min > 0.0) || !(radial_half_width > 0.0))
    throw InputError("rational rectangle: delta_e_min and the radial half-width must be positive");
  if (!(e_phase_share > 0.0) || !(e_phase_share < 1.0)) throw InputError("rational rectangle: the e phase share must lie in (0, 1)");
  const double dw_c = 0.5 * (delta_omega_min + delta_omega_max), dw = 0.5 * (delta_omega_max - delta_omega_min);
  SectorWindows w;
  w.e.radius_min = delta_e_min;                                  // (3.65)
  w.e.radius_max = delta_e_min + 2.0 * radial_half_width;        // (3.64)
  w.e.phase_centre = dw_c + node_centre;                         // (3.73) with (3.58)
  w.e.phase_half_width = e_phase_share * dw;                     // (3.72)
  w.i.radius_min = phi_i_min * w.e.radius_max;                   // (3.74)
  w.i.radius_max = w.i.radius_min + 2.0 * radial_half_width;     // (3.68)–(3.69), Δδi = Δδe
  w.i.phase_centre = node_centre;
  w.i.phase_half_width = (1.0 - e_phase_share) * dw;
  return w;
}

RationalRectangle rational_rectangle_of_sectors(const SectorWindows& w) {
  const double dw_c = w.e.phase_centre - w.i.phase_centre, dw = w.e.phase_half_width + w.i.phase_half_width;
  return {w.i.radius_min / w.e.radius_max, w.i.radius_max / w.e.radius_min, dw_c - dw, dw_c + dw};
}

Vec2d rational_point(const Vec2d& de, const Vec2d& di) {
  return Vec2d(di.norm() / de.norm(), std::atan2(de.y() * di.x() - de.x() * di.y(), de.x() * di.x() + de.y() * di.y()));
}

std::vector<Vec2d> rational_egg(const CircularWindow& e, const CircularWindow& i, int samples) {
  if (!(e.centre.norm() > e.radius) || !(i.centre.norm() > i.radius))
    throw InputError("rational_egg: both windows must leave out the origin (Assumption 3.11)");
  if (samples < 8 || samples > 1000000) throw InputError("rational_egg: samples must lie in [8, 1e6]");
  const double pe = std::atan2(e.centre.y(), e.centre.x()), pi_c = std::atan2(i.centre.y(), i.centre.x());
  const double dw_c = pe - pi_c;
  std::vector<Vec2d> out;
  out.reserve(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    const double theta = 2.0 * pi * k / samples;
    // (3.61), written for δΩ_c = 0; in general both offsets turn with the i-window centre's phase.
    const Vec2d de = e.centre + e.radius * unit(theta + pe);
    const Vec2d di = i.centre + i.radius * unit(theta + pi_c + pi);
    Vec2d p = rational_point(de, di);
    p.y() = dw_c + wrapped(p.y() - dw_c);
    out.push_back(p);
  }
  return out;
}

}  // namespace sk::collocation
