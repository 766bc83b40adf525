#include "sk/conjunction/cdm.hpp"

#include <algorithm>
#include <charconv>

#include "sk/core/constants.hpp"

namespace sk::conjunction {

const CdmField* CdmBlock::find(std::string_view keyword) const {
  for (const CdmField& f : fields) {
    if (f.keyword == keyword) return &f;
  }
  return nullptr;
}

std::string CdmBlock::value_or(std::string_view keyword, std::string fallback) const {
  const CdmField* f = find(keyword);
  return f ? f->value : fallback;
}

bool is_earth_fixed_frame(std::string_view f) {
  if (f == "ITRF" || f == "ECEF" || f == "ECF") return true;
  // ITRF realisations: ITRF93, ITRF97, ITRF2000, ITRF-2008, ITRF2014, ITRF2020.
  if (f.rfind("ITRF", 0) != 0) return false;
  std::string_view year = f.substr(4);
  if (!year.empty() && year.front() == '-') year.remove_prefix(1);
  return (year.size() == 2 || year.size() == 4) &&
         std::all_of(year.begin(), year.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool is_inertial_frame(std::string_view f) {
  return f == "EME2000" || f == "GCRF" || f == "ICRF" || f == "TEME" || f == "TOD" || f == "MOD" || f == "J2000";
}

std::optional<double> CdmObject::area_pc_m2() const {
  const CdmField* f = additional_parameters.find("AREA_PC");
  if (!f) return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(f->value.data(), f->value.data() + f->value.size(), v);
  if (ec != std::errc() || ptr != f->value.data() + f->value.size()) return std::nullopt;
  return v;
}

Vec6d encounter_state_si(const CdmObject& object) {
  Vec6d x = object.state_km * 1e3;
  if (is_earth_fixed_frame(object.ref_frame())) {
    const Vec3d omega(0.0, 0.0, constants::earth_rotation_rate);
    x.tail<3>() += omega.cross(Vec3d(x.head<3>()));
  }
  return x;
}

ConjunctionGeometry geometry_at_tca(const Cdm& cdm, double hard_body_radius_m) {
  const Vec6d p = encounter_state_si(cdm.objects[0]), s = encounter_state_si(cdm.objects[1]);
  ConjunctionGeometry g;
  g.r_primary = p.head<3>();
  g.v_primary = p.tail<3>();
  g.r_secondary = s.head<3>();
  g.v_secondary = s.tail<3>();
  g.covariance_primary_rtn = cdm.objects[0].covariance_rtn.topLeftCorner<3, 3>();
  g.covariance_secondary_rtn = cdm.objects[1].covariance_rtn.topLeftCorner<3, 3>();
  g.hard_body_radius = hard_body_radius_m;
  return g;
}

}  // namespace sk::conjunction
