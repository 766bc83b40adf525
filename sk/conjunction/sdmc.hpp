// Simulated-dynamics Monte Carlo collision probability (the method of NASA CARA's Pc_SDMC, here
// with two-body dynamics): both objects' states are sampled at TCA from their 6×6 Gaussians, each
// pair is propagated by exact two-body motion over the encounter window, its closest approach is
// found (roots of the range rate Δr·Δv, bracketed per window segment of at most P/16 and solved by
// safeguarded Newton), and a hit is a closest approach below the hard-body radius.
//
// Importance sampling (defensive mixture, Hesterberg 1995, "Weighted average importance sampling
// and defensive mixture distributions", Technometrics 37(2)): each sample is drawn with
// probability ½ from the nominal Gaussian p and with ½ from q, the same Gaussian with its mean
// shifted by δ = Σ Hᵀ A⁻¹ (b* − Δr̄), where H picks the relative position Δr = r_p − r_s, A is its
// covariance, Δr̄ its mean and b* the point of the line through the origin along the relative
// velocity closest to Δr̄ in the A-metric (so a shifted pair meets head-on at TCA under
// straight-line motion). The weight of a sample is w = p/(½p + ½q) = 2/(1 + e^ℓ), ℓ = aᵀ(Δr − Δr̄)
// − ½aᵀAa with a = A⁻¹(b* − Δr̄); w ≤ 2, so the variance is at most twice that of plain sampling
// and orders of magnitude smaller for a rare event. The estimator is P̂ = (1/N) Σ wᵢhᵢ, its
// variance s²/N with s² = (1/(N−1)) Σ (wᵢhᵢ − P̂)². The shift is only used when aᵀAa > 4 (the
// line is more than 2σ from the mean); otherwise plain sampling (w = 1).
//
// Interval: Wilson's 95 % score interval (Wilson 1927) on the effective counts n_eff = P̂(1 − P̂)/
// (s²/N), k_eff = P̂·n_eff (for plain sampling these are N and the hit count); with no hit, the
// Wilson bound for 0 of N, [0, z²/(N + z²)].
//
// Sample n is drawn from its own random stream (seed, run 1, satellite 0, monte_carlo, n) and the
// sums are accumulated per block of 4096 samples and added in block order, so the result depends
// on the seed and the sample count only, never on the number of threads.
//
// Sample count: with rel_accuracy > 0 the samples are drawn in rounds (65536, then doubling the
// total) until the 95 % half-width is below rel_accuracy·P̂ with at least 10 effective hits, or
// max_samples is reached; with rel_accuracy = 0 exactly max_samples are drawn.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <utility>

#include "sk/conjunction/monte_carlo.hpp"

namespace sk::conjunction {

inline constexpr std::size_t sdmc_max_samples = 1'000'000'000;

struct SdmcOptions {
  std::size_t max_samples = 10'000'000;
  double rel_accuracy = 0.0;     // 0: draw exactly max_samples
  std::uint64_t seed = 20061992;
  unsigned threads = 0;          // 0: std::thread::hardware_concurrency()
  bool importance_sampling = true;
  std::optional<std::pair<double, double>> span_s;  // window about TCA; default: Hall 3D's span
  // Called on the calling thread with the fraction of max_samples drawn so far (after each of its
  // blocks, then 1 at the end, also when --rel-accuracy stops early); never changes the result.
  std::function<void(double)> progress;
};

struct SdmcResult {
  double pc = 0.0;
  double lower = 0.0, upper = 0.0;  // Wilson 95 %
  double standard_error = 0.0;
  std::size_t samples = 0;
  std::size_t hits = 0;             // unweighted
  double effective_samples = 0.0;
  bool importance_sampling = false; // the shift was used
  double shift_mahalanobis = 0.0;   // √(aᵀAa) of the shift
  double start_s = 0.0, end_s = 0.0;
  unsigned threads = 1;
};

// Throws InputError for max_samples outside 1..sdmc_max_samples or rel_accuracy not in [0, 1);
// NumericalError for non-finite states or covariances or a non-positive radius.
SdmcResult pc_sdmc(const ObjectState& primary, const ObjectState& secondary, double hard_body_radius,
                   const SdmcOptions& options = {});

}  // namespace sk::conjunction
