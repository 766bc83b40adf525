// The monomial tables of a truncated power series algebra in n variables to order o: how the
// C(n+o, o) coefficients of a DA number are laid out and how exponents add. One immutable Context per
// (order, nvars) is shared by all DA numbers of that algebra; the layout follows the two-half scheme of
// Berz's COSY and of DACE (Massari & Wittig): variables are split into a "low" and a "high" half so that
// index(e) = base[high part] + rank[low part] and the product kernel adds exponents by table lookup.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

namespace sk::da {

class Context {
 public:
  // Builds the tables. Throws sk::InputError for order < 1, nvars < 1 or an algebra with more than
  // max_monomials coefficients (each DA number stores all of them).
  Context(int order, int nvars);

  static constexpr std::int64_t max_monomials = 20'000'000;

  int order() const { return order_; }
  int nvars() const { return nvars_; }
  int size() const { return size_; }  // number of monomials, C(nvars + order, order)

  // Exponent of variable v in monomial k.
  int exponent(int k, int v) const { return exponents_[std::size_t(k) * nvars_ + v]; }
  int degree(int k) const { return degree_[k]; }
  // Index of the monomial with these exponents (nvars entries), or -1 when its degree exceeds order.
  int index_of(std::span<const int> exponents) const;

  // Monomial indices sorted by total degree; degree d occupies [degree_begin(d), degree_begin(d+1)).
  std::span<const int> by_degree() const { return by_degree_; }
  int degree_begin(int d) const { return degree_begin_[d]; }
  // For evaluation: every monomial of degree >= 1 is its parent times variable parent_variable(k).
  int parent(int k) const { return parent_[k]; }
  int parent_variable(int k) const { return parent_var_[k]; }

  // --- tables of the product kernel (see da.cpp, multiply_kernel) ---
  int n_lo() const { return n_lo_; }
  int n_hi() const { return n_hi_; }
  struct Half {
    int count = 0;                    // monomials of this half with degree <= order
    std::vector<int> degree;          // degree of each, non-decreasing
    std::vector<int> count_upto;      // count_upto[d]: number of monomials with degree <= d
    std::vector<int> add_offset;      // row start of monomial i in add
    std::vector<int> add;             // add[add_offset[i] + j] = rank of (i + j), deg(i)+deg(j) <= order
    std::vector<std::uint8_t> exps;   // exponents, vars entries per monomial
    std::unordered_map<std::uint64_t, int> rank_of_key;  // packed exponents -> rank
  };
  const Half& lo() const { return lo_; }
  const Half& hi() const { return hi_; }
  // First coefficient index of the block of high-half monomial h (its low parts follow by rank).
  int block_base(int h) const { return block_base_[h]; }
  // Every pair of high-half monomials (a, b) with a + b = h, sorted by the rank of a (hence by its
  // degree): the product kernel visits the result's blocks one at a time and fuses two pairs of equal
  // degrees that add into the same block.
  struct HiPair {
    int a, b;
  };
  std::span<const HiPair> hi_pairs(int h) const {
    return {hi_pairs_.data() + hi_pair_begin_[h], hi_pairs_.data() + hi_pair_begin_[h + 1]};
  }

  // Full table of exponent sums, built when it has at most max_pair_table entries (small algebras
  // such as 12 variables at order 4, where the two-half kernel's inner loops would be too short):
  // pair_row(k)[m] = index(k + by_degree()[m]) for m < degree_begin(order - degree(k) + 1).
  static constexpr std::int64_t max_pair_table = 4'000'000;
  bool has_pair_table() const { return !pair_offset_.empty(); }
  const int* pair_row(int k) const { return pair_index_.data() + pair_offset_[k]; }

 private:
  int order_, nvars_, n_lo_, n_hi_, size_ = 0, key_bits_ = 0;
  Half lo_, hi_;
  std::vector<int> block_base_;
  std::vector<int> hi_pair_begin_;
  std::vector<HiPair> hi_pairs_;
  std::vector<std::uint8_t> exponents_;
  std::vector<int> degree_, by_degree_, degree_begin_, parent_, parent_var_;
  std::vector<std::int64_t> pair_offset_;
  std::vector<int> pair_index_;

  void build_half(Half& half, int vars);
  std::uint64_t key(std::span<const std::uint8_t> exps) const;
};

using ContextPtr = std::shared_ptr<const Context>;

// The shared context of the algebra (order, nvars). Contexts are immutable; this factory keeps a
// process-wide cache of weak references behind a mutex so that two calls with the same arguments
// return the same object (DA numbers can only be combined when they share one context). The cache
// changes no result; it only avoids rebuilding tables. Thread-safe.
ContextPtr make_context(int order, int nvars);

}  // namespace sk::da
