#include "sk/io/cdm_screening.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/core/frames.hpp"
#include "sk/io/cdm_detail.hpp"
#include "sk/orbit/local_frames.hpp"

namespace sk::io {
namespace {

// Shortest text that reads back to the same double (fmt's default format).
std::string number(double v) {
  if (!std::isfinite(v)) throw InternalError("CDM writer: a non-finite value");
  return fmt::format("{}", v);
}

void add(conjunction::CdmBlock& b, const std::string& key, const std::string& value, const std::string& units = "") {
  b.fields.push_back({key, value, units, 0});
}

std::string ccsds_time(const Epoch& t) { return t.to_iso(TimeScale::UTC, 6); }

void add_object(conjunction::CdmObject& o, int n, const conjunction::ScreeningObject& obj, const Vec6d& state,
                const ObjectCovariance& cov) {
  o.metadata.comments.push_back("Covariance: " + cov.comment);
  add(o.metadata, "OBJECT", n == 0 ? "OBJECT1" : "OBJECT2");
  add(o.metadata, "OBJECT_DESIGNATOR", obj.id.empty() ? "UNKNOWN" : obj.id);
  add(o.metadata, "CATALOG_NAME", "SATCAT");
  add(o.metadata, "OBJECT_NAME", obj.name.empty() ? "UNKNOWN" : obj.name);
  add(o.metadata, "INTERNATIONAL_DESIGNATOR", "UNKNOWN");
  add(o.metadata, "EPHEMERIS_NAME", "NONE");
  add(o.metadata, "COVARIANCE_METHOD", cov.method);
  add(o.metadata, "MANEUVERABLE", "N/A");
  add(o.metadata, "REF_FRAME", "GCRF");
  const char* sv[6] = {"X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT"};
  for (int i = 0; i < 6; ++i) add(o.state_vector, sv[i], number(state(i) / 1e3), i < 3 ? "km" : "km/s");
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j <= i; ++j)
      add(o.covariance, cdm_detail::covariance_keyword(i, j), number(cov.rtn(i, j)), cdm_detail::covariance_units(i, j));
}

}  // namespace

conjunction::Cdm screening_cdm(const conjunction::CloseApproach& ev, const conjunction::ScreeningObject& primary,
                               const conjunction::ScreeningObject& secondary, const ObjectCovariance& cp,
                               const ObjectCovariance& cs, const conjunction::ScreeningOptions& screening,
                               const ScreeningCdmOptions& options) {
  conjunction::Cdm cdm;
  add(cdm.header, "CCSDS_CDM_VERS", "1.0");
  add(cdm.header, "CREATION_DATE", options.creation_date.empty() ? ccsds_time(screening.start) : options.creation_date);
  add(cdm.header, "ORIGINATOR", options.originator);
  add(cdm.header, "MESSAGE_ID", options.message_id.empty()
                                    ? primary.id + "-" + secondary.id + "-" + ev.tca.to_iso(TimeScale::UTC, 3)
                                    : options.message_id);
  if (options.hard_body_radius_m) cdm.header.comments.push_back(fmt::format("HBR = {} [m]", *options.hard_body_radius_m));
  const Vec6d& p = ev.primary_state;
  const Mat3d rtn = orbit::rtn_rotation(p.head<3>(), p.tail<3>());
  const Vec3d dv = rtn * (ev.secondary_state.tail<3>() - p.tail<3>());
  conjunction::CdmBlock& r = cdm.relative;
  r.comments.push_back("Relative state of OBJECT2 with respect to OBJECT1, in OBJECT1's RTN axes");
  add(r, "TCA", ccsds_time(ev.tca));
  add(r, "MISS_DISTANCE", number(ev.miss_distance_m), "m");
  add(r, "RELATIVE_SPEED", number(ev.relative_speed_mps), "m/s");
  add(r, "RELATIVE_POSITION_R", number(ev.miss_rtn_m.x()), "m");
  add(r, "RELATIVE_POSITION_T", number(ev.miss_rtn_m.y()), "m");
  add(r, "RELATIVE_POSITION_N", number(ev.miss_rtn_m.z()), "m");
  add(r, "RELATIVE_VELOCITY_R", number(dv.x()), "m/s");
  add(r, "RELATIVE_VELOCITY_T", number(dv.y()), "m/s");
  add(r, "RELATIVE_VELOCITY_N", number(dv.z()), "m/s");
  add(r, "START_SCREEN_PERIOD", ccsds_time(screening.start));
  add(r, "STOP_SCREEN_PERIOD", ccsds_time(screening.end));
  add(r, "SCREEN_VOLUME_FRAME", "RTN");
  add(r, "SCREEN_VOLUME_SHAPE", screening.volume.shape == conjunction::VolumeShape::box ? "BOX" : "ELLIPSOID");
  add(r, "SCREEN_VOLUME_X", number(screening.volume.radial_m), "m");
  add(r, "SCREEN_VOLUME_Y", number(screening.volume.in_track_m), "m");
  add(r, "SCREEN_VOLUME_Z", number(screening.volume.cross_track_m), "m");
  add_object(cdm.objects[0], 0, primary, ev.primary_state, cp);
  add_object(cdm.objects[1], 1, secondary, ev.secondary_state, cs);
  return cdm;
}

}  // namespace sk::io
