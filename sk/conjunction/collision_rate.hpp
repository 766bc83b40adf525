// The instantaneous collision rate of two objects with Gaussian states carried along two-body
// motion: the probability flux into the combined hard-body sphere,
//   Ṅc(t) = R² ∮ f_r(R n̂) E[(−n̂·v)⁺ | r = R n̂] dΩ,
// with r, v the relative position and velocity (primary − secondary) at time t, their joint
// Gaussian obtained by propagating each object's mean by two-body motion and its 6×6 covariance by
// the linearised two-body state-transition matrix about that mean (Coppola 2012, AAS 12-247,
// Eqs. 9-20; Hall 2021, "Expected collision rates for tracked satellites", J. Spacecraft Rockets
// 58(3), the rate integrand of the 3D-Nc method without its peak-overlap re-linearisation). Shared
// by the Coppola (probability3d) and Hall (probability_hall3d) time integrals.
#pragma once

#include <vector>

#include "sk/conjunction/monte_carlo.hpp"

namespace sk::conjunction {

// The sphere integral: when the smallest position σ is at least R/2 the density varies slowly over
// the sphere and a fixed product rule is used (below); otherwise it is a patch or band of angular
// width ~σ_min/R and a nested adaptive Gauss–Kronrod rule is used, pole along the covariance's
// narrowest axis, break points at the point of highest density, relative tolerance 1e-6.
//
// Unit-sphere rule: Gauss–Legendre nodes in cos θ on each hemisphere of a pole along the mean
// relative velocity (so the kink of the inflow at n̂·v = 0 falls on the equator) × a trapezoid in φ.
struct SphereRule {
  int polar_nodes = 16;
  int azimuth_nodes = 32;
  std::vector<double> cos_theta, weight;  // both hemispheres, weights include 2π/azimuth_nodes
  std::vector<double> cos_phi, sin_phi;   // of the azimuths 2πj/azimuth_nodes (not recomputed per rate)
};
SphereRule make_sphere_rule(int polar_nodes, int azimuth_nodes);

// Gauss–Legendre nodes and weights on [−1, 1].
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w);

// Linearised two-body state-transition matrix over dt (central differences of the exact flow).
Mat6d two_body_transition_matrix(const Vec6d& x0, double dt);

// The relative mean state and combined 6×6 covariance at t (s from the states' epoch).
struct RelativeGaussian {
  Vec6d mean;       // primary − secondary
  Mat6d covariance; // Φp Cp Φpᵀ + Φs Cs Φsᵀ
};
RelativeGaussian relative_gaussian_at(const ObjectState& primary, const ObjectState& secondary, double t);

// Ṅc at t (1/s). Throws NumericalError when the propagated position covariance is not positive
// definite.
double collision_rate(const RelativeGaussian& g, double hard_body_radius, const SphereRule& rule);
double collision_rate(const ObjectState& primary, const ObjectState& secondary, double hard_body_radius,
                      double t, const SphereRule& rule);

}  // namespace sk::conjunction
