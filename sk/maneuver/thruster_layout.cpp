#include "sk/maneuver/thruster_layout.hpp"

#include <cmath>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk::maneuver {

int ThrusterLayout::index_of(std::string_view thruster_name) const {
  for (std::size_t j = 0; j < thrusters.size(); ++j) {
    if (thrusters[j].name == thruster_name) return static_cast<int>(j);
  }
  throw InputError("thruster layout '" + name + "' has no thruster named '" +
                   std::string(thruster_name) + "'");
}

Eigen::Matrix<double, 3, Eigen::Dynamic> ThrusterLayout::unit_configuration_matrix() const {
  Eigen::Matrix<double, 3, Eigen::Dynamic> gamma(3, static_cast<Eigen::Index>(thrusters.size()));
  for (std::size_t j = 0; j < thrusters.size(); ++j) {
    gamma.col(static_cast<Eigen::Index>(j)) = thrusters[j].direction_rtn;
  }
  return gamma;
}

namespace {

void check_thruster_parameters(double thrust, double min_on_time, double isp) {
  if (!(thrust > 0.0) || !std::isfinite(thrust))
    throw InputError("thrust must be positive and finite, got " + std::to_string(thrust));
  if (!(min_on_time >= 0.0) || !std::isfinite(min_on_time))
    throw InputError("minimum on-time must be non-negative, got " + std::to_string(min_on_time));
  if (!(isp > 0.0) || !std::isfinite(isp))
    throw InputError("specific impulse must be positive, got " + std::to_string(isp));
}

}  // namespace

ThrusterLayout reference_layout(double thrust, double min_on_time, double isp) {
  check_thruster_parameters(thrust, min_on_time, isp);
  ThrusterLayout layout{"REF", {}};
  layout.thrusters = {
      {"N", Vec3d(0, 0, 1), thrust, min_on_time, isp},
      {"S", Vec3d(0, 0, -1), thrust, min_on_time, isp},
      {"E", Vec3d(0, 1, 0), thrust, min_on_time, isp},
      {"W", Vec3d(0, -1, 0), thrust, min_on_time, isp},
  };
  return layout;
}

ThrusterLayout canted_layout(std::string name, double gamma, double beta, double thrust,
                             double min_on_time, double isp) {
  check_thruster_parameters(thrust, min_on_time, isp);
  const double quarter_turn = 0.5 * constants::pi;
  if (!(gamma >= 0.0 && gamma <= quarter_turn) || !(beta >= 0.0 && beta <= quarter_turn))
    throw InputError("canted layout angles gamma and beta must lie in [0, 90] deg");
  const double sg = std::sin(gamma), cg = std::cos(gamma);
  const double sb = std::sin(beta), cb = std::cos(beta);
  const double radial = -sg * cb;
  ThrusterLayout layout{std::move(name), {}};
  layout.thrusters = {
      {"T1", Vec3d(radial, -sg * sb, -cg), thrust, min_on_time, isp},
      {"T2", Vec3d(radial, -sg * sb, +cg), thrust, min_on_time, isp},
      {"T3", Vec3d(radial, +sg * sb, +cg), thrust, min_on_time, isp},
      {"T4", Vec3d(radial, +sg * sb, -cg), thrust, min_on_time, isp},
  };
  return layout;
}

ThrusterLayout electric_layout_a(double thrust, double min_on_time, double isp) {
  return canted_layout("A", 45.0 * constants::deg, 90.0 * constants::deg, thrust, min_on_time,
                       isp);
}

ThrusterLayout electric_layout_b(double thrust, double min_on_time, double isp) {
  return canted_layout("B", 45.0 * constants::deg, 10.0 * constants::deg, thrust, min_on_time,
                       isp);
}

}  // namespace sk::maneuver
