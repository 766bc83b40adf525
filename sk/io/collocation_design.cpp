#include "sk/io/collocation_design.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/core/input_file.hpp"
#include "sk/io/detail/toml_table.hpp"
#include "sk/io/toml_guard.hpp"

namespace sk::io {

namespace {

using constants::deg;
using detail::StrictTable;

constexpr std::size_t max_design_bytes = 1 << 20;
constexpr std::size_t max_followers = 64;  // 2,080 pairs of Problem 3.1 searches (~10 ms each)

std::string fmt_bound(double b) { return fmt::format("{:g}", b); }

// A window centre: [x, y] (`key`) or [magnitude, angle_deg] (`key`_polar), not both.
Eigen::Vector2d centre(StrictTable& t, const std::string& key, double bound) {
  const std::string polar = key + "_polar";
  if (t.has(key) && t.has(polar)) t.fail(polar, "give " + key + " or " + polar + ", not both");
  if (!t.has(key) && !t.has(polar)) t.fail_missing(key);
  Eigen::Vector2d v;
  if (t.has(key)) {
    v = t.vector2(key, Eigen::Vector2d::Zero());
    if (v.cwiseAbs().maxCoeff() > bound) t.fail(key, "entries must be below " + fmt_bound(bound) + " in magnitude");
    return v;
  }
  const Eigen::Vector2d p = t.vector2(polar, Eigen::Vector2d::Zero());
  if (!(p.x() >= 0.0) || p.x() > bound) t.fail(polar, "the magnitude must be in [0, " + fmt_bound(bound) + "]");
  if (std::abs(p.y()) > 360.0) t.fail(polar, "the angle must be in [−360°, 360°]");
  return p.x() * Eigen::Vector2d(std::cos(p.y() * deg), std::sin(p.y() * deg));
}

// [[leader.sensor]] / [[follower.sensor]]: name, boresight_rtn, half_angle_deg.
std::vector<collocation::NamedCone> sensors(StrictTable& owner) {
  std::vector<collocation::NamedCone> out;
  if (!owner.has("sensor")) return out;
  std::set<std::string> names;
  for (StrictTable s : owner.tables("sensor")) {
    collocation::NamedCone cone;
    cone.name = s.string("name");
    if (!names.insert(cone.name).second) s.fail("name", "two sensors have this name");
    const Vec3d b = s.vector3("boresight_rtn");
    if (!(b.norm() > 1e-9)) s.fail("boresight_rtn", "must not be the zero vector");
    cone.cone.boresight = b.normalized();
    cone.cone.half_angle = s.required_bounded("half_angle_deg", 0.0, 90.0, true, true) * deg;
    s.finish();
    out.push_back(cone);
  }
  return out;
}

// fleet (issue #14 item 4): an annular-sector window, `radii` = [smallest, largest] magnitude and
// `phase` = [lowest, highest] phase in degrees (de Bruijn 2017 (3.64)–(3.71)).
std::optional<collocation::AnnularSector> sector(StrictTable& t, const std::string& radii, const std::string& phase,
                                                 double bound) {
  if (!t.has(radii) && !t.has(phase)) return std::nullopt;
  if (!t.has(radii)) t.fail(phase, "needs " + radii + " as well");
  if (!t.has(phase)) t.fail(radii, "needs " + phase + " as well");
  const Eigen::Vector2d r = t.vector2(radii, Eigen::Vector2d::Zero());
  if (!(r.x() > 0.0) || !(r.y() > r.x()) || r.y() > bound)
    t.fail(radii, "needs [smallest, largest] with 0 < smallest < largest <= " + fmt_bound(bound));
  const Eigen::Vector2d p = t.vector2(phase, Eigen::Vector2d::Zero());
  if (std::abs(p.x()) > 360.0 || std::abs(p.y()) > 360.0 || !(p.y() > p.x()) || !(p.y() - p.x() < 180.0))
    t.fail(phase, "needs [lowest, highest] in degrees within ±360°, lowest < highest, less than 180° apart");
  const collocation::AnnularSector s{r.x(), r.y(), 0.5 * (p.x() + p.y()) * deg, 0.5 * (p.y() - p.x()) * deg};
  if (s.radius_min / std::cos(s.phase_half_width) > s.radius_max)
    t.fail(radii, "the chord replacing the inner arc leaves the outer arc: widen the radii or narrow the phases");
  return s;
}

}  // namespace

collocation::CollocationDesign parse_collocation_design(std::string_view text, const std::string& source) {
  if (text.size() > max_design_bytes) throw InputError(source, 0, "", "the design file is larger than 1 MiB");
  if (const std::size_t bad = find_invalid_utf8(text); bad != std::string_view::npos)
    throw InputError(source, 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(bad), '\n')), "",
                     "not UTF-8 text (byte " + std::to_string(bad) + ")");
  check_toml_text(text, source);
  const toml::table root = detail::parse_toml(text, source);
  StrictTable top(&root, source, "", 1);
  collocation::CollocationDesign d;
  d.a = top.bounded("a_m", 42164.17e3, 4.0e7, 4.5e7);
  d.min_distance = top.bounded("min_distance_km", 5.0, 0.0, 1000.0) * 1e3;
  d.phi_a_max = top.bounded("phi_a_max", 0.1, 0.0, 2.0);
  {
    StrictTable slot = top.table("slot");
    d.slot_half_longitude = slot.required_bounded("half_width_longitude_deg", 0.0, 5.0, true) * deg;
    d.slot_half_latitude = slot.required_bounded("half_width_latitude_deg", 0.0, 5.0, true) * deg;
    slot.finish();
  }
  {
    StrictTable leader = top.table("leader");
    d.leader.eccentricity = leader.required_bounded("e", 0.0, 0.01);
    d.leader.inclination = leader.required_bounded("i_rad", 0.0, 0.1);
    d.leader.mean_longitude = leader.required_bounded("dl_rad", 0.0, 0.1);
    d.leader_sensors = sensors(leader);
    leader.finish();
  }
  const auto followers = top.tables("follower");
  if (followers.size() > max_followers)
    top.fail("follower", std::to_string(followers.size()) + " followers (limit " + std::to_string(max_followers) + ")");
  std::set<std::string> names{"L"};
  for (StrictTable f : followers) {
    collocation::FollowerDesign w;
    w.name = f.string("name");
    if (!names.insert(w.name).second) f.fail("name", "names must be unique (\"L\" is the leader)");
    // A circle (centre and radius) or a sector, for e and for i.
    if (f.has("e_sector") || f.has("e_sector_phase_deg")) {
      for (const char* k : {"e_centre", "e_centre_polar", "e_radius"})
        if (f.has(k)) f.fail(k, "give e_sector or a circle (e_centre, e_radius), not both");
      w.e_sector = sector(f, "e_sector", "e_sector_phase_deg", 0.01);
    } else {
      w.e.centre = centre(f, "e_centre", 0.01);
      w.e.radius = f.required_bounded("e_radius", 0.0, 0.01);
    }
    if (f.has("i_sector_rad") || f.has("i_sector_phase_deg")) {
      for (const char* k : {"i_centre_rad", "i_centre_rad_polar", "i_radius_rad"})
        if (f.has(k)) f.fail(k, "give i_sector_rad or a circle (i_centre_rad, i_radius_rad), not both");
      w.i_sector = sector(f, "i_sector_rad", "i_sector_phase_deg", 0.1);
    } else {
      w.i.centre = centre(f, "i_centre_rad", 0.1);
      w.i.radius = f.required_bounded("i_radius_rad", 0.0, 0.1);
    }
    w.sensors = sensors(f);
    const Eigen::Vector2d dl = f.vector2("dl_window_rad", Eigen::Vector2d::Zero());
    if (!f.has("dl_window_rad")) f.fail_missing("dl_window_rad");
    if (dl.cwiseAbs().maxCoeff() > 0.1) f.fail("dl_window_rad", "entries must be below 0.1 rad in magnitude");
    if (!(dl.y() >= dl.x())) f.fail("dl_window_rad", "needs [lower, upper] with lower ≤ upper");
    w.dl_lower = dl.x();
    w.dl_upper = dl.y();
    f.finish();
    d.followers.push_back(w);
  }
  top.finish();
  if (d.followers.empty()) top.fail_missing("follower");
  return d;
}

collocation::CollocationDesign read_collocation_design(const std::string& path) {
  return parse_collocation_design(read_text_file(path, max_design_bytes, "collocation design"), path);
}

}  // namespace sk::io
