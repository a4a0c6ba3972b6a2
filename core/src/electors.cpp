#include "symskel/core/electors.h"
#include "symskel/core/parallel.h"

#include "symskel/core/error.h"
#include "symskel/core/memory.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <set>
#include <string>

namespace symskel::core {

PairList allNodePairs(int nodeCount) {
  PairList pairs;
  if (nodeCount < 2) return pairs;
  pairs.reserve(static_cast<std::size_t>(nodeCount) * (nodeCount - 1) / 2);
  for (int i = 0; i < nodeCount; ++i) {
    for (int j = i + 1; j < nodeCount; ++j) pairs.push_back({i, j});
  }
  return pairs;
}

PairList similarityFilter(const PairList& pairs, const NodeFeatures& features, const SimilarityOptions& options) {
  if (!options.enabled) return pairs;
  const double limit = options.threshold * features.sdfMax;
  PairList kept;
  for (const NodePair& pair : pairs) {
    if (std::abs(features.sdf[pair.a] - features.sdf[pair.b]) < limit) kept.push_back(pair);
  }
  return kept;
}

PairList branchFilter(const PairList& pairs, const SkeletonTopology& topology, const BranchOptions& options) {
  if (!options.enabled) return pairs;
  PairList kept;
  for (const NodePair& pair : pairs) {
    if (!shareBranch(topology, pair.a, pair.b)) kept.push_back(pair);
  }
  return kept;
}

PairList profileFilter(const PairList& pairs, const NodeFeatures& features, const ProfileOptions& options) {
  if (!options.enabled) return pairs;
  const double limit = options.threshold * features.maxProfileDifference;
  PairList kept;
  for (const NodePair& pair : pairs) {
    if ((features.profiles.row(pair.a) - features.profiles.row(pair.b)).norm() < limit) kept.push_back(pair);
  }
  return kept;
}

bool supportsEachOther(const Eigen::MatrixXd& geodesics, NodePair pq, NodePair st, double epsilon) {
  // Eq. 1: d_S(p,s) = d_S(q,t) and d_S(p,t) = d_S(q,s). Swapping s and t swaps the two equalities, so the
  // test does not depend on the orientation of {s,t}.
  return std::abs(geodesics(pq.a, st.a) - geodesics(pq.b, st.b)) <= epsilon &&
         std::abs(geodesics(pq.a, st.b) - geodesics(pq.b, st.a)) <= epsilon;
}

double pairDistance(const Eigen::MatrixXd& geodesics, NodePair pq, NodePair st, DeviationForm form) {
  const double first = geodesics(pq.a, st.a) - geodesics(pq.b, st.b);
  const double second = geodesics(pq.a, st.b) - geodesics(pq.b, st.a);
  if (form == DeviationForm::Signed) return std::max(first, second);  // as printed below Eq. 2
  return std::max(std::abs(first), std::abs(second));
}

namespace {

// Eq. 2: the mean pair distance over all C(N_E, 2) pairs of node pairs of the elector. Electors of
// thousands of pairs (support counted over all C(N,2) pairs) would cost N_E²/2 terms each; beyond
// kExactTerms the mean is estimated from evenly spaced rows of the (symmetric) table of pair distances, each
// row whole: about kExactTerms terms, the same for the same elector, read in order and without a random draw.
constexpr std::size_t kExactTerms = 200000;

// Σ_j pairDistance(pairs[i], pairs[j]) over j in [from, to), j ≠ i, read from the columns of p and q (the matrix is
// symmetric) as the support test does.
double rowSum(const Eigen::MatrixXd& geodesics, const std::vector<NodePair>& pairs, std::size_t i, std::size_t from,
              std::size_t to, DeviationForm form) {
  const double* fromP = geodesics.col(pairs[i].a).data();
  const double* fromQ = geodesics.col(pairs[i].b).data();
  double sum = 0;
  for (std::size_t j = from; j < to; ++j) {
    if (j == i) continue;
    const NodePair st = pairs[j];
    const double first = fromP[st.a] - fromQ[st.b];
    const double second = fromP[st.b] - fromQ[st.a];
    sum += form == DeviationForm::Signed ? std::max(first, second) : std::max(std::abs(first), std::abs(second));
  }
  return sum;
}

/// The pair distances intrinsicDeviation reads for an elector of `n` pairs: all C(n, 2), or whole rows of n − 1.
double deviationTerms(std::size_t n) {
  if (n < 2) return 0;
  const std::size_t terms = n * (n - 1) / 2;
  if (terms <= kExactTerms) return static_cast<double>(terms);
  const std::size_t rows = (kExactTerms + n - 2) / (n - 1);
  return static_cast<double>(rows) * static_cast<double>(n - 1);
}

double intrinsicDeviation(const Eigen::MatrixXd& geodesics, const std::vector<NodePair>& pairs, DeviationForm form) {
  const std::size_t n = pairs.size();
  if (n < 2) return 0.0;
  const std::size_t terms = n * (n - 1) / 2;
  double sum = 0;
  if (terms <= kExactTerms) {
    for (std::size_t i = 0; i + 1 < n; ++i) sum += rowSum(geodesics, pairs, i, i + 1, n, form);
    return sum / static_cast<double>(terms);
  }
  const std::size_t rows = (kExactTerms + n - 2) / (n - 1);  // < n, as terms > kExactTerms
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t i = (2 * r + 1) * n / (2 * rows);  // the middle of the r-th of `rows` equal stretches
    sum += rowSum(geodesics, pairs, i, 0, n, form);
  }
  return sum / static_cast<double>(rows * (n - 1));
}

// The node pairs st (s < t, in allNodePairs' order) other than pq that support pq (Eq. 1): |d(p,s) − d(q,t)| ≤ ε
// and |d(p,t) − d(q,s)| ≤ ε, from the columns d(p,·) and d(q,·). For each s only the t whose d(q,t) lies within ε
// of d(p,s) can pass, found by bisection in the nodes sorted by d(q,·): the same list as testing all C(N,2) pairs,
// in N log N plus the window sizes instead of N²/2 (a skeleton of hundreds of nodes has narrow windows).
void supportersAmongAllPairs(const double* fromP, const double* fromQ, int n, double epsilon, NodePair pq,
                             std::vector<NodePair>& list) {
  const auto test = [&](int s, int t) {
    return std::abs(fromP[s] - fromQ[t]) <= epsilon && std::abs(fromP[t] - fromQ[s]) <= epsilon;
  };
  bool finite = true;
  for (int i = 0; i < n && finite; ++i) finite = std::isfinite(fromP[i]) && std::isfinite(fromQ[i]);
  if (!finite) {  // no order to bisect in: every pair tested
    for (int s = 0; s < n; ++s) {
      for (int t = s + 1; t < n; ++t) {
        if (NodePair{s, t} != pq && test(s, t)) list.push_back({s, t});
      }
    }
    return;
  }
  std::vector<int> byQ(static_cast<std::size_t>(n));
  std::iota(byQ.begin(), byQ.end(), 0);
  std::sort(byQ.begin(), byQ.end(), [&](int x, int y) { return fromQ[x] < fromQ[y]; });
  std::vector<double> sortedQ(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) sortedQ[static_cast<std::size_t>(k)] = fromQ[byQ[static_cast<std::size_t>(k)]];
  std::vector<int> partners;
  for (int s = 0; s + 1 < n; ++s) {
    // The window is widened by far more than a rounding of the subtraction; `test` decides exactly.
    const double slack = 1e-9 * (std::abs(fromP[s]) + epsilon) + 1e-300;
    const auto first = std::lower_bound(sortedQ.begin(), sortedQ.end(), fromP[s] - epsilon - slack);
    const auto last = std::upper_bound(first, sortedQ.end(), fromP[s] + epsilon + slack);
    partners.clear();
    for (auto k = first; k != last; ++k) {
      const int t = byQ[static_cast<std::size_t>(k - sortedQ.begin())];
      if (t > s && NodePair{s, t} != pq && test(s, t)) partners.push_back(t);
    }
    std::sort(partners.begin(), partners.end());
    for (const int t : partners) list.push_back({s, t});
  }
}

/// A large count for a message: "356357", "1.3e+11".
std::string formatCount(double value) {
  char text[32];
  std::snprintf(text, sizeof text, value < 1e7 ? "%.0f" : "%.2g", value);
  return text;
}

[[noreturn]] void throwDeviationBound(double terms, bool atLeast) {
  // `atLeast`: counted so far, the lists not all built; the count is then just past the bound.
  const std::string count =
      atLeast ? "more than " + formatCount(kMaxDeviationTerms) + " pair distances, the most"
              : formatCount(terms) + " pair distances, more than the " + formatCount(kMaxDeviationTerms);
  throw InputError("Symmetry-Support filter (§3.3.4): the intrinsic deviations (Eq. 2) of the electors would take " +
                   count +
                   " the detection is bounded to (docs/cli.md: Limits): nearly every candidate pair supports every "
                   "other (a skeleton of many interchangeable branches); use a skeleton of the shape's limbs or a "
                   "larger support.fraction");
}

}  // namespace

ElectorResult selectElectors(const PairList& candidates, const Eigen::MatrixXd& geodesics, double spacing,
                             const SupportOptions& options, ProgressSink* sink, std::uint64_t memoryLimit) {
  ElectorResult result;
  const int n = static_cast<int>(geodesics.rows());
  const double allPairs = 0.5 * n * (n - 1.0);
  result.epsilon = options.tolerance * spacing;
  result.supportThreshold = options.fraction * allPairs;

  const std::size_t count = candidates.size();
  const double domainSize = options.domain == SupportDomain::AllPairs ? allPairs : static_cast<double>(count);
  if (static_cast<double>(count) * domainSize > kMaxSupportTests) {
    throw InputError("Symmetry-Support filter (§3.3.4): " + std::to_string(count) + " candidate pairs, each tested " +
                     "against " + formatCount(domainSize) + " node pairs, are " +
                     formatCount(static_cast<double>(count) * domainSize) + " tests, more than the " +
                     formatCount(kMaxSupportTests) +
                     " the detection is bounded to (docs/cli.md: Limits): the skeleton (" + std::to_string(n) +
                     " nodes after refinement) has many interchangeable branches or is much finer "
                     "than the shape; use a skeleton of the shape's limbs, a larger refine.spacing or stricter "
                     "similarity.threshold / profile.threshold");
  }
  std::vector<std::vector<NodePair>> supporters(count);
  std::vector<char> passes(count, 0);
  // The supporter lists are the filter's only large arrays (up to C(N,2) entries per candidate); they are counted
  // as they grow, so that the limit stops the filter before the memory runs out.
  const std::uint64_t maxEntries = memoryLimit == 0 ? std::numeric_limits<std::uint64_t>::max()
                                                    : memoryLimit / (2 * sizeof(NodePair));  // list + growth slack
  std::atomic<std::uint64_t> entries{0};
  std::atomic<bool> overLimit{false};
  // The electors' deviation terms (Eq. 2, counted below) as the lists come: a skeleton beyond that bound is
  // refused as soon as it is, not after every list was built (a 14 kB star of 300 arms: 10 s and 3 GB first).
  std::atomic<std::uint64_t> termsSoFar{0};
  std::atomic<bool> overTerms{false};
  const auto termsOf = [](std::size_t supporterCount) { return deviationTerms(supporterCount + 1); };
  // `newEntries` list entries kept, and a passing list of `supporterCount` supporters (0: none).
  const auto countPassing = [&](std::uint64_t newEntries, std::size_t supporterCount) {
    if (entries.fetch_add(newEntries, std::memory_order_relaxed) + newEntries > maxEntries) {
      overLimit.store(true, std::memory_order_relaxed);
    }
    if (supporterCount == 0) return;
    const auto terms = static_cast<std::uint64_t>(termsOf(supporterCount));
    if (static_cast<double>(termsSoFar.fetch_add(terms, std::memory_order_relaxed) + terms) > kMaxDeviationTerms) {
      overTerms.store(true, std::memory_order_relaxed);
    }
  };
  const bool survivorsDomain = options.domain == SupportDomain::Survivors;
  std::vector<std::vector<int>> later(survivorsDomain ? count : 0);  // the supporters after each candidate

  // Candidates are processed in chunks so that progress and cancellation are checked from this thread.
  const std::size_t chunk = std::max<std::size_t>(64, count / 40);
  for (std::size_t begin = 0; begin < count; begin += chunk) {
    const std::size_t end = std::min(count, begin + chunk);
    ParallelFailure failure;  // std::bad_alloc of a growing list: rethrown after the loop, not an abort
#pragma omp parallel for schedule(dynamic, 4)
    for (long long c = static_cast<long long>(begin); c < static_cast<long long>(end); ++c) {
      if (overLimit.load(std::memory_order_relaxed) || overTerms.load(std::memory_order_relaxed)) continue;
      failure.run([&] {
        const NodePair pq = candidates[c];
        auto& list = supporters[c];
        // supportsEachOther on the columns of p and q: the matrix is symmetric (geodesicDistances), so
        // d_S(p, s) = column p at row s, and the two columns stay in the cache while st runs over the domain
        // (rows of p and q, N doubles apart a step, made the star skeletons' tests 5-10 times slower).
        const double* fromP = geodesics.col(pq.a).data();
        const double* fromQ = geodesics.col(pq.b).data();
        const double epsilon = result.epsilon;
        if (!survivorsDomain) {
          supportersAmongAllPairs(fromP, fromQ, n, epsilon, pq, list);
          passes[c] = !options.enabled || static_cast<double>(list.size()) > result.supportThreshold;
          if (!passes[c]) std::vector<NodePair>().swap(list);  // a failed candidate's list is not needed again
          if (passes[c]) countPassing(list.size(), list.size());
          return;
        }
        // Support is symmetric (Eq. 1 with pq and st exchanged is the same two tests, the matrix being exactly
        // symmetric), so each candidate tests only the ones after it; the lists are assembled below.
        auto& after = later[c];
        for (std::size_t c2 = static_cast<std::size_t>(c) + 1; c2 < count; ++c2) {
          const NodePair st = candidates[c2];
          if (st == pq) continue;
          if (std::abs(fromP[st.a] - fromQ[st.b]) <= epsilon && std::abs(fromP[st.b] - fromQ[st.a]) <= epsilon) {
            after.push_back(static_cast<int>(c2));
          }
        }
        // Each found pair is an entry of two lists; a list already above the threshold passes, and its deviation
        // terms are at least those of its present length.
        const bool surelyPasses = static_cast<double>(after.size()) > result.supportThreshold;
        countPassing(2 * after.size(), surelyPasses ? after.size() : 0);
      });
    }
    failure.rethrow();
    if (overLimit.load()) {
      throw InputError("Symmetry-Support filter (§3.3.4): the supporting pairs of " + std::to_string(count) +
                       " candidate pairs need more than " + formatBytes(memoryLimit) +
                       " of memory (the memory limit of this process); the skeleton's nodes are denser than its "
                       "spacing h "
                       "(refine.spacing, refine.decimate) or the filters before it pass too many pairs");
    }
    if (overTerms.load()) throwDeviationBound(static_cast<double>(termsSoFar.load()), true);
    report(sink, static_cast<double>(end) / std::max<std::size_t>(count, 1) * 0.7, "electors");
    if (isCancelled(sink)) {
      result.status = Status::Cancelled;
      return result;
    }
  }

  if (survivorsDomain) {
    // A candidate's supporters in the order of `candidates`: those before it (it is in their `later`), then its
    // own `later`.
    std::vector<std::size_t> before(count, 0);
    for (const std::vector<int>& after : later) {
      for (const int c2 : after) ++before[static_cast<std::size_t>(c2)];
    }
    for (std::size_t c = 0; c < count; ++c) {
      passes[c] = !options.enabled || static_cast<double>(before[c] + later[c].size()) > result.supportThreshold;
      if (passes[c]) supporters[c].reserve(before[c] + later[c].size());
    }
    for (std::size_t c = 0; c < count; ++c) {
      for (const int c2 : later[c]) {
        if (passes[static_cast<std::size_t>(c2)]) supporters[static_cast<std::size_t>(c2)].push_back(candidates[c]);
      }
    }
    for (std::size_t c = 0; c < count; ++c) {
      if (passes[c]) {
        for (const int c2 : later[c]) supporters[c].push_back(candidates[static_cast<std::size_t>(c2)]);
      }
      std::vector<int>().swap(later[c]);
    }
  }
  double terms = 0;
  for (std::size_t c = 0; c < count; ++c) {
    if (passes[c]) terms += termsOf(supporters[c].size());
  }
  if (terms > kMaxDeviationTerms) throwDeviationBound(terms, false);
  for (std::size_t c = 0; c < count; ++c) {
    if (!passes[c]) continue;
    result.survivors.push_back(candidates[c]);
    Elector elector;
    elector.seed = candidates[c];
    elector.pairs.reserve(supporters[c].size() + 1);
    elector.pairs.push_back(candidates[c]);
    elector.pairs.insert(elector.pairs.end(), supporters[c].begin(), supporters[c].end());
    std::vector<NodePair>().swap(supporters[c]);
    result.electors.push_back(std::move(elector));
  }
  std::set<NodePair> distinct;
  for (const Elector& elector : result.electors) distinct.insert(elector.pairs.begin(), elector.pairs.end());
  result.distinctPairs = distinct.size();
  ParallelFailure failure;
#pragma omp parallel for schedule(dynamic, 4)
  for (long long e = 0; e < static_cast<long long>(result.electors.size()); ++e) {
    failure.run([&] {
      Elector& elector = result.electors[e];
      elector.deviation = intrinsicDeviation(geodesics, elector.pairs, options.deviation);
    });
  }
  failure.rethrow();
  report(sink, 1.0, "electors");
  return result;
}

}  // namespace symskel::core
