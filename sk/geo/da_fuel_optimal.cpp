#include "sk/geo/da_fuel_optimal.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unsupported/Eigen/NonLinearOptimization>

#include "sk/core/error.hpp"

namespace sk::geo {

namespace {

void check_inputs(double duration, double mass, const FopSettings& s) {
  if (!(duration > 0.0) || !(mass > 0.0) || !(s.specific_impulse > 0.0) || !(s.g0 > 0.0) || !(s.thrust > 0.0) ||
      !(s.arc_step > 0.0))
    throw InputError("DA station keeping (fuel-optimal arc): the thrust arc, the mass, the thrust, I_sp, g0 and "
                     "the step must be positive");
}

Vec14d start_state(const Vec6d& x0, const Vec6d& l0, double lm0) {
  Vec14d z;
  z << x0, 1.0, l0, lm0;
  return z;
}

void finish(const SeedModel& m, const FopConstants& k, const Vec6d& target, double mass, FopArc& out) {
  const Vec14d& zf = out.trajectory.back();
  out.final_state = zf.head<6>();
  out.final_mass_costate = zf[13];
  out.residual = (out.final_state - target).cwiseAbs().maxCoeff();
  const double mf = zf[6];
  out.delta_v = k.exhaust_velocity * m.velocity_unit() * std::log(1.0 / mf);
  out.burnt_mass = mass * (1.0 - mf);
  out.on_time = (1.0 - mf) * k.exhaust_velocity / k.thrust_acceleration * m.time_unit();
}

// One step with throttle u (0 or 1).
Vec14d bang_step(const SeedModel& m, const FopConstants& k, double t, const Vec14d& z, double h, double u) {
  auto f = [&m, &k, u](double tt, const Vec14d& y) { return fop_derivative(m, k, tt, y, u); };
  return propagate::rkf78_step(f, t, z, h);
}

}  // namespace

FopConstants fop_constants(const SeedModel& m, double mass, const FopSettings& s) {
  FopConstants k;
  k.thrust_acceleration = s.thrust / mass / m.acceleration_unit();
  k.exhaust_velocity = s.specific_impulse * s.g0 / m.velocity_unit();
  return k;
}

FopArc propagate_fop_bang_bang(const SeedModel& m, double t0, double duration, const Vec6d& x0,
                               const Vec6d& costate0, double mass_costate0, const Vec6d& target, double mass,
                               const FopSettings& s) {
  check_inputs(duration, mass, s);
  const FopConstants k = fop_constants(m, mass, s);
  const int steps = step_count(duration, s.arc_step);
  const double span = duration / m.time_unit();
  const double h = span / steps;
  FopArc out;
  out.costate0 = costate0;
  out.mass_costate0 = mass_costate0;
  Vec14d z = start_state(x0, costate0, mass_costate0);
  out.trajectory.assign(1, z);
  out.times.assign(1, t0);
  // The throttle of the first segment from the sign of ρ at the start (ρ = 0 exactly: OFF).
  double u = fop_switching_function(k, z) < 0.0 ? 1.0 : 0.0;
  // True when ρ at z calls for the other throttle than u.
  auto flips = [&k](const Vec14d& y, double uu) {
    const double rho = fop_switching_function(k, y);
    return uu == 1.0 ? rho > 0.0 : rho < 0.0;
  };
  for (int i = 0; i < steps; ++i) {
    double t = t0 + i * h;
    const double t_end = t0 + (i + 1) * h;
    // A step may hold several roots: cut at each, continue to the step's end.
    for (int cuts = 0; cuts < 8; ++cuts) {
      const double rest = t_end - t;
      const Vec14d trial = bang_step(m, k, t, z, rest, u);
      if (!flips(trial, u)) {
        z = trial;
        t = t_end;
        break;
      }
      // Regula falsi (Illinois) on the step length τ ∈ (0, rest) for ρ(z(t + τ)) = 0, with the
      // throttle u held: the root of the switching function along the current segment.
      double a = 0.0, b = rest;
      double ga = fop_switching_function(k, z), gb = fop_switching_function(k, trial);
      int side = 0;
      double tau = b;
      for (int it = 0; it < 100; ++it) {
        tau = (a * gb - b * ga) / (gb - ga);
        if (!(tau > a && tau < b)) tau = 0.5 * (a + b);
        const double g = fop_switching_function(k, bang_step(m, k, t, z, tau, u));
        if (g == 0.0) break;
        if ((g > 0.0) == (gb > 0.0)) {
          b = tau;
          gb = g;
          if (side == 1) ga *= 0.5;
          side = 1;
        } else {
          a = tau;
          ga = g;
          if (side == -1) gb *= 0.5;
          side = -1;
        }
        if (b - a < 1e-13 * rest) break;
      }
      z = bang_step(m, k, t, z, tau, u);
      t += tau;
      out.trajectory.push_back(z);
      out.times.push_back(t);
      u = 1.0 - u;
      out.switches.push_back(FopSwitch{t, u == 1.0});
    }
    out.trajectory.push_back(z);
    out.times.push_back(t_end);
  }
  finish(m, k, target, mass, out);
  return out;
}

FopArc propagate_fop_smoothed(const SeedModel& m, double t0, double duration, const Vec6d& x0,
                              const Vec6d& costate0, double mass_costate0, double p, const Vec6d& target,
                              double mass, const FopSettings& s) {
  check_inputs(duration, mass, s);
  const FopConstants k = fop_constants(m, mass, s);
  const int steps = step_count(duration, s.arc_step);
  const double h = duration / m.time_unit() / steps;
  auto f = [&m, &k, p](double t, const Vec14d& y) {
    return fop_derivative(m, k, t, y, fop_smoothed_throttle(k, y, p));
  };
  FopArc out;
  out.costate0 = costate0;
  out.mass_costate0 = mass_costate0;
  Vec14d z = start_state(x0, costate0, mass_costate0);
  out.trajectory.assign(1, z);
  out.times.assign(1, t0);
  for (int i = 0; i < steps; ++i) {
    z = propagate::rkf78_step(f, t0 + i * h, z, h);
    out.trajectory.push_back(z);
    out.times.push_back(t0 + (i + 1) * h);
  }
  finish(m, k, target, mass, out);
  return out;
}

namespace {

// hybrd functor: the 7 residuals (x_f − x_T scaled, λ_m(t_f) scaled) of an arc propagator.
struct FopFunctor {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  std::function<FopArc(const Vec6d&, double)> arc;
  Vec6d target;
  Eigen::Matrix<double, 7, 1> scale;  // residual scales; the unknowns are costate / unknown_scale
  Eigen::Matrix<double, 7, 1> unknown_scale;
  mutable int evaluations = 0;
  int inputs() const { return 7; }
  int values() const { return 7; }
  int operator()(const Eigen::VectorXd& q, Eigen::VectorXd& fvec) const {
    ++evaluations;
    const Eigen::Matrix<double, 7, 1> y = q.cwiseProduct(unknown_scale);
    const FopArc a = arc(y.head<6>(), y[6]);
    fvec.resize(7);
    fvec.head<6>() = (a.final_state - target).cwiseQuotient(scale.head<6>());
    fvec[6] = a.final_mass_costate / scale[6];
    return std::isfinite(fvec.squaredNorm()) ? 0 : -1;
  }
};

FopArc shoot(const SeedModel& m, const Vec6d& target, const Vec6d& l_guess, double lm_guess, const FopSettings& s,
             const std::function<FopArc(const Vec6d&, double)>& arc) {
  FopFunctor fun;
  fun.arc = arc;
  fun.target = target;
  // 1 m in r, 1e-8 rad in the angles (0.3 m at GEO), 1e-4 m/s, 1e-8 rad per T in the rates (as the
  // EOP's shooting), 1e-9 in λ_m (ρ is O(1)).
  fun.scale << 1.0 / m.length_unit(), 1e-8, 1e-8, 1e-4 / m.velocity_unit(), 1e-8, 1e-8, 1e-9;
  // Unknowns scaled to O(1) by the guess's magnitudes (the costates span orders of magnitude).
  const double lnorm = std::max(l_guess.cwiseAbs().maxCoeff(), 1e-12);
  for (int i = 0; i < 6; ++i) fun.unknown_scale[i] = std::max(std::abs(l_guess[i]), 1e-3 * lnorm);
  fun.unknown_scale[6] = std::max(std::abs(lm_guess), 1e-4);
  Eigen::VectorXd q(7);
  for (int i = 0; i < 6; ++i) q[i] = l_guess[i] / fun.unknown_scale[i];
  q[6] = lm_guess / fun.unknown_scale[6];
  Eigen::HybridNonLinearSolver<FopFunctor> solver(fun);
  solver.parameters.xtol = s.tolerance;
  solver.parameters.maxfev = s.max_evaluations;
  solver.parameters.epsfcn = 1e-14;  // forward-difference step ≈ 1e-7 of each scaled unknown
  solver.useExternalScaling = false;
  const auto status = solver.solveNumericalDiff(q);
  const Eigen::Matrix<double, 7, 1> y = q.cwiseProduct(fun.unknown_scale);
  FopArc out = arc(y.head<6>(), y[6]);
  out.evaluations = fun.evaluations;
  out.status = static_cast<int>(status);
  // Converged when the final state matches to 1e-3 of the scales (1 mm, 1e-11 rad, 1e-7 m/s) and
  // |λ_m(t_f)| < 1e-12 (hybrd may stop "not making progress" at round-off).
  Eigen::Matrix<double, 7, 1> err;
  err.head<6>() = (out.final_state - target).cwiseQuotient(fun.scale.head<6>());
  err[6] = out.final_mass_costate / fun.scale[6];
  out.converged = std::isfinite(err.squaredNorm()) && err.cwiseAbs().maxCoeff() < 1e-3;
  return out;
}

}  // namespace

FopArc solve_fop_bang_bang(const SeedModel& m, double t0, double duration, const Vec6d& x0, const Vec6d& target,
                           double mass, const Vec6d& costate_guess, double mass_costate_guess,
                           const FopSettings& s) {
  check_inputs(duration, mass, s);
  return shoot(m, target, costate_guess, mass_costate_guess, s, [&](const Vec6d& l, double lm) {
    return propagate_fop_bang_bang(m, t0, duration, x0, l, lm, target, mass, s);
  });
}

FopArc solve_fop(const SeedModel& m, double t0, double duration, const Vec6d& x0, const Vec6d& target, double mass,
                 const Vec6d& eop_costate, const FopSettings& s) {
  check_inputs(duration, mass, s);
  if (!(s.p_first > 0.0) || !(s.p_last >= s.p_first))
    throw InputError("DA station keeping (fuel-optimal arc): the continuation needs 0 < p_first <= p_last");
  const FopConstants k = fop_constants(m, mass, s);
  const double kappa = 1.0 / (k.exhaust_velocity * s.guess_fraction * k.thrust_acceleration);
  Vec6d l = kappa * eop_costate;
  double lm = 0.0;
  std::vector<double> ps;
  for (double p = s.p_first; p <= s.p_last; p *= 2.0) {
    const FopArc a = shoot(m, target, l, lm, s, [&](const Vec6d& ll, double lml) {
      return propagate_fop_smoothed(m, t0, duration, x0, ll, lml, p, target, mass, s);
    });
    ps.push_back(p);
    if (!a.converged) break;  // keep the last converged costates as the guess of the hard shoot
    l = a.costate0;
    lm = a.mass_costate0;
    int intermediate = 0;
    for (const Vec14d& z : a.trajectory) {
      const double u = fop_smoothed_throttle(k, z, p);
      if (u > s.bang_bang_tolerance && u < 1.0 - s.bang_bang_tolerance) ++intermediate;
    }
    if (intermediate <= s.intermediate_fraction * double(a.trajectory.size())) break;
  }
  FopArc out = solve_fop_bang_bang(m, t0, duration, x0, target, mass, l, lm, s);
  out.continuation = ps;
  return out;
}

}  // namespace sk::geo
