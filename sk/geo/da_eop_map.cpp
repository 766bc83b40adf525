#include "sk/geo/da_eop_map.hpp"

#include <array>

#include <Eigen/LU>

#include "sk/core/error.hpp"
#include "sk/da/context.hpp"

namespace sk::geo {

EopMap build_eop_map(const SeedModel& m, double t0, double duration, const Vec6d& reference, int order,
                     const EopSettings& settings) {
  if (order < 1 || order > 6) throw InputError("DA station keeping: the map order must be 1 to 6");
  if (!(duration > 0.0)) throw InputError("DA station keeping: the thrust arc must be positive");
  EopMap out;
  out.order = order;
  out.t0 = t0;
  out.duration = duration;
  out.reference = reference;
  const auto ctx = da::make_context(order, 12);
  Vec12<da::DA> z;
  for (int i = 0; i < 6; ++i) z[i] = da::DA::variable(ctx, i, reference[i]);
  for (int i = 0; i < 6; ++i) z[6 + i] = da::DA::variable(ctx, 6 + i, 0.0);
  const Vec12<da::DA> zf =
      seed_eop_arc(m, t0, duration / m.time_unit(), z, step_count(duration, settings.arc_step));
  da::DAVector xf(6);
  for (int i = 0; i < 6; ++i) {
    xf[i] = zf[i];
    out.ballistic_final[i] = zf[i].cons();
  }
  // (δx_f, δx0) = (M_xf, I)(δx0, δλ0), inverted for δλ0 (slots 6..11).
  const std::array<int, 6> solve_for = {6, 7, 8, 9, 10, 11};
  out.costate_law = da::invert_partial(xf, solve_for);
  return out;
}

Vec6d eop_costate_from_map(const EopMap& map, const Vec6d& start, const Vec6d& target) {
  Eigen::VectorXd p(12);
  p.head<6>() = start - map.reference;
  p.tail<6>() = target - map.ballistic_final;
  const Eigen::VectorXd l = da::evaluate(map.costate_law, p);
  return l;
}

SeedModelParameters geopotential_only(SeedModelParameters p) {
  p.sun = false;
  p.moon = false;
  p.srp = false;
  return p;
}

EopMap build_autonomous_eop_map(const SeedModel& m, double duration, const Vec6d& nominal, int order,
                                const EopSettings& settings) {
  const SeedModel gg(geopotential_only(m.parameters()), m.anchor(), m.gcrf_to_fixed_at_anchor());
  return build_eop_map(gg, 0.0, duration, nominal, order, settings);
}

Vec6d eop_costate_da_stm(const SeedModel& m, const EopMap& autonomous, double t0, const Vec6d& start,
                         const Vec6d& target, const EopSettings& settings) {
  const Vec6d& xn = autonomous.reference;
  const Vec6d l_gg = eop_costate_from_map(autonomous, start, target);
  // The full dynamics from [x_n; λ0^GG] with the STM (order 1 in the 12 initial states).
  const auto ctx = da::make_context(1, 12);
  Vec12<da::DA> z;
  for (int i = 0; i < 6; ++i) z[i] = da::DA::variable(ctx, i, xn[i]);
  for (int i = 0; i < 6; ++i) z[6 + i] = da::DA::variable(ctx, 6 + i, l_gg[i]);
  const Vec12<da::DA> zf = seed_eop_arc(m, t0, autonomous.duration / m.time_unit(), z,
                                        step_count(autonomous.duration, settings.arc_step));
  Vec6d xf;
  Eigen::Matrix<double, 6, 6> phi_xx, phi_xl;
  for (int i = 0; i < 6; ++i) {
    xf[i] = zf[i].cons();
    for (int j = 0; j < 6; ++j) {
      std::array<int, 12> e{};
      e[static_cast<std::size_t>(j)] = 1;
      phi_xx(i, j) = zf[i].coefficient(e);
      e[static_cast<std::size_t>(j)] = 0;
      e[static_cast<std::size_t>(6 + j)] = 1;
      phi_xl(i, j) = zf[i].coefficient(e);
    }
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(phi_xl);
  if (!lu.isInvertible()) throw NumericalError("DA + STM: the costate block of the arc's STM is singular");
  const Vec6d dl = lu.solve(target - xf - phi_xx * (start - xn));
  return l_gg + dl;
}

}  // namespace sk::geo
