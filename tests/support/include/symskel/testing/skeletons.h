// Skeleton fixtures shared by the core and the CLI tests.
#pragma once

#include "symskel/core/types.h"

namespace symskel::testing {

/// `skeleton` with every bone split into `parts` equal pieces: an over-dense skeleton, as voxel thinning gives one
/// node per voxel. The input nodes keep their indices; the new ones follow, bone by bone.
inline core::Skeleton densified(const core::Skeleton& skeleton, int parts) {
  core::Skeleton dense;
  dense.nodes = skeleton.nodes;
  for (const auto& [a, b] : skeleton.edges) {
    int previous = a;
    for (int k = 1; k < parts; ++k) {
      const double t = static_cast<double>(k) / parts;
      dense.nodes.push_back((1 - t) * skeleton.nodes[a] + t * skeleton.nodes[b]);
      const int id = static_cast<int>(dense.nodes.size()) - 1;
      dense.edges.emplace_back(previous, id);
      previous = id;
    }
    dense.edges.emplace_back(previous, b);
  }
  return dense;
}

}  // namespace symskel::testing
