#include "sk/sim/slot_frame.hpp"

#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/frames.hpp"
#include "sk/geo/slot.hpp"
#include "sk/orbit/synchronous.hpp"

namespace sk::sim {

SlotFrame::SlotFrame(std::shared_ptr<const EarthRotation> rotation, double slot_longitude)
    : rotation_(std::move(rotation)), slot_longitude_(slot_longitude) {}

double SlotFrame::earth_rotation_angle(const Epoch& t) const {
  // The EarthRotation is built without EOP here (UT1 = UTC), so the ERA takes UT1 = UTC as well.
  return sk::earth_rotation_angle(t, 0.0);
}

double SlotFrame::slot_right_ascension(const Epoch& t) const {
  return slot_longitude_ + earth_rotation_angle(t);
}

Mat3d SlotFrame::gcrf_to_cirs(const Epoch& t) const {
  // R = W R3(ERA) Q with W = I (no polar motion) ⇒ Q = R3(ERA)ᵀ R.
  const Mat3d r = rotation_->gcrf_to_itrf(t - rotation_->reference());
  return rotation_z(earth_rotation_angle(t)).transpose() * r;
}

orbit::SynchronousElements SlotFrame::elements(const Epoch& t, const Vec6d& state_gcrf) const {
  const Mat3d q = gcrf_to_cirs(t);
  orbit::CartesianState<double> s;
  s.r = q * state_gcrf.head<3>();
  s.v = q * state_gcrf.tail<3>();
  return orbit::cartesian_to_synchronous(s, slot_longitude_, earth_rotation_angle(t),
                                         constants::gm_earth, era_rate);
}

Vec6d SlotFrame::state_from_elements(const Epoch& t, const orbit::SynchronousElements& x) const {
  const Mat3d q = gcrf_to_cirs(t);
  const orbit::CartesianState<double> s = orbit::synchronous_to_cartesian(
      x, slot_longitude_, earth_rotation_angle(t), constants::gm_earth, era_rate);
  Vec6d out;
  out << q.transpose() * s.r, q.transpose() * s.v;
  return out;
}

double SlotFrame::right_ascension(const Epoch& t, const Vec3d& direction_gcrf) const {
  const Vec3d d = gcrf_to_cirs(t) * direction_gcrf;
  return std::atan2(d.y(), d.x());
}

SlotFrame::LongitudeLatitude SlotFrame::longitude_latitude(const Epoch& t,
                                                           const Vec3d& r_gcrf) const {
  const Vec3d r = rotation_->gcrf_to_itrf(t - rotation_->reference()) * r_gcrf;
  LongitudeLatitude out;
  out.longitude_offset = geo::wrap_pi(std::atan2(r.y(), r.x()) - slot_longitude_);
  out.latitude = std::asin(r.z() / r.norm());
  return out;
}

}  // namespace sk::sim
