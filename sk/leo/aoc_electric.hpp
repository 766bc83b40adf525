// Electric (low-thrust) manoeuvres of the CNES autonomous orbit control (Cavallari 2019 §2.3; digest
// §8 item 10): a burn is a "degraded impulse" spread over an arc of the orbit around the optimal
// point. Its efficiency is
//     ρ̂ = (sin α_end − sin α_start)/(α_end − α_start)     (α from the optimal point; sin φ/φ for a
//                                                           symmetric arc of half-width φ)
// so an impulse ΔV_imp becomes ΔV_elec = ΔV_imp/ρ̂, burnt in m0 ΔV_elec/F (mass held over an orbit),
// using m0 (1 − exp(−ΔV/(g0 Isp))) of propellant. A slot (here: one arc per orbit) holds at most
// ΔV_achievable = F·(arc duration)/m0, clipped to the propulsion's ΔV_max; ΔV_best is spread over
// the ranked slots until it is met or the slots run out.
//
// Where ρ̂ applies (project reading, see docs/notes/leo.md): to the effects that depend on where on
// the orbit the thrust acts, Δi of a normal burn (cos α) and Δe of a tangential one (cos α, sin α).
// The semi-major axis change of a tangential arc does not depend on where it burns (Gauss:
// da/dt = 2a²V a_T/μ on a circular orbit), so an sma burn is not scaled by 1/ρ̂ (the thesis scales
// every ΔV; that would overshoot Δa by 1/ρ̂).
#pragma once

#include <span>
#include <vector>

namespace sk::leo {

// (sin α_end − sin α_start)/(α_end − α_start), α in rad from the optimal point; 1 for a zero-length
// arc. InputError for non-finite angles.
double arc_efficiency(double alpha_start, double alpha_end);
// The half-width φ ∈ (0, π) of the symmetric arc with sin φ/φ = ρ̂, by Newton's method to 1e-14.
// InputError unless ρ̂ ∈ (0, 1]; 0 for ρ̂ = 1 (an impulse).
double arc_half_width(double efficiency);
// m0 ΔV/F, s. InputError for a non-positive mass or thrust or a negative ΔV.
double electric_burn_time(double mass, double dv, double thrust);
// m0 (1 − exp(−ΔV/(g0 Isp))), kg (g0 = 9.80665 m/s²).
double electric_propellant_mass(double mass, double dv, double isp);
// F·duration/m0 clipped to dv_max; 0 when below dv_min (the slot cannot take an acceptable burn).
double achievable_dv(double slot_duration, double mass, double thrust, double dv_min, double dv_max);

// ΔV_best spread over slots in rank order: each takes min(achievable, what is left) until the
// total is met or the slots run out. One entry per slot (0 for slots not used).
std::vector<double> spread_over_slots(double dv_best, std::span<const double> achievable_in_rank_order);

}  // namespace sk::leo
