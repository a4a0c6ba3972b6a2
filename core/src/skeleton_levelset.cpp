// The level-set (Reeb graph) skeleton of the average geodesic distance; see skeleton_levelset.h.
#include "symskel/core/skeleton_levelset.h"
#include "symskel/core/parallel.h"

#include "disjoint_sets.h"

#include "symskel/core/error.h"
#include "symskel/core/point_index.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <string>
#include <utility>

namespace symskel::core {

namespace {

constexpr std::string_view kStage = "level sets";

/// The symmetrised kNN graph in compressed rows (Euclidean edge lengths).
struct Graph {
  std::vector<int> start{0};
  std::vector<int> target;
  std::vector<double> length;
  [[nodiscard]] int size() const { return static_cast<int>(start.size()) - 1; }
};

/// The graph of each point's neighbour list (symmetric, repeats allowed) with Euclidean edge lengths.
Graph compressedRows(const std::vector<Vec3>& points, std::vector<std::vector<int>>& rows) {
  const int n = static_cast<int>(points.size());
  Graph graph;
  graph.start.reserve(n + 1);
  for (int i = 0; i < n; ++i) {
    std::vector<int>& row = rows[i];
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    for (const int j : row) {
      graph.target.push_back(j);
      graph.length.push_back((points[i] - points[j]).norm());
    }
    graph.start.push_back(static_cast<int>(graph.target.size()));
  }
  return graph;
}

Graph knnGraph(const std::vector<Vec3>& points, int k) {
  const int n = static_cast<int>(points.size());
  const PointIndex index(points);
  std::vector<std::vector<int>> near(n);
  ParallelFailure failure;
#pragma omp parallel for schedule(dynamic, 256)
  for (int i = 0; i < n; ++i) {
    failure.run([&] {
      near[i] = index.nearestK(points[i], k + 1);
      std::erase(near[i], i);
    });
  }
  failure.rethrow();
  std::vector<std::vector<int>> rows(n);
  for (int i = 0; i < n; ++i) {
    for (const int j : near[i]) {
      rows[i].push_back(j);
      rows[j].push_back(i);
    }
  }
  return compressedRows(points, rows);
}

/// The graph of a mesh's edges.
Graph meshGraph(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles) {
  const int n = static_cast<int>(points.size());
  std::vector<std::vector<int>> rows(n);
  for (const auto& t : triangles) {
    for (int c = 0; c < 3; ++c) {
      const int a = t[c];
      const int b = t[(c + 1) % 3];
      if (a == b || a < 0 || b < 0 || a >= n || b >= n) continue;
      rows[a].push_back(b);
      rows[b].push_back(a);
    }
  }
  return compressedRows(points, rows);
}

std::vector<double> geodesicsFrom(const Graph& graph, int source) {
  std::vector<double> distance(graph.size(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  distance[source] = 0;
  queue.emplace(0.0, source);
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > distance[i]) continue;
    for (int e = graph.start[i]; e < graph.start[i + 1]; ++e) {
      const int j = graph.target[e];
      const double through = d + graph.length[e];
      if (through < distance[j]) {
        distance[j] = through;
        queue.emplace(through, j);
      }
    }
  }
  return distance;
}

/// Farthest-point sources among `members`, the first the member farthest from their centroid (no seed, no
/// dependence on the order of the points but for exact ties).
std::vector<int> farthestSources(const std::vector<Vec3>& points, const std::vector<int>& members, int count) {
  Vec3 centroid = Vec3::Zero();
  for (const int i : members) centroid += points[i];
  centroid /= static_cast<double>(members.size());
  std::vector<double> nearest(members.size());
  for (std::size_t m = 0; m < members.size(); ++m) nearest[m] = (points[members[m]] - centroid).squaredNorm();
  std::vector<int> sources;
  count = std::min<int>(count, static_cast<int>(members.size()));
  for (int s = 0; s < count; ++s) {
    const auto far = static_cast<std::size_t>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    const int source = members[far];
    sources.push_back(source);
    if (s == 0) std::fill(nearest.begin(), nearest.end(), std::numeric_limits<double>::infinity());
    for (std::size_t m = 0; m < members.size(); ++m)
      nearest[m] = std::min(nearest[m], (points[members[m]] - points[source]).squaredNorm());
  }
  return sources;
}

void validate(const std::vector<Vec3>& points, const LevelSetOptions& options) {
  if (options.neighbours < 3 || options.neighbours > 64)
    throw ParameterError("level-set skeleton: neighbours must be in 3..64, got " + std::to_string(options.neighbours));
  if (options.sources < 1 || options.sources > 1024)
    throw ParameterError("level-set skeleton: sources must be in 1..1024, got " + std::to_string(options.sources));
  if (!(options.levelWidth >= 1e-4 && options.levelWidth <= 0.5))
    throw ParameterError("level-set skeleton: level width must be in 1e-4..0.5 × the diagonal");
  if (options.minimumPoints < 1) throw ParameterError("level-set skeleton: minimum points must be at least 1");
  if (!(options.twigReach >= 0 && options.twigReach <= 10))
    throw ParameterError("level-set skeleton: twig reach must be in 0..10");
  if (!(options.twigLevels >= 0 && options.twigLevels <= 1000))
    throw ParameterError("level-set skeleton: twig levels must be in 0..1000");
  const std::size_t fewest = 4 * (static_cast<std::size_t>(options.neighbours) + 1);
  if (points.size() < fewest)
    throw InputError("level-set skeleton: expected at least " + std::to_string(fewest) + " points, got " +
                     std::to_string(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw InputError("level-set skeleton: point " + std::to_string(i) + " is not finite");
  }
  if (!(principalDiagonal(points) > 0)) throw InputError("level-set skeleton: all points are identical");
}

/// The level-set skeleton of points without repeats (or of a mesh's vertices); see extractLevelSetSkeleton.
SkeletonExtraction extractDistinct(const std::vector<Vec3>& points, const LevelSetOptions& options, ProgressSink* sink,
                                   const std::vector<std::array<int, 3>>* triangles) {
  SkeletonExtraction result;
  const int n = static_cast<int>(points.size());
  const double diagonal = principalDiagonal(points);
  report(sink, 0.0, kStage);

  // The graph (kNN, or the mesh's edges) and its largest connected piece.
  const Graph graph = triangles != nullptr && !triangles->empty() ? meshGraph(points, *triangles)
                                                                  : knnGraph(points, options.neighbours);
  std::vector<int> piece(n);
  std::iota(piece.begin(), piece.end(), 0);
  for (int i = 0; i < n; ++i) {
    for (int e = graph.start[i]; e < graph.start[i + 1]; ++e) unite(piece, i, graph.target[e]);
  }
  std::map<int, int> pieceSize;
  for (int i = 0; i < n; ++i) ++pieceSize[findRoot(piece, i)];
  int largest = pieceSize.begin()->first;
  for (const auto& [root, size] : pieceSize) {
    if (size > pieceSize[largest]) largest = root;
  }
  std::vector<int> members;
  for (int i = 0; i < n; ++i) {
    if (findRoot(piece, i) == largest) members.push_back(i);
  }
  if (pieceSize.size() > 1) {
    result.notes.push_back("the cloud falls apart into " + std::to_string(pieceSize.size()) +
                           " pieces; skeletonised the largest (" + std::to_string(members.size()) + " of " +
                           std::to_string(n) + " points), the others are unmapped");
  }
  if (isCancelled(sink)) return SkeletonExtraction{{}, {}, {}, 0, 1.0, Status::Cancelled, {}};

  // f: the average geodesic distance from the sources, in batches of kBatch sources (the memory is kBatch distance
  // arrays whatever the source count), each batch's distances kept apart and summed in source order, so that the
  // result does not depend on the number of threads.
  const std::vector<int> sources = farthestSources(points, members, options.sources);
  constexpr int kBatch = 8;
  std::vector<double> f(n, 0.0);
  std::vector<std::vector<double>> fromSource(kBatch);
  for (int first = 0; first < static_cast<int>(sources.size()); first += kBatch) {
    const int count = std::min<int>(kBatch, static_cast<int>(sources.size()) - first);
    ParallelFailure failure;
#pragma omp parallel for schedule(dynamic, 1)
    for (int s = 0; s < count; ++s) failure.run([&] { fromSource[s] = geodesicsFrom(graph, sources[first + s]); });
    failure.rethrow();
    for (int s = 0; s < count; ++s) {
      for (const int i : members) f[i] += fromSource[s][i];
    }
    if (isCancelled(sink)) return SkeletonExtraction{{}, {}, {}, 0, 1.0, Status::Cancelled, {}};
  }
  for (const int i : members) f[i] /= static_cast<double>(sources.size());
  fromSource.clear();
  report(sink, 0.6, kStage);
  if (isCancelled(sink)) return SkeletonExtraction{{}, {}, {}, 0, 1.0, Status::Cancelled, {}};

  // Levels, and the connected components of each level: the Reeb graph's nodes.
  double low = std::numeric_limits<double>::infinity();
  for (const int i : members) low = std::min(low, f[i]);
  const double width = options.levelWidth * diagonal;
  std::vector<int> level(n, -1);
  for (const int i : members) level[i] = static_cast<int>(std::floor((f[i] - low) / width));
  std::vector<int> component(n);
  std::iota(component.begin(), component.end(), 0);
  for (const int i : members) {
    for (int e = graph.start[i]; e < graph.start[i + 1]; ++e) {
      const int j = graph.target[e];
      if (level[j] == level[i]) unite(component, i, j);
    }
  }
  // Components too small to be a cross-section join the neighbour they share the most graph edges with.
  for (int pass = 0; pass < 4; ++pass) {
    std::map<int, int> size;
    for (const int i : members) ++size[findRoot(component, i)];
    std::map<int, std::map<int, int>> links;  // small component -> neighbour -> edges
    for (const int i : members) {
      const int a = findRoot(component, i);
      if (size[a] >= options.minimumPoints) continue;
      for (int e = graph.start[i]; e < graph.start[i + 1]; ++e) {
        const int b = findRoot(component, graph.target[e]);
        if (b != a) ++links[a][b];
      }
    }
    if (links.empty()) break;
    for (const auto& [a, neighbours] : links) {
      const auto best = std::max_element(neighbours.begin(), neighbours.end(),
                                         [](const auto& x, const auto& y) { return x.second < y.second; });
      unite(component, a, best->first);
    }
  }

  // Nodes numbered in the order of their lowest point index; edges weighted by the graph edges between two
  // components (the spanning tree below breaks ties between equal weights in that order).
  std::vector<int> nodeOf(n, -1);
  std::map<int, int> nodeOfRoot;
  for (const int i : members) {
    const int root = findRoot(component, i);
    const auto [it, added] = nodeOfRoot.emplace(root, static_cast<int>(nodeOfRoot.size()));
    nodeOf[i] = it->second;
  }
  const int nodes = static_cast<int>(nodeOfRoot.size());
  std::map<std::pair<int, int>, int> link;
  for (const int i : members) {
    for (int e = graph.start[i]; e < graph.start[i + 1]; ++e) {
      const int a = nodeOf[i];
      const int b = nodeOf[graph.target[e]];
      if (a < b) ++link[{a, b}];
    }
  }
  // A tree: the maximum spanning tree by edge count. A cycle only arises where the graph bridges touching parts
  // (the Reeb graph of a closed genus-0 surface is a tree), and a bridge holds fewer edges than a limb's section.
  std::vector<std::pair<std::pair<int, int>, int>> byStrength(link.begin(), link.end());
  std::stable_sort(byStrength.begin(), byStrength.end(),
                   [](const auto& x, const auto& y) { return x.second > y.second; });
  std::vector<int> tree(nodes);
  std::iota(tree.begin(), tree.end(), 0);
  std::vector<std::vector<int>> adjacent(nodes);
  int cut = 0;
  for (const auto& [pair, count] : byStrength) {
    if (findRoot(tree, pair.first) == findRoot(tree, pair.second)) {
      ++cut;
      continue;
    }
    unite(tree, pair.first, pair.second);
    adjacent[pair.first].push_back(pair.second);
    adjacent[pair.second].push_back(pair.first);
  }
  if (cut > 0) result.notes.push_back("level sets: " + std::to_string(cut) + " link(s) closing a cycle cut");

  std::vector<Vec3> centre(nodes, Vec3::Zero());
  std::vector<double> height(nodes, 0.0);  // the mean of f over the node's points
  std::vector<std::vector<int>> pointsOf(nodes);
  for (const int i : members) pointsOf[nodeOf[i]].push_back(i);
  for (int v = 0; v < nodes; ++v) {
    for (const int i : pointsOf[v]) centre[v] += points[i], height[v] += f[i];
    centre[v] /= static_cast<double>(pointsOf[v].size());
    height[v] /= static_cast<double>(pointsOf[v].size());
  }

  // Twigs: terminal branches whose points stay within twigReach × the junction's cross-section radius of the
  // junction's centre and that span at most twigLevels levels of f (the first levels around f's minimum, which are
  // patches of one side of the torso, fingers, ripples of the levels on noise; a head is as short as a twig but
  // rises many levels). Their points join the junction. Repeats, as in the contraction's pruning.
  // Each junction's cross-section radius as the levels gave it: absorbed twigs must not widen it (nor move its
  // centre), or each pruned twig would make the next one easier to prune, in the order of the nodes.
  std::vector<double> sectionRadius(nodes, 0.0);
  for (int v = 0; v < nodes; ++v) {
    for (const int i : pointsOf[v]) sectionRadius[v] = std::max(sectionRadius[v], (points[i] - centre[v]).norm());
  }
  std::vector<bool> alive(nodes, true);
  for (bool changed = true; changed && options.twigReach > 0;) {
    changed = false;
    for (int t = 0; t < nodes; ++t) {
      if (!alive[t] || adjacent[t].size() != 1) continue;
      std::vector<int> branch = {t};
      int previous = t;
      int current = adjacent[t].front();
      while (adjacent[current].size() == 2) {
        const int next = adjacent[current][0] == previous ? adjacent[current][1] : adjacent[current][0];
        branch.push_back(current);
        previous = current;
        current = next;
      }
      if (adjacent[current].size() < 3) continue;  // the whole tree is one path
      const int junction = current;
      const double radius = sectionRadius[junction];
      double reach = 0;
      for (const int v : branch) {
        for (const int i : pointsOf[v]) reach = std::max(reach, (points[i] - centre[junction]).norm());
      }
      double levels = 0;
      for (const int v : branch) levels = std::max(levels, std::abs(height[v] - height[junction]) / width);
      if (reach > options.twigReach * radius || levels > options.twigLevels) continue;
      for (const int v : branch) {
        for (const int w : adjacent[v]) std::erase(adjacent[w], v);
        adjacent[v].clear();
        alive[v] = false;
        for (const int i : pointsOf[v]) {
          pointsOf[junction].push_back(i);
          nodeOf[i] = junction;
        }
        pointsOf[v].clear();
      }
      changed = true;
    }
  }

  // Compact the surviving nodes.
  std::vector<int> compact(nodes, -1);
  for (int v = 0; v < nodes; ++v) {
    if (!alive[v]) continue;
    compact[v] = result.skeleton.nodeCount();
    result.skeleton.nodes.push_back(centre[v]);
  }
  for (int v = 0; v < nodes; ++v) {
    for (const int w : adjacent[v]) {
      if (v < w) result.skeleton.edges.emplace_back(compact[v], compact[w]);
    }
  }
  result.pointToNode.assign(n, -1);
  result.contracted = points;
  for (const int i : members) {
    result.pointToNode[i] = compact[nodeOf[i]];
    result.contracted[i] = centre[nodeOf[i]];
  }
  report(sink, 1.0, kStage);
  return result;
}

}  // namespace

SkeletonExtraction extractLevelSetSkeleton(const std::vector<Vec3>& points, const LevelSetOptions& options,
                                           ProgressSink* sink, const std::vector<std::array<int, 3>>* triangles) {
  validate(points, options);
  if (triangles != nullptr && !triangles->empty()) return extractDistinct(points, options, sink, triangles);
  // Repeated points (merged scans) would fill each other's kNN and thin the graph: the level sets run on the
  // distinct points (the lowest index of each), and each copy takes its twin's node.
  const double tolerance = 1e-9 * principalDiagonal(points);
  const PointIndex index(points);
  std::vector<int> distinctOf(points.size(), -1);
  std::vector<Vec3> distinct;
  for (std::size_t i = 0; i < points.size(); ++i) {
    int representative = static_cast<int>(i);
    for (const int j : index.withinRadius(points[i], tolerance)) representative = std::min(representative, j);
    if (representative == static_cast<int>(i)) {
      distinctOf[i] = static_cast<int>(distinct.size());
      distinct.push_back(points[i]);
    } else {
      distinctOf[i] = distinctOf[representative];
    }
  }
  if (distinct.size() == points.size()) return extractDistinct(points, options, sink, nullptr);
  const std::size_t fewest = 4 * (static_cast<std::size_t>(options.neighbours) + 1);
  if (distinct.size() < fewest) {
    throw InputError("level-set skeleton: expected at least " + std::to_string(fewest) + " distinct points, got " +
                     std::to_string(distinct.size()));
  }
  SkeletonExtraction part = extractDistinct(distinct, options, sink, nullptr);
  if (part.status == Status::Cancelled) return part;
  SkeletonExtraction result;
  result.skeleton = std::move(part.skeleton);
  result.notes = std::move(part.notes);
  result.notes.push_back(std::to_string(points.size() - distinct.size()) +
                         " repeated points take the node of their twin");
  result.pointToNode.resize(points.size());
  result.contracted.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    result.pointToNode[i] = part.pointToNode[distinctOf[i]];
    result.contracted[i] = result.pointToNode[i] >= 0 ? result.skeleton.nodes[result.pointToNode[i]] : points[i];
  }
  return result;
}

}  // namespace symskel::core
