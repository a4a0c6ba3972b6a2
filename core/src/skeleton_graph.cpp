#include "symskel/core/skeleton_graph.h"
#include "symskel/core/parallel.h"

#include "symskel/core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <set>
#include <string>

namespace symskel::core {

void validateSkeleton(const Skeleton& skeleton, const std::string& source) {
  const int n = skeleton.nodeCount();
  if (n < 2) {
    throw InputError(source + ": the skeleton has " + std::to_string(n) +
                     " node(s); at least two connected nodes are needed");
  }
  for (int i = 0; i < n; ++i) {
    if (!skeleton.nodes[static_cast<std::size_t>(i)].allFinite()) {
      throw InputError(source + ": node " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
  }
  if (skeleton.edges.empty()) throw InputError(source + ": the skeleton has no edges");
  for (std::size_t e = 0; e < skeleton.edges.size(); ++e) {
    const auto [a, b] = skeleton.edges[e];
    if (a < 0 || b < 0 || a >= n || b >= n) {
      throw InputError(source + ": edge " + std::to_string(e) + " (" + std::to_string(a) + ", " + std::to_string(b) +
                       ") refers to a node outside 0.." + std::to_string(n - 1));
    }
    if (a == b)
      throw InputError(source + ": edge " + std::to_string(e) + " is a self-loop on node " + std::to_string(a));
  }
  std::vector<int> component;
  const int components = connectedComponents(skeleton, component);
  if (components > 1) {
    throw InputError(source + ": the skeleton is disconnected (" + std::to_string(components) +
                     " components); the method needs geodesic distances between all nodes "
                     "(use --largest-component to keep the largest one)");
  }
}

namespace {

/// Where the skeleton's box sits against the cloud's: its centre inside the cloud's box (with a margin of a tenth
/// of the diagonal), and the ratio of the two diagonals.
struct Placement {
  bool inside = false;
  double scale = 0;
};

Placement placement(const Skeleton& skeleton, const std::vector<Vec3>& points) {
  const BoundingBox cloud = boundingBox(points);
  const BoundingBox bones = boundingBox(skeleton.nodes);
  // Relative only: an absolute floor (it was 1e-12) called a cloud of 1e-16 and its own skeleton a misfit.
  const double diagonal = std::max(cloud.diagonal(), std::numeric_limits<double>::min());
  const Vec3 margin = Vec3::Constant(0.1 * diagonal);
  const Vec3 centre = 0.5 * (bones.min + bones.max);
  const bool inside =
      (centre.array() >= (cloud.min - margin).array()).all() && (centre.array() <= (cloud.max + margin).array()).all();
  return {inside, bones.diagonal() / diagonal};
}

}  // namespace

bool skeletonFitsCloud(const Skeleton& skeleton, const std::vector<Vec3>& points) {
  if (skeleton.nodes.empty() || points.empty()) return true;
  const Placement at = placement(skeleton, points);
  return at.inside && at.scale >= 0.15 && at.scale <= 2.0;
}

bool skeletonHasLength(const Skeleton& skeleton, const std::vector<Vec3>& points) {
  if (skeleton.nodes.empty() || points.empty()) return false;
  const auto span = [](const BoundingBox& box) { return (box.max - box.min).maxCoeff(); };
  return span(boundingBox(skeleton.nodes)) > 1e-9 * span(boundingBox(points));
}

bool skeletonForeignToCloud(const Skeleton& skeleton, const std::vector<Vec3>& points) {
  if (skeleton.nodes.empty() || points.empty()) return false;
  // A cloud that is unusable itself (all points at one spot, or beyond the spread squared distances allow) is no
  // yardstick: the pipeline refuses it, naming the cloud, not the skeleton.
  for (const Vec3& p : points) {
    if (!p.allFinite()) return false;
  }
  if (!cloudSpanProblem(points).empty()) return false;
  const Placement at = placement(skeleton, points);
  return !at.inside || at.scale > 2.0 || at.scale < 0.01;
}

Skeleton withUniqueEdges(const Skeleton& skeleton) {
  Skeleton result;
  result.nodes = skeleton.nodes;
  std::set<std::pair<int, int>> seen;
  for (const auto& [a, b] : skeleton.edges) {
    const auto key = std::minmax(a, b);
    if (seen.insert(key).second) result.edges.emplace_back(a, b);
  }
  return result;
}

int connectedComponents(const Skeleton& skeleton, std::vector<int>& componentOfNode) {
  const int n = skeleton.nodeCount();
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  };
  for (const auto& [a, b] : skeleton.edges) {
    if (a < 0 || b < 0 || a >= n || b >= n) continue;
    parent[static_cast<std::size_t>(find(a))] = find(b);
  }
  componentOfNode.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> label(static_cast<std::size_t>(n), -1);
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const int root = find(i);
    if (label[static_cast<std::size_t>(root)] < 0) label[static_cast<std::size_t>(root)] = count++;
    componentOfNode[static_cast<std::size_t>(i)] = label[static_cast<std::size_t>(root)];
  }
  return count;
}

Skeleton largestComponent(const Skeleton& skeleton, std::vector<int>* keptNodes) {
  std::vector<int> component;
  const int count = connectedComponents(skeleton, component);
  std::vector<int> sizes(static_cast<std::size_t>(std::max(count, 1)), 0);
  for (int c : component) ++sizes[static_cast<std::size_t>(c)];
  const int largest = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  std::vector<int> newIndex(skeleton.nodes.size(), -1);
  Skeleton result;
  if (keptNodes != nullptr) keptNodes->clear();
  for (std::size_t i = 0; i < skeleton.nodes.size(); ++i) {
    if (component[i] != largest) continue;
    newIndex[i] = result.nodeCount();
    result.nodes.push_back(skeleton.nodes[i]);
    if (keptNodes != nullptr) keptNodes->push_back(static_cast<int>(i));
  }
  for (const auto& [a, b] : skeleton.edges) {
    if (a < 0 || b < 0 || a >= skeleton.nodeCount() || b >= skeleton.nodeCount()) continue;
    if (newIndex[static_cast<std::size_t>(a)] >= 0 && newIndex[static_cast<std::size_t>(b)] >= 0) {
      result.edges.emplace_back(newIndex[static_cast<std::size_t>(a)], newIndex[static_cast<std::size_t>(b)]);
    }
  }
  return result;
}

std::vector<std::vector<std::pair<int, double>>> adjacency(const Skeleton& skeleton) {
  std::vector<std::vector<std::pair<int, double>>> result(skeleton.nodes.size());
  for (const auto& [a, b] : skeleton.edges) {
    const double length =
        (skeleton.nodes[static_cast<std::size_t>(a)] - skeleton.nodes[static_cast<std::size_t>(b)]).norm();
    result[static_cast<std::size_t>(a)].emplace_back(b, length);
    result[static_cast<std::size_t>(b)].emplace_back(a, length);
  }
  return result;
}

Eigen::MatrixXd geodesicDistances(const Skeleton& skeleton) {
  const int n = skeleton.nodeCount();
  const auto graph = adjacency(skeleton);
  Eigen::MatrixXd distances = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity());
  ParallelFailure failure;
#pragma omp parallel for schedule(dynamic, 8)
  for (int source = 0; source < n; ++source) {
    failure.run([&] {
      std::vector<double> dist(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
      using Entry = std::pair<double, int>;
      std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
      dist[static_cast<std::size_t>(source)] = 0;
      queue.emplace(0.0, source);
      while (!queue.empty()) {
        const auto [d, u] = queue.top();
        queue.pop();
        if (d > dist[static_cast<std::size_t>(u)]) continue;
        for (const auto& [v, w] : graph[static_cast<std::size_t>(u)]) {
          if (d + w < dist[static_cast<std::size_t>(v)]) {
            dist[static_cast<std::size_t>(v)] = d + w;
            queue.emplace(d + w, v);
          }
        }
      }
      for (int j = 0; j < n; ++j) distances(source, j) = dist[static_cast<std::size_t>(j)];
    });
  }
  failure.rethrow();
  // Symmetrise away rounding differences between the two Dijkstra runs.
  distances = (0.5 * (distances + distances.transpose())).eval();
  return distances;
}

SkeletonTopology analyseTopology(const Skeleton& skeleton) {
  const int n = skeleton.nodeCount();
  const auto graph = adjacency(skeleton);
  SkeletonTopology topology;
  topology.degree.resize(static_cast<std::size_t>(n));
  topology.branchesOfNode.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int degree = static_cast<int>(graph[static_cast<std::size_t>(i)].size());
    topology.degree[static_cast<std::size_t>(i)] = degree;
    if (degree >= 3) topology.junctions.push_back(i);
    if (degree == 1) topology.terminals.push_back(i);
  }
  auto isEnd = [&](int v) { return topology.degree[static_cast<std::size_t>(v)] != 2; };
  // Trace each branch from an end node (junction or terminal) along degree-2 nodes to the next end node.
  std::set<std::pair<int, int>> usedEdges;
  auto addBranch = [&](std::vector<int> nodes) {
    const int id = static_cast<int>(topology.branches.size());
    for (int v : nodes) {
      auto& list = topology.branchesOfNode[static_cast<std::size_t>(v)];
      if (std::find(list.begin(), list.end(), id) == list.end()) list.push_back(id);
    }
    topology.branches.push_back(std::move(nodes));
  };
  for (int start = 0; start < n; ++start) {
    if (!isEnd(start)) continue;
    for (const auto& [next, w] : graph[static_cast<std::size_t>(start)]) {
      if (usedEdges.count(std::minmax(start, next)) != 0) continue;
      std::vector<int> nodes{start};
      int previous = start;
      int current = next;
      usedEdges.insert(std::minmax(start, next));
      while (!isEnd(current)) {
        nodes.push_back(current);
        int following = -1;
        for (const auto& [candidate, w2] : graph[static_cast<std::size_t>(current)]) {
          if (candidate != previous && usedEdges.count(std::minmax(current, candidate)) == 0) following = candidate;
        }
        if (following < 0) break;  // closed back onto the start
        usedEdges.insert(std::minmax(current, following));
        previous = current;
        current = following;
      }
      nodes.push_back(current);
      addBranch(std::move(nodes));
    }
  }
  // Cycles made only of degree-2 nodes have no end node: each is one branch.
  for (int start = 0; start < n; ++start) {
    if (!topology.branchesOfNode[static_cast<std::size_t>(start)].empty() ||
        graph[static_cast<std::size_t>(start)].empty())
      continue;
    std::vector<int> nodes{start};
    int previous = -1;
    int current = start;
    while (true) {
      int following = -1;
      for (const auto& [candidate, w] : graph[static_cast<std::size_t>(current)]) {
        if (candidate != previous) {
          following = candidate;
          break;
        }
      }
      if (following < 0 || following == start) break;
      nodes.push_back(following);
      previous = current;
      current = following;
    }
    addBranch(std::move(nodes));
  }
  return topology;
}

bool shareBranch(const SkeletonTopology& topology, int i, int j) {
  const auto& a = topology.branchesOfNode[static_cast<std::size_t>(i)];
  const auto& b = topology.branchesOfNode[static_cast<std::size_t>(j)];
  for (int x : a) {
    if (std::find(b.begin(), b.end(), x) != b.end()) return true;
  }
  return false;
}

}  // namespace symskel::core
