#include "symskel/core/scm.h"
#include "symskel/core/parallel.h"

#include "symskel/core/error.h"
#include "symskel/core/memory.h"
#include "symskel/core/point_index.h"
#include "symskel/core/skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <tuple>
#include <unordered_map>

namespace symskel::core {

namespace {

// One relevant node pair of the point pair {x_i, x_j}, stored in row i < j.
struct Relevant {
  int j;
  float distance;       // d̃({x_i, x_j}, {n_p, n_q})
  float dissimilarity;  // D_{n_p, n_q}
};

// The order in which a point pair's relevant node pairs are blended, so that the sums do not depend on the
// order the assembly found them in (and the dense reference gives the same entries to the last bit).
// A function object, so that std::sort inlines it (through a function pointer it was a third of the stage).
constexpr auto blendOrder = [](const Relevant& x, const Relevant& y) {
  return std::tie(x.j, x.distance, x.dissimilarity) < std::tie(y.j, y.distance, y.dissimilarity);
};

// Sorts `items` by blendOrder, given that it is the concatenation of runs already in that order, starting at
// `runs` (ascending offsets): merged pairwise, O(n log runs). A row's relevant pairs come as one run per node pair
// {n_p, n_q} (η_q ascending), so merging is cheaper than sorting the whole row. Equal elements are equal in every
// field, so the order is the same as any sort's. `scratch`, `scratchRuns`:
// reused storage.
void mergeRuns(std::vector<Relevant>& items, std::vector<std::size_t>& runs, std::vector<Relevant>& scratch,
               std::vector<std::size_t>& scratchRuns) {
  while (runs.size() > 1) {
    scratch.resize(items.size());
    scratchRuns.clear();
    const auto at = [](auto& v, std::size_t offset) { return v.begin() + static_cast<std::ptrdiff_t>(offset); };
    for (std::size_t r = 0; r < runs.size(); r += 2) {
      const std::size_t middle = r + 1 < runs.size() ? runs[r + 1] : items.size();
      const std::size_t end = r + 2 < runs.size() ? runs[r + 2] : items.size();
      std::merge(at(items, runs[r]), at(items, middle), at(items, middle), at(items, end), at(scratch, runs[r]),
                 blendOrder);
      scratchRuns.push_back(runs[r]);
    }
    items.swap(scratch);
    runs.swap(scratchRuns);
  }
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// η_p for every node (§3.5).
std::vector<std::vector<int>> neighbourhoods(const std::vector<Vec3>& samples, const std::vector<int>& sampleNode,
                                             const Skeleton& skeleton, const ScmOptions& options) {
  const int n = skeleton.nodeCount();
  std::vector<std::vector<int>> eta(static_cast<std::size_t>(n));
  if (options.neighbourhood == Neighbourhood::Knn) {
    const PointIndex index(samples);
    for (int p = 0; p < n; ++p) eta[p] = index.nearestK(skeleton.nodes[p], options.k);
  } else {
    const auto graph = adjacency(skeleton);
    for (std::size_t s = 0; s < sampleNode.size(); ++s) {
      const int v = sampleNode[s];
      eta[v].push_back(static_cast<int>(s));
      for (const auto& [u, length] : graph[v]) eta[u].push_back(static_cast<int>(s));
    }
  }
  return eta;
}

// Eq. 3 on the relevant node pairs [begin, end) of one point pair: the blended dissimilarity D_ij.
template <class Iterator>
double blend(Iterator begin, Iterator end, Blending blending) {
  double maxDistance = 0;
  for (Iterator r = begin; r != end; ++r) maxDistance = std::max(maxDistance, static_cast<double>(r->distance));
  double weighted = 0;
  double weights = 0;
  for (Iterator r = begin; r != end; ++r) {
    double w = 1.0;
    if (blending == Blending::Paper) {
      if (maxDistance > 0) w = std::pow(1.0 - r->distance / maxDistance, 2);
    } else if (maxDistance > 0) {
      // The printed weight gives the farthest relevant pair weight 0, so a point pair with a single relevant
      // pair would get D = 0 (66% of all entries, docs/calibration.md); halving the ratio keeps every
      // relevant pair in the blend, and the weighted mean keeps D on the scale of the node dissimilarities.
      w = std::pow(1.0 - 0.5 * r->distance / maxDistance, 2);
    }
    weighted += w * r->dissimilarity;
    weights += w;
  }
  return blending == Blending::Paper ? weighted : (weights > 0 ? weighted / weights : 0.0);
}

// The nodes whose neighbourhood holds each sample, with multiplicity (η may list a sample twice).
std::vector<std::vector<int>> nodesOfSamples(const std::vector<std::vector<int>>& eta, std::size_t samples) {
  std::vector<std::vector<int>> nodesOf(samples);
  for (int p = 0; p < static_cast<int>(eta.size()); ++p)
    for (int i : eta[p]) nodesOf[i].push_back(p);
  return nodesOf;
}

// The node pairs touching each node as (partner node, dissimilarity), both orientations of every pair: a pair
// {n, n} is listed twice at n, as the enumeration of η_a × η_b over its point pairs visits (i, j) and (j, i).
std::vector<std::vector<std::pair<int, double>>> pairsByNode(const std::vector<std::pair<NodePair, double>>& pairs,
                                                             int nodes) {
  std::vector<std::vector<std::pair<int, double>>> partners(static_cast<std::size_t>(nodes));
  for (const auto& [pair, deviation] : pairs) {
    partners[pair.a].emplace_back(pair.b, deviation);
    partners[pair.b].emplace_back(pair.a, deviation);
  }
  return partners;
}

// The reference path: D_ij for every point pair i < j, evaluated pair by pair into a dense #M by #M matrix
// (NaN: no relevant node pair). Row i gathers, per partner node q, the node pairs {n_p, q} with i ∈ η_p and
// |x_i − n_p|; column j then looks up the nodes whose η holds j. This visits exactly the (node pair, i, j)
// triples the sparse assembly enumerates, with the same float rounding of d̃ and D, so the entries agree.
Eigen::MatrixXd denseDissimilarities(const std::vector<Vec3>& samples, const Skeleton& skeleton,
                                     const std::vector<std::vector<int>>& eta,
                                     const std::vector<std::pair<NodePair, double>>& pairs, Blending blending,
                                     ProgressSink* sink, bool& cancelled) {
  const auto m = static_cast<Eigen::Index>(samples.size());
  const int n = skeleton.nodeCount();
  const std::vector<std::vector<int>> nodesOf = nodesOfSamples(eta, static_cast<std::size_t>(m));
  const std::vector<std::vector<std::pair<int, double>>> partners = pairsByNode(pairs, n);
  Eigen::MatrixXd d = Eigen::MatrixXd::Constant(m, m, std::numeric_limits<double>::quiet_NaN());
  struct Half {
    float distance;  // |x_i − n_p|
    float dissimilarity;
  };
  std::vector<std::vector<Half>> byPartner(static_cast<std::size_t>(n));
  std::vector<int> touched;
  std::vector<Relevant> gamma;
  for (Eigen::Index i = 0; i < m; ++i) {
    for (int q : touched) byPartner[q].clear();
    touched.clear();
    for (int p : nodesOf[i]) {
      const auto di = static_cast<float>((samples[i] - skeleton.nodes[p]).norm());
      for (const auto& [q, deviation] : partners[p]) {
        if (byPartner[q].empty()) touched.push_back(q);
        byPartner[q].push_back({di, static_cast<float>(deviation)});
      }
    }
    for (Eigen::Index j = i + 1; j < m; ++j) {
      gamma.clear();
      for (int q : nodesOf[j]) {
        if (byPartner[q].empty()) continue;
        const auto dj = static_cast<float>((samples[j] - skeleton.nodes[q]).norm());
        for (const Half& h : byPartner[q]) gamma.push_back({0, std::max(h.distance, dj), h.dissimilarity});
      }
      if (gamma.empty()) continue;
      std::sort(gamma.begin(), gamma.end(), blendOrder);
      d(i, j) = d(j, i) = blend(gamma.begin(), gamma.end(), blending);
    }
    if (i % 256 == 0) {
      report(sink, 0.2 + 0.6 * static_cast<double>(i) / static_cast<double>(m), "scm");
      if (isCancelled(sink)) {
        cancelled = true;
        return {};
      }
    }
  }
  return d;
}

// Gaussian kernel C_ij = exp(−(D / (σ·D_max))²); identical dissimilarities everywhere (an exactly symmetric
// skeleton gives D = 0) make every relevant pair fully symmetric.
double kernel(double d, double scale) { return scale > 0 ? std::exp(-std::pow(d / scale, 2)) : 1.0; }

// The reference path's SCM into `result`; `pairs` may be result.nodePairDissimilarity itself.
void denseScm(const std::vector<Vec3>& samples, const Skeleton& skeleton, const std::vector<std::vector<int>>& eta,
              const std::vector<std::pair<NodePair, double>>& pairs, const ScmOptions& options, ProgressSink* sink,
              ScmResult& result) {
  bool cancelled = false;
  Eigen::MatrixXd c = denseDissimilarities(samples, skeleton, eta, pairs, options.blending, sink, cancelled);
  if (cancelled) {
    result.status = Status::Cancelled;
    return;
  }
  const Eigen::Index m = c.rows();
  double maxDissimilarity = 0;
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = 0; i < m; ++i)
      if (!std::isnan(c(i, j))) maxDissimilarity = std::max(maxDissimilarity, std::abs(c(i, j)));
  result.maxDissimilarity = maxDissimilarity;
  const double scale = options.sigma * maxDissimilarity;
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = 0; i < m; ++i) c(i, j) = i == j ? 1.0 : std::isnan(c(i, j)) ? 0.0 : kernel(c(i, j), scale);
  report(sink, 0.9, "scm");
  // Downstream stages take the sparse form; dropping the exact zeros loses nothing.
  result.matrix = c.sparseView(1.0, 0.0);
  result.matrix.makeCompressed();
  std::vector<char> covered(static_cast<std::size_t>(m), 0);
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(result.matrix, j); it; ++it)
      if (it.row() != j) covered[it.row()] = 1, ++result.nonZeros;
  result.coveredSamples = static_cast<int>(std::count(covered.begin(), covered.end(), 1));
  report(sink, 1.0, "scm");
}

/// Refuses an SCM whose visits (Σ |η_p|·|η_q| over the relevant node pairs) exceed kMaxScmVisits, or whose
/// entries may not fit in `memoryLimit`: each entry is held as a row entry while the rows are built (16 bytes) and
/// twice in the symmetric sparse matrix (12 bytes each), and the rows' relevant pairs as they are gathered.
/// `eta` empty: every neighbourhood has `uniformSize` samples (kNN, checked before they are searched).
template <class Pairs>
void checkScmWork(const std::vector<std::vector<int>>& eta, const Pairs& pairs, std::uint64_t samples,
                  const ScmOptions& options, std::uint64_t memoryLimit, std::size_t uniformSize = 0) {
  const auto sizeOf = [&](int node) {
    return static_cast<double>(eta.empty() ? uniformSize : eta[static_cast<std::size_t>(node)].size());
  };
  double visits = 0;
  for (const auto& [pair, deviation] : pairs) {
    (void)deviation;
    visits += sizeOf(pair.a) * sizeOf(pair.b);
  }
  const std::string advice = options.neighbourhood == Neighbourhood::Knn
                                 ? "use a smaller scm.k or the mapped neighbourhood"
                                 : "use fewer samples (sampling.count, scm.max_samples) or a coarser skeleton";
  const std::string what = options.neighbourhood == Neighbourhood::Knn
                               ? "scm.k: a kNN neighbourhood of " + std::to_string(options.k) + " samples"
                               : "the SCM (§3.5): the samples' neighbourhoods";
  if (visits > kMaxScmVisits) {
    char count[32];
    std::snprintf(count, sizeof count, "%.2g", visits);
    throw ParameterError(what + " on " + std::to_string(pairs.size()) + " symmetric node pairs would take " + count +
                         " sample-pair visits to build the SCM, more than the 2e+08 the detection is bounded "
                         "to (docs/cli.md: Limits); " +
                         advice);
  }
  if (memoryLimit == 0) return;
  const double entries = std::min(visits, 0.5 * static_cast<double>(samples) * static_cast<double>(samples));
  const double need = entries * (16 + 2 * 12) + visits / static_cast<double>(std::max<std::uint64_t>(samples, 1)) * 24;
  if (need > static_cast<double>(memoryLimit)) {
    throw ParameterError(what + " on " + std::to_string(pairs.size()) + " symmetric node pairs: the SCM needs about " +
                         formatBytes(static_cast<std::uint64_t>(need)) + " of memory, " + availableText(memoryLimit) +
                         "; " + advice);
  }
}

}  // namespace

ScmResult buildScm(const std::vector<Vec3>& samples, const std::vector<int>& sampleNode, const Skeleton& skeleton,
                   const ElectorResult& electors, const VoteResult& votes, const ScmOptions& options,
                   ProgressSink* sink, std::uint64_t memoryLimit) {
  if (const std::size_t span = scmSpan(samples.size(), options); span < samples.size()) {
    // Beyond the paper (scale, ScmOptions::maxSamples): the SCM of the first maxSamples samples only.
    const auto core = static_cast<std::ptrdiff_t>(span);
    return buildScm(std::vector<Vec3>(samples.begin(), samples.begin() + core),
                    std::vector<int>(sampleNode.begin(), sampleNode.begin() + core), skeleton, electors, votes, options,
                    sink, memoryLimit);
  }
  ScmResult result;
  const auto m = static_cast<std::uint64_t>(samples.size());
  const int n = skeleton.nodeCount();

  // D_{n_p,n_q}: the minimal intrinsic deviation over the electors containing the pair (§3.5).
  std::unordered_map<std::uint64_t, double> electorDeviation;
  for (const Elector& elector : electors.electors) {
    for (const NodePair& pair : elector.pairs) {
      const std::uint64_t key = static_cast<std::uint64_t>(pair.a) * n + pair.b;
      auto [it, inserted] = electorDeviation.emplace(key, elector.deviation);
      if (!inserted) it->second = std::min(it->second, elector.deviation);
    }
  }
  std::vector<std::pair<NodePair, double>>& pairs = result.nodePairDissimilarity;
  if (options.pairSource == ScmPairSource::Electors) {
    for (const auto& [key, deviation] : electorDeviation) {
      pairs.push_back({{static_cast<int>(key / n), static_cast<int>(key % n)}, deviation});
    }
    std::sort(pairs.begin(), pairs.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  } else {
    for (const VotedPair& voted : votes.symmetricPairs) {
      const auto it = electorDeviation.find(static_cast<std::uint64_t>(voted.pair.a) * n + voted.pair.b);
      // A voted pair got its votes from electors, so it is in one; guard anyway.
      if (it != electorDeviation.end()) pairs.push_back({voted.pair, it->second});
    }
  }
  if (options.axisPairs && !votes.axisNodes.empty()) {
    // An axis pair {n, n} is in no elector; it takes the median dissimilarity of the symmetric pairs, so it
    // is neither the most nor the least trusted correspondence.
    std::vector<double> values;
    for (const auto& [pair, deviation] : pairs) values.push_back(deviation);
    const double axisDeviation = median(values);
    for (int v : votes.axisNodes) pairs.push_back({{v, v}, axisDeviation});
  }

  const bool knn = options.neighbourhood == Neighbourhood::Knn;
  if (knn) {
    // Its neighbourhoods have min(k, M) samples each, known before they are searched and stored (nodes × k ints).
    const std::size_t size = std::min<std::size_t>(static_cast<std::size_t>(std::max(options.k, 0)), m);
    checkScmWork(std::vector<std::vector<int>>(), pairs, m, options, memoryLimit, size);
  }
  auto eta = neighbourhoods(samples, sampleNode, skeleton, options);
  if (!knn) checkScmWork(eta, pairs, m, options, memoryLimit);  // the mapped ones' sizes are known only now
  report(sink, 0.2, "scm");
  if (isCancelled(sink)) {
    result.status = Status::Cancelled;
    return result;
  }

  if (options.dense) {
    denseScm(samples, skeleton, eta, pairs, options, sink, result);
    return result;
  }

  // Relevant node pairs Γ_ij of every point pair i < j (§3.5), with d̃ (the larger of the two point-to-node
  // distances), gathered row by row in parallel: row i visits the nodes p whose η holds x_i, the pairs {n_p, n_q}
  // touching them and the samples j > i of η_q, so each (node pair, i, j) of η_a × η_b is visited once, in row
  // min(i, j). Then Eq. 3 per point pair on the row's relevant pairs sorted by blendOrder (no array of all
  // relevant pairs, which a counting and a filling pass in one thread had to build first).
  // η sorted (the kNN neighbourhoods come by distance), so that row i starts η_q past i; the order of a row's
  // relevant pairs is blendOrder's anyway.
  for (auto& members : eta) std::sort(members.begin(), members.end());
  const std::vector<std::vector<int>> nodesOf = nodesOfSamples(eta, m);
  const std::vector<std::vector<std::pair<int, double>>> partners = pairsByNode(pairs, n);
  struct Entry {
    int j;
    double value;  // D_ij, then C_ij
  };
  std::vector<std::vector<Entry>> upper(m);
  const auto rows = static_cast<std::int64_t>(m);
  // In blocks of rows, with progress and cancellation between them.
  constexpr std::int64_t kRowBlock = 2048;
  for (std::int64_t block = 0; block < rows; block += kRowBlock) {
    const std::int64_t blockEnd = std::min(rows, block + kRowBlock);
    ParallelFailure failure;
#pragma omp parallel if (m > 500)
    {
      std::vector<Relevant> gamma, merged;
      std::vector<std::size_t> runs, mergedRuns;
#pragma omp for schedule(dynamic, 32)
      for (std::int64_t i = block; i < blockEnd; ++i) {
        failure.run([&] {
          gamma.clear();
          runs.clear();
          for (const int p : nodesOf[i]) {
            const double di = (samples[i] - skeleton.nodes[p]).norm();
            for (const auto& [q, deviation] : partners[p]) {
              const Vec3& nq = skeleton.nodes[q];
              const std::vector<int>& members = eta[q];
              runs.push_back(gamma.size());
              for (auto j = std::upper_bound(members.begin(), members.end(), i); j != members.end(); ++j)
                gamma.push_back(
                    {*j, static_cast<float>(std::max(di, (samples[*j] - nq).norm())), static_cast<float>(deviation)});
            }
          }
          mergeRuns(gamma, runs, merged, mergedRuns);
          std::size_t distinct = 0;
          for (auto r = gamma.begin(); r != gamma.end(); ++r)
            distinct += (r == gamma.begin() || r->j != (r - 1)->j) ? 1 : 0;
          upper[i].reserve(distinct);
          for (auto begin = gamma.begin(); begin != gamma.end();) {
            auto end = begin;
            while (end != gamma.end() && end->j == begin->j) ++end;
            upper[i].push_back({begin->j, blend(begin, end, options.blending)});
            begin = end;
          }
        });
      }
    }
    failure.rethrow();
    report(sink, 0.2 + 0.6 * static_cast<double>(blockEnd) / static_cast<double>(rows), "scm");
    if (isCancelled(sink)) {
      result.status = Status::Cancelled;
      return result;
    }
  }

  double maxDissimilarity = 0;
  for (const auto& row : upper)
    for (const Entry& e : row) maxDissimilarity = std::max(maxDissimilarity, std::abs(e.value));
  result.maxDissimilarity = maxDissimilarity;
  const double scale = options.sigma * maxDissimilarity;
#pragma omp parallel for schedule(dynamic, 64) if (m > 4000)
  for (std::int64_t i = 0; i < rows; ++i) {
    auto& row = upper[i];
    for (Entry& e : row) e.value = kernel(e.value, scale);
    // Underflow: as dissimilar as a pair with no relevant node pair.
    std::erase_if(row, [](const Entry& e) { return e.value <= 0; });
  }

  // The symmetric matrix in compressed columns, written directly: column i holds the rows k < i (from the rows
  // before it, in ascending order as they are visited), then the diagonal, then its own row's entries j > i.
  std::vector<Eigen::Index> columnSize(m, 1);
  std::vector<char> covered(m, 0);
  std::size_t offDiagonal = 0;
  for (std::uint64_t i = 0; i < m; ++i) {
    columnSize[i] += static_cast<Eigen::Index>(upper[i].size());
    for (const Entry& e : upper[i]) ++columnSize[e.j], covered[e.j] = 1;
    if (!upper[i].empty()) covered[i] = 1;
    offDiagonal += 2 * upper[i].size();
  }
  auto& matrix = result.matrix;
  matrix.resize(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  matrix.resizeNonZeros(static_cast<Eigen::Index>(offDiagonal + m));
  auto* outer = matrix.outerIndexPtr();
  auto* inner = matrix.innerIndexPtr();
  auto* values = matrix.valuePtr();
  zeroInParallel(inner, sizeof(*inner) * (offDiagonal + m));  // first touches in parallel: the fill below scatters
  zeroInParallel(values, sizeof(*values) * (offDiagonal + m));
  outer[0] = 0;
  for (std::uint64_t i = 0; i < m; ++i) outer[i + 1] = outer[i] + static_cast<int>(columnSize[i]);
  std::vector<int> next(outer, outer + m);
  for (std::uint64_t i = 0; i < m; ++i) {
    const int column = static_cast<int>(i);
    inner[next[i]] = column, values[next[i]++] = 1.0;
    for (const Entry& e : upper[i]) {
      inner[next[i]] = e.j, values[next[i]++] = e.value;
      inner[next[e.j]] = column, values[next[e.j]++] = e.value;
    }
    std::vector<Entry>().swap(upper[i]);
  }
  result.nonZeros = offDiagonal;
  result.coveredSamples = static_cast<int>(std::count(covered.begin(), covered.end(), 1));
  report(sink, 1.0, "scm");
  return result;
}

}  // namespace symskel::core
