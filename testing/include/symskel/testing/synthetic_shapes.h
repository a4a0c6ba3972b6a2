// Seeded synthetic articulated shapes whose intrinsic (left-right) symmetry is known by construction, for the
// end-to-end tests and `symskel sweep`. The left half and the mid-plane parts are sampled in a rest pose that is
// mirror-symmetric about x = 0, mirrored with exact index pairing, then re-posed with different joint rotations
// on the left and the right (so the symmetry is intrinsic, not extrinsic), noised and optionally scanned from a
// few virtual views. Bad options (fewer than two points, negative noise or views) throw ParameterError.
// A library of its own (symskel::testing), not the product's core: the tests, `symskel bench` and `symskel sweep`
// link it.
#pragma once

#include "symskel/core/types.h"
#include "symskel/core/virtual_scan.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace symskel::testing {

struct SyntheticShape {
  core::PointCloud cloud;                ///< #P positions and outward unit normals (normals stay noise-free)
  core::Skeleton skeleton;               ///< the joint graph (17 / 19 nodes), posed like the cloud; edges are
                                         ///< bones oriented from the root outwards
  std::vector<int> truePartner;          ///< #P mirror point of each point (an involution), -1 if a partial
                                         ///< scan removed it; a point on the mirror plane is its own partner
  std::vector<int> trueSkeletonPartner;  ///< #nodes mirror node (mid-plane nodes: themselves)
  std::vector<int> trueBonePartner;      ///< #edges mirror bone (mid-plane bones: themselves)
  std::vector<int> pointBone;            ///< #P the bone (skeleton edge) whose surface the point was sampled on
  std::vector<int> surfaceMap;           ///< #P the nearer end node of the point's bone (along the bone's axis)
  /// #P the limb the point lies on, with its side (index into partNames): the parts a researcher expects the
  /// regions to be (trunk, head, left arm, right arm, …; see makeHumanoid, makeQuadruped).
  std::vector<int> pointPart;
  std::vector<std::string> partNames;  ///< per part: "trunk", "left arm", "right arm", …
  std::vector<int> partOrbit;          ///< per part: its symmetry orbit (a left and a right limb share one)
};

struct SyntheticOptions {
  int points = 6000;           ///< points of the complete shape (before `views` removes some)
  std::uint64_t seed = 1;      ///< drives sampling, pose, noise and views through independent streams
  double noise = 0;            ///< Gaussian sigma per coordinate, as a multiple of the clean mean point spacing
  bool asymmetricPose = true;  ///< rotate left and right limb joints differently (15–40° each); false keeps the
                               ///< rest pose, where partner(i) is the exact mirror (x → −x) of i
  int views = 0;               ///< 0: complete; > 0: keep only the points virtualScan() sees from that many
                               ///< scanners around the y axis (cell: the clean mean spacing)
  std::optional<std::uint64_t> poseSeed;  ///< drives the pose instead of `seed` (the same sampled surface in
                                          ///< other poses); none: `seed`
};

/// Torso, neck, head, two arms, two legs: 17 nodes, 5 terminals (head, hands, feet). About 1.75 units tall,
/// y up, z forward, the left side at x < 0.
[[nodiscard]] SyntheticShape makeHumanoid(const SyntheticOptions& options);

/// Torso, neck and head, a two-bone tail, four legs (hind legs longer than front legs): 19 nodes, 6 terminals
/// (nose, tail tip, four feet). y up, z forward, the left side at x < 0.
[[nodiscard]] SyntheticShape makeQuadruped(const SyntheticOptions& options);

/// The mean distance of the points to their nearest neighbour (core/virtual_scan.h), which the options' noise and
/// the tests' tolerances are measured in.
using core::meanSpacing;

}  // namespace symskel::testing
