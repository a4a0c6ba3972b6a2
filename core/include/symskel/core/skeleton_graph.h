// Skeleton validation, graph distances and topology (paper §3.1 pre-computation, §3.3.2 branches).
#pragma once

#include "symskel/core/types.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace symskel::core {

/// Throws InputError unless `skeleton` is usable by the method: at least two nodes, finite coordinates, edges
/// in range, no self-loops, connected. `source` names the skeleton (a file name) in the message.
/// Duplicate edges are not an error (see `withUniqueEdges`).
void validateSkeleton(const Skeleton& skeleton, const std::string& source);

/// The skeleton with duplicate edges ({i,j} given twice, or as {j,i}) removed.
[[nodiscard]] Skeleton withUniqueEdges(const Skeleton& skeleton);

/// Whether `skeleton` plausibly belongs to the cloud `points`: its bounding-box centre lies in the cloud's box
/// grown by 10% of the cloud's diagonal, and its diagonal is 0.15–2 × the cloud's. A skeleton of another shape or
/// in other units (e.g. normalised to the unit box) fails; the detection would run and mean nothing (§4.7).
/// True when either is empty.
[[nodiscard]] bool skeletonFitsCloud(const Skeleton& skeleton, const std::vector<Vec3>& points);

/// Whether `skeleton` clearly belongs to another cloud than `points`: its bounding-box centre outside the cloud's
/// box grown by 10% of the cloud's diagonal, or its diagonal above 2 × or below 0.01 × the cloud's. Weaker than
/// !skeletonFitsCloud, which also doubts short skeletons: a compact shape's skeleton may be a fortieth of its
/// cloud (the paper's SimpleJoint model: 0.025 ×). What the studio and `symskel detect` refuse. False when either
/// is empty.
[[nodiscard]] bool skeletonForeignToCloud(const Skeleton& skeleton, const std::vector<Vec3>& points);

/// Whether `skeleton`'s nodes spread over more than 1e-9 of the largest side of `points`' box: bones of no length
/// give every geodesic 0 and a result that means nothing. False when either is empty.
[[nodiscard]] bool skeletonHasLength(const Skeleton& skeleton, const std::vector<Vec3>& points);

/// Connected-component label of every node (0-based, component 0 holds node 0); returns the count.
int connectedComponents(const Skeleton& skeleton, std::vector<int>& componentOfNode);

/// The largest connected component, nodes renumbered in their original order. `keptNodes` receives, per new
/// node, its index in `skeleton`.
[[nodiscard]] Skeleton largestComponent(const Skeleton& skeleton, std::vector<int>* keptNodes = nullptr);

/// Adjacency lists: per node, (neighbour, Euclidean edge length).
[[nodiscard]] std::vector<std::vector<std::pair<int, double>>> adjacency(const Skeleton& skeleton);

/// All-pairs geodesic distances along the skeleton's edges (Dijkstra from every node). #N by #N, symmetric.
/// d_S of Eq. 1. Unreachable pairs are +inf.
[[nodiscard]] Eigen::MatrixXd geodesicDistances(const Skeleton& skeleton);

/// Junctions, terminals and branches (§3.3.2). A junction has at least three incident bones, a terminal
/// exactly one. A branch is a maximal chain of nodes between two junction/terminal nodes, traced one by one;
/// a cycle without junctions is one branch.
struct SkeletonTopology {
  std::vector<int> degree;                       ///< #N
  std::vector<int> junctions;                    ///< node indices, ascending
  std::vector<int> terminals;                    ///< node indices, ascending
  std::vector<std::vector<int>> branches;        ///< per branch: its nodes in order, end points included
  std::vector<std::vector<int>> branchesOfNode;  ///< #N: the branches each node lies on (junctions: several)
};

[[nodiscard]] SkeletonTopology analyseTopology(const Skeleton& skeleton);

/// True if nodes i and j lie on a common branch (the Branch filter's test).
[[nodiscard]] bool shareBranch(const SkeletonTopology& topology, int i, int j);

}  // namespace symskel::core
