// Finding a scan's holes from its symmetry (beyond the paper, whose §4.6 has the user mark them; issue 24): a
// present part whose mirror image is missing. Each point is carried over by the reflection the point map fitted at
// its node (PointMapResult::nodeRotation, nodeTranslation); where the mirrored position has no input point near it,
// the point is a witness of missing surface. Witnesses whose mirrored positions touch form one hole, given as the
// ball that holds those positions (what `symskel complete --holes auto` and the studio's Find Holes fill).
#pragma once

#include "symskel/core/completion.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/types.h"

#include <cstddef>
#include <vector>

namespace symskel::core {

struct HoleFindingOptions {
  /// A mirrored position farther than this from every input point is missing surface, in units of the cloud's
  /// spacing (the mean distance of a point to its nearest neighbour). Below about 2 the mirror's own error (a few
  /// tenths of a spacing on a good map, more on an extracted skeleton) makes holes everywhere.
  double emptySpacings = 3.0;
  /// Mirrored positions within this of each other, in spacings, belong to one hole.
  double linkSpacings = 3.0;
  /// A hole has at least this many witnesses; fewer are the map's noise (a few points at a fold or a tip).
  int minWitnesses = 12;
  /// A group of witnesses is a hole only if at least this many of their mirrored positions lie in a gap of the
  /// surface: the input points nearest to them (within `ringSpacings` of the nearest or `ringReach` times its
  /// distance, at most `ringPoints`) surround them (their mean direction from the position, in the points' tangent
  /// plane, at most `maxOneSidedness`) along the surface (the mean |cos| of
  /// the angle between a direction and that point's normal at most `maxFacing`). Off the surface, where a poor
  /// reflection lands above a patch or inside a limb, the nearest points lie to one side or face the position.
  int minInGap = 4;
  int ringPoints = 96;
  double ringSpacings = 2.0;
  double ringReach = 2.0;  ///< the ring also reaches this many times the nearest point's distance
  double maxOneSidedness = 0.5;
  double maxFacing = 0.5;
  int normalNeighbours = 12;  ///< points in the PCA of each point's normal (the cloud's own normals are not needed)
  /// The found ball reaches this far beyond the outermost mirrored position, in spacings (the fill keeps only what
  /// lands off the existing surface, so a margin costs nothing and covers the hole's rim).
  double marginSpacings = 2.0;
  friend bool operator==(const HoleFindingOptions&, const HoleFindingOptions&) = default;
};

struct FoundHole {
  Vec3 centre = Vec3::Zero();  ///< centre of the ball that holds the missing surface (cloud coordinates)
  double radius = 0;           ///< its radius, same unit
  std::vector<int> witnesses;  ///< input points whose mirror image is missing (ascending)
  std::size_t inGap = 0;       ///< how many of their mirrored positions lie in a gap of the surface (minInGap)
  [[nodiscard]] Hole hole() const { return Hole::sphere(centre, radius); }
};

/// The holes of `cloud` that its symmetry reveals, largest first. `detection` ran on `cloud` and has its point
/// map; points on nodes without a fitted reflection are not looked at. Empty when nothing is missing.
/// Throws InputError when the detection has no surface or point-map stage or was run on another cloud.
[[nodiscard]] std::vector<FoundHole> findHoles(const PointCloud& cloud, const DetectionResult& detection,
                                               const HoleFindingOptions& options = {});

}  // namespace symskel::core
