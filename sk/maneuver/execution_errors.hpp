// Manoeuvre execution errors of seed-002 §2.8 (eqs. 2.54–2.59): each firing independently gets a
// thrust-magnitude factor 1 + Δτ, Δτ ~ N(0, σ_τ), and a pointing error, a rotation by α ~ N(0, σ_α)
// about an axis uniform on the sphere, applied with Rodrigues' formula.
#pragma once

#include <random>

#include "sk/core/constants.hpp"
#include "sk/core/types.hpp"
#include "sk/maneuver/burn.hpp"

namespace sk::maneuver {

struct ExecutionErrorModel {
  double thrust_magnitude_sigma = 0.0167;          // σ_τ, relative (3σ = 5 %), eq. (2.54)
  double thrust_direction_sigma = 0.5 * constants::deg;  // σ_α, rad, eqs. (2.55)–(2.59)
};

// The burn as executed: thrust τ(1 + Δτ) (clipped at zero, reachable only for σ_τ far beyond the
// model's), direction C·d with C = I + Ω sin α + Ω²(1 − cos α), Ω the skew matrix of the axis w;
// start and duration as commanded, so Burn::delta_v becomes the realised Δv = nominal·(1 + Δτ).
// Draws per call, in this order: Δτ, then u and v of the axis (θ = 2πu, φ = acos(2v − 1)), then α.
// The draws use only the generator's raw 64-bit output (uniforms from its top 53 bits, normals by
// Box–Muller), so a seed gives the same burns with any standard library.
// Throws InputError for a negative or non-finite σ.
Burn perturbed_burn(const Burn& nominal, const ExecutionErrorModel& model, std::mt19937_64& rng);

// The pieces, exposed for tests and for other error models:
// uniform in [0, 1) with 53 random bits;
double uniform_01(std::mt19937_64& rng);
// standard normal by Box–Muller (two uniforms per draw, the sine branch unused);
double standard_normal(std::mt19937_64& rng);
// axis uniform on the unit sphere, eq. (2.55)–(2.56): (cos θ sin φ, sin θ sin φ, cos φ);
Vec3d uniform_unit_vector(std::mt19937_64& rng);
// rotation by `angle` about the unit `axis`, Rodrigues' formula, eq. (2.57)–(2.59).
Mat3d rodrigues_rotation(const Vec3d& axis, double angle);

}  // namespace sk::maneuver
