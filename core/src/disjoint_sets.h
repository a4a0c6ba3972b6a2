// Union–find over 0 … n − 1 stored in a parent vector (parent[x] == x for a root), for the extractors' connected
// pieces and components. Internal to the core (not installed).
#pragma once

#include <algorithm>
#include <vector>

namespace symskel::core {

/// The root of x, halving the path on the way.
inline int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/// Joins the sets of a and b; the smaller root survives, so that the labels do not depend on the order of the
/// unions.
inline void unite(std::vector<int>& parent, int a, int b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

}  // namespace symskel::core
