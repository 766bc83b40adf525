// Hall's 3D-Nc collision probability (Hall 2021, "Expected collision rates for tracked satellites",
// J. Spacecraft Rockets 58(3), pp. 715-728; the method of NASA CARA's Pc3D_Hall): the expected
// number of collisions over the encounter,
//   Nc = ∫ Ṅc(t) dt,   Ṅc(t) = R² ∮ f_r(R n̂) E[(−n̂·v)⁺ | r = R n̂] dΩ  (collision_rate.hpp),
// with both objects' means carried by two-body motion and their covariances by the two-body STM
// about each mean trajectory. Pc is reported as Nc itself (NASA CARA's Pc3D convention; Nc is an
// upper bound of Pc, reached when no sample enters the sphere twice), and also as the Poisson
// value 1 − exp(−Nc). The Monte Carlo decides between them on Alfano 2009 case 1 (Nc 0.2166, a
// 1e8-sample Monte Carlo 0.2175 and 0.2169 here, 1 − exp(−Nc) = 0.195): the entries of the two
// humps of the rate come from disjoint samples, so their probabilities add.
//
// The time span starts from the linear-conjunction bounds of Coppola 2012b ("Evaluating the
// short encounter assumption of the probability of collision formula", AAS 12-248, Eqs. 12-16,
// with γ = 1e-16 as in Pc3D_Hall), derived here as the range of closest-approach times
// −(x̂·r)/|v| of the relative positions whose cross-track part lies in the hard-body disk, ±α√2σ_c
// with σ_c the along-track σ conditioned on the cross-track coordinates and α = erfc⁻¹(γ). Those
// bounds ignore velocity uncertainty and curvature, which dominate slow encounters, so the span
// is joined with every cell of a scan of the rate over one orbital period of the shorter-period
// object (±P/2 about TCA, Hall 2021's limit of one conjunction) where the rate exceeds
// tail_tolerance × its largest value, each widened by a cell. Each interval is integrated by
// globally adaptive Gauss–Kronrod (7/15 points) to rel_tolerance. The sphere integral is a fixed
// product rule when the position covariance is wide compared with the sphere (σ_min ≥ R/2) and a
// nested adaptive one otherwise (collision_rate.hpp).
//
// Not implemented: Hall's re-linearisation about the peak overlap of the two position PDFs and
// his equinoctial-element Gaussians (Pc3D_Hall with POPmaxiter ≤ 1 is this linearised form).
#pragma once

#include <optional>
#include <utility>

#include "sk/conjunction/monte_carlo.hpp"

namespace sk::conjunction {

struct Hall3dOptions {
  double gamma = 1e-16;               // Coppola 2012b bound probability
  double tail_tolerance = 1e-6;       // scan cells with Ṅc above tail_tolerance · max Ṅc are integrated
  int scan_cells = 200;               // cells of the rate scan over one orbital period
  double rel_tolerance = 1e-5;        // Gauss–Kronrod error target, relative to Nc
  int max_rate_evaluations = 20000;   // cost bound (each ≈ 50 µs)
  int polar_nodes = 16;               // per hemisphere
  int azimuth_nodes = 32;
  std::optional<std::pair<double, double>> span_s;  // explicit [start, end] about TCA: no scan
};

struct Hall3dResult {
  double pc = 0.0;          // = nc (see above)
  double pc_poisson = 0.0;  // 1 − exp(−Nc)
  double nc = 0.0;  // expected number of collisions over the span
  double coppola_start_s = 0.0, coppola_end_s = 0.0;  // linear-conjunction bounds (Coppola 2012b)
  double start_s = 0.0, end_s = 0.0;                  // first and last time integrated
  double orbital_period_s = 0.0;                      // the shorter of the two
  bool span_limited_by_period = false;  // the rate had not decayed at ±half an orbital period
  bool converged = true;                // quadrature reached rel_tolerance within the budget
  int rate_evaluations = 0;
};

// Throws NumericalError for non-finite states, a non-positive radius, a propagated position
// covariance that is not positive definite or a hyperbolic orbit (no period to bound the span).
Hall3dResult pc_hall_3d(const ObjectState& primary, const ObjectState& secondary, double hard_body_radius,
                        const Hall3dOptions& options = {});

// The Coppola 2012b linear-conjunction bounds (s about TCA) for bound probability γ.
std::pair<double, double> linear_conjunction_bounds(const ObjectState& primary, const ObjectState& secondary,
                                                    double hard_body_radius, double gamma);

// Period 2π√(a³/μ) of a two-body state; +∞ for an unbound one.
double orbital_period(const Vec6d& state);

}  // namespace sk::conjunction
