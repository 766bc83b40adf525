#include "sk/da/map.hpp"

#include <Eigen/LU>
#include <string>

#include "sk/core/error.hpp"

namespace sk::da {
namespace {

// The context shared by the components (null when all are pure constants).
ContextPtr map_context(const DAVector& map) {
  ContextPtr c;
  for (Eigen::Index i = 0; i < map.size(); ++i) {
    const ContextPtr& ci = map[i].context();
    if (!ci) continue;
    if (c && c != ci) throw Error("DA map components belong to different algebras");
    c = ci;
  }
  return c;
}

void check_point(const Context& ctx, Eigen::Index size) {
  if (size != ctx.nvars())
    throw InputError("", 0, "point",
                     "DA evaluation point has " + std::to_string(size) + " entries, the algebra " +
                         std::to_string(ctx.nvars()) + " variables");
}

// Values of every monomial of the algebra at dx, in the context's index layout.
void monomial_values(const Context& ctx, const double* dx, std::vector<double>& values) {
  values.resize(ctx.size());
  const std::span<const int> order = ctx.by_degree();
  values[order[0]] = 1.0;
  for (std::size_t i = 1; i < order.size(); ++i) {
    const int k = order[i];
    values[k] = values[ctx.parent(k)] * dx[ctx.parent_variable(k)];
  }
}

// sum_j m(i, j) v_j for DA vectors.
DAVector linear_combination(const Eigen::MatrixXd& m, const DAVector& v, const ContextPtr& ctx) {
  DAVector r(m.rows());
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    DA s(ctx, 0.0);
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (m(i, j) != 0.0) s += m(i, j) * v[j];
    r[i] = s;
  }
  return r;
}

}  // namespace

DAVector identity(const ContextPtr& context) {
  return identity(context, Eigen::VectorXd::Zero(context->nvars()));
}

DAVector identity(const ContextPtr& context, const Eigen::VectorXd& centre) {
  check_point(*context, centre.size());
  DAVector x(context->nvars());
  for (int i = 0; i < context->nvars(); ++i) x[i] = DA::variable(context, i, centre[i]);
  return x;
}

Eigen::VectorXd cons(const DAVector& map) {
  Eigen::VectorXd c(map.size());
  for (Eigen::Index i = 0; i < map.size(); ++i) c[i] = map[i].cons();
  return c;
}

Eigen::MatrixXd jacobian(const DAVector& map) {
  const ContextPtr ctx = map_context(map);
  if (!ctx) return Eigen::MatrixXd::Zero(map.size(), 0);
  const int n = ctx->nvars();
  Eigen::MatrixXd j(map.size(), n);
  std::vector<int> e(n, 0);
  for (int v = 0; v < n; ++v) {
    e[v] = 1;
    const int k = ctx->index_of(e);
    for (Eigen::Index i = 0; i < map.size(); ++i) j(i, v) = map[i].coefficient_at(k);
    e[v] = 0;
  }
  return j;
}

DAVector truncate(const DAVector& map, int max_degree) {
  DAVector r(map.size());
  for (Eigen::Index i = 0; i < map.size(); ++i) r[i] = truncate(map[i], max_degree);
  return r;
}

DAVector concat(const DAVector& upper, const DAVector& lower) {
  DAVector r(upper.size() + lower.size());
  r << upper, lower;
  return r;
}

double evaluate(const DA& a, const Eigen::VectorXd& dx) {
  DAVector v(1);
  v[0] = a;
  return evaluate(v, dx)[0];
}

Eigen::VectorXd evaluate(const DAVector& map, const Eigen::VectorXd& dx) {
  return evaluate_many(map, dx);
}

Eigen::MatrixXd evaluate_many(const DAVector& map, const Eigen::MatrixXd& dx) {
  const ContextPtr ctx = map_context(map);
  Eigen::MatrixXd out(map.size(), dx.cols());
  if (!ctx) {
    for (Eigen::Index p = 0; p < dx.cols(); ++p) out.col(p) = cons(map);
    return out;
  }
  check_point(*ctx, dx.rows());
  std::vector<double> values;
  const Eigen::MatrixXd points = dx;  // contiguous columns
  for (Eigen::Index p = 0; p < points.cols(); ++p) {
    monomial_values(*ctx, points.col(p).data(), values);
    for (Eigen::Index i = 0; i < map.size(); ++i) {
      if (!map[i].context()) {
        out(i, p) = map[i].cons();
        continue;
      }
      const std::span<const double> c = map[i].coefficients();
      double s = 0.0;
      for (int k = 0; k < ctx->size(); ++k) s += c[k] * values[k];
      out(i, p) = s;
    }
  }
  return out;
}

DA compose(const DA& f, const DAVector& g) {
  DAVector v(1);
  v[0] = f;
  return compose(v, g)[0];
}

DAVector compose(const DAVector& f, const DAVector& g) {
  const ContextPtr fc = map_context(f);
  if (!fc) return f;
  if (g.size() != fc->nvars())
    throw InputError("", 0, "g",
                     "composition needs " + std::to_string(fc->nvars()) + " inner components, got " +
                         std::to_string(g.size()));
  const Context& ctx = *fc;
  const ContextPtr gc = map_context(g);
  // Only monomials that carry a coefficient somewhere, and their chains of factors, are built.
  std::vector<char> needed(ctx.size(), 0);
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    if (!f[i].context()) continue;
    const std::span<const double> c = f[i].coefficients();
    for (int k = 0; k < ctx.size(); ++k)
      if (c[k] != 0.0) needed[k] = 1;
  }
  const std::span<const int> order = ctx.by_degree();
  for (std::size_t i = order.size(); i-- > 1;)
    if (needed[order[i]]) needed[ctx.parent(order[i])] = 1;

  std::vector<DA> value(ctx.size());
  value[order[0]] = DA(gc, 1.0);
  for (std::size_t i = 1; i < order.size(); ++i) {
    const int k = order[i];
    if (needed[k]) value[k] = value[ctx.parent(k)] * g[ctx.parent_variable(k)];
  }
  DAVector r(f.size());
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    DA s(gc, f[i].context() ? 0.0 : f[i].cons());
    if (f[i].context()) {
      const std::span<const double> c = f[i].coefficients();
      for (int k = 0; k < ctx.size(); ++k)
        if (c[k] != 0.0) s += c[k] * value[k];
    }
    r[i] = s;
  }
  return r;
}

DAVector invert(const DAVector& map) {
  const ContextPtr ctx = map_context(map);
  if (!ctx) throw InputError("", 0, "map", "cannot invert a constant map");
  const int n = ctx->nvars();
  if (map.size() != n)
    throw InputError("", 0, "map",
                     "map inversion needs a square map: " + std::to_string(map.size()) +
                         " components in " + std::to_string(n) + " variables");
  const Eigen::MatrixXd linear = jacobian(map);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(linear);
  if (!lu.isInvertible()) throw NumericalError("DA map inversion: the linear part is singular");
  const Eigen::MatrixXd linear_inverse = lu.inverse();
  const DAVector x = identity(ctx);

  // map - map(0) = L x + N(x). The inverse A satisfies A = L^-1 (y - N(A(y))); each fixed-point
  // sweep makes A exact to one more order (Berz 1999, §2.3.1).
  DAVector nonlinear(n);
  for (int i = 0; i < n; ++i) {
    DA ni = map[i] - map[i].cons();
    for (int j = 0; j < n; ++j) ni -= linear(i, j) * x[j];
    nonlinear[i] = ni;
  }
  DAVector inverse = linear_combination(linear_inverse, x, ctx);
  for (int k = 2; k <= ctx->order(); ++k) {
    const DAVector nl = compose(nonlinear, inverse);
    DAVector residual(n);
    for (int i = 0; i < n; ++i) residual[i] = x[i] - nl[i];
    inverse = linear_combination(linear_inverse, residual, ctx);
  }
  return inverse;
}

DAVector invert_partial(const DAVector& map, std::span<const int> solve_for) {
  const ContextPtr ctx = map_context(map);
  if (!ctx) throw InputError("", 0, "map", "cannot invert a constant map");
  const int n = ctx->nvars();
  if (map.size() != Eigen::Index(solve_for.size()))
    throw InputError("", 0, "solve_for", "partial inversion needs one variable per component");
  DAVector full = identity(ctx);
  std::vector<char> used(n, 0);
  for (std::size_t j = 0; j < solve_for.size(); ++j) {
    const int v = solve_for[j];
    if (v < 0 || v >= n || used[v])
      throw InputError("", 0, "solve_for", "variable indices must be distinct and in range");
    used[v] = 1;
    full[v] = map[Eigen::Index(j)];
  }
  const DAVector inverse = invert(full);
  DAVector r(map.size());
  for (std::size_t j = 0; j < solve_for.size(); ++j) r[Eigen::Index(j)] = inverse[solve_for[j]];
  return r;
}

CompiledMap::CompiledMap(const DAVector& map) {
  const ContextPtr ctx = map_context(map);
  if (!ctx) {
    nvars_ = 0;
    parent_ = {-1};
    variable_ = {-1};
    coefficients_ = cons(map);
    return;
  }
  nvars_ = ctx->nvars();
  std::vector<char> needed(ctx->size(), 0);
  for (Eigen::Index i = 0; i < map.size(); ++i)
    for (int k = 0; k < ctx->size(); ++k)
      if (map[i].coefficient_at(k) != 0.0) needed[k] = 1;
  const std::span<const int> order = ctx->by_degree();
  needed[order[0]] = 1;
  for (std::size_t i = order.size(); i-- > 1;)
    if (needed[order[i]]) needed[ctx->parent(order[i])] = 1;
  std::vector<int> compact(ctx->size(), -1);
  std::vector<int> kept;
  for (int k : order)
    if (needed[k]) {
      compact[k] = int(kept.size());
      kept.push_back(k);
    }
  parent_.resize(kept.size());
  variable_.resize(kept.size());
  coefficients_.resize(map.size(), Eigen::Index(kept.size()));
  for (std::size_t m = 0; m < kept.size(); ++m) {
    const int k = kept[m];
    parent_[m] = ctx->degree(k) == 0 ? -1 : compact[ctx->parent(k)];
    variable_[m] = ctx->parent_variable(k);
    for (Eigen::Index i = 0; i < map.size(); ++i)
      coefficients_(i, Eigen::Index(m)) = map[i].coefficient_at(k);
  }
}

Eigen::VectorXd CompiledMap::operator()(const Eigen::VectorXd& dx) const {
  return evaluate_many(dx);
}

Eigen::MatrixXd CompiledMap::evaluate_many(const Eigen::MatrixXd& dx) const {
  if (nvars_ > 0 && dx.rows() != nvars_)
    throw InputError("", 0, "point",
                     "compiled map expects " + std::to_string(nvars_) + " inputs, got " +
                         std::to_string(dx.rows()));
  const Eigen::Index n_mono = Eigen::Index(parent_.size());
  Eigen::MatrixXd values(n_mono, dx.cols());
  for (Eigen::Index p = 0; p < dx.cols(); ++p) {
    double* v = values.col(p).data();
    v[0] = 1.0;
    for (Eigen::Index m = 1; m < n_mono; ++m) v[m] = v[parent_[m]] * dx(variable_[m], p);
  }
  return coefficients_ * values;
}

}  // namespace sk::da
