#include "sk/cam/bvp_collocation.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sk/core/error.hpp"

namespace sk::cam {

int BvpSolution::intervals() const {
  int n = 0;
  for (const auto& r : regions) n += static_cast<int>(r.t.size()) - 1;
  return n;
}

namespace {

// The interior points of 5-point Lobatto quadrature, where the residual of the interpolant is
// sampled (Kierzenka & Shampine 2001 §3; it vanishes at the ends and the midpoint).
const double lobatto_offsets[2] = {0.5 - std::sqrt(21.0) / 14.0, 0.5 + std::sqrt(21.0) / 14.0};

struct Layout {
  std::vector<int> offset;  // of region k's first node in z
  int n = 0, m = 0, size = 0;
};

Layout layout_of(const BvpProblem& p, const std::vector<BvpRegionMesh>& regions) {
  Layout l;
  l.n = p.dimension;
  l.m = p.parameters;
  int at = 0;
  for (const auto& r : regions) {
    l.offset.push_back(at);
    at += static_cast<int>(r.t.size()) * l.n;
  }
  l.size = at + l.m;
  return l;
}

void jacobian_of(const BvpProblem& p, int k, double t, const VecXd& y, const VecXd& par, MatXd& jy, MatXd& jp) {
  jy.setZero(p.dimension, p.dimension);
  jp.setZero(p.dimension, p.parameters);
  if (p.jacobian) {
    p.jacobian(k, t, y, par, jy, jp);
    return;
  }
  const VecXd f0 = p.rhs(k, t, y, par);
  for (int j = 0; j < p.dimension; ++j) {
    VecXd yy = y;
    const double h = 1.5e-8 * std::max(1.0, std::abs(y(j)));
    yy(j) += h;
    jy.col(j) = (p.rhs(k, t, yy, par) - f0) / h;
  }
  for (int j = 0; j < p.parameters; ++j) {
    VecXd pp = par;
    const double h = 1.5e-8 * std::max(1.0, std::abs(par(j)));
    pp(j) += h;
    jp.col(j) = (p.rhs(k, t, y, pp) - f0) / h;
  }
}

struct Unpacked {
  std::vector<std::vector<VecXd>> y;
  VecXd par;
};

Unpacked unpack(const Layout& l, const std::vector<BvpRegionMesh>& regions, const VecXd& z) {
  Unpacked u;
  for (std::size_t k = 0; k < regions.size(); ++k) {
    std::vector<VecXd> ys;
    for (std::size_t i = 0; i < regions[k].t.size(); ++i) ys.push_back(z.segment(l.offset[k] + l.n * i, l.n));
    u.y.push_back(std::move(ys));
  }
  u.par = z.tail(l.m);
  return u;
}

// Residual F(z) of the conditions (first n·K + m rows) and of the collocation equations
// y_{i+1} − y_i − h/6 (f_i + 4 f_mid + f_{i+1}) = 0, y_mid = (y_i + y_{i+1})/2 − h/8 (f_{i+1} − f_i);
// with `jac`, also its Jacobian.
VecXd residual(const BvpProblem& p, const Layout& l, const std::vector<BvpRegionMesh>& regions, const VecXd& z,
               Eigen::SparseMatrix<double>* jac) {
  const int n = l.n, m = l.m;
  const int nk = static_cast<int>(regions.size());
  const Unpacked u = unpack(l, regions, z);
  VecXd f(l.size);
  std::vector<Eigen::Triplet<double>> trip;
  // Conditions.
  std::vector<VecXd> ya(nk), yb(nk);
  for (int k = 0; k < nk; ++k) {
    ya[k] = u.y[k].front();
    yb[k] = u.y[k].back();
  }
  const int nc = n * nk + m;
  const VecXd g = p.conditions(ya, yb, u.par);
  if (g.size() != nc) throw InternalError("solve_bvp: the conditions must number n·K + m");
  f.head(nc) = g;
  if (jac) {
    const auto add_column = [&](int col, const VecXd& d) {
      for (int r = 0; r < nc; ++r) trip.emplace_back(r, col, d(r));
    };
    for (int k = 0; k < nk; ++k) {
      for (int side = 0; side < 2; ++side) {
        std::vector<VecXd>& v = side == 0 ? ya : yb;
        const int node = side == 0 ? 0 : static_cast<int>(regions[k].t.size()) - 1;
        for (int j = 0; j < n; ++j) {
          const double x = v[k](j);
          const double h = 1e-7 * std::max(1.0, std::abs(x));
          v[k](j) = x + h;
          const VecXd gp = p.conditions(ya, yb, u.par);
          v[k](j) = x - h;
          const VecXd gm = p.conditions(ya, yb, u.par);
          v[k](j) = x;
          add_column(l.offset[k] + n * node + j, (gp - gm) / (2.0 * h));
        }
      }
    }
    VecXd par = u.par;
    for (int j = 0; j < m; ++j) {
      const double x = par(j);
      const double h = 1e-7 * std::max(1.0, std::abs(x));
      par(j) = x + h;
      const VecXd gp = p.conditions(ya, yb, par);
      par(j) = x - h;
      const VecXd gm = p.conditions(ya, yb, par);
      par(j) = x;
      add_column(l.size - m + j, (gp - gm) / (2.0 * h));
    }
  }
  // Collocation.
  int row = nc;
  MatXd ji(n, n), jpi(n, m), jn(n, n), jpn(n, m), jm(n, n), jpm(n, m);
  const MatXd eye = MatXd::Identity(n, n);
  for (int k = 0; k < nk; ++k) {
    const auto& t = regions[k].t;
    const auto& y = u.y[k];
    VecXd fi = p.rhs(k, t[0], y[0], u.par);
    if (jac) jacobian_of(p, k, t[0], y[0], u.par, ji, jpi);
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
      const double h = t[i + 1] - t[i];
      const VecXd fn = p.rhs(k, t[i + 1], y[i + 1], u.par);
      const VecXd ym = 0.5 * (y[i] + y[i + 1]) - h / 8.0 * (fn - fi);
      const double tm = t[i] + 0.5 * h;
      const VecXd fm = p.rhs(k, tm, ym, u.par);
      f.segment(row, n) = y[i + 1] - y[i] - h / 6.0 * (fi + 4.0 * fm + fn);
      if (jac) {
        jacobian_of(p, k, t[i + 1], y[i + 1], u.par, jn, jpn);
        jacobian_of(p, k, tm, ym, u.par, jm, jpm);
        const MatXd dym_di = 0.5 * eye + h / 8.0 * ji;
        const MatXd dym_dn = 0.5 * eye - h / 8.0 * jn;
        const MatXd a = -eye - h / 6.0 * (ji + 4.0 * jm * dym_di);
        const MatXd b = eye - h / 6.0 * (jn + 4.0 * jm * dym_dn);
        const int ci = l.offset[k] + n * static_cast<int>(i);
        for (int r = 0; r < n; ++r) {
          for (int c = 0; c < n; ++c) {
            trip.emplace_back(row + r, ci + c, a(r, c));
            trip.emplace_back(row + r, ci + n + c, b(r, c));
          }
        }
        if (m > 0) {
          const MatXd dym_dp = -h / 8.0 * (jpn - jpi);
          const MatXd cp = -h / 6.0 * (jpi + 4.0 * (jpm + jm * dym_dp) + jpn);
          for (int r = 0; r < n; ++r) {
            for (int c = 0; c < m; ++c) {
              trip.emplace_back(row + r, l.size - m + c, cp(r, c));
            }
          }
        }
        ji = jn;
        jpi = jpn;
      }
      fi = fn;
      row += n;
    }
  }
  if (jac) {
    jac->resize(l.size, l.size);
    jac->setFromTriplets(trip.begin(), trip.end());
  }
  return f;
}

VecXd pack(const Layout& l, const std::vector<BvpRegionMesh>& regions, const VecXd& par) {
  VecXd z(l.size);
  for (std::size_t k = 0; k < regions.size(); ++k) {
    for (std::size_t i = 0; i < regions[k].t.size(); ++i) z.segment(l.offset[k] + l.n * i, l.n) = regions[k].y[i];
  }
  z.tail(l.m) = par;
  return z;
}

void store(const Layout& l, std::vector<BvpRegionMesh>& regions, VecXd& par, const VecXd& z) {
  for (std::size_t k = 0; k < regions.size(); ++k) {
    for (std::size_t i = 0; i < regions[k].t.size(); ++i) regions[k].y[i] = z.segment(l.offset[k] + l.n * i, l.n);
  }
  par = z.tail(l.m);
}

// Damped Newton on one mesh. Returns false when it stalls or the Jacobian is singular.
bool newton(const BvpProblem& p, std::vector<BvpRegionMesh>& regions, VecXd& par, const BvpOptions& o, int* iterations,
            std::string* why) {
  const Layout l = layout_of(p, regions);
  VecXd z = pack(l, regions, par);
  Eigen::SparseMatrix<double> jac;
  VecXd f = residual(p, l, regions, z, &jac);
  double fnorm = f.norm();
  // The pattern (every entry of every block is stored, zero or not) is the same for all Newton
  // iterations on one mesh: the column ordering and symbolic analysis are done once.
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  lu.analyzePattern(jac);
  for (int it = 0; it < o.max_newton_iterations; ++it) {
    if (!std::isfinite(fnorm)) {
      *why = "non-finite residual";
      return false;
    }
    lu.factorize(jac);
    if (lu.info() != Eigen::Success) {
      *why = "singular collocation Jacobian";
      return false;
    }
    const VecXd dz = lu.solve(-f);
    if (!dz.allFinite()) {
      *why = "singular collocation Jacobian";
      return false;
    }
    ++*iterations;
    double lambda = 1.0;
    VecXd zn, fn;
    double fnn = 0.0;
    bool accepted = false;
    // Damping by the natural monotonicity test of Deuflhard's affine-invariant Newton method
    // (Deuflhard 2004, NLEQ-ERR): the simplified Newton correction J⁻¹F(z + λΔ), with the factored
    // Jacobian, must be shorter than the step Δ. Unlike ‖F‖ this does not depend on how the
    // equations are scaled — costates weakly seen through a small thrust make ‖F‖ a poor judge.
    const double dz_norm = dz.norm();
    for (int ls = 0; ls < 12; ++ls) {
      zn = z + lambda * dz;
      fn = residual(p, l, regions, zn, nullptr);
      fnn = fn.norm();
      if (std::isfinite(fnn)) {
        const VecXd dbar = lu.solve(-fn);
        if (dbar.allFinite() && (dbar.norm() <= (1.0 - 0.25 * lambda) * dz_norm || fnn <= o.residual_tolerance)) {
          accepted = true;
          break;
        }
      }
      lambda *= 0.5;
    }
    const double step = (lambda * dz).lpNorm<Eigen::Infinity>();
    const double size = 1.0 + z.lpNorm<Eigen::Infinity>();
    if (!accepted) {
      // At the rounding floor the residual cannot decrease any more: a step already negligible is
      // convergence, anything else a stall.
      if (dz.lpNorm<Eigen::Infinity>() <= 1e3 * o.newton_tolerance * size ||
          f.lpNorm<Eigen::Infinity>() <= 1e2 * o.residual_tolerance) {
        store(l, regions, par, z);
        return true;
      }
      *why = "Newton stalled (no decrease of the collocation residual)";
      return false;
    }
    z = zn;
    f = fn;
    fnorm = fnn;
    // Converged when the step is negligible, or when the equations hold to the residual floor (with
    // weakly coupled unknowns — costates seen through a small thrust — the step cannot shrink below
    // the rounding of the equations divided by the coupling).
    if ((lambda == 1.0 && step <= o.newton_tolerance * size) || f.lpNorm<Eigen::Infinity>() <= o.residual_tolerance) {
      store(l, regions, par, z);
      return true;
    }
    residual(p, l, regions, z, &jac);
  }
  *why = "Newton did not converge in the allowed iterations";
  return false;
}

VecXd hermite(double t0, double t1, const VecXd& y0, const VecXd& f0, const VecXd& y1, const VecXd& f1, double t,
              VecXd* deriv) {
  const double h = t1 - t0;
  const double s = (t - t0) / h;
  const double s2 = s * s, s3 = s2 * s;
  if (deriv) {
    *deriv = ((6.0 * s2 - 6.0 * s) * y0 + (-6.0 * s2 + 6.0 * s) * y1) / h + (3.0 * s2 - 4.0 * s + 1.0) * f0 +
             (3.0 * s2 - 2.0 * s) * f1;
  }
  return (2.0 * s3 - 3.0 * s2 + 1.0) * y0 + h * (s3 - 2.0 * s2 + s) * f0 + (-2.0 * s3 + 3.0 * s2) * y1 +
         h * (s3 - s2) * f1;
}

// Scaled residual of every interval of region k (max over the two Lobatto points and components).
std::vector<double> interval_residuals(const BvpProblem& p, const BvpRegionMesh& r, int k, const VecXd& par,
                                       const BvpOptions& o, const VecXd& atol) {
  std::vector<double> out;
  VecXd f0 = p.rhs(k, r.t[0], r.y[0], par);
  for (std::size_t i = 0; i + 1 < r.t.size(); ++i) {
    const VecXd f1 = p.rhs(k, r.t[i + 1], r.y[i + 1], par);
    double worst = 0.0;
    for (double c : lobatto_offsets) {
      const double t = r.t[i] + c * (r.t[i + 1] - r.t[i]);
      VecXd ds;
      const VecXd s = hermite(r.t[i], r.t[i + 1], r.y[i], f0, r.y[i + 1], f1, t, &ds);
      const VecXd fs = p.rhs(k, t, s, par);
      for (int j = 0; j < p.dimension; ++j) {
        const double e = std::abs(ds(j) - fs(j)) / (atol(j) + o.rel_tolerance * std::abs(fs(j)));
        if (!(e <= worst)) worst = e;
      }
    }
    out.push_back(worst);
    f0 = f1;
  }
  return out;
}

}  // namespace

VecXd bvp_evaluate(const BvpProblem& p, const BvpSolution& s, int k, double t) {
  const BvpRegionMesh& r = s.regions.at(k);
  t = std::clamp(t, r.t.front(), r.t.back());
  const auto it = std::upper_bound(r.t.begin(), r.t.end(), t);
  std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - r.t.begin()) - 1));
  if (i + 1 >= r.t.size()) i = r.t.size() - 2;
  const VecXd f0 = p.rhs(k, r.t[i], r.y[i], s.parameters);
  const VecXd f1 = p.rhs(k, r.t[i + 1], r.y[i + 1], s.parameters);
  return hermite(r.t[i], r.t[i + 1], r.y[i], f0, r.y[i + 1], f1, t, nullptr);
}

BvpSolution solve_bvp(const BvpProblem& p, const BvpSolution& guess, const BvpOptions& o) {
  const int nk = static_cast<int>(p.breakpoints.size()) - 1;
  if (p.dimension < 1 || p.parameters < 0 || nk < 1 || static_cast<int>(guess.regions.size()) != nk ||
      guess.parameters.size() != p.parameters) {
    throw InternalError("solve_bvp: the guess must have one mesh per region and the problem's parameters");
  }
  for (int k = 0; k < nk; ++k) {
    const auto& r = guess.regions[k];
    if (r.t.size() < 2 || r.t.size() != r.y.size() || r.t.front() != p.breakpoints[k] ||
        r.t.back() != p.breakpoints[k + 1] || !std::is_sorted(r.t.begin(), r.t.end()) ||
        std::adjacent_find(r.t.begin(), r.t.end()) != r.t.end()) {
      throw InternalError("solve_bvp: each region's mesh must run strictly increasing from its breakpoints");
    }
  }
  const VecXd atol = o.abs_tolerance.size() == p.dimension ? o.abs_tolerance
                                                           : VecXd::Constant(p.dimension, 1e-3 * o.rel_tolerance);
  BvpSolution s = guess;
  s.converged = false;
  s.newton_iterations = 0;
  s.meshes = 0;
  // A guess close to the solution (the previous step of a continuation) whose interpolant misses
  // the new problem's residual tolerance locally — a sharper layer — gets nodes there before Newton.
  for (int pass = 0; pass < o.refine_guess_passes; ++pass) {
    bool split = false;
    int total = 0;
    std::vector<BvpRegionMesh> refined(nk);
    for (int k = 0; k < nk; ++k) {
      const BvpRegionMesh& r = s.regions[k];
      const std::vector<double> res = interval_residuals(p, r, k, s.parameters, o, atol);
      BvpRegionMesh& nr = refined[k];
      for (std::size_t i = 0; i + 1 < r.t.size(); ++i) {
        nr.t.push_back(r.t[i]);
        nr.y.push_back(r.y[i]);
        const int parts = res[i] > 100.0 ? 3 : (res[i] > 1.0 ? 2 : 1);
        for (int q = 1; q < parts; ++q) {
          const double t = r.t[i] + (r.t[i + 1] - r.t[i]) * q / parts;
          nr.t.push_back(t);
          nr.y.push_back(bvp_evaluate(p, s, k, t));
          split = true;
        }
      }
      nr.t.push_back(r.t.back());
      nr.y.push_back(r.y.back());
      total += static_cast<int>(nr.t.size()) - 1;
    }
    if (!split || total > o.max_intervals) break;
    s.regions = std::move(refined);
  }
  for (;;) {
    ++s.meshes;
    std::string why;
    if (!newton(p, s.regions, s.parameters, o, &s.newton_iterations, &why)) {
      s.message = why;
      return s;
    }
    // Residual control and refinement (Kierzenka & Shampine 2001 §4: an interval whose residual is
    // too large is split in two, or in three when it is more than 100 times too large).
    double worst = 0.0;
    std::vector<BvpRegionMesh> refined(nk);
    int total = 0;
    for (int k = 0; k < nk; ++k) {
      const BvpRegionMesh& r = s.regions[k];
      const std::vector<double> res = interval_residuals(p, r, k, s.parameters, o, atol);
      BvpRegionMesh& nr = refined[k];
      for (std::size_t i = 0; i + 1 < r.t.size(); ++i) {
        worst = std::max(worst, res[i]);
        nr.t.push_back(r.t[i]);
        nr.y.push_back(r.y[i]);
        const int parts = res[i] > 100.0 ? 3 : (res[i] > 1.0 ? 2 : 1);
        for (int q = 1; q < parts; ++q) {
          const double t = r.t[i] + (r.t[i + 1] - r.t[i]) * q / parts;
          nr.t.push_back(t);
          nr.y.push_back(bvp_evaluate(p, s, k, t));
        }
      }
      nr.t.push_back(r.t.back());
      nr.y.push_back(r.y.back());
      total += static_cast<int>(nr.t.size()) - 1;
    }
    s.max_residual = worst;
    if (!(worst <= 1.0) && !std::isfinite(worst)) {
      s.message = "non-finite residual of the interpolant";
      return s;
    }
    if (worst <= 1.0 || !o.refine) {
      s.converged = worst <= 1.0 || !o.refine;
      s.message = worst <= 1.0 ? "residual tolerance met" : "solved on the given mesh (no refinement)";
      return s;
    }
    if (total > o.max_intervals) {
      s.message = "the mesh would exceed the maximum number of intervals";
      return s;
    }
    if (s.meshes >= o.max_meshes) {
      s.message = "residual tolerance not met after the maximum number of meshes";
      return s;
    }
    s.regions = std::move(refined);
  }
}

}  // namespace sk::cam
