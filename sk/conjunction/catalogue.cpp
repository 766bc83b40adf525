#include "sk/conjunction/catalogue.hpp"

#include <fmt/core.h>

#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/core/frames.hpp"
#include "sk/orbit/local_frames.hpp"

namespace sk::conjunction {
namespace {

Mat6d rotate_block_diagonal(const Mat3d& m, const Mat6d& c) {
  Mat6d j = Mat6d::Zero();
  j.topLeftCorner<3, 3>() = m;
  j.bottomRightCorner<3, 3>() = m;
  return j * c * j.transpose();
}

bool is_local_frame(const std::string& f) { return f == "RTN" || f == "RSW" || f == "RIC"; }

}  // namespace

ObjectCovariance default_tle_covariance(const TleElements& e, const Epoch& t) {
  constexpr double mu_wgs72 = 398600.8e9;
  const double n = e.mean_motion_rev_per_day * constants::two_pi / constants::seconds_per_day;
  const double a = std::cbrt(mu_wgs72 / (n * n));
  const bool leo = a * (1.0 - e.eccentricity) - 6378135.0 < 2000e3;
  const double days = std::abs(t - tle_epoch(e)) / constants::seconds_per_day;
  const Vec3d sigma = leo ? Vec3d(100.0, 500.0 + 1000.0 * days, 200.0) : Vec3d(1000.0, 5000.0 + 1000.0 * days, 1000.0);
  ObjectCovariance c;
  for (int i = 0; i < 3; ++i) {
    c.rtn(i, i) = sigma(i) * sigma(i);
    c.rtn(i + 3, i + 3) = sigma(i) * sigma(i) * n * n;
  }
  c.method = "DEFAULT";
  c.comment = fmt::format("stationkeep default element-set model ({} regime, {:.3f} d from the element epoch; "
                          "sk/conjunction/catalogue.hpp, docs/models.md)",
                          leo ? "LEO" : "MEO/GEO", days);
  return c;
}

std::optional<ObjectCovariance> ephemeris_covariance(const std::vector<EpochCovariance>& blocks, const Epoch& t,
                                                     const Vec6d& state) {
  if (blocks.empty()) return std::nullopt;
  const EpochCovariance* best = &blocks.front();
  for (const EpochCovariance& b : blocks)
    if (std::abs(b.epoch - t) < std::abs(best->epoch - t)) best = &b;
  ObjectCovariance c;
  c.method = "CALCULATED";
  if (is_local_frame(best->frame)) {
    c.rtn = best->covariance;
  } else {
    const Mat3d to_gcrf = frame_rotation(parse_frame(best->frame), Frame::GCRF, best->epoch).rotation;
    if (!frame_rotation(parse_frame(best->frame), Frame::GCRF, best->epoch).rotation_rate.isZero())
      throw InputError("ephemeris covariance in an Earth-fixed frame (" + best->frame + ") is not supported");
    const Mat3d to_rtn = orbit::rtn_rotation(state.head<3>(), state.tail<3>()) * to_gcrf;
    c.rtn = rotate_block_diagonal(to_rtn, best->covariance);
  }
  c.comment = fmt::format("from the ephemeris, the block of {} ({} frame), {:.1f} s from TCA, not propagated",
                          best->epoch.to_iso(TimeScale::UTC, 3), best->frame, best->epoch - t);
  return c;
}

ObjectCovariance CatalogueObject::covariance(const Epoch& t, const Vec6d& state) const {
  if (elements) return default_tle_covariance(*elements, t);
  if (auto c = ephemeris_covariance(covariances, t, state)) return *c;
  // An ephemeris without covariance: the default model of the MEO/GEO regime is no better founded;
  // say so and write zeros (a CDM reader then sees an object without uncertainty).
  ObjectCovariance none;
  none.method = "DEFAULT";
  none.comment = "none in the ephemeris; zero written";
  return none;
}

}  // namespace sk::conjunction
