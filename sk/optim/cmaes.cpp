#include "sk/optim/cmaes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "sk/core/error.hpp"
#include "sk/core/random.hpp"

namespace sk::optim {

namespace {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

void check_settings(const std::vector<double>& x0, const CmaesSettings& s) {
  if (x0.empty()) throw InputError("CMA-ES: the start point is empty");
  for (double v : x0)
    if (!std::isfinite(v)) throw InputError("CMA-ES: the start point must be finite");
  if (!(s.sigma0 > 0.0) || !std::isfinite(s.sigma0)) throw InputError("CMA-ES: sigma0 must be positive and finite");
  if (s.population < 0 || s.population == 1) throw InputError("CMA-ES: the population must be 0 (default) or at least 2");
  if (s.max_evaluations < 0) throw InputError("CMA-ES: max_evaluations must not be negative");
  if (s.lower.has_value() != s.upper.has_value()) throw InputError("CMA-ES: give both lower and upper bounds or neither");
  if (s.lower) {
    if (s.lower->size() != x0.size() || s.upper->size() != x0.size())
      throw InputError("CMA-ES: the bounds must have the dimension of the start point");
    for (std::size_t i = 0; i < x0.size(); ++i)
      if (!((*s.lower)[i] < (*s.upper)[i]) || !std::isfinite((*s.lower)[i]) || !std::isfinite((*s.upper)[i]))
        throw InputError("CMA-ES: bound " + std::to_string(i) + " needs finite lower < upper");
  }
  if (!(s.bound_penalty >= 0.0)) throw InputError("CMA-ES: bound_penalty must not be negative");
}

}  // namespace

CmaesResult cmaes_minimize(const Objective& f, const std::vector<double>& x0, const CmaesSettings& s) {
  check_settings(x0, s);
  const int n = static_cast<int>(x0.size());
  const double nd = n;
  // ---- Strategy parameters (Hansen 2016 Table 1) ----
  const int lambda = s.population > 0 ? s.population : 4 + static_cast<int>(std::floor(3.0 * std::log(nd)));
  const int mu = lambda / 2;
  VecX w(mu);
  for (int i = 0; i < mu; ++i) w[i] = std::log((lambda + 1) / 2.0) - std::log(i + 1.0);
  w /= w.sum();
  const double mu_eff = 1.0 / w.squaredNorm();
  const double c_sigma = (mu_eff + 2.0) / (nd + mu_eff + 5.0);
  const double d_sigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((mu_eff - 1.0) / (nd + 1.0)) - 1.0) + c_sigma;
  const double c_c = (4.0 + mu_eff / nd) / (nd + 4.0 + 2.0 * mu_eff / nd);
  const double c_1 = 2.0 / ((nd + 1.3) * (nd + 1.3) + mu_eff);
  const double c_mu = std::min(1.0 - c_1, 2.0 * (mu_eff - 2.0 + 1.0 / mu_eff) / ((nd + 2.0) * (nd + 2.0) + mu_eff));
  const double chi_n = std::sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));  // E‖N(0, I)‖
  const int max_evals = s.max_evaluations > 0 ? s.max_evaluations : 1000 * n * n;

  // ---- State ----
  VecX mean = Eigen::Map<const VecX>(x0.data(), n);
  double sigma = s.sigma0;
  VecX p_sigma = VecX::Zero(n), p_c = VecX::Zero(n);
  MatX C = MatX::Identity(n, n), B = MatX::Identity(n, n);
  VecX D = VecX::Ones(n);  // √eigenvalues of C
  MatX inv_sqrt_C = MatX::Identity(n, n);
  int eigen_generation = 0;

  RandomStream rng(StreamKey{.seed = s.seed, .purpose = StreamPurpose::cmaes});
  CmaesResult best;
  best.f = std::numeric_limits<double>::infinity();
  std::vector<double> recent_best;

  const auto evaluate = [&](const VecX& x, VecX& repaired) {
    repaired = x;
    double penalty = 0.0;
    if (s.lower)
      for (int i = 0; i < n; ++i) {
        const double c = std::clamp(x[i], (*s.lower)[i], (*s.upper)[i]);
        penalty += (x[i] - c) * (x[i] - c);
        repaired[i] = c;
      }
    const std::vector<double> xv(repaired.data(), repaired.data() + n);
    const double v = f(xv);
    if (std::isnan(v)) throw NumericalError("CMA-ES: the objective returned NaN");
    ++best.evaluations;
    if (v < best.f) {
      best.f = v;
      best.x = xv;
    }
    return v + s.bound_penalty * penalty;
  };

  MatX y(n, lambda), x(n, lambda);
  std::vector<double> fitness(lambda);
  std::vector<int> order(lambda);
  VecX repaired(n);
  for (int g = 1;; ++g) {
    best.generations = g;
    // ---- Sample and evaluate (eqs. 38–40) ----
    for (int k = 0; k < lambda; ++k) {
      VecX z(n);
      for (int i = 0; i < n; ++i) z[i] = rng.standard_normal();
      y.col(k) = B * D.cwiseProduct(z);
      x.col(k) = mean + sigma * y.col(k);
      fitness[k] = evaluate(x.col(k), repaired);
    }
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return fitness[a] < fitness[b]; });
    // ---- Recombination (41) ----
    VecX y_w = VecX::Zero(n);
    for (int i = 0; i < mu; ++i) y_w += w[i] * y.col(order[i]);
    mean += sigma * y_w;  // c_m = 1
    // ---- Step size (43–44) ----
    p_sigma = (1.0 - c_sigma) * p_sigma + std::sqrt(c_sigma * (2.0 - c_sigma) * mu_eff) * (inv_sqrt_C * y_w);
    const double ps_norm = p_sigma.norm();
    const double h_sigma =
        ps_norm / std::sqrt(1.0 - std::pow(1.0 - c_sigma, 2.0 * g)) < (1.4 + 2.0 / (nd + 1.0)) * chi_n ? 1.0 : 0.0;
    // ---- Covariance (45–47) ----
    p_c = (1.0 - c_c) * p_c + h_sigma * std::sqrt(c_c * (2.0 - c_c) * mu_eff) * y_w;
    MatX rank_mu = MatX::Zero(n, n);
    for (int i = 0; i < mu; ++i) rank_mu += w[i] * y.col(order[i]) * y.col(order[i]).transpose();
    const double delta_h = (1.0 - h_sigma) * c_c * (2.0 - c_c);
    C = (1.0 + c_1 * delta_h - c_1 - c_mu) * C + c_1 * p_c * p_c.transpose() + c_mu * rank_mu;
    sigma *= std::exp(std::min(1.0, (c_sigma / d_sigma) * (ps_norm / chi_n - 1.0)));
    // ---- Eigendecomposition, every ≈ 1/(10 n (c_1 + c_μ)) generations (Hansen 2016 §B.2) ----
    if (g - eigen_generation > 1.0 / (10.0 * nd * (c_1 + c_mu))) {
      eigen_generation = g;
      C = 0.5 * (C + C.transpose());
      Eigen::SelfAdjointEigenSolver<MatX> es(C);
      if (es.info() != Eigen::Success) throw NumericalError("CMA-ES: the covariance matrix lost its eigendecomposition");
      B = es.eigenvectors();
      D = es.eigenvalues().cwiseMax(1e-300).cwiseSqrt();
      inv_sqrt_C = B * D.cwiseInverse().asDiagonal() * B.transpose();
    }
    // ---- Stopping ----
    const double gen_best = fitness[order.front()], gen_worst = fitness[order.back()];
    recent_best.push_back(gen_best);
    if (recent_best.size() > 10) recent_best.erase(recent_best.begin());
    const auto [mn, mx] = std::minmax_element(recent_best.begin(), recent_best.end());
    best.sigma = sigma;
    if (best.f <= s.stop_fitness) {
      best.stop_reason = "stop_fitness";
      break;
    }
    if (sigma * std::sqrt(C.diagonal().maxCoeff()) < s.tol_x) {
      best.stop_reason = "tol_x";
      break;
    }
    if (g > 10 && std::max(gen_worst - gen_best, *mx - *mn) < s.tol_fun) {
      best.stop_reason = "tol_fun";
      break;
    }
    if (best.evaluations + lambda > max_evals) {
      best.stop_reason = "max_evaluations";
      break;
    }
  }
  return best;
}

}  // namespace sk::optim
