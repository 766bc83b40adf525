// The DA solution of the energy-optimal arc (Carcano 2022 §3.3.2, eqs. 3.13–3.15): the order-k Taylor
// map of the 12-state flow about the ballistic reference z0 = [x_n; 0] over the arc, its final-state
// part M_xf(δx0, δλ0) concatenated with the identity in δx0 and inverted for δλ0 (sk/da/map.hpp
// invert_partial), so that the initial costates of any start x_C and target x_T are one polynomial
// evaluation: λ0 = P(x_C − x_n, x_T − x̄_f) with x̄_f the ballistic final state. Order 1 is the
// linear (STM) law of eq. 2.55. The map is rebuilt per cycle (the Sun and Moon make the flow
// time-dependent); evaluating it for a new start or target costs one polynomial evaluation, which
// CompiledMap makes cheap on board.
#pragma once

#include "sk/da/map.hpp"
#include "sk/geo/da_model.hpp"
#include "sk/geo/da_shooting.hpp"

namespace sk::geo {

struct EopMap {
  int order = 0;
  double t0 = 0.0, duration = 0.0;  // model time of the arc's start, seconds
  Vec6d reference = Vec6d::Zero();  // x_n (model units)
  Vec6d ballistic_final = Vec6d::Zero();  // x̄_f: the ballistic state at the arc's end
  // δλ0 as polynomials in 12 slots: 0..5 = δx0 = x_C − x_n, 6..11 = δx_f = x_T − x̄_f.
  da::DAVector costate_law;
};

// Builds the order-k map over [t0, t0 + duration] about [reference; 0] (steps of settings.arc_step).
EopMap build_eop_map(const SeedModel& m, double t0, double duration, const Vec6d& reference, int order,
                     const EopSettings& settings = {});

// λ0 for the start x_C and the target x_T (model units): one evaluation of the map.
Vec6d eop_costate_from_map(const EopMap& map, const Vec6d& start, const Vec6d& target);

// ---- DA + STM (Carcano 2022 §3.3.3, Alg. 3.2/3.3, eqs. 3.16–3.21) ----
// The autonomous map: the order-k (4 in the thesis) map of the arc in the geopotential-only model
// (no Sun, Moon or SRP: the Earth-fixed dynamics do not depend on time), about [x_n; 0] with x_n
// the slot's nominal geostationary state. It is built once and reused for every cycle.
SeedModelParameters geopotential_only(SeedModelParameters p);
EopMap build_autonomous_eop_map(const SeedModel& m, double duration, const Vec6d& nominal, int order = 4,
                                const EopSettings& settings = {});

// One cycle's costates by DA + STM: λ0^GG from the autonomous map for (x_C − x_n, x_T − x̄_f^GG);
// then the full (time-dependent) model flown from [x_n; λ0^GG] over the arc from model time t0 with
// its state transition matrix Φ (an order-1 DA propagation, equal to the variational equations for
// the fixed-step integrator), and one linear correction δλ0 = Φ_xλ⁻¹[x_T − x_f^L − Φ_xx (x_C − x_n)]
// (eq. 2.55): λ0 = λ0^GG + δλ0. Throws NumericalError when Φ_xλ is singular.
Vec6d eop_costate_da_stm(const SeedModel& m, const EopMap& autonomous, double t0, const Vec6d& start,
                         const Vec6d& target, const EopSettings& settings = {});

}  // namespace sk::geo
