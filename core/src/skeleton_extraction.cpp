// Cao, Tagliasacchi, Olson, Zhang, Su 2010 (SMI), "Point cloud skeletons via Laplacian-based contraction".
// §3.1 point-cloud Laplacian, §3.2 contraction, §4 topological thinning and re-centring. Where the paper leaves a
// detail open, this follows the authors' MATLAB code (cloudcontr) and says so.
#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/parallel.h"

#include "disjoint_sets.h"
#include "skeleton_contraction.h"

#include "symskel/core/error.h"
#include "symskel/core/point_index.h"
#include "symskel/core/sampling.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

namespace symskel::core {

using namespace extraction_detail;

namespace {

/// The authors' code scales the cloud so that its largest bounding-box side is 1.6; the defaults are tuned there.
constexpr double kFrameSide = 1.6;
/// Points closer than this (× the diagonal) are one point for the contraction (a 1-ring needs distinct points).
constexpr double kDuplicateDistance = 1e-9;
/// A cloud whose thinnest principal extent is below this share of its widest is flat (or a line).
constexpr double kFlatness = 1e-3;

/// The node graph during the thinning (§4): positions, adjacency, and which ball absorbed which.
struct NodeGraph {
  std::vector<Vec3> position;
  std::vector<std::set<int>> adjacent;
  std::vector<int> mergedInto;  ///< itself while alive
};

int triangleCount(const NodeGraph& g, int u, int v) {
  const std::set<int>& a = g.adjacent[u].size() < g.adjacent[v].size() ? g.adjacent[u] : g.adjacent[v];
  const std::set<int>& b = &a == &g.adjacent[u] ? g.adjacent[v] : g.adjacent[u];
  return static_cast<int>(std::count_if(a.begin(), a.end(), [&](int w) { return b.contains(w); }));
}

/// §4 edge collapse: while a triangle is left, collapse the shortest edge that lies in one into its midpoint.
/// (Collapsing the edge in the most triangles first grew hubs that swallowed whole limbs: 9 of 18 synthetic
/// shapes had the right terminal count against 13 shortest-first.) Each collapse removes a node, so this ends
/// after fewer collapses than there are nodes.
void collapseTriangles(NodeGraph& g) {
  using Key = std::tuple<double, int, int>;  // (length, u, v), u < v
  std::set<Key> queue;
  std::map<std::pair<int, int>, Key> keyOf;
  auto update = [&](int u, int v) {
    if (u > v) std::swap(u, v);
    if (const auto it = keyOf.find({u, v}); it != keyOf.end()) {
      queue.erase(it->second);
      keyOf.erase(it);
    }
    if (g.mergedInto[u] != u || g.mergedInto[v] != v || !g.adjacent[u].contains(v)) return;
    const int triangles = triangleCount(g, u, v);
    if (triangles == 0) return;
    const Key key{(g.position[u] - g.position[v]).norm(), u, v};
    queue.insert(key);
    keyOf.emplace(std::pair{u, v}, key);
  };
  const int n = static_cast<int>(g.position.size());
  for (int u = 0; u < n; ++u) {
    for (const int v : g.adjacent[u]) {
      if (u < v) update(u, v);
    }
  }
  while (!queue.empty()) {
    const auto [length, u, v] = *queue.begin();
    update(u, v);  // removes it
    g.position[u] = 0.5 * (g.position[u] + g.position[v]);
    g.mergedInto[v] = u;
    g.adjacent[u].erase(v);
    for (const int w : g.adjacent[v]) {
      if (w == u) continue;
      update(v, w);
      g.adjacent[w].erase(v);
      g.adjacent[w].insert(u);
      g.adjacent[u].insert(w);
    }
    g.adjacent[v].clear();
    const std::vector<int> around(g.adjacent[u].begin(), g.adjacent[u].end());
    for (const int w : around) update(u, w);
    for (const int x : around) {
      for (const int y : around) {
        if (x < y && g.adjacent[x].contains(y)) update(x, y);
      }
    }
  }
}

int finalNode(std::vector<int>& mergedInto, int x) {
  while (mergedInto[x] != x) {
    mergedInto[x] = mergedInto[mergedInto[x]];
    x = mergedInto[x];
  }
  return x;
}

/// A terminal branch: its nodes from the terminal inwards, up to the first junction (degree >= 3, not included).
struct TerminalBranch {
  std::vector<int> nodes;
  int junction = -1;
  double length = 0;  ///< along the nodes' positions, terminal to junction
};

std::vector<TerminalBranch> terminalBranches(const NodeGraph& g) {
  std::vector<TerminalBranch> out;
  const int n = static_cast<int>(g.position.size());
  for (int t = 0; t < n; ++t) {
    if (g.mergedInto[t] != t || g.adjacent[t].size() != 1) continue;
    TerminalBranch branch;
    branch.nodes.push_back(t);
    int previous = t;
    int current = *g.adjacent[t].begin();
    branch.length = (g.position[current] - g.position[t]).norm();
    while (g.adjacent[current].size() == 2) {
      const int next =
          *g.adjacent[current].begin() == previous ? *g.adjacent[current].rbegin() : *g.adjacent[current].begin();
      branch.nodes.push_back(current);
      branch.length += (g.position[next] - g.position[current]).norm();
      previous = current;
      current = next;
    }
    if (g.adjacent[current].size() < 3) continue;  // the whole skeleton is one path
    branch.junction = current;
    out.push_back(std::move(branch));
  }
  return out;
}

/// The contracted points around a node at contracted position `at`: those within r of it, the radius doubled
/// until they are at least `minimum` (the collapse can leave a node in a gap between clumps of contracted points:
/// it moves to midpoints of midpoints).
std::vector<int> pointsAround(const Vec3& at, const PointIndex& index, double radius, int minimum) {
  std::vector<int> near = index.withinRadius(at, radius);
  for (int grow = 0; static_cast<int>(near.size()) < minimum && grow < 8; ++grow) {
    radius *= 2;
    near = index.withinRadius(at, radius);
  }
  return near;
}

/// Removes twigs: terminal branches whose original points reach no farther from the junction than `reach` × the
/// junction's cross-section radius (the farthest original point around the junction), or shorter than `length`.
/// A limb's points run far out of the junction's cross-section; a twig grown from a part that did not contract
/// fully (a torso's flank) holds points of that cross-section. Pruning repeats, as removing a twig can turn its
/// junction into a limb node and lengthen the branches through it.
void pruneBranches(NodeGraph& g, const std::vector<int>& ball, const std::vector<Vec3>& original,
                   const PointIndex& contractedIndex, double radius, int minimum, double length, double reach) {
  const int m = static_cast<int>(ball.size());
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> nodeOf(m);
    for (int i = 0; i < m; ++i) nodeOf[i] = finalNode(g.mergedInto, ball[i]);
    const std::vector<TerminalBranch> branches = terminalBranches(g);
    const int count = static_cast<int>(branches.size());
    std::vector<int> branchOf(g.position.size(), -1);
    for (int b = 0; b < count; ++b) {
      for (const int x : branches[b].nodes) branchOf[x] = b;
    }
    // Each junction's centre and cross-section radius, in the original cloud.
    std::vector<Vec3> junctionCentre(count, Vec3::Zero());
    std::vector<double> junctionRadius(count, 0.0);
    for (int b = 0; b < count; ++b) {
      const std::vector<int> near = pointsAround(g.position[branches[b].junction], contractedIndex, radius, minimum);
      for (const int i : near) junctionCentre[b] += original[i];
      junctionCentre[b] /= static_cast<double>(near.size());
      for (const int i : near)
        junctionRadius[b] = std::max(junctionRadius[b], (original[i] - junctionCentre[b]).norm());
    }
    std::vector<double> farthest(count, 0.0);
    for (int i = 0; i < m; ++i) {
      const int b = branchOf[nodeOf[i]];
      if (b >= 0) farthest[b] = std::max(farthest[b], (original[i] - junctionCentre[b]).norm());
    }
    for (int b = 0; b < count; ++b) {
      const TerminalBranch& branch = branches[b];
      if (branch.length >= length && farthest[b] > reach * junctionRadius[b]) continue;
      const int junction = branch.junction;
      if (g.mergedInto[junction] != junction || g.adjacent[junction].size() < 3) continue;  // pruned this pass
      for (const int x : branch.nodes) {
        for (const int w : g.adjacent[x]) g.adjacent[w].erase(x);
        g.adjacent[x].clear();
        g.mergedInto[x] = junction;
      }
      changed = true;
    }
  }
}

/// Moves `start` up the distance to the cloud, by at most `reach`: a junction's centroid leans towards the limbs
/// it joins, off the medial axis of the body; the distance to the surface peaks on the axis (the centres of the
/// maximal inscribed balls). Steps away from the nearest point, halved when they do not increase the distance.
Vec3 climbDistance(const Vec3& start, const PointIndex& surface, const std::vector<Vec3>& points, double reach) {
  Vec3 at = start;
  Vec3 nearest = points[surface.nearest(at)];
  double distance = (at - nearest).norm();
  double step = 0.25 * distance;
  for (int iteration = 0; iteration < 64 && step > 1e-3 * reach && distance > 0; ++iteration) {
    Vec3 candidate = at + step * (at - nearest) / distance;
    if ((candidate - start).norm() > reach) candidate = start + reach * (candidate - start).normalized();
    const Vec3 candidateNearest = points[surface.nearest(candidate)];
    const double candidateDistance = (candidate - candidateNearest).norm();
    if (candidateDistance > distance) {
      at = candidate;
      nearest = candidateNearest;
      distance = candidateDistance;
    } else {
      step *= 0.5;
    }
  }
  return at;
}

void validate(const std::vector<Vec3>& points, const SkeletonExtractionOptions& options) {
  const ContractionOptions& c = options.contraction;
  if (c.neighbours < 4 || c.neighbours > 64)
    throw ParameterError("skeleton extraction: neighbours must be in 4..64, got " + std::to_string(c.neighbours));
  if (!(c.initialContraction > 0) || !(c.attraction > 0) || !(c.contractionGrowth >= 1) || !(c.maxContraction > 0) ||
      !(c.maxAttraction >= c.attraction) || c.maxIterations < 1 || c.maxIterations > 1000 ||
      !(c.areaRatio >= 0 && c.areaRatio < 1))
    throw ParameterError(
        "skeleton extraction: the contraction weights must be positive, the growth >= 1, the iterations in 1..1000 "
        "and the area ratio in [0, 1)");
  const ThinningOptions& t = options.thinning;
  if (!(t.sampleRadius > 0 && t.sampleRadius < 1) || !(t.pruneLength >= 0 && t.pruneLength < 1) ||
      !(t.twigReach >= 0 && t.twigReach <= 10))
    throw ParameterError(
        "skeleton extraction: the sample radius must be in (0, 1), the prune length in [0, 1) and the twig reach in "
        "[0, 10]");

  const int minimum = minimumPoints(c);
  if (static_cast<int>(points.size()) < minimum)
    throw InputError("skeleton extraction needs at least " + std::to_string(minimum) + " points, the cloud has " +
                     std::to_string(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite())
      throw InputError("skeleton extraction: point " + std::to_string(i) + " has a non-finite coordinate");
  }
  if (const std::string problem = cloudSpanProblem(points); !problem.empty())
    throw InputError("skeleton extraction: " + problem);
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::Vector3d spread = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues();
  if (!(spread[2] > 0)) throw InputError("skeleton extraction: all points coincide");  // too few distinct ones
  if (spread[0] < kFlatness * kFlatness * spread[2])
    throw InputError(
        "skeleton extraction: the cloud is flat (planar or linear); a curve skeleton needs the surface of a solid");
}

SkeletonExtraction cancelledResult() {
  SkeletonExtraction result;
  result.status = Status::Cancelled;
  return result;
}

/// One extraction per seed of `seeds` (the first ball of the sampling), sharing the contraction; a single cancelled
/// extraction if cancelled.
std::vector<SkeletonExtraction> extractFromAll(const std::vector<Vec3>& points,
                                               const SkeletonExtractionOptions& options,
                                               const std::vector<std::uint64_t>& seeds, ProgressSink* sink);

/// `count` of `total` indices, uniformly at random (seeded partial Fisher–Yates), in increasing order.
std::vector<int> randomSubset(int total, int count, std::uint64_t seed) {
  std::vector<int> indices(total);
  std::iota(indices.begin(), indices.end(), 0);
  std::mt19937_64 engine(seed);
  for (int i = 0; i < count; ++i) {
    std::uniform_int_distribution<int> pick(i, total - 1);
    std::swap(indices[i], indices[pick(engine)]);
  }
  indices.resize(count);
  std::sort(indices.begin(), indices.end());
  return indices;
}

}  // namespace

int minimumPoints(const ContractionOptions& options) { return 4 * (options.neighbours + 1); }

SkeletonExtraction extractSkeleton(const std::vector<Vec3>& points, const SkeletonExtractionOptions& options,
                                   ProgressSink* sink) {
  return std::move(extractSkeletons(points, options, 1, sink).front());
}

std::vector<int> extractionSubset(const std::vector<Vec3>& points, const SkeletonExtractionOptions& options) {
  if (options.maxPoints < 0) throw ParameterError("skeleton.max_points: expected 0 (all points) or a positive count");
  const int total = static_cast<int>(points.size());
  if (options.maxPoints == 0 || total <= options.maxPoints) return {};
  validate(points, options);
  return randomSubset(total, options.maxPoints, options.seed);
}

SkeletonExtraction extendToAllPoints(SkeletonExtraction part, const std::vector<Vec3>& points,
                                     const std::vector<int>& subset) {
  if (part.status == Status::Cancelled) return part;
  const int total = static_cast<int>(points.size());
  std::vector<Vec3> chosen;
  chosen.reserve(subset.size());
  for (const int i : subset) chosen.push_back(points[i]);
  SkeletonExtraction result;
  result.skeleton = std::move(part.skeleton);
  result.iterations = part.iterations;
  result.areaRatio = part.areaRatio;
  result.notes = std::move(part.notes);
  result.notes.insert(result.notes.begin(),
                      "skeletonised from " + std::to_string(subset.size()) + " of the " + std::to_string(total) +
                          " points (skeleton.max_points); every other point takes its nearest chosen point's node");
  // Every point takes the node and the contracted position of the nearest chosen point (the chosen ones their own).
  const PointIndex index(chosen);
  result.pointToNode.resize(total);
  result.contracted.resize(total);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < total; ++i) {
    const int nearest = index.nearest(points[i]);
    result.pointToNode[i] = part.pointToNode[nearest];
    result.contracted[i] = part.contracted[nearest] + (points[i] - chosen[nearest]);
  }
  for (std::size_t k = 0; k < subset.size(); ++k) {
    result.pointToNode[subset[k]] = part.pointToNode[k];
    result.contracted[subset[k]] = part.contracted[k];
  }
  return result;
}

std::vector<SkeletonExtraction> extractSkeletons(const std::vector<Vec3>& points,
                                                 const SkeletonExtractionOptions& options, int count,
                                                 ProgressSink* sink) {
  if (count < 1) throw ParameterError("skeleton.candidates: expected at least 1");
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < count; ++k) seeds.push_back(options.seed + static_cast<std::uint64_t>(k));
  const std::vector<int> subset = extractionSubset(points, options);
  if (subset.empty()) return extractFromAll(points, options, seeds, sink);
  std::vector<Vec3> chosen;
  chosen.reserve(subset.size());
  for (const int i : subset) chosen.push_back(points[i]);
  std::vector<SkeletonExtraction> parts = extractFromAll(chosen, options, seeds, sink);
  if (parts.front().status == Status::Cancelled) return parts;
  std::vector<SkeletonExtraction> results;
  for (SkeletonExtraction& part : parts) results.push_back(extendToAllPoints(std::move(part), points, subset));
  return results;
}

namespace {

std::vector<SkeletonExtraction> extractFromAll(const std::vector<Vec3>& points,
                                               const SkeletonExtractionOptions& options,
                                               const std::vector<std::uint64_t>& seeds, ProgressSink* sink) {
  validate(points, options);
  SkeletonExtraction result;
  const int total = static_cast<int>(points.size());

  // The authors' frame: centred on the bounding box, largest side 1.6. The box is the principal one (types.h), not
  // the axis-aligned box of the authors' code, whose sides and so the scale of every default change as the cloud
  // turns (up to √3 for an elongated shape); the points are turned into the principal axes as well.
  const PrincipalFrame frame = principalFrame(points);
  const double scale = kFrameSide / frame.extent.maxCoeff();
  std::vector<Vec3> normalised(points.size());
  for (int i = 0; i < total; ++i) normalised[i] = frame.toLocal(points[i]) * scale;
  const double diagonal = frame.diagonal() * scale;
  const auto toCloud = [&frame, scale](const Vec3& x) { return frame.fromLocal(x / scale); };

  // Exact duplicates become one point (the lowest index).
  std::vector<int> uniqueOf(total, -1);
  std::vector<Vec3> unique;
  {
    const PointIndex index(normalised);
    for (int i = 0; i < total; ++i) {
      int representative = i;
      for (const int j : index.withinRadius(normalised[i], kDuplicateDistance * diagonal))
        representative = std::min(representative, j);
      if (representative == i) {
        uniqueOf[i] = static_cast<int>(unique.size());
        unique.push_back(normalised[i]);
      } else {
        uniqueOf[i] = uniqueOf[representative];
      }
    }
  }
  if (static_cast<int>(unique.size()) < total)
    result.notes.push_back(std::to_string(total - static_cast<int>(unique.size())) +
                           " duplicate points were contracted with their twins");
  if (static_cast<int>(unique.size()) < minimumPoints(options.contraction))
    throw InputError("skeleton extraction: only " + std::to_string(unique.size()) + " distinct points");

  bool cancelled = false;
  const Rings allRings = buildRings(unique, options.contraction.neighbours, sink, cancelled);
  if (cancelled) return {cancelledResult()};

  // Several pieces: the largest is skeletonised (a skeleton must be one connected graph).
  int components = 0;
  const std::vector<int> kept = largestRingComponent(allRings, components);
  if (components > 1)
    result.notes.push_back("the cloud falls apart into " + std::to_string(components) +
                           " pieces; skeletonised the largest (" + std::to_string(kept.size()) + " of " +
                           std::to_string(unique.size()) + " distinct points), the others are unmapped");
  if (static_cast<int>(kept.size()) < minimumPoints(options.contraction))
    throw InputError("skeleton extraction: the largest connected piece of the cloud has only " +
                     std::to_string(kept.size()) + " points");
  const Rings rings = components > 1 ? restrictRings(allRings, kept) : allRings;
  std::vector<Vec3> start(kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) start[i] = unique[kept[i]];

  ContractionOutcome contraction = contract(start, rings, options.contraction, sink);
  if (contraction.cancelled) return {cancelledResult()};
  result.iterations = contraction.iterations;
  result.areaRatio = contraction.areaRatio;
  const std::vector<Vec3>& contracted = contraction.positions;
  const int m = static_cast<int>(contracted.size());
  const double radius = options.thinning.sampleRadius * diagonal;
  const PointIndex contractedIndex(contracted);
  std::optional<PointIndex> surface;  // for the re-centring of junctions
  if (options.recentre) surface.emplace(points);

  // Each input point's kept (contracted) point, -1 for points left out, the original points of each kept point,
  // and the contracted positions in the cloud's frame: the same for every seed.
  std::vector<int> keptOfUnique(unique.size(), -1);
  for (int i = 0; i < m; ++i) keptOfUnique[kept[i]] = i;
  std::vector<int> keptOf(total, -1);
  std::vector<std::vector<int>> originalsOf(m);
  result.contracted.resize(total);
  for (int i = 0; i < total; ++i) {
    const int k = keptOfUnique[uniqueOf[i]];
    keptOf[i] = k;
    if (k >= 0) {
      originalsOf[k].push_back(i);
      result.contracted[i] = toCloud(contracted[k]);
    } else {
      result.contracted[i] = points[i];
    }
  }
  const SkeletonExtraction base = std::move(result);  // the notes, the contraction's figures and positions

  // What follows depends on the seed: one skeleton per seed from the same contracted points.
  const auto thin = [&](std::size_t candidate) -> SkeletonExtraction {
    const std::uint64_t seed = seeds[candidate];
    const double share = 0.1 / static_cast<double>(seeds.size());
    SkeletonExtraction result = base;

    // §4 farthest-point ball sampling of the contracted points: the next centre is the point farthest from all
    // centres so far, until every point lies within r of one; each point joins its nearest centre's ball.
    report(sink, 0.9 + share * static_cast<double>(candidate), "thinning");
    const BallCover cover = farthestPointBalls(contracted, radius, seed, sink);
    if (cover.status == Status::Cancelled) return cancelledResult();
    const std::vector<int>& ball = cover.ball;

    // Connectivity (§4): balls are adjacent when a ring edge joins their points.
    const int balls = static_cast<int>(cover.centres.size());
    NodeGraph graph;
    graph.position.assign(balls, Vec3::Zero());
    graph.adjacent.resize(balls);
    graph.mergedInto.resize(balls);
    std::iota(graph.mergedInto.begin(), graph.mergedInto.end(), 0);
    std::vector<int> ballSize(balls, 0);
    for (int i = 0; i < m; ++i) {
      graph.position[ball[i]] += contracted[i];
      ++ballSize[ball[i]];
      for (int e = rings.neighbourStart[i]; e < rings.neighbourStart[i + 1]; ++e) {
        const int other = ball[rings.neighbours[e]];
        if (other != ball[i]) {
          graph.adjacent[ball[i]].insert(other);
          graph.adjacent[other].insert(ball[i]);
        }
      }
    }
    for (int b = 0; b < balls; ++b) graph.position[b] /= static_cast<double>(ballSize[b]);
    if (isCancelled(sink)) return cancelledResult();
    report(sink, 0.9 + share * (static_cast<double>(candidate) + 0.5), "thinning");
    collapseTriangles(graph);
    // A node's neighbourhood holds at least as many contracted points as a ball holds on average.
    const int minimumAround = std::max(1, m / balls);
    pruneBranches(graph, ball, start, contractedIndex, radius, minimumAround, options.thinning.pruneLength * diagonal,
                  options.thinning.twigReach);

    // Compact the surviving nodes.
    std::vector<int> nodeOfBall(balls, -1);
    int nodeCount = 0;
    for (int b = 0; b < balls; ++b) {
      if (graph.mergedInto[b] == b) nodeOfBall[b] = nodeCount++;
    }
    for (int b = 0; b < balls; ++b) nodeOfBall[b] = nodeOfBall[finalNode(graph.mergedInto, b)];
    result.skeleton.nodes.resize(nodeCount);
    for (int b = 0; b < balls; ++b) {
      if (graph.mergedInto[b] != b) continue;
      result.skeleton.nodes[nodeOfBall[b]] = toCloud(graph.position[b]);
      for (const int w : graph.adjacent[b]) {
        if (b < w) result.skeleton.edges.emplace_back(nodeOfBall[b], nodeOfBall[w]);
      }
    }

    // The point → node map, for every input point.
    result.pointToNode.assign(total, -1);
    for (int i = 0; i < total; ++i) {
      if (keptOf[i] >= 0) result.pointToNode[i] = nodeOfBall[ball[keptOf[i]]];
    }

    // §4 end, re-centring: each node moves to the mean of the original points whose contracted positions lie
    // within r of the node's (contracted) position. Not the whole merged ball: after the collapses a ball can
    // span a bend, whose mean lies off the axis.
    if (options.recentre) {
      for (int b = 0; b < balls; ++b) {
        if (graph.mergedInto[b] != b) continue;
        Vec3 sum = Vec3::Zero();
        int count = 0;
        for (const int i : pointsAround(graph.position[b], contractedIndex, radius,
                                        graph.adjacent[b].size() >= 3 ? minimumAround : 1)) {
          for (const int original : originalsOf[i]) {
            sum += points[original];
            ++count;
          }
        }
        if (count == 0) continue;
        Vec3 centroid = sum / count;
        // On a limb (two neighbours) the mean above leans into a bend; the centroid of the original points in a
        // thin slab across the local skeleton direction is the centre of the cross-section.
        if (graph.adjacent[b].size() == 2) {
          const Vec3 along =
              frame.axes *
              (graph.position[*graph.adjacent[b].rbegin()] - graph.position[*graph.adjacent[b].begin()]).normalized();
          const double halfWidth = 0.5 * radius / scale;
          Vec3 slabSum = Vec3::Zero();
          int slabCount = 0;
          for (const int i : contractedIndex.withinRadius(graph.position[b], 2 * radius)) {
            for (const int original : originalsOf[i]) {
              if (std::abs((points[original] - centroid).dot(along)) > halfWidth) continue;
              slabSum += points[original];
              ++slabCount;
            }
          }
          if (slabCount > 0) centroid = slabSum / slabCount;
        } else if (graph.adjacent[b].size() >= 3) {
          centroid = climbDistance(centroid, *surface, points, 2 * radius / scale);
        }
        result.skeleton.nodes[nodeOfBall[b]] = centroid;
      }
    }
    if (options.repairJunctions && result.skeleton.nodes.size() >= 3) {
      JunctionRepair repair = repairJunctions(points, result.skeleton, result.pointToNode, options.junctions);
      result.skeleton = std::move(repair.skeleton);
      result.pointToNode = std::move(repair.pointToNode);
      if (repair.movedJunctions + repair.cutBones + repair.mergedJunctions + repair.removedBranches > 0) {
        result.notes.push_back("junction repair: " + std::to_string(repair.movedJunctions) + " junction(s) moved, " +
                               std::to_string(repair.cutBones) + " bone(s) leaving the shape cut, " +
                               std::to_string(repair.mergedJunctions) + " junction pair(s) merged, " +
                               std::to_string(repair.removedBranches) + " inner branch(es) removed");
      }
    }
    return result;
  };
  std::vector<SkeletonExtraction> extractions;
  for (std::size_t candidate = 0; candidate < seeds.size(); ++candidate) {
    extractions.push_back(thin(candidate));
    if (extractions.back().status == Status::Cancelled) return {cancelledResult()};
  }
  report(sink, 1.0, "thinning");
  return extractions;
}

}  // namespace

}  // namespace symskel::core
