// Impulsive mixed in-track/cross-track manoeuvres of the CNES autonomous orbit control (Cavallari
// 2019 chapter 3; digest §3.6, §8 item 11), the construction of one mixed burn: an out-of-plane
// burn ΔV_N tilted toward +T. A pure normal burn already raises the speed (and a) by
//     ΔV_T,induced = √(V0² + ΔV_N²) − V0,   Δa_induced ≈ 2a ΔV_T,induced/V0   (V0: the mean speed of
//                                                                            the guidance orbit)
// so the T component asked of the mixed burn is ΔV_T = ΔV_T,required − ΔV_T,induced, accepted when
//     0 < ΔV_T ≤ ΔV_T,max = min(√(ΔV_max² − ΔV_N²), |ΔV_N| tan γ±)
// (γ+ for ΔV_N > 0, γ− for ΔV_N < 0, from the slot: glare.hpp). sma-down stays separate (the mixed
// T component is never negative). Not yet used by the planner (the search over candidates, the four
// outcomes and the electric variant are open; docs/notes/leo.md).
#pragma once

#include <optional>

namespace sk::leo {

// √(V0² + ΔV_N²) − V0, m/s (≥ 0). InputError for V0 ≤ 0 or non-finite input.
double induced_tangential_dv(double v0, double dv_n);

// ΔV_T,max = min(√(ΔV_max² − ΔV_N²), |ΔV_N| tan γ), 0 when |ΔV_N| ≥ ΔV_max. InputError for γ outside
// [0, 45°] or a negative ΔV_max.
double mixed_tangential_limit(double dv_n, double dv_max, double gamma);

struct MixedBurn {
  double dv_t = 0.0, dv_n = 0.0;  // m/s, the vector [ΔV_T, 0, ΔV_N] in ρTN order (T, N here)
};
// The mixed burn for an out-of-plane ΔV_N and a required tangential ΔV_T,required (the in-plane
// law's ΔV at the same instant), or nothing when ΔV_T = required − induced is not in (0, ΔV_T,max]
// (then a standard in-plane burn is searched: Cavallari 2019 §3.2 step 4).
std::optional<MixedBurn> mixed_burn(double v0, double dv_n, double dv_t_required, double dv_max, double gamma_plus,
                                    double gamma_minus);

}  // namespace sk::leo
