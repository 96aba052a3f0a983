// Disjoint sets (union-find) over 0 .. n-1: the classes of opposite block edges, the
// components of a cap's or a section's graph, the loops joined by links or cuts. Path halving
// on find; unite(a, b) hangs a's root under b's, so that the roots, which callers use as class
// ids, depend only on the order of the unions.
#pragma once
#include <cstddef>
#include <numeric>
#include <vector>

namespace hb {

template <class I = int>
class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), I(0)); }

  I find(I x) {
    while (parent_[size_t(x)] != x) x = parent_[size_t(x)] = parent_[size_t(parent_[size_t(x)])];
    return x;
  }
  void unite(I a, I b) { parent_[size_t(find(a))] = find(b); }

 private:
  std::vector<I> parent_;
};

}  // namespace hb
