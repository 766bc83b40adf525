#include "sk/dynamics/dynamics.hpp"

#include "sk/core/error.hpp"
#include "sk/env/shadow.hpp"

namespace sk {

void validate(const Dynamics& d) {
  if (d.gravity_field && !d.earth_rotation) {
    throw InputError("dynamics: a gravity field needs the Earth rotation (GCRF to ITRF)");
  }
  if (d.density && !d.earth_rotation) {
    throw InputError("dynamics: drag needs the Earth rotation (co-rotating atmosphere)");
  }
  if ((d.sun_gravity || d.moon_gravity || d.solar_radiation_pressure || d.density) && !d.ephemeris) {
    throw InputError("dynamics: Sun/Moon gravity, SRP and drag need a Sun/Moon ephemeris");
  }
  if (!(d.spacecraft.mass > 0.0)) throw InputError("dynamics: spacecraft mass must be positive");
  if (d.solar_radiation_pressure && !(d.spacecraft.srp_area >= 0.0 && d.spacecraft.cr >= 0.0)) {
    throw InputError("dynamics: SRP area and C_r must be non-negative");
  }
}

DynamicsEnvironment environment_at(const Dynamics& d, double t) {
  DynamicsEnvironment env;
  env.t = t;
  env.epoch = d.reference_epoch + t;
  if (d.earth_rotation && (d.gravity_field || d.density)) {
    const double t_rot = env.epoch - d.earth_rotation->reference();
    if (d.density) {
      const EarthRotationState s = d.earth_rotation->state(t_rot);
      env.gcrf_to_itrf = s.rotation;
      const Mat3d omega_cross = -s.rotation_rate * s.rotation.transpose();
      env.earth_angular_velocity =
          s.rotation.transpose() * Vec3d(omega_cross(2, 1), omega_cross(0, 2), omega_cross(1, 0));
    } else {
      env.gcrf_to_itrf = d.earth_rotation->gcrf_to_itrf(t_rot);
    }
    env.have_rotation = true;
  }
  if (d.ephemeris) {
    if (d.sun_gravity || d.solar_radiation_pressure || d.density) {
      env.sun = d.ephemeris->sun(env.epoch);
      env.have_sun = true;
    }
    if (d.moon_gravity) {
      env.moon = d.ephemeris->moon(env.epoch);
      env.have_moon = true;
    }
  }
  return env;
}

double illumination(const Dynamics& d, const Vec3d& r, const Vec3d& r_sun) {
  switch (d.shadow) {
    case ShadowModel::None:
      return 1.0;
    case ShadowModel::Cylindrical:
      return shadow_fraction_cylindrical(r, r_sun);
    case ShadowModel::Conical:
      // On the sunward side of the terminator plane and above 1.5 Earth radii the Earth's disc
      // (≤ 41.8°) and the Sun's (0.27°) are ≥ 89.9° apart: fully lit, as the conical model would
      // say, without its asin/atan2 (most evaluations of a GEO year).
      if (r.dot(r_sun) > 0.0 && r.squaredNorm() > 2.25 * constants::earth_radius * constants::earth_radius) return 1.0;
      return shadow_fraction_conical(r, r_sun);
  }
  return 1.0;
}

Vec3d srp_acceleration_per_cr(const Dynamics& d, const DynamicsEnvironment& env, const Vec3d& r,
                              double mass) {
  if (!d.solar_radiation_pressure) return Vec3d::Zero();
  const double nu = illumination(d, r, env.sun);
  return solar_radiation_pressure_acceleration(r, env.sun, d.spacecraft.srp_area / mass, nu);
}

Mat3d acceleration_position_gradient(const Dynamics& d, const DynamicsEnvironment& env,
                                     const Vec3d& r) {
  Mat3d g;
  if (d.gravity_field) {
    const Mat3d& R = env.gcrf_to_itrf;
    Mat3d g_itrf;
    d.gravity_field->acceleration(Vec3d(R * r), &g_itrf);
    g = R.transpose() * g_itrf * R;
  } else {
    g = central_gravity_gradient(r, d.central_gm);
  }
  if (d.sun_gravity) g += third_body_gradient(r, env.sun, d.gm_sun);
  if (d.moon_gravity) g += third_body_gradient(r, env.moon, d.gm_moon);
  return g;
}

}  // namespace sk
