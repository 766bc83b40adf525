#include "sk/conjunction/probability3d.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sk/conjunction/collision_rate.hpp"
#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"

namespace sk::conjunction {

double pc_coppola_3d(const ObjectState& primary, const ObjectState& secondary,
                     double hard_body_radius, const Coppola3dOptions& options) {
  check_finite_all(primary.state, "primary state");
  check_finite_all(secondary.state, "secondary state");
  if (!(hard_body_radius > 0.0)) throw NumericalError("hard-body radius must be positive");
  std::vector<double> tx, tw;
  gauss_legendre(8, tx, tw);
  const SphereRule rule = make_sphere_rule(options.polar_nodes, options.azimuth_nodes);

  // The flux arrives over the crossing time of the position Gaussian conditioned on the cross-track
  // coordinates, σ_c/v with σ_c = 1/√(uᵀP⁻¹u), centred where the density along the line through
  // the sphere centre peaks, t_c = −uᵀP⁻¹m/(v·uᵀP⁻¹u). σ_c can be far shorter than the marginal σ
  // along u when the covariance is elongated obliquely, so the default window is t_c ± (8σ_c + 2R)/v
  // with at least one 8-node panel per σ_c/v (at most 2000 panels).
  const Vec3d m0 = primary.state.head<3>() - secondary.state.head<3>();
  const Vec3d v_rel = primary.state.tail<3>() - secondary.state.tail<3>();
  const double speed = v_rel.norm();
  const Vec3d u = v_rel / speed;
  const Mat3d c0 = primary.covariance.topLeftCorner<3, 3>() + secondary.covariance.topLeftCorner<3, 3>();
  const Eigen::LLT<Mat3d> c0_llt(c0);
  if (c0_llt.info() != Eigen::Success) throw NumericalError("3D probability: position covariance not positive definite");
  const double u_pinv_u = u.dot(c0_llt.solve(u));
  const double sigma_cond = 1.0 / std::sqrt(u_pinv_u);
  double t_lo, t_hi;
  if (options.window_s > 0.0) {
    t_lo = -options.window_s;
    t_hi = options.window_s;
  } else {
    const double cap = default_encounter_window(primary, secondary, hard_body_radius);
    const double t_c = std::clamp(-u.dot(c0_llt.solve(m0)) / (speed * u_pinv_u), -cap, cap);
    const double half = (8.0 * sigma_cond + 2.0 * hard_body_radius) / speed;
    t_lo = std::max(-cap, t_c - half);
    t_hi = std::min(cap, t_c + half);
  }
  // The rate varies on the time scale σ_c/v (smoothed edges of width σ_c/v when σ_c < R): one panel
  // per σ_c/v. (Resolving min(σ_c, R)/v instead asked for up to 20000 panels, 30 s, on data.dat
  // events whose σ_c is hundreds of times R, where the rate is smooth over the whole window.)
  const double needed = (t_hi - t_lo) * speed / sigma_cond;
  const int panels = static_cast<int>(std::min(2000.0, std::max<double>(options.time_panels, std::ceil(needed))));
  double total = 0.0;
  const double panel = (t_hi - t_lo) / panels;
  for (int k = 0; k < panels; ++k) {
    const double t0 = t_lo + k * panel;
    for (int q = 0; q < 8; ++q) {
      const double t = t0 + 0.5 * panel * (tx[q] + 1.0);
      const double wt = 0.5 * panel * tw[q];
      total += wt * collision_rate(primary, secondary, hard_body_radius, t, rule);
    }
  }
  return total;
}

}  // namespace sk::conjunction
