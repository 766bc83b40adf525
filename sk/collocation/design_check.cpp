#include "sk/collocation/design_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sk/core/error.hpp"
#include "sk/optim/golden_section.hpp"

namespace sk::collocation {

namespace {

void check_inputs(const CollocationDesign& d) {
  auto finite_non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!(d.a > 0.0) || !std::isfinite(d.a)) throw InputError("collocation design: a must be positive");
  if (!(d.slot_half_longitude > 0.0) || !(d.slot_half_latitude > 0.0) || !std::isfinite(d.slot_half_longitude) ||
      !std::isfinite(d.slot_half_latitude))
    throw InputError("collocation design: the slot half-widths must be positive");
  if (!finite_non_negative(d.leader.eccentricity) || !finite_non_negative(d.leader.inclination) ||
      !finite_non_negative(d.leader.mean_longitude))
    throw InputError("collocation design: the leader's contributors must be finite and not negative");
  if (!finite_non_negative(d.min_distance) || !finite_non_negative(d.phi_a_max))
    throw InputError("collocation design: the safety distance and φ_a bound must be finite and not negative");
  if (d.followers.empty()) throw InputError("collocation design: no follower");
  std::set<std::string> names{"L"};
  for (const auto& f : d.followers) {
    if (f.name.empty() || !names.insert(f.name).second)
      throw InputError("collocation design: follower names must be unique, not empty and not 'L'");
    for (const CircularWindow* w : {&f.e, &f.i})
      if (!w->centre.allFinite() || !finite_non_negative(w->radius))
        throw InputError("collocation design: follower " + f.name + " has a window that is not finite");
    if (!std::isfinite(f.dl_lower) || !std::isfinite(f.dl_upper) || !(f.dl_upper >= f.dl_lower))
      throw InputError("collocation design: follower " + f.name + " needs a ΔL window with lower ≤ upper");
  }
  auto check_cone = [](const NamedCone& s) {
    if (!(s.cone.half_angle > 0.0) || !(s.cone.half_angle < M_PI / 2) || !(std::abs(s.cone.boresight.norm() - 1.0) < 1e-9))
      throw InputError("collocation design: sensor " + s.name + " needs a unit boresight and a half-angle in (0°, 90°)");
  };
  for (const auto& s : d.leader_sensors) check_cone(s);
  bool sectors = false;
  for (const auto& f : d.followers) {
    for (const auto& s : f.sensors) check_cone(s);
    if (f.e_sector) check_sector(*f.e_sector, ("collocation design: follower " + f.name + " e sector").c_str());
    if (f.i_sector) check_sector(*f.i_sector, ("collocation design: follower " + f.name + " i sector").c_str());
    sectors = sectors || f.e_sector || f.i_sector;
  }
  if (sectors && d.followers.size() > 1)
    throw InputError("collocation design: annular-sector windows are checked for a leader and one follower only "
                     "(de Bruijn 2017 §3.7: follower–follower sectors need a numerical analysis)");
}

// A window of relative e or i: a circle, or an annular sector about the origin in its place.
struct Window {
  CircularWindow circle;
  std::optional<AnnularSector> sector;
};
Window e_window(const FollowerDesign& f) { return {f.e, f.e_sector}; }
Window i_window(const FollowerDesign& f) { return {f.i, f.i_sector}; }

// The window seen from the other end of the pair (leader − follower).
Window negated(Window w) {
  w.circle.centre = -w.circle.centre;
  if (w.sector) w.sector->phase_centre += M_PI;
  return w;
}

// Points of a window: its centre and boundary, and for a sector an interior grid of
// interior × interior points (for the searches of C2, whose minimum need not lie on a sector's edge).
std::vector<Vec2d> window_points(const Window& w, int boundary, int interior) {
  std::vector<Vec2d> out;
  if (!w.sector) {
    out.push_back(w.circle.centre);
    for (int k = 0; k < boundary; ++k) {
      const double t = 2.0 * M_PI * k / boundary;
      out.push_back(w.circle.centre + w.circle.radius * Vec2d(std::cos(t), std::sin(t)));
    }
    return out;
  }
  const AnnularSector& s = *w.sector;
  out.push_back(s.radius_centre() * Vec2d(std::cos(s.phase_centre), std::sin(s.phase_centre)));
  for (const Vec2d& p : convexified_sector_boundary(s, std::max(2, boundary / 4))) out.push_back(p);
  for (int a = 0; a < interior; ++a)
    for (int b = 0; b < interior; ++b) {
      const double r = s.radius_min + (s.radius_max - s.radius_min) * (a + 0.5) / interior;
      const double ph = s.phase_centre + s.phase_half_width * (2.0 * (b + 0.5) / interior - 1.0);
      const Vec2d p = r * Vec2d(std::cos(ph), std::sin(ph));
      if (in_convexified_sector(s, p)) out.push_back(p);
    }
  return out;
}

// C2 over windows given as point sets: Soop's form (3.23)–(3.25) at every pair.
double min_distance_over_points(double a, const std::vector<Vec2d>& e, const std::vector<Vec2d>& i) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2d& de : e)
    for (const Vec2d& di : i) best = std::min(best, min_radial_normal_distance_soop(a, de, di));
  return best;
}

// The ΔL open ends of `cone` over the relative windows (e, i) of the observed satellite, checked
// against its relative ΔL window [lower, upper].
void add_cone_checks(std::vector<DesignCheck>& out, const std::string& label, const SensorCone& cone, const Window& e,
                     const Window& i, double lower, double upper, double phi_a_max) {
  const ConeOpenEnds ends = !e.sector && !i.sector
                                ? cone_open_ends_over_windows(e.circle, i.circle, phi_a_max, cone)
                                : cone_open_ends_over_points(window_points(e, 72, 0), window_points(i, 72, 0), phi_a_max, cone);
  if (std::isfinite(ends.positive))
    out.push_back({label + " +ΔL open end", upper, ends.positive, ends.positive - upper, "mrad"});
  if (std::isfinite(ends.negative))
    out.push_back({label + " −ΔL open end", lower, ends.negative, lower - ends.negative, "mrad"});
}

}  // namespace

double enclosing_circle_radius(const std::vector<CircularWindow>& discs) {
  // max_k |c_k − x| + r_k is convex in x; its minimum by nested golden sections over the discs'
  // bounding box (the inner minimum over y is a convex function of x).
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0, scale = 0.0;
  for (const auto& d : discs) {
    x0 = std::min(x0, d.centre.x() - d.radius), x1 = std::max(x1, d.centre.x() + d.radius);
    y0 = std::min(y0, d.centre.y() - d.radius), y1 = std::max(y1, d.centre.y() + d.radius);
  }
  scale = std::max({x1 - x0, y1 - y0, 1e-300});
  const double tolerance = 1e-10 * scale;
  auto cost = [&](double x, double y) {
    double m = 0.0;
    for (const auto& d : discs) m = std::max(m, std::hypot(d.centre.x() - x, d.centre.y() - y) + d.radius);
    return m;
  };
  auto over_y = [&](double x) { return optim::golden_section_minimum([&](double y) { return cost(x, y); }, y0, y1, tolerance).smallest_probe; };
  return optim::golden_section_minimum(over_y, x0, x1, tolerance).smallest_probe;
}

std::vector<DesignCheck> check_design(const CollocationDesign& d) {
  check_inputs(d);
  std::vector<DesignCheck> out;
  // C1 (3.75): the envelope of every satellite's window (the leader's own is its independent sum).
  std::vector<CircularWindow> e_discs{{Vec2d::Zero(), 0.0}}, i_discs{{Vec2d::Zero(), 0.0}};
  double dl_low = 0.0, dl_high = 0.0;
  for (const auto& f : d.followers) {
    // A sector enters as its boundary points (zero-radius discs): the circle enclosing them encloses it.
    for (const auto& [window, discs] : {std::pair{e_window(f), &e_discs}, std::pair{i_window(f), &i_discs}}) {
      if (!window.sector) {
        discs->push_back(window.circle);
        continue;
      }
      for (const Vec2d& p : window_points(window, 180, 0)) discs->push_back({p, 0.0});
    }
    dl_low = std::min(dl_low, f.dl_lower);
    dl_high = std::max(dl_high, f.dl_upper);
  }
  const double e_max = d.leader.eccentricity + enclosing_circle_radius(e_discs);
  const double i_max = d.leader.inclination + enclosing_circle_radius(i_discs);
  const double longitude = 4.0 * e_max + d.leader.mean_longitude + (dl_high - dl_low);
  out.push_back({"C1 longitude (4 e_max + ΔL_tot)", longitude, 2.0 * d.slot_half_longitude,
                 2.0 * d.slot_half_longitude - longitude, "mrad"});
  out.push_back({"C1 latitude (i_max)", i_max, d.slot_half_latitude, d.slot_half_latitude - i_max, "mrad"});
  // C2: every pair; the windows of follower j relative to follower k differ by the centres, radii add.
  FollowerDesign leader;
  leader.name = "L";
  std::vector<FollowerDesign> all{leader};
  all.insert(all.end(), d.followers.begin(), d.followers.end());
  for (std::size_t j = 0; j < all.size(); ++j)
    for (std::size_t k = j + 1; k < all.size(); ++k) {
      if (all[k].e_sector || all[k].i_sector) {  // leader–follower (check_inputs: one follower only)
        const double rho = min_distance_over_points(d.a, window_points(e_window(all[k]), 720, 20),
                                                    window_points(i_window(all[k]), 720, 20));
        out.push_back({"C2 " + all[j].name + "–" + all[k].name, rho, d.min_distance, rho - d.min_distance, "km"});
        continue;
      }
      const CircularWindow e{all[k].e.centre - all[j].e.centre, all[k].e.radius + all[j].e.radius};
      const CircularWindow i{all[k].i.centre - all[j].i.centre, all[k].i.radius + all[j].i.radius};
      const double rho = worst_case_circular_windows(d.a, e, i).distance;
      out.push_back({"C2 " + all[j].name + "–" + all[k].name, rho, d.min_distance, rho - d.min_distance, "km"});
    }
  // C3/C4: the follower's ΔL window inside each leader sensor's open ends.
  for (const auto& s : d.leader_sensors)
    for (const auto& f : d.followers)
      add_cone_checks(out, s.name + " " + f.name, s.cone, e_window(f), i_window(f), f.dl_lower, f.dl_upper, d.phi_a_max);
  // Sensors on a follower: the leader seen from it (negated windows and ΔL window), and every other
  // follower (circles: centre differences, summed radii; the ΔL windows' difference).
  for (const auto& f : d.followers)
    for (const auto& s : f.sensors) {
      const std::string carrier = f.name + "." + s.name + " ";
      add_cone_checks(out, carrier + "L", s.cone, negated(e_window(f)), negated(i_window(f)), -f.dl_upper, -f.dl_lower,
                      d.phi_a_max);
      for (const auto& g : d.followers) {
        if (&g == &f) continue;
        const Window e{{g.e.centre - f.e.centre, g.e.radius + f.e.radius}, std::nullopt};
        const Window i{{g.i.centre - f.i.centre, g.i.radius + f.i.radius}, std::nullopt};
        add_cone_checks(out, carrier + g.name, s.cone, e, i, g.dl_lower - f.dl_upper, g.dl_upper - f.dl_lower, d.phi_a_max);
      }
    }
  return out;
}

}  // namespace sk::collocation
