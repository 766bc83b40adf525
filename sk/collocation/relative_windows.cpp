#include "sk/collocation/relative_windows.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "sk/core/error.hpp"
#include "sk/optim/linear_program.hpp"

namespace sk::collocation {

namespace {

void check_windows(const FollowerWindows& w) {
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (w.leader.empty()) throw InputError("relative windows: the leader is not named");
  if (!non_negative(w.e_radius) || !non_negative(w.i_radius) || !non_negative(w.final_e_radius) ||
      !non_negative(w.final_i_radius))
    throw InputError("relative windows: radii must be finite and not negative");
  if (!w.e_nominal.allFinite() || !w.i_nominal.allFinite())
    throw InputError("relative windows: nominal relative e and i must be finite");
  for (double v : {w.dl_upper, w.final_dl_upper})
    if (!std::isfinite(v)) throw InputError("relative windows: ΔL bounds must be finite");
  for (double v : {w.dl_lower, w.final_dl_lower})
    if (std::isnan(v) || v == std::numeric_limits<double>::infinity())
      throw InputError("relative windows: ΔL bounds must be finite");
  if ((std::isinf(w.dl_lower) && !(w.dl_upper > 0.0)) || (std::isinf(w.final_dl_lower) && !(w.final_dl_upper > 0.0)))
    throw InputError("relative windows: an upper ΔL bound alone must be positive");
  if (w.e_sector) check_sector(*w.e_sector, "relative windows: e sector");
  if (w.i_sector) check_sector(*w.i_sector, "relative windows: i sector");
  if (!std::isfinite(w.final_sector_scale) || w.final_sector_scale < 0.0 || w.final_sector_scale > 1.0)
    throw InputError("relative windows: the final sector scale must lie in [0, 1]");
  if (w.dl_upper < w.dl_lower || w.final_dl_upper < w.final_dl_lower)
    throw InputError("relative windows: a ΔL band needs lower ≤ upper");
  if (!(w.window_weight > 0.0) || !std::isfinite(w.window_weight) || !(w.final_window_weight > 0.0) ||
      !std::isfinite(w.final_window_weight))
    throw InputError("relative windows: the slack weights must be positive");
  if (w.polygon_sides < 8) throw InputError("relative windows: the polygon needs at least 8 sides");
}

// ‖x_F − x_L − nominal‖ ≤ r on the 2-vector of elements (e, e+1): with the LP's scaled columns
// c = x/s, nᵀ(s c − x_L − nominal)/r ≤ cos(π/M) (1 + slack) per side.
void add_circle(geo::ConvexFormulationView& lp, int b, int e, const Eigen::Vector2d& leader,
                const Eigen::Vector2d& nominal, double radius, const FollowerWindows& w, double weight,
                const std::string& label) {
  const optim::PolygonWindow polygon = optim::inscribed_polygon(w.polygon_sides);
  const int node = lp.boundary_node(b);
  const int slack = lp.add_slack(weight, label, node);
  const double s = lp.element_scale(e);
  const Eigen::Vector2d centre = leader + nominal;
  for (const Eigen::Vector2d& normal : polygon.normals) {
    const int row = lp.program().add_row(-optim::infinity, polygon.offset_factor + normal.dot(centre) / radius);
    lp.program().add_coefficient(row, lp.state_column(b, e), normal.x() * s / radius);
    lp.program().add_coefficient(row, lp.state_column(b, e + 1), normal.y() * s / radius);
    lp.program().add_coefficient(row, slack, -polygon.offset_factor);
  }
}

// (5.9)/(5.10): x_F − x_L in the convexified annular sector: the two radial sides and the chord,
// nᵀ(s c − x_L) ≤ offset, normalised by the sector's radial width, and the outer arc as the inscribed
// polygon of radius r_max about the leader; one hinge slack (in units of the radial width and of
// r_max) for the window.
void add_sector(geo::ConvexFormulationView& lp, int b, int e, const Eigen::Vector2d& leader, const AnnularSector& sector,
                const FollowerWindows& w, double weight, const std::string& label) {
  const int node = lp.boundary_node(b);
  const int slack = lp.add_slack(weight, label, node);
  const double s = lp.element_scale(e);
  const double width = sector.radius_max - sector.radius_min;
  for (const HalfPlane& h : convexified_sector_half_planes(sector)) {
    const int row = lp.program().add_row(-optim::infinity, (h.offset + h.normal.dot(leader)) / width);
    lp.program().add_coefficient(row, lp.state_column(b, e), h.normal.x() * s / width);
    lp.program().add_coefficient(row, lp.state_column(b, e + 1), h.normal.y() * s / width);
    lp.program().add_coefficient(row, slack, -1.0);
  }
  const optim::PolygonWindow polygon = optim::inscribed_polygon(w.polygon_sides);
  const double radius = sector.radius_max;
  for (const Eigen::Vector2d& normal : polygon.normals) {
    const int row = lp.program().add_row(-optim::infinity, polygon.offset_factor + normal.dot(leader) / radius);
    lp.program().add_coefficient(row, lp.state_column(b, e), normal.x() * s / radius);
    lp.program().add_coefficient(row, lp.state_column(b, e + 1), normal.y() * s / radius);
    lp.program().add_coefficient(row, slack, -polygon.offset_factor);
  }
}

// lower ≤ ΔL_F − ΔL_L ≤ upper, normalised by the half-width, with two hinge slacks; an upper bound
// alone (lower = −∞) is normalised by the bound.
void add_band(geo::ConvexFormulationView& lp, int b, double leader, double lower, double upper, double weight,
              const std::string& label) {
  const int node = lp.boundary_node(b);
  if (std::isinf(lower)) {
    const double scale = upper;
    const int row = lp.program().add_row(-optim::infinity, (leader + upper) / scale);
    lp.program().add_coefficient(row, lp.state_column(b, 5), lp.element_scale(5) / scale);
    lp.program().add_coefficient(row, lp.add_slack(weight, label + " upper", node), -1.0);
    return;
  }
  const double mid = 0.5 * (lower + upper), half = 0.5 * (upper - lower);
  const double shift = (leader + mid) / half;
  const int row = lp.program().add_row(-1.0 + shift, 1.0 + shift);
  lp.program().add_coefficient(row, lp.state_column(b, 5), lp.element_scale(5) / half);
  lp.program().add_coefficient(row, lp.add_slack(weight, label + " upper", node), -1.0);
  lp.program().add_coefficient(row, lp.add_slack(weight, label + " lower", node), 1.0);
}

}  // namespace

RelativeWindowTerm::RelativeWindowTerm(FollowerWindows windows, std::function<Vec6d(const Epoch&)> leader_elements)
    : windows_(std::move(windows)), leader_(std::move(leader_elements)) {
  check_windows(windows_);
  if (!leader_) throw InputError("relative windows: no leader trajectory");
}

void RelativeWindowTerm::add_to(geo::ConvexFormulationView& lp, const geo::ConvexProblem&) const {
  const FollowerWindows& w = windows_;
  const std::string prefix = "relative (" + w.leader + ") ";
  for (int b = 1; b <= lp.segments(); ++b) {
    if (!lp.has_state_column(b)) continue;
    const Epoch t = lp.node_epoch(lp.boundary_node(b));
    const Vec6d leader = leader_(t);
    if (!leader.allFinite()) throw NumericalError("relative windows: the leader's elements at " + t.to_iso() + " are not finite");
    const bool final = b == lp.segments();
    const double path = w.window_weight, last = w.final_window_weight;
    if (w.e_radius > 0.0) add_circle(lp, b, 1, leader.segment<2>(1), w.e_nominal, w.e_radius, w, path, prefix + "path e");
    if (w.i_radius > 0.0) add_circle(lp, b, 3, leader.segment<2>(3), w.i_nominal, w.i_radius, w, path, prefix + "path i");
    if (w.e_sector) add_sector(lp, b, 1, leader.segment<2>(1), *w.e_sector, w, path, prefix + "path e sector");
    if (w.i_sector) add_sector(lp, b, 3, leader.segment<2>(3), *w.i_sector, w, path, prefix + "path i sector");
    if (w.has_dl()) add_band(lp, b, leader(5), w.dl_lower, w.dl_upper, path, prefix + "path ΔL");
    if (!final) continue;
    if (w.final_sector_scale > 0.0) {
      if (w.e_sector)
        add_sector(lp, b, 1, leader.segment<2>(1), scaled_sector(*w.e_sector, w.final_sector_scale), w, last, prefix + "final e sector");
      if (w.i_sector)
        add_sector(lp, b, 3, leader.segment<2>(3), scaled_sector(*w.i_sector, w.final_sector_scale), w, last, prefix + "final i sector");
    }
    if (w.final_e_radius > 0.0)
      add_circle(lp, b, 1, leader.segment<2>(1), w.e_nominal, w.final_e_radius, w, last, prefix + "final e");
    if (w.final_i_radius > 0.0)
      add_circle(lp, b, 3, leader.segment<2>(3), w.i_nominal, w.final_i_radius, w, last, prefix + "final i");
    if (w.has_final_dl()) add_band(lp, b, leader(5), w.final_dl_lower, w.final_dl_upper, last, prefix + "final ΔL");
  }
}

WindowExcursion relative_window_excursion(const FollowerWindows& w, const Vec6d& x) {
  WindowExcursion out;
  if (w.e_radius > 0.0) out.e = (x.segment<2>(1) - w.e_nominal).norm() / w.e_radius;
  if (w.i_radius > 0.0) out.i = (x.segment<2>(3) - w.i_nominal).norm() / w.i_radius;
  if (w.e_sector) out.e = std::max(out.e, sector_excursion(*w.e_sector, x.segment<2>(1)));
  if (w.i_sector) out.i = std::max(out.i, sector_excursion(*w.i_sector, x.segment<2>(3)));
  if (w.has_dl() && std::isinf(w.dl_lower)) {
    out.dl = std::max(x(5), 0.0) / w.dl_upper;
  } else if (w.has_dl()) {
    const double mid = 0.5 * (w.dl_lower + w.dl_upper), half = 0.5 * (w.dl_upper - w.dl_lower);
    out.dl = std::abs(x(5) - mid) / half;
  }
  return out;
}

}  // namespace sk::collocation
