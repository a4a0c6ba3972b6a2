// Junction repair of an extracted curve skeleton. Laplacian contraction (Cao et al. 2010) merges the limbs of a
// joint one after the other, so a junction ends where the first limb met the body (at a shoulder, in a thigh, on
// the surface) and the other limbs reach it by bones that run across the body or leave it. The symmetry method
// measures geodesic distances from the junctions (Jiang et al. 2013 §3.3, Eq. 1), so this moves each junction to
// the centre of its largest inscribed ball nearby, absorbs what lies inside that ball, re-attaches the limbs to
// it by straight bones, and cuts bones that leave the shape. Generic geometry: no knowledge of the shape class.
#pragma once

#include "symskel/core/types.h"

#include <string>
#include <vector>

namespace symskel::core {

/// Lengths are multiples of the cloud's mean point spacing s (unit-free) or of a local inscribed-ball radius r
/// (the distance from a skeleton position to the nearest cloud point: the medial criterion of Blum's medial axis).
struct JunctionOptions {
  double searchReach = 2.0;     ///< a junction's new centre is sought along its bones up to this × the largest r
                                ///< met so far from the junction (2: a limb's root lies about one body radius away
                                ///< from the body's axis; measured on TOSCA and the synthetic shapes)
  int ascentSteps = 8;          ///< steps up the distance field from each candidate towards the medial axis (Au et
                                ///< al. 2008 embedding refinement moves nodes to the centre of their region; here
                                ///< the largest ball's centre); 0 keeps candidates on the bones
  int balanceSteps = 6;         ///< then steps of the centre towards the mean of its attached limbs' directions
                                ///< (clipped to the search reach), each followed by the ascent; 0 keeps the
                                ///< deepest place (a flat torso's axis is a sheet: the deepest place on it is
                                ///< arbitrary)
  double balanceDepth = 0.9;    ///< a balancing step is taken only if the centre keeps this share of its depth
  double zone = 1.0;            ///< nodes within this × r of the new centre are absorbed into it: the inscribed
                                ///< ball of a junction holds no limb (Tagliasacchi et al. 2012 MCS, a junction is one
                                ///< medial ball where the tubes meet)
  double crossing = 0.5;        ///< a bone runs through a gap where it passes within this × s of the cloud at two
                                ///< places with a stretch clear of it between them, and is deeper than
                                ///< `crossingDepth` × s before and after (a graze or an end on the surface stays);
                                ///< a new centre must not pass within 2 × this × s of the cloud once inside. 0.5:
                                ///< larger values also cut grazing bones on TOSCA (0.75 cost horse0 0.13 of its rate)
  double crossingDepth = 1.5;   ///< see `crossing`
  double mergeScale = 1.0;      ///< junctions closer than this × the larger r are merged into one
  double junctionShare = 0.25;  ///< a junction moves at most this share of the shortest chain to another junction
                                ///< (0.5 would let the two meet half-way: TOSCA horse0's shoulders and hips did,
                                ///< rate at 5% 1.00 -> 0.52)
  double innerTwig = 2.0;       ///< a terminal branch whose end lies inside the shape within this × r of another
                                ///< part's node is removed (a torso sheet thinned into two curves: TOSCA michael0,
                                ///< rate at 5% 0.50 -> see docs/results.md); 0 keeps all
  friend bool operator==(const JunctionOptions&, const JunctionOptions&) = default;
};

struct JunctionRepair {
  Skeleton skeleton;               ///< the repaired skeleton, one connected component
  std::vector<int> pointToNode;    ///< #points: renumbered map; points of removed nodes go to the nearest kept
                                   ///< node among the repaired junction and its limbs' attachment nodes; -1 stays -1
  int movedJunctions = 0;          ///< junctions moved to a new centre
  int cutBones = 0;                ///< bones removed because they leave the shape
  int mergedJunctions = 0;         ///< junction pairs merged
  int removedBranches = 0;         ///< terminal branches removed as copies of another part
  std::vector<std::string> notes;  ///< one line per repair
};

/// Repairs the junctions of `skeleton` (a valid, connected skeleton of the cloud `points`, #P) whose point → node
/// map is `pointToNode` (#P, -1 for unmapped points). Throws InputError for a map of the wrong size or with node
/// indices out of range, ParameterError for options out of range.
[[nodiscard]] JunctionRepair repairJunctions(const std::vector<Vec3>& points, const Skeleton& skeleton,
                                             const std::vector<int>& pointToNode, const JunctionOptions& options = {});

}  // namespace symskel::core
