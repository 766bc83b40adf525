// The fuel-optimal thrust arc of Carcano 2022 ch. 4 (FOP, §4.1, eqs. 4.1–4.13): minimise the
// propellant J = (T_max/(I_sp g0)) ∫u dt with a throttle u ∈ [0, 1] of a thruster of bounded thrust
// T_max and free direction, from x(t_Ci) = x_Ci to x(t_Cf) = x_T with the mass free at the end.
// Augmented state z = [x (6), m, λ_x (6), λ_m] (14 components). The dynamics are those of
// sk/geo/da_model.hpp with the control acceleration a = (T_max/m) u α̂ in the local radial/east/north
// axes, ṁ = −T_max u/(I_sp g0).
//  - Direction (eq. 4.8 with the digest's [ERR] fix): α̂ = −Bᵀλ_v/|Bᵀλ_v|.
//  - Switching function (eq. 4.10, not the misplaced bracket of eq. 4.19): ρ = 1 − (I_sp g0/m)|Bᵀλ_v|
//    − λ_m; u = 0 for ρ > 0, u = 1 for ρ < 0 (eq. 4.9).
//  - Costates (eq. 4.11): λ̇_x = −(∂f(x, a)/∂x)ᵀλ_x with a held fixed (the envelope form, as the EOP),
//    λ̇_m = −T_max u |Bᵀλ_v|/m².
//  - Transversality λ_m(t_f) = 0 (m(t_f) free): 7 unknowns (λ0, λ_m0), 7 equations.
// Solution (Alg. 4.1/4.2): continuation through the smoothed law u = 1/(1 + e^{pρ}) (eq. 4.13) from
// the energy-optimal costates, then a hard bang-bang shoot whose integration locates the roots of ρ
// (each fixed RKF7(8) step that changes the sign of ρ is cut at the root, found by regula falsi on
// the step length, and the rest of the step continues with the other throttle), so that the final
// state is a smooth function of the initial costates. Both shoots use MINPACK's hybrid method
// (Eigen's HybridNonLinearSolver, hybrd with forward differences), the routine of the thesis's fsolve.
//
// Units: the model units of sk/geo/da_model.hpp, with the mass in units of the arc's initial mass
// (m(t_Ci) = 1), so T_max enters as the acceleration at full mass.
#pragma once

#include <cmath>
#include <vector>

#include "sk/geo/da_model.hpp"
#include "sk/geo/da_propagation.hpp"

namespace sk::geo {

template <class T>
using Vec14 = Eigen::Matrix<T, 14, 1>;
using Vec14d = Vec14<double>;

// Constants of the FOP in model units (mass unit = the arc's initial mass).
struct FopConstants {
  double thrust_acceleration = 0.0;  // T_max/m0 in L/T²
  double exhaust_velocity = 0.0;     // I_sp g0 in L/T
};

// |Bᵀλ_v| with Bᵀλ_v = (λ_v, λ_ξ/(r cos φ), λ_η/r) (the 6×3 B of the digest's fix of eq. 3.7).
template <class T>
Vec3<T> fop_primer(const Vec14<T>& z) {
  using std::cos;
  const T inv_r = 1.0 / z[0];
  return Vec3<T>(z[10], z[11] * inv_r / cos(z[2]), z[12] * inv_r);
}

// ρ = 1 − (I_sp g0/m)|Bᵀλ_v| − λ_m (eq. 4.10).
template <class T>
T fop_switching_function(const FopConstants& k, const Vec14<T>& z) {
  using std::sqrt;
  const Vec3<T> p = fop_primer(z);
  return 1.0 - k.exhaust_velocity * sqrt(p.squaredNorm()) / z[6] - z[13];
}

// The 14-state flow for a given throttle u ∈ [0, 1] (the caller chooses the law).
template <class T, class Time>
Vec14<T> fop_derivative(const SeedModel& m, const FopConstants& k, const Time& t, const Vec14<T>& z,
                        const T& throttle) {
  using std::sqrt;
  const Vec6<T> x = z.template head<6>();
  const T& mass = z[6];
  const Vec3<T> p = fop_primer(z);
  const T pn = sqrt(p.squaredNorm());
  const T accel = k.thrust_acceleration * throttle / mass;  // (T_max/m) u
  const Vec3<T> a = (-accel / pn) * p;                      // (T_max/m) u α̂, α̂ = −Bᵀλ_v/|Bᵀλ_v|
  Mat6<T> jac;
  const Vec6<T> f = seed_derivative_and_jacobian(m, t, x, a, jac);
  Vec14<T> out;
  out.template head<6>() = f;
  out[6] = -(k.thrust_acceleration / k.exhaust_velocity) * throttle;
  for (int j = 0; j < 6; ++j) {
    T s = jac(3, j) * z[10] + jac(4, j) * z[11] + jac(5, j) * z[12];
    if (j >= 3) s += z[7 + j - 3];
    out[7 + j] = -s;
  }
  out[13] = -(accel / mass) * pn;  // −T_max u |Bᵀλ_v|/m²
  return out;
}

// The smoothed law of eq. 4.13, u = 1/(1 + e^{pρ}).
template <class T>
T fop_smoothed_throttle(const FopConstants& k, const Vec14<T>& z, double p) {
  using std::exp;
  return 1.0 / (1.0 + exp(p * fop_switching_function(k, z)));
}

struct FopSettings {
  double thrust = 0.33;              // N, T_max (Carcano 2022 Table 4.1)
  double specific_impulse = 3800.0;  // s
  double g0 = 9.81;                  // m/s²: the thesis's FOP numbers imply I_sp g0 = 37278 m/s (digest §2.4)
  double arc_step = 600.0;           // s, fixed RKF7(8) step (144 steps for the 1-day arc)
  double tolerance = 1e-12;          // hybrd's relative tolerance on the unknowns
  int max_evaluations = 400;         // residual evaluations per shoot
  // Continuation p = p_first, 2 p_first, 4 p_first, … (the thesis steps p by 1; doubling reaches the
  // bang-bang regime in fewer shoots) until the smoothed throttle is within `bang_bang_tolerance`
  // of 0 or 1 for all but `intermediate_fraction` of the arc, or p exceeds p_last.
  double p_first = 1.0;
  double p_last = 4096.0;
  double bang_bang_tolerance = 1e-3;
  double intermediate_fraction = 0.02;
  // The costate guess from the energy-optimal costates: λ_x = κ λ_x^EOP with κ = m/(I_sp g0 a_s), so
  // that ρ = 0 where the EOP's |u| equals a_s = guess_fraction · T_max/m; λ_m0 = 0.
  double guess_fraction = 0.5;
};

struct FopSwitch {
  double time = 0.0;  // model time
  bool on = false;    // true: OFF ⇒ ON (ρ: + ⇒ −)
};

struct FopArc {
  Vec6d costate0 = Vec6d::Zero();  // λ_x(t_Ci), model units (mass unit = the arc's initial mass)
  double mass_costate0 = 0.0;      // λ_m(t_Ci)
  Vec6d final_state = Vec6d::Zero();
  double final_mass_costate = 0.0;  // λ_m(t_Cf), 0 at a solution
  double residual = 0.0;            // max |x_f − x_T| over the components, model units
  bool converged = false;
  int evaluations = 0;               // residual evaluations of the last shoot
  int status = 0;                    // HybridNonLinearSolverSpace::Status of the last shoot
  std::vector<double> continuation;  // the values of p shot, in order (empty: not by continuation)
  std::vector<FopSwitch> switches;   // the roots of ρ (bang-bang law only)
  double delta_v = 0.0;              // m/s, I_sp g0 ln(m0/m_f)
  double burnt_mass = 0.0;           // kg
  double on_time = 0.0;              // s, ∫u dt
  std::vector<double> times;         // model time of the nodes (step ends and switches)
  std::vector<Vec14d> trajectory;    // z at the nodes
};

FopConstants fop_constants(const SeedModel& m, double mass, const FopSettings& s);

// The bang-bang arc from [x0, m = 1, λ0, λ_m0] at model time t0 over `duration` seconds, with the
// roots of ρ located in the integration; the bookkeeping of FopArc filled, residual against target.
FopArc propagate_fop_bang_bang(const SeedModel& m, double t0, double duration, const Vec6d& x0,
                               const Vec6d& costate0, double mass_costate0, const Vec6d& target, double mass,
                               const FopSettings& s = {});

// The smoothed arc (eq. 4.13, parameter p) from the same start.
FopArc propagate_fop_smoothed(const SeedModel& m, double t0, double duration, const Vec6d& x0,
                              const Vec6d& costate0, double mass_costate0, double p, const Vec6d& target,
                              double mass, const FopSettings& s = {});

// The hard bang-bang shoot from the guess (λ0, λ_m0).
FopArc solve_fop_bang_bang(const SeedModel& m, double t0, double duration, const Vec6d& x0, const Vec6d& target,
                           double mass, const Vec6d& costate_guess, double mass_costate_guess,
                           const FopSettings& s = {});

// Alg. 4.1/4.2: the smoothing continuation from the energy-optimal costates λ^EOP of the same arc
// (sk/geo/da_shooting.hpp, EOP model units), then the hard bang-bang shoot.
FopArc solve_fop(const SeedModel& m, double t0, double duration, const Vec6d& x0, const Vec6d& target, double mass,
                 const Vec6d& eop_costate, const FopSettings& s = {});

}  // namespace sk::geo
