// The contraction of Cao et al. 2010 (§3.1 the point-cloud Laplacian on 1-rings, §3.2 the contraction), for the
// skeleton extraction (skeleton_extraction.cpp). Internal to core: not installed.
#pragma once

#include "symskel/core/progress.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/types.h"

#include <array>
#include <vector>

namespace symskel::core::extraction_detail {

/// The 1-ring of every point (§3.1), fixed across the iterations (§3.2): CSR lists of the ring neighbours and of
/// the ring triangles (i, a, b), given as the pair (a, b).
struct Rings {
  std::vector<int> neighbourStart{0};
  std::vector<int> neighbours;
  std::vector<int> triangleStart{0};
  std::vector<std::array<int, 2>> triangles;

  [[nodiscard]] int size() const { return static_cast<int>(neighbourStart.size()) - 1; }
};

/// The 1-rings of `points` from the local Delaunay triangulations of their `k` nearest neighbours (§3.1), in
/// parallel; `cancelled` set (and the rings incomplete) when `sink` asked to stop.
Rings buildRings(const std::vector<Vec3>& points, int k, ProgressSink* sink, bool& cancelled);

/// Connected components of the symmetrised 1-ring graph; returns the points of the largest, ascending.
std::vector<int> largestRingComponent(const Rings& rings, int& componentCount);

/// The rings restricted to `kept` (a union of components, so no ring leaves it), renumbered.
Rings restrictRings(const Rings& rings, const std::vector<int>& kept);

struct ContractionOutcome {
  std::vector<Vec3> positions;
  int iterations = 0;
  double areaRatio = 1;
  double sizeRatio = 1;
  bool cancelled = false;
};

/// §3.2: the contraction of `start` on the fixed `rings` (see skeleton_contraction.cpp for the iteration and its
/// stopping rules).
ContractionOutcome contract(const std::vector<Vec3>& start, const Rings& rings, const ContractionOptions& options,
                            ProgressSink* sink);

}  // namespace symskel::core::extraction_detail
