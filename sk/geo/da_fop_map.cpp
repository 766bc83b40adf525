#include "sk/geo/da_fop_map.hpp"

#include <array>
#include <cmath>

#include "sk/core/error.hpp"
#include "sk/da/context.hpp"
#include "sk/da/da.hpp"

namespace sk::geo {

namespace {

using da::DA;

// One segment from t_a to t_b (DA times) with throttle u, in `steps` equal steps of τ ∈ [0, 1].
Vec14<DA> da_segment(const SeedModel& m, const FopConstants& k, const DA& ta, const DA& tb, const Vec14<DA>& z0,
                     double u, int steps) {
  const DA span = tb - ta;
  auto f = [&](double tau, const Vec14<DA>& z) {
    const DA t = ta + tau * span;
    const Vec14<DA> d = fop_derivative(m, k, t, z, DA(u));
    Vec14<DA> out;
    for (int i = 0; i < 14; ++i) out[i] = span * d[i];
    return out;
  };
  Vec14<DA> z = z0;
  const double h = 1.0 / steps;
  for (int i = 0; i < steps; ++i) z = propagate::rkf78_step(f, i * h, z, h);
  return z;
}

}  // namespace

FopMap build_fop_map(const SeedModel& m, const FopArc& ref, double t0, double duration, const Vec6d& x0,
                     double mass, int order, const FopSettings& s) {
  if (order < 1 || order > 4) throw InputError("DA station keeping: the fuel-optimal map order must be 1 to 4");
  if (!ref.converged || ref.trajectory.empty())
    throw InputError("DA station keeping: the fuel-optimal map needs a converged bang-bang reference");
  const FopConstants k = fop_constants(m, mass, s);
  FopMap out;
  out.order = order;
  out.t0 = t0;
  out.duration = duration;
  out.mass = mass;
  out.start = x0;
  out.costate0 = ref.costate0;
  out.mass_costate0 = ref.mass_costate0;
  out.starts_on = fop_switching_function(k, ref.trajectory.front()) < 0.0;
  const auto ctx = da::make_context(order, 15);
  Vec14<DA> z;
  for (int i = 0; i < 6; ++i) z[i] = DA::variable(ctx, i, x0[i]);
  z[6] = DA::variable(ctx, 6, 1.0);
  for (int i = 0; i < 6; ++i) z[7 + i] = DA::variable(ctx, 7 + i, ref.costate0[i]);
  z[13] = DA::variable(ctx, 13, ref.mass_costate0);
  const double tf = t0 + duration / m.time_unit();
  DA ta(t0);
  double u = out.starts_on ? 1.0 : 0.0;
  std::vector<DA> laws;
  const std::array<int, 1> slot_t = {14};
  for (const FopSwitch& sw : ref.switches) {
    out.switch_times.push_back(sw.time);
    const DA tb = DA::variable(ctx, 14, sw.time);
    const int steps = step_count((sw.time - ta.cons()) * m.time_unit(), s.arc_step);
    const Vec14<DA> zs = da_segment(m, k, ta, tb, z, u, steps);
    // (δρ_i, identity) inverted for δt_s,i; ρ_i = 0 imposed by δρ_i = 0 (the reference's ρ_i is zero
    // to the root finder's tolerance, 1e-13 of a step).
    da::DAVector rho(1);
    rho[0] = fop_switching_function(k, zs);
    const da::DAVector inv = da::invert_partial(rho, slot_t);
    da::DAVector g(15);
    for (int i = 0; i < 14; ++i) g[i] = DA::variable(ctx, i, 0.0);
    g[14] = DA::variable(ctx, 14, 0.0) * 0.0;  // δρ = 0
    const DA dt = da::compose(inv[0], g);      // δt_s,i(δx0, δm0, δλ0, δλ_m0)
    laws.push_back(dt);
    // Eliminate δt_s,i: the state at the switch as a function of the 14 initial deviations.
    g[14] = dt;
    da::DAVector zv(14);
    for (int i = 0; i < 14; ++i) zv[i] = zs[i];
    const da::DAVector zc = da::compose(zv, g);
    for (int i = 0; i < 14; ++i) z[i] = zc[i];
    ta = sw.time + dt;
    u = 1.0 - u;
  }
  const int steps = step_count((tf - ta.cons()) * m.time_unit(), s.arc_step);
  const Vec14<DA> zf = da_segment(m, k, ta, DA(tf), z, u, steps);
  da::DAVector fin(7);
  for (int i = 0; i < 6; ++i) {
    fin[i] = zf[i];
    out.final_state[i] = zf[i].cons();
  }
  fin[6] = zf[13];
  out.final_mass_costate = zf[13].cons();
  const std::array<int, 7> solve_for = {7, 8, 9, 10, 11, 12, 13};
  out.costate_law = da::invert_partial(fin, solve_for);
  out.switch_laws.resize(static_cast<Eigen::Index>(laws.size()));
  for (std::size_t i = 0; i < laws.size(); ++i) out.switch_laws[static_cast<Eigen::Index>(i)] = laws[i];
  return out;
}

FopMapSolution evaluate_fop_map(const FopMap& map, const Vec6d& start, const Vec6d& target) {
  Eigen::VectorXd p = Eigen::VectorXd::Zero(15);
  p.head<6>() = start - map.start;
  p.segment<6>(7) = target - map.final_state;
  p[13] = -map.final_mass_costate;
  const Eigen::VectorXd dl = da::evaluate(map.costate_law, p);
  FopMapSolution out;
  out.costate0 = map.costate0 + dl.head<6>();
  out.mass_costate0 = map.mass_costate0 + dl[6];
  if (map.switch_laws.size() > 0) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(15);
    q.head<6>() = start - map.start;
    q.segment<6>(7) = dl.head<6>();
    q[13] = dl[6];
    const Eigen::VectorXd dt = da::evaluate(map.switch_laws, q);
    for (Eigen::Index i = 0; i < dt.size(); ++i) out.switch_times.push_back(map.switch_times[static_cast<std::size_t>(i)] + dt[i]);
  }
  return out;
}

}  // namespace sk::geo
