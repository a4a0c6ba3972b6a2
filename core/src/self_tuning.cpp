// Zelnik-Manor & Perona's self-tuning spectral clustering as the spectral stage uses it (§3.6 [25]): the affinity
// on the SFE among SCM neighbours and the rotation that aligns its leading eigenvectors with the axes, whose
// quality chooses the cluster count (spectral.cpp).
#include "spectral_internal.h"

#include "symskel/core/parallel.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <vector>

namespace symskel::core::spectral_detail {

namespace {}  // namespace

// ZP's affinity on the SFE (`points`, one row per covered sample). Candidate neighbours of i are its SCM
// neighbours, of which the `neighbours` nearest in SFE space are kept (symmetrised); σ_i is the SFE distance to
// the localScale-th of them and A_ij = exp(−d_ij² / (σ_i σ_j)). Returns L = D^-1/2 A D^-1/2.
// Why SCM neighbours and not the kNN of the SFE points: within a cluster the SFE varies only at a scale that
// λ^t has made tiny and that is nearly one-dimensional; the scale-invariant kNN graph resolves it as a chain,
// whose spectrum has many eigenvalues near 1, and both count criteria then over-count (block SCMs of the
// tests: eigengap 8–12 instead of 3–5, self-tuning 6 instead of 3). The SCM says which samples can share an
// orbit at all; its graph inside a cluster is as well connected as the SCM itself.
SparseMatrix selfTuningAffinity(const SubMatrix& scm, const RowMatrix& points, int neighbours, int localScale) {
  const Index n = points.rows();
  std::vector<std::vector<std::pair<double, Index>>> near(static_cast<std::size_t>(n));
  Eigen::VectorXd sigma = Eigen::VectorXd::Zero(n);
  // The candidates of a row in one scratch list per thread; a row keeps only its nearest (as lists reserved
  // at the SCM row's length, the candidates were 2.8 MB of new memory at 2,000 samples of the bundled elephant).
  ParallelFailure failure;
#pragma omp parallel if (n > 500)
  {
    std::vector<std::pair<double, Index>> candidates;
#pragma omp for schedule(dynamic, 64)
    for (Index i = 0; i < n; ++i) {
      failure.run([&] {
        candidates.clear();
        scm.forEachIn(i, [&](Index row, double value) {
          if (row != i && value != 0) candidates.emplace_back((points.row(i) - points.row(row)).squaredNorm(), row);
        });
        const auto kept = static_cast<std::ptrdiff_t>(std::min<std::size_t>(candidates.size(), neighbours));
        std::partial_sort(candidates.begin(), candidates.begin() + kept, candidates.end());
        near[i].assign(candidates.begin(), candidates.begin() + kept);
        if (kept > 0) sigma[i] = std::sqrt(near[i][std::min<std::ptrdiff_t>(kept, localScale) - 1].first);
      });
    }
  }
  failure.rethrow();
  // Resolution: SFE distances below 1e-3 of the embedding's RMS extent are not resolved. Without this floor a
  // cluster whose samples coincide to 1e-9 (λ^t of its inner eigenvalues) has σ ≈ 1e-9, and any sample slightly
  // off it (e.g. one with an SCM entry into another cluster) loses every affinity and becomes its own cluster.
  const double extent = std::sqrt((points.rowwise() - points.colwise().mean()).squaredNorm() / static_cast<double>(n));
  sigma = sigma.cwiseMax(extent > 0 ? 1e-3 * extent : 1.0);

  // The symmetrised graph (i, j where j is among i's kept neighbours or i among j's) in compressed columns,
  // written in place: each column's candidates (A_ij from i's list and from j's, the same value: d_ij and
  // σ_i σ_j are symmetric), sorted by row in parallel, repeats and underflowed weights dropped, then the columns
  // packed. Through triplets and setFromTriplets the graph was copied three times.
  std::vector<int> start(static_cast<std::size_t>(n) + 1, 0);
  for (Index i = 0; i < n; ++i) {
    start[i + 1] += static_cast<int>(near[i].size());
    for (const auto& entry : near[i]) ++start[entry.second + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  SparseMatrix affinity(n, n);
  affinity.resizeNonZeros(start[n]);
  int* outer = affinity.outerIndexPtr();
  int* inner = affinity.innerIndexPtr();
  double* values = affinity.valuePtr();
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (Index i = 0; i < n; ++i) {
    for (const auto& [squared, j] : near[i]) {
      const double w = std::exp(-squared / (sigma[i] * sigma[j]));
      inner[fill[i]] = static_cast<int>(j), values[fill[i]++] = w;
      inner[fill[j]] = static_cast<int>(i), values[fill[j]++] = w;
    }
  }
  std::vector<int> kept(static_cast<std::size_t>(n), 0);
  ParallelFailure columnFailure;
#pragma omp parallel if (n > 500)
  {
    std::vector<std::pair<int, double>> column;
#pragma omp for schedule(dynamic, 64)
    for (Index j = 0; j < n; ++j) {
      columnFailure.run([&] {
        column.clear();
        for (int k = start[j]; k < start[j + 1]; ++k)
          if (!(values[k] <= 0)) column.emplace_back(inner[k], values[k]);
        // A repeated row keeps its largest weight (setFromTriplets' max; both sides give the same one today).
        std::sort(column.begin(), column.end(), [](const auto& x, const auto& y) {
          return x.first != y.first ? x.first < y.first : x.second > y.second;
        });
        column.erase(
            std::unique(column.begin(), column.end(), [](const auto& x, const auto& y) { return x.first == y.first; }),
            column.end());
        int k = start[j];
        for (const auto& [row, w] : column) inner[k] = row, values[k++] = w;
        kept[j] = k - start[j];
      });
    }
  }
  columnFailure.rethrow();
  int next = 0;
  for (Index j = 0; j < n; ++j) {
    outer[j] = next;
    if (next != start[j]) {  // columns only move towards the front
      std::copy_n(inner + start[j], kept[j], inner + next);
      std::copy_n(values + start[j], kept[j], values + next);
    }
    next += kept[j];
  }
  outer[n] = next;
  affinity.resizeNonZeros(next);  // keeps the capacity of the candidates: no copy
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(n);
  for (Index j = 0; j < n; ++j)
    for (SparseMatrix::InnerIterator it(affinity, j); it; ++it) scale[it.row()] += it.value();
  for (Index i = 0; i < n; ++i) scale[i] = scale[i] > 0 ? 1.0 / std::sqrt(scale[i]) : 0.0;
  for (Index j = 0; j < n; ++j)
    for (SparseMatrix::InnerIterator it(affinity, j); it; ++it) it.valueRef() *= scale[it.row()] * scale[j];
  return affinity;
}

// ZP's alignment cost J = Σ_i Σ_j Z_ij² / M_i², M_i = max_j |Z_ij|, i.e. Σ_i |Z_i|² / max_j Z_ij² (the row norm
// is rotation invariant), minimised over rotations of the columns; quality = 1 − (J/rows − 1)/c. Rows that are
// zero (no weight in these eigenvectors, e.g. a component none of them covers) carry no cost and are skipped.
Alignment alignRotation(RowMatrix z) {
  const Index n = z.rows();
  const Index c = z.cols();
  if (c <= 1 || n == 0) return {1.0, std::move(z)};
  const Eigen::VectorXd norm = z.rowwise().squaredNorm();
  const double threshold = 1e-24 * norm.maxCoeff();
  std::vector<Index> rows;
  for (Index i = 0; i < n; ++i)
    if (norm[i] > threshold) rows.push_back(i);
  if (rows.empty()) return {1.0, std::move(z)};
  const auto cost = [&] {
    double sum = 0;
    for (const Index i : rows) sum += norm[i] / z.row(i).cwiseAbs2().maxCoeff();
    return sum;
  };

  // Per pair (a, b) only rows where column a or b can hold the row maximum depend on the angle.
  struct Row {
    double za, zb, others, norm;
  };
  std::vector<Row> active;
  const auto pairCost = [&](double angle) {
    const double cs = std::cos(angle), sn = std::sin(angle);
    double sum = 0;
    for (const Row& r : active) {
      const double u = cs * r.za - sn * r.zb, v = sn * r.za + cs * r.zb;
      sum += r.norm / std::max({r.others, u * u, v * v});
    }
    return sum;
  };
  constexpr int kGrid = 8;
  constexpr int kGolden = 12;
  const double quarter = std::numbers::pi / 4;  // the cost has period π/2 in the angle
  const double spacing = 2 * quarter / kGrid;

  // Per row its three largest squared entries (and their columns): the largest outside columns a and b is
  // then read off in O(1) instead of a scan of the row per pair (measured: the scans were most of the cost).
  // Kept exact: after a rotation of (a, b), a row whose top three held a or b is rescanned.
  struct Top {
    std::array<double, 3> value{};
    std::array<Index, 3> column{-1, -1, -1};
    void offer(double v, Index j) {
      if (v > value[0]) {
        value = {v, value[0], value[1]}, column = {j, column[0], column[1]};
      } else if (v > value[1]) {
        value[2] = value[1], column[2] = column[1], value[1] = v, column[1] = j;
      } else if (v > value[2]) {
        value[2] = v, column[2] = j;
      }
    }
    [[nodiscard]] double without(Index a, Index b) const {
      for (int k = 0; k < 3; ++k)
        if (column[k] != a && column[k] != b) return value[k];
      return 0;
    }
    [[nodiscard]] bool holds(Index j) const { return column[0] == j || column[1] == j || column[2] == j; }
  };
  std::vector<Top> top(static_cast<std::size_t>(n));
  const auto rescan = [&](Index i) {
    top[i] = Top{};
    for (Index j = 0; j < c; ++j) top[i].offer(z(i, j) * z(i, j), j);
  };
  for (const Index i : rows) rescan(i);

  // A row counts for the pair (a, b) only if z_ia² + z_ib² exceeds its largest square outside a and b, so only
  // if z_ia² or z_ib² is at least half its largest square (if neither column holds the maximum, that maximum is
  // the one to exceed). Per column a bitmap of the rows where it is: a pair visits the rows of two bitmaps, in
  // increasing order as before, instead of every row (the scan was most of the cost at 40 and more columns).
  const Index words = (n + 63) / 64;
  std::vector<std::uint64_t> half(static_cast<std::size_t>(c * words), 0);
  const auto setHalf = [&](Index i, Index j) {
    const std::uint64_t bit = std::uint64_t{1} << (i % 64);
    std::uint64_t& word = half[static_cast<std::size_t>(j * words + i / 64)];
    word = z(i, j) * z(i, j) >= 0.5 * top[i].value[0] ? word | bit : word & ~bit;
  };
  for (const Index i : rows)
    for (Index j = 0; j < c; ++j) setHalf(i, j);

  double total = cost();
  for (int sweep = 0; sweep < 100; ++sweep) {
    const double before = total;
    for (Index a = 0; a + 1 < c; ++a) {
      for (Index b = a + 1; b < c; ++b) {
        active.clear();
        const std::uint64_t* wordsA = &half[static_cast<std::size_t>(a * words)];
        const std::uint64_t* wordsB = &half[static_cast<std::size_t>(b * words)];
        for (Index w = 0; w < words; ++w) {
          for (std::uint64_t m = wordsA[w] | wordsB[w]; m != 0; m &= m - 1) {
            const Index i = w * 64 + std::countr_zero(m);
            const double others = top[i].without(a, b);
            const double za = z(i, a), zb = z(i, b);
            if (za * za + zb * zb > others) active.push_back({za, zb, others, norm[i]});
          }
        }
        if (active.empty()) continue;
        const double start = pairCost(0);
        double bestAngle = 0, best = start;
        for (int g = 0; g < kGrid; ++g) {
          const double angle = -quarter + g * spacing;
          const double value = pairCost(angle);
          if (value < best) best = value, bestAngle = angle;
        }
        const double ratio = (std::sqrt(5.0) - 1) / 2;
        double lo = bestAngle - spacing, hi = bestAngle + spacing;
        double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
        double f1 = pairCost(x1), f2 = pairCost(x2);
        for (int it = 0; it < kGolden; ++it) {
          if (f1 < f2) {
            hi = x2, x2 = x1, f2 = f1;
            x1 = hi - ratio * (hi - lo), f1 = pairCost(x1);
          } else {
            lo = x1, x1 = x2, f1 = f2;
            x2 = lo + ratio * (hi - lo), f2 = pairCost(x2);
          }
        }
        if (f1 < best) best = f1, bestAngle = x1;
        if (f2 < best) best = f2, bestAngle = x2;
        if (!(best < start - 1e-12 * start)) continue;
        const double cs = std::cos(bestAngle), sn = std::sin(bestAngle);
        for (Index i = 0; i < n; ++i) {
          const double za = z(i, a), zb = z(i, b);
          z(i, a) = cs * za - sn * zb;
          z(i, b) = sn * za + cs * zb;
        }
        for (const Index i : rows) {
          const double largest = top[i].value[0];
          if (top[i].holds(a) || top[i].holds(b)) {
            rescan(i);
          } else {
            top[i].offer(z(i, a) * z(i, a), a);
            top[i].offer(z(i, b) * z(i, b), b);
          }
          if (top[i].value[0] != largest) {
            for (Index j = 0; j < c; ++j) setHalf(i, j);
          } else {
            setHalf(i, a);
            setHalf(i, b);
          }
        }
      }
    }
    total = cost();
    if (before - total <= 1e-6 * static_cast<double>(rows.size())) break;
  }
  const double quality = 1.0 - (total / static_cast<double>(rows.size()) - 1.0) / static_cast<double>(c);
  return {std::clamp(quality, 0.0, 1.0), std::move(z)};
}

}  // namespace symskel::core::spectral_detail
