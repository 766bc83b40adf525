#include "sk/da/context.hpp"

#include <algorithm>
#include <bit>
#include <map>
#include <mutex>
#include <numeric>
#include <string>
#include <utility>

#include "sk/core/error.hpp"

namespace sk::da {
namespace {

// C(n + k, k) in floating point, only to check sizes before allocating.
double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n + i) / i;
  return r;
}

// All exponent vectors of `vars` variables with total degree d, lexicographically descending.
void compositions(int vars, int d, std::vector<std::uint8_t>& current, int pos,
                  std::vector<std::uint8_t>& out) {
  if (pos == vars - 1) {
    current[pos] = std::uint8_t(d);
    out.insert(out.end(), current.begin(), current.end());
    return;
  }
  for (int e = d; e >= 0; --e) {
    current[pos] = std::uint8_t(e);
    compositions(vars, d - e, current, pos + 1, out);
  }
}

}  // namespace

std::uint64_t Context::key(std::span<const std::uint8_t> exps) const {
  std::uint64_t k = 0;
  for (std::uint8_t e : exps) k = (k << key_bits_) | e;
  return k;
}

void Context::build_half(Half& half, int vars) {
  half.count_upto.assign(order_ + 1, 0);
  if (vars == 0) {
    half.count = 1;
    half.degree = {0};
  } else {
    std::vector<std::uint8_t> current(vars);
    for (int d = 0; d <= order_; ++d) {
      const std::size_t before = half.exps.size() / vars;
      compositions(vars, d, current, 0, half.exps);
      const std::size_t after = half.exps.size() / vars;
      half.degree.insert(half.degree.end(), after - before, d);
    }
    half.count = int(half.degree.size());
  }
  for (int i = 0; i < half.count; ++i) {
    for (int d = half.degree[i]; d <= order_; ++d) ++half.count_upto[d];
    const std::span<const std::uint8_t> e(half.exps.data() + std::size_t(i) * vars, vars);
    half.rank_of_key.emplace(key(e), i);
  }
  // Addition of exponents as a table of ranks: exponent fields never carry because every sum of
  // degrees stored here is <= order < 2^key_bits.
  half.add_offset.resize(half.count);
  std::size_t total = 0;
  for (int i = 0; i < half.count; ++i) total += half.count_upto[order_ - half.degree[i]];
  half.add.resize(total);
  std::size_t pos = 0;
  for (int i = 0; i < half.count; ++i) {
    half.add_offset[i] = int(pos);
    const std::uint64_t ki = key({half.exps.data() + std::size_t(i) * vars, std::size_t(vars)});
    const int nj = half.count_upto[order_ - half.degree[i]];
    for (int j = 0; j < nj; ++j) {
      const std::uint64_t kj = key({half.exps.data() + std::size_t(j) * vars, std::size_t(vars)});
      half.add[pos++] = half.rank_of_key.at(ki + kj);
    }
  }
}

Context::Context(int order, int nvars) : order_(order), nvars_(nvars) {
  if (order < 1 || order > 63)
    throw InputError("", 0, "order", "DA order must be in [1, 63], got " + std::to_string(order));
  if (nvars < 1 || nvars > 64)
    throw InputError("", 0, "nvars", "DA variable count must be in [1, 64], got " +
                                         std::to_string(nvars));
  n_lo_ = nvars - nvars / 2;
  n_hi_ = nvars / 2;
  key_bits_ = int(std::bit_width(unsigned(order)));
  if (key_bits_ * n_lo_ > 64)
    throw InputError("", 0, "nvars", "DA algebra too large for the exponent keys");
  const double monomials = binomial(nvars, order);
  const double add_entries = binomial(2 * n_lo_, order);
  if (monomials > double(max_monomials) || add_entries > 4.0 * double(max_monomials))
    throw InputError("", 0, "order",
                     "DA algebra of order " + std::to_string(order) + " in " +
                         std::to_string(nvars) + " variables has " + std::to_string(monomials) +
                         " monomials, more than the supported " + std::to_string(max_monomials));
  build_half(lo_, n_lo_);
  build_half(hi_, n_hi_);

  hi_pair_begin_.assign(hi_.count + 1, 0);
  for (int ha = 0; ha < hi_.count; ++ha)
    for (int hb = 0; hb < hi_.count_upto[order_ - hi_.degree[ha]]; ++hb)
      ++hi_pair_begin_[hi_.add[hi_.add_offset[ha] + hb] + 1];
  for (int h = 0; h < hi_.count; ++h) hi_pair_begin_[h + 1] += hi_pair_begin_[h];
  hi_pairs_.resize(hi_pair_begin_[hi_.count]);
  {
    std::vector<int> fill(hi_pair_begin_.begin(), hi_pair_begin_.end() - 1);
    for (int ha = 0; ha < hi_.count; ++ha)
      for (int hb = 0; hb < hi_.count_upto[order_ - hi_.degree[ha]]; ++hb)
        hi_pairs_[fill[hi_.add[hi_.add_offset[ha] + hb]]++] = {ha, hb};
  }

  block_base_.resize(hi_.count);
  for (int h = 0; h < hi_.count; ++h) {
    block_base_[h] = size_;
    size_ += lo_.count_upto[order_ - hi_.degree[h]];
  }
  exponents_.assign(std::size_t(size_) * nvars_, 0);
  degree_.resize(size_);
  for (int h = 0; h < hi_.count; ++h) {
    const int nl = lo_.count_upto[order_ - hi_.degree[h]];
    for (int l = 0; l < nl; ++l) {
      const int k = block_base_[h] + l;
      std::uint8_t* e = exponents_.data() + std::size_t(k) * nvars_;
      for (int v = 0; v < n_lo_; ++v) e[v] = lo_.exps[std::size_t(l) * n_lo_ + v];
      for (int v = 0; v < n_hi_; ++v) e[n_lo_ + v] = hi_.exps[std::size_t(h) * n_hi_ + v];
      degree_[k] = lo_.degree[l] + hi_.degree[h];
    }
  }
  by_degree_.resize(size_);
  std::iota(by_degree_.begin(), by_degree_.end(), 0);
  std::stable_sort(by_degree_.begin(), by_degree_.end(),
                   [&](int a, int b) { return degree_[a] < degree_[b]; });
  degree_begin_.assign(order_ + 2, 0);
  for (int k = 0; k < size_; ++k) ++degree_begin_[degree_[k] + 1];
  for (int d = 0; d <= order_; ++d) degree_begin_[d + 1] += degree_begin_[d];

  if (binomial(2 * nvars_, order_) <= double(max_pair_table)) {
    std::vector<int> hi_rank(size_), lo_rank(size_);
    for (int h = 0; h < hi_.count; ++h)
      for (int l = 0; l < lo_.count_upto[order_ - hi_.degree[h]]; ++l) {
        hi_rank[block_base_[h] + l] = h;
        lo_rank[block_base_[h] + l] = l;
      }
    pair_offset_.resize(size_);
    std::int64_t total = 0;
    for (int k = 0; k < size_; ++k) {
      pair_offset_[k] = total;
      total += degree_begin_[order_ - degree_[k] + 1];
    }
    pair_index_.resize(total);
    for (int k = 0; k < size_; ++k) {
      const int ha = hi_rank[k], la = lo_rank[k];
      const int row_length = degree_begin_[order_ - degree_[k] + 1];
      int* row = pair_index_.data() + pair_offset_[k];
      for (int m = 0; m < row_length; ++m) {
        const int j = by_degree_[m];
        row[m] = block_base_[hi_.add[hi_.add_offset[ha] + hi_rank[j]]] +
                 lo_.add[lo_.add_offset[la] + lo_rank[j]];
      }
    }
  }

  parent_.assign(size_, -1);
  parent_var_.assign(size_, -1);
  std::vector<int> e(nvars_);
  for (int k = 0; k < size_; ++k) {
    if (degree_[k] == 0) continue;
    for (int v = 0; v < nvars_; ++v) e[v] = exponent(k, v);
    int v = 0;
    while (e[v] == 0) ++v;
    --e[v];
    parent_[k] = index_of(e);
    parent_var_[k] = v;
  }
}

int Context::index_of(std::span<const int> exponents) const {
  if (int(exponents.size()) != nvars_)
    throw InputError("", 0, "exponents", "expected " + std::to_string(nvars_) + " exponents");
  int degree = 0;
  for (int e : exponents) {
    if (e < 0) throw InputError("", 0, "exponents", "negative exponent");
    degree += e;
  }
  if (degree > order_) return -1;
  std::uint64_t klo = 0, khi = 0;
  for (int v = 0; v < n_lo_; ++v) klo = (klo << key_bits_) | std::uint64_t(exponents[v]);
  for (int v = 0; v < n_hi_; ++v) khi = (khi << key_bits_) | std::uint64_t(exponents[n_lo_ + v]);
  return block_base_[hi_.rank_of_key.at(khi)] + lo_.rank_of_key.at(klo);
}

ContextPtr make_context(int order, int nvars) {
  static std::mutex mutex;
  static std::map<std::pair<int, int>, std::weak_ptr<const Context>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  std::weak_ptr<const Context>& slot = cache[{order, nvars}];
  if (ContextPtr existing = slot.lock()) return existing;
  auto created = std::make_shared<const Context>(order, nvars);
  slot = created;
  return created;
}

}  // namespace sk::da
