#include "symskel/core/skeleton_refine.h"

#include "symskel/core/error.h"
#include "symskel/core/parallel.h"
#include "symskel/core/skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <set>
#include <string>
#include <utility>

namespace symskel::core {

namespace {

using Graph = std::vector<std::vector<std::pair<int, double>>>;

/// Dijkstra from `source`: the farthest reachable node and its distance.
std::pair<int, double> farthestNode(const Graph& graph, int source) {
  std::vector<double> dist(graph.size(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  dist[source] = 0;
  queue.emplace(0.0, source);
  std::pair<int, double> farthest{source, 0.0};
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    if (d > farthest.second) farthest = {u, d};
    for (const auto& [v, w] : graph[u]) {
      if (d + w < dist[v]) {
        dist[v] = d + w;
        queue.emplace(d + w, v);
      }
    }
  }
  return farthest;
}

/// Below this many nodes a skeleton with cycles gets the exact maximum (a Dijkstra run from every node).
constexpr int kExactPathNodes = 4000;

struct Decimation {
  Skeleton skeleton;
  std::vector<int> kept;         ///< per node of `skeleton`: its input node
  std::vector<int> nodeOfInput;  ///< per input node: its node of `skeleton`
};

Decimation decimate(const Skeleton& input, double h) {
  const int n = input.nodeCount();
  const Graph graph = adjacency(input);
  std::vector<char> keep(n, 0);
  for (int v = 0; v < n; ++v) keep[v] = graph[v].size() != 2;
  if (n > 0 && std::none_of(keep.begin(), keep.end(), [](char k) { return k != 0; })) keep[0] = 1;  // a pure loop
  std::vector<int> assigned(n, -1);  // per input node: the kept input node it joins
  std::vector<std::pair<int, int>> chords;
  std::set<std::pair<int, int>> walked;  // bones already walked, as (min, max)
  std::set<std::pair<int, int>> chordSet;
  auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  auto length = [&](int a, int b) { return (input.nodes[a] - input.nodes[b]).norm(); };
  // Bones between two kept nodes stay as they are: a chain collapsing onto one of them keeps a node (below).
  for (const auto& [a, b] : input.edges) {
    if (keep[a] && keep[b]) chordSet.insert(key(a, b));
  }

  for (int start = 0; start < n; ++start) {
    if (!keep[start]) continue;
    for (const auto& [first, firstLength] : graph[start]) {
      if (walked.count(key(start, first)) != 0) continue;
      // The chain start → ... → end through nodes of degree 2.
      std::vector<int> chain = {start};
      int previous = start;
      int current = first;
      walked.insert(key(start, first));
      while (!keep[current] && graph[current].size() == 2) {
        chain.push_back(current);
        const int next = graph[current][0].first == previous ? graph[current][1].first : graph[current][0].first;
        walked.insert(key(current, next));
        previous = current;
        current = next;
      }
      chain.push_back(current);
      const std::size_t last = chain.size() - 1;
      // Which inner nodes stay: those with a bone of h/2 or more (anchors), and between two anchors the nodes
      // nearest to round(S / h) − 1 equally spaced arc lengths, S the chain's length between them.
      std::vector<double> arc(chain.size(), 0.0);
      for (std::size_t i = 1; i <= last; ++i) arc[i] = arc[i - 1] + length(chain[i - 1], chain[i]);
      std::vector<std::size_t> anchors = {0};
      for (std::size_t i = 1; i < last; ++i) {
        if (arc[i] - arc[i - 1] >= 0.5 * h || arc[i + 1] - arc[i] >= 0.5 * h) anchors.push_back(i);
      }
      anchors.push_back(last);
      std::vector<std::size_t> stays = {0};
      for (std::size_t k = 0; k + 1 < anchors.size(); ++k) {
        const std::size_t from = anchors[k];
        const std::size_t to = anchors[k + 1];
        const double span = arc[to] - arc[from];
        const long segments = h > 0 ? std::max(1L, std::lround(span / h)) : 1L;
        std::size_t i = from + 1;
        for (long s = 1; s < segments && i < to; ++s) {
          const double target = arc[from] + span * static_cast<double>(s) / static_cast<double>(segments);
          while (i + 1 < to && std::abs(arc[i + 1] - target) <= std::abs(arc[i] - target)) ++i;
          stays.push_back(i);
          ++i;
        }
        stays.push_back(to);
      }
      const bool collapses = stays.size() == 2 && last > 1;
      if (collapses && (chain.front() == chain.back() || chordSet.count(key(chain.front(), chain.back())) != 0)) {
        stays.insert(stays.begin() + 1, last / 2);  // a loop, or a second chain between the same two nodes
      }
      for (std::size_t s = 0; s < stays.size(); ++s) keep[chain[stays[s]]] = 1;
      for (std::size_t s = 0; s + 1 < stays.size(); ++s) {
        const int a = chain[stays[s]];
        const int b = chain[stays[s + 1]];
        chords.emplace_back(a, b);
        chordSet.insert(key(a, b));
        // The dropped nodes between two kept ones join the nearer one along the chain.
        double fromA = 0;
        double total = 0;
        for (std::size_t i = stays[s]; i < stays[s + 1]; ++i) total += length(chain[i], chain[i + 1]);
        for (std::size_t i = stays[s] + 1; i < stays[s + 1]; ++i) {
          fromA += length(chain[i - 1], chain[i]);
          assigned[chain[i]] = fromA <= total - fromA ? a : b;
        }
      }
    }
  }

  Decimation result;
  std::vector<int> newIndex(n, -1);
  for (int v = 0; v < n; ++v) {
    if (!keep[v]) continue;
    newIndex[v] = result.skeleton.nodeCount();
    result.skeleton.nodes.push_back(input.nodes[v]);
    result.kept.push_back(v);
  }
  for (const auto& [a, b] : chords) result.skeleton.edges.emplace_back(newIndex[a], newIndex[b]);
  result.nodeOfInput.resize(n);
  for (int v = 0; v < n; ++v) result.nodeOfInput[v] = keep[v] ? newIndex[v] : newIndex[assigned[v]];
  return result;
}

}  // namespace

double maximalPathLength(const Skeleton& skeleton) {
  const int n = skeleton.nodeCount();
  if (n < 2) return 0;
  const Graph graph = adjacency(skeleton);
  std::vector<int> component;
  const bool tree = static_cast<int>(skeleton.edges.size()) == n - 1 && connectedComponents(skeleton, component) == 1;
  if (!tree && n <= kExactPathNodes) {
    double longest = 0;
    ParallelFailure failure;
#pragma omp parallel for schedule(dynamic, 8) reduction(max : longest)
    for (int source = 0; source < n; ++source) {
      failure.run([&] { longest = std::max(longest, farthestNode(graph, source).second); });
    }
    failure.rethrow();
    return longest;
  }
  // Farthest-node sweeps: on a tree the node farthest from any node ends a longest path (two sweeps are exact).
  double longest = 0;
  int from = 0;
  for (int sweep = 0; sweep < (tree ? 2 : 8); ++sweep) {
    const auto [node, distance] = farthestNode(graph, from);
    longest = std::max(longest, distance);
    from = node;
  }
  return longest;
}

RefinedSkeleton refineSkeleton(const Skeleton& input, const RefineOptions& options) {
  RefinedSkeleton result;
  const int inputNodes = input.nodeCount();
  const Skeleton* skeleton = &input;
  Decimation decimation;
  const double inputLength = maximalPathLength(input);
  if (options.decimate) {
    decimation = decimate(input, options.spacingFraction * inputLength);
    if (decimation.skeleton.nodeCount() < inputNodes) skeleton = &decimation.skeleton;
  }
  const bool decimated = skeleton != &input;
  // The chords of a decimated skeleton cut the corners of bent chains: its own maximal path is a little shorter.
  result.maxPathLength = decimated ? maximalPathLength(*skeleton) : inputLength;
  result.spacing = options.spacingFraction * result.maxPathLength;
  result.droppedNodes = inputNodes - skeleton->nodeCount();

  Skeleton& refined = result.skeleton;
  refined.nodes = skeleton->nodes;
  result.inputNode.resize(skeleton->nodes.size());
  for (int i = 0; i < skeleton->nodeCount(); ++i) result.inputNode[i] = decimated ? decimation.kept[i] : i;
  result.inputEdge.assign(skeleton->nodes.size(), -1);
  result.inputEdges.reserve(skeleton->edges.size());
  for (const auto& [a, b] : skeleton->edges) result.inputEdges.emplace_back(result.inputNode[a], result.inputNode[b]);
  if (decimated) {
    result.nodeOfInput = std::move(decimation.nodeOfInput);
  } else {
    result.nodeOfInput.resize(inputNodes);
    std::iota(result.nodeOfInput.begin(), result.nodeOfInput.end(), 0);
  }

  // The node count first (in double: a bone far longer than h would overflow an int), so that a skeleton whose
  // refinement is beyond every N×N stage is refused before anything is allocated for it.
  const auto segmentsAt = [](double length, double spacing) {
    return spacing > 0 ? std::max(1.0, std::round(length / spacing)) : 1.0;
  };
  const auto segmentsOf = [&](double length) { return segmentsAt(length, result.spacing); };
  const auto nodesAt = [&](double spacing) {
    double count = static_cast<double>(skeleton->nodes.size());
    for (const auto& [a, b] : skeleton->edges)
      count += segmentsAt((skeleton->nodes[b] - skeleton->nodes[a]).norm(), spacing) - 1;
    return count;
  };
  const double total = nodesAt(result.spacing);
  double bones = 0;
  for (const auto& [a, b] : skeleton->edges) bones += (skeleton->nodes[b] - skeleton->nodes[a]).norm();
  const double defaultFraction = RefineOptions{}.spacingFraction;
  if (!(total <= static_cast<double>(kMaxRefinedNodes)) && options.spacingFraction < defaultFraction &&
      nodesAt(defaultFraction * result.maxPathLength) <= static_cast<double>(kMaxRefinedNodes)) {
    // The skeleton is fine; the spacing asked is what makes it too dense: a parameter error, not the input's.
    char text[96];
    std::snprintf(text, sizeof text, "refine.spacing: %g of the maximal path length (§3.1) would refine",
                  options.spacingFraction);
    std::string message = text;
    std::snprintf(text, sizeof text, " the skeleton to %.0f nodes, more than the ", total);
    message += text;
    std::snprintf(text, sizeof text, "; use a larger refine.spacing (the default %g)", defaultFraction);
    throw ParameterError(message + std::to_string(kMaxRefinedNodes) +
                         " the detection is bounded to (docs/cli.md: Limits)" + text);
  }
  if (!(total <= static_cast<double>(kMaxRefinedNodes))) {
    char count[32];
    std::snprintf(count, sizeof count, "%.0f", total);
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.0f", bones / std::max(result.maxPathLength, 1e-300));
    char spacing[32];
    std::snprintf(spacing, sizeof spacing, "%.4g", result.spacing);
    throw InputError(std::string("refined at the spacing h = ") + spacing +
                     " (refine.spacing x the maximal path length, §3.1) the skeleton would have " + count +
                     " nodes, more than the " + std::to_string(kMaxRefinedNodes) +
                     " the detection is bounded to (docs/cli.md: Limits): its bones add up to " + ratio +
                     " times its maximal path length (a tree-like skeleton of a shape: 2-10); use a skeleton of the "
                     "shape's limbs or a larger refine.spacing");
  }

  for (std::size_t e = 0; e < skeleton->edges.size(); ++e) {
    const auto [a, b] = skeleton->edges[e];
    const Vec3 pa = skeleton->nodes[a];
    const Vec3 pb = skeleton->nodes[b];
    const double length = (pb - pa).norm();
    const int segments = static_cast<int>(segmentsOf(length));
    int previous = a;
    for (int s = 1; s < segments; ++s) {
      const double t = static_cast<double>(s) / segments;
      const int id = refined.nodeCount();
      refined.nodes.push_back((1 - t) * pa + t * pb);
      result.inputNode.push_back(-1);
      result.inputEdge.push_back(static_cast<int>(e));
      refined.edges.emplace_back(previous, id);
      previous = id;
    }
    refined.edges.emplace_back(previous, b);
  }
  return result;
}

}  // namespace symskel::core
