// Cao, Tagliasacchi, Olson, Zhang, Su 2010 (SMI), "Point cloud skeletons via Laplacian-based contraction": §3.1 the
// point-cloud Laplacian on 1-rings, §3.2 the contraction. Where the paper leaves a detail open, this follows the
// authors' MATLAB code (cloudcontr) and says so.
#include "skeleton_contraction.h"

#include "disjoint_sets.h"

#include "symskel/core/error.h"
#include "symskel/core/parallel.h"
#include "symskel/core/point_index.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>

namespace symskel::core::extraction_detail {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;

/// The contraction's factor work per n^1.5 from which a cloud is called a filled volume: surface samples measured
/// 90-300 (the elephant, spheres, tori), a filled cube of 10,000 points 3,000.
constexpr double kVolumeLikeWork = 1000;
/// Bound on |cot| of a 1-ring angle: contracted triangles degenerate to slivers, whose cotangents blow up.
constexpr double kMaxCotangent = 1e3;
/// cos of the largest angle a ring triangle may have and still give cotangent weights (150°).
constexpr double kFlatTriangleCosine = -0.866;

/// One point's 1-ring from the local Delaunay triangulation of its kNN projected onto their PCA plane (§3.1).
/// The Delaunay neighbours of the centre are the points whose bisectors bound its Voronoi cell, in the cell's
/// cyclic order; two consecutive bisector edges meet at a Voronoi vertex, the circumcentre of a Delaunay
/// triangle of the umbrella. The cell starts as a square of half-size ρ (the kNN radius): a circumcentre farther
/// than that belongs to a triangle the local neighbourhood cannot certify (boundaries, sparse sides), which is
/// dropped, leaving an open umbrella.
void localRing(const Vec3& centre, const std::vector<Vec3>& points, const std::vector<int>& knn,
               std::vector<int>& ringOut, std::vector<std::array<int, 2>>& trianglesOut) {
  ringOut.clear();
  trianglesOut.clear();
  if (knn.size() < 2) return;
  Vec3 mean = centre;
  for (const int j : knn) mean += points[j];
  mean /= static_cast<double>(knn.size() + 1);
  Eigen::Matrix3d covariance = (centre - mean) * (centre - mean).transpose();
  for (const int j : knn) covariance += (points[j] - mean) * (points[j] - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(covariance);
  const Vec3 u = pca.eigenvectors().col(2);
  const Vec3 v = pca.eigenvectors().col(1);

  const std::size_t count = knn.size();
  std::vector<Eigen::Vector2d> local(count);
  double radius = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const Vec3 d = points[knn[j]] - centre;
    local[j] = {d.dot(u), d.dot(v)};
    radius = std::max(radius, local[j].norm());
  }
  if (radius <= 0) return;

  // Voronoi cell of the origin: vertices and, per edge from vertex t to t+1, the neighbour whose bisector it
  // lies on (-1: the bounding square). Sutherland–Hodgman clipping by each bisector half-plane x·q <= |q|²/2.
  std::vector<Eigen::Vector2d> cell = {{-radius, -radius}, {radius, -radius}, {radius, radius}, {-radius, radius}};
  std::vector<int> label = {-1, -1, -1, -1};
  std::vector<Eigen::Vector2d> nextCell;
  std::vector<int> nextLabel;
  for (std::size_t j = 0; j < count; ++j) {
    const Eigen::Vector2d& q = local[j];
    const double limit = 0.5 * q.squaredNorm();
    if (limit <= 0) continue;
    nextCell.clear();
    nextLabel.clear();
    const std::size_t n = cell.size();
    for (std::size_t t = 0; t < n; ++t) {
      const Eigen::Vector2d& a = cell[t];
      const Eigen::Vector2d& b = cell[(t + 1) % n];
      const double fa = a.dot(q) - limit;
      const double fb = b.dot(q) - limit;
      const bool inA = fa <= 0;
      const bool inB = fb <= 0;
      if (inA) {
        nextCell.push_back(a);
        nextLabel.push_back(label[t]);
      }
      if (inA != inB) {
        const Eigen::Vector2d x = a + (fa / (fa - fb)) * (b - a);
        nextCell.push_back(x);
        nextLabel.push_back(inA ? static_cast<int>(j) : label[t]);
      }
    }
    cell.swap(nextCell);
    label.swap(nextLabel);
    if (cell.size() < 3) return;
  }
  const std::size_t n = label.size();
  for (std::size_t t = 0; t < n; ++t) {
    if (label[t] < 0) continue;
    const int a = knn[label[t]];
    if (std::find(ringOut.begin(), ringOut.end(), a) == ringOut.end()) ringOut.push_back(a);
    const int next = label[(t + 1) % n];
    if (next >= 0 && next != label[t]) trianglesOut.push_back({a, knn[next]});
  }
}

}  // namespace

Rings buildRings(const std::vector<Vec3>& points, int k, ProgressSink* sink, bool& cancelled) {
  const int n = static_cast<int>(points.size());
  const PointIndex index(points);
  std::vector<std::vector<int>> ring(n);
  std::vector<std::vector<std::array<int, 2>>> triangles(n);
  constexpr int kChunk = 4096;
  cancelled = false;
  for (int begin = 0; begin < n && !cancelled; begin += kChunk) {
    const int end = std::min(n, begin + kChunk);
    ParallelFailure failure;
#pragma omp parallel for schedule(dynamic, 64)
    for (int i = begin; i < end; ++i) {
      failure.run([&] {
        std::vector<int> knn = index.nearestK(points[i], k + 1);
        std::erase(knn, i);
        if (static_cast<int>(knn.size()) > k) knn.resize(k);
        localRing(points[i], points, knn, ring[i], triangles[i]);
      });
    }
    failure.rethrow();
    report(sink, 0.1 * end / n, "contraction");
    cancelled = isCancelled(sink);
  }
  Rings rings;
  rings.neighbourStart.reserve(n + 1);
  rings.triangleStart.reserve(n + 1);
  for (int i = 0; i < n; ++i) {
    rings.neighbours.insert(rings.neighbours.end(), ring[i].begin(), ring[i].end());
    rings.triangles.insert(rings.triangles.end(), triangles[i].begin(), triangles[i].end());
    rings.neighbourStart.push_back(static_cast<int>(rings.neighbours.size()));
    rings.triangleStart.push_back(static_cast<int>(rings.triangles.size()));
  }
  return rings;
}

/// Connected components of the symmetrised 1-ring graph; returns the points of the largest, ascending.
std::vector<int> largestRingComponent(const Rings& rings, int& componentCount) {
  const int n = rings.size();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < n; ++i) {
    for (int e = rings.neighbourStart[i]; e < rings.neighbourStart[i + 1]; ++e) {
      const int a = findRoot(parent, i);
      const int b = findRoot(parent, rings.neighbours[e]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<int> size(n, 0);
  for (int i = 0; i < n; ++i) ++size[findRoot(parent, i)];
  componentCount = static_cast<int>(std::count_if(size.begin(), size.end(), [](int s) { return s > 0; }));
  const int best = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<int> kept;
  for (int i = 0; i < n; ++i) {
    if (findRoot(parent, i) == best) kept.push_back(i);
  }
  return kept;
}

/// The rings restricted to `kept` (a union of components, so no ring leaves it), renumbered.
Rings restrictRings(const Rings& rings, const std::vector<int>& kept) {
  std::vector<int> newIndex(rings.size(), -1);
  for (int i = 0; i < static_cast<int>(kept.size()); ++i) newIndex[kept[i]] = i;
  Rings out;
  for (const int i : kept) {
    for (int e = rings.neighbourStart[i]; e < rings.neighbourStart[i + 1]; ++e)
      out.neighbours.push_back(newIndex[rings.neighbours[e]]);
    for (int t = rings.triangleStart[i]; t < rings.triangleStart[i + 1]; ++t)
      out.triangles.push_back({newIndex[rings.triangles[t][0]], newIndex[rings.triangles[t][1]]});
    out.neighbourStart.push_back(static_cast<int>(out.neighbours.size()));
    out.triangleStart.push_back(static_cast<int>(out.triangles.size()));
  }
  return out;
}

namespace {

double cotangent(const Vec3& apex, const Vec3& a, const Vec3& b) {
  const Vec3 da = a - apex;
  const Vec3 db = b - apex;
  const double sine = da.cross(db).norm();
  const double cosine = da.dot(db);
  return std::clamp(cosine / std::max(sine, std::numeric_limits<double>::min()), 0.0, kMaxCotangent);
}

/// The cotangent Laplacian on the fixed 1-rings at positions `p` (§3.1, "as for a mesh"): w_ia gets half the cot
/// of the angle opposite edge ia in each ring triangle of i; the weights are symmetrised, (W + Wᵀ)/2, so that
/// every ring edge is one spring; L = W − diag(W·1). #P by #P.
SparseMatrix laplacian(const std::vector<Vec3>& p, const Rings& rings) {
  const int n = rings.size();
  std::vector<Triplet> triplets;
  triplets.reserve(rings.triangles.size() * 4 + rings.neighbours.size() * 2);
  std::vector<double> diagonal(n, 0.0);
  for (int i = 0; i < n; ++i) {
    // Every ring edge enters the pattern (weight 0 if in no triangle) so that the pattern never changes.
    for (int e = rings.neighbourStart[i]; e < rings.neighbourStart[i + 1]; ++e) {
      triplets.emplace_back(i, rings.neighbours[e], 0.0);
      triplets.emplace_back(rings.neighbours[e], i, 0.0);
    }
    for (int t = rings.triangleStart[i]; t < rings.triangleStart[i + 1]; ++t) {
      const auto [a, b] = rings.triangles[t];
      // A triangle flattened onto a line (an angle near 180°) has two cotangents at the bound; it would pull its
      // points along the line, not across it, and is left out (its edges stay in the pattern with weight 0).
      const double cosineAtI = (p[a] - p[i]).normalized().dot((p[b] - p[i]).normalized());
      const double cosineAtA = (p[i] - p[a]).normalized().dot((p[b] - p[a]).normalized());
      const double cosineAtB = (p[i] - p[b]).normalized().dot((p[a] - p[b]).normalized());
      if (std::min({cosineAtI, cosineAtA, cosineAtB}) < kFlatTriangleCosine ||
          !std::isfinite(cosineAtI + cosineAtA + cosineAtB))
        continue;
      const double wa = 0.25 * cotangent(p[b], p[i], p[a]);  // angle at b, opposite edge ia; ½ · ½ (symmetrised)
      const double wb = 0.25 * cotangent(p[a], p[i], p[b]);
      triplets.emplace_back(i, a, wa);
      triplets.emplace_back(a, i, wa);
      triplets.emplace_back(i, b, wb);
      triplets.emplace_back(b, i, wb);
      diagonal[i] -= wa + wb;
      diagonal[a] -= wa;
      diagonal[b] -= wb;
    }
  }
  for (int i = 0; i < n; ++i) triplets.emplace_back(i, i, diagonal[i]);
  SparseMatrix L(n, n);
  L.setFromTriplets(triplets.begin(), triplets.end());
  return L;
}

/// A_i: the area of the 1-ring of every point at positions `p`.
std::vector<double> ringAreas(const std::vector<Vec3>& p, const Rings& rings) {
  const int n = rings.size();
  std::vector<double> area(n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int t = rings.triangleStart[i]; t < rings.triangleStart[i + 1]; ++t) {
      const auto [a, b] = rings.triangles[t];
      area[i] += 0.5 * (p[a] - p[i]).cross(p[b] - p[i]).norm();
    }
  }
  return area;
}

std::vector<double> ringSizes(const std::vector<Vec3>& p, const Rings& rings) {
  const int n = rings.size();
  std::vector<double> size(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int e = rings.neighbourStart[i]; e < rings.neighbourStart[i + 1]; ++e)
      best = std::min(best, (p[rings.neighbours[e]] - p[i]).norm());
    size[i] = std::isfinite(best) ? best : 0.0;
  }
  return size;
}

/// Eigen's sparse LDLᵀ with the work its symbolic analysis foresees for the numeric factorisation.
class CostedSolver : public Eigen::SimplicialLDLT<SparseMatrix> {
 public:
  /// After analyzePattern: Σ_k c_k² over the column counts c_k of L, the factorisation's operations up to a small
  /// constant (the same measure as the spectral stage's).
  [[nodiscard]] double work() const {
    const auto* start = m_matrix.outerIndexPtr();
    double sum = 0;
    for (Eigen::Index k = 0; k < m_matrix.outerSize(); ++k) {
      const auto count = static_cast<double>(start[k + 1] - start[k]);
      sum += count * count;
    }
    return sum;
  }
};

}  // namespace

/// §3.2: P^{t+1} = argmin ‖W_L L^t P'‖² + Σ W_H,i² ‖p'_i − p_i^t‖², solved by the normal equations
/// (W_L² LᵀL + W_H²) P' = W_H² P^t with a sparse Cholesky factorisation (its symbolic analysis done once: the
/// rings are fixed, so is the pattern); then W_L ← s_L W_L, W_H,i ← W_H^0 √(A_i^0 / A_i^t). Stops on the area
/// ratio (§3.2), on a stall of the mean shortest ring edge (authors' code, checked from the third iteration on,
/// as the first steps of a dense cloud are slow), or after maxIterations.
ContractionOutcome contract(const std::vector<Vec3>& start, const Rings& rings, const ContractionOptions& options,
                            ProgressSink* sink) {
  ContractionOutcome out;
  const int n = rings.size();
  out.positions = start;
  const std::vector<double> area0 = ringAreas(start, rings);
  const double totalArea0 = std::accumulate(area0.begin(), area0.end(), 0.0);
  const std::vector<double> size0 = ringSizes(start, rings);
  const double totalSize0 = std::accumulate(size0.begin(), size0.end(), 0.0);

  double edgeSum = 0;
  for (int i = 0; i < n; ++i) {
    for (int e = rings.neighbourStart[i]; e < rings.neighbourStart[i + 1]; ++e)
      edgeSum += (start[rings.neighbours[e]] - start[i]).norm();
  }
  const double meanEdge = rings.neighbours.empty() ? 0.0 : edgeSum / static_cast<double>(rings.neighbours.size());
  if (!(meanEdge > 0) || !(totalArea0 > 0)) return out;  // nothing to contract: no ring triangles

  double wl = std::min(options.initialContraction / meanEdge, options.maxContraction);
  Eigen::VectorXd wh = Eigen::VectorXd::Constant(n, options.attraction);
  CostedSolver solver;
  Eigen::Index analysedNonZeros = -1;
  Eigen::MatrixXd rhs(n, 3);
  Eigen::MatrixXd solution(n, 3);

  for (int iteration = 0; iteration < options.maxIterations; ++iteration) {
    report(sink, 0.1 + 0.8 * iteration / options.maxIterations, "contraction");
    if (isCancelled(sink)) {
      out.cancelled = true;
      return out;
    }
    const SparseMatrix L = laplacian(out.positions, rings);
    SparseMatrix system = (wl * wl) * SparseMatrix(L.transpose() * L);
    for (int i = 0; i < n; ++i) {
      system.coeffRef(i, i) += wh[i] * wh[i];
      rhs.row(i) = wh[i] * wh[i] * out.positions[i].transpose();
    }
    if (system.nonZeros() != analysedNonZeros) {
      solver.analyzePattern(system);
      analysedNonZeros = system.nonZeros();
      if (const double work = solver.work(); work > kMaxContractionWork) {
        std::ostringstream what;
        what << std::setprecision(2) << "skeleton extraction: the contraction of " << n
             << " points would factorise a system of " << work << " operations per step, more than the "
             << kMaxContractionWork << " it is bounded to (docs/cli.md: Limits): ";
        // The factor's work grows with about n^1.5 for surface samples (a few hundred times that for limbs and
        // for closed round surfaces) and with n² for a filled volume (thousands of times n^1.5).
        const double points = static_cast<double>(n);
        if (work >= kVolumeLikeWork * points * std::sqrt(points)) {
          what << "the cloud looks like a filled volume, not a surface (Cao et al. contract surface samples); give "
                  "a skeleton, or a lower skeleton.max_points";
        } else {
          const double fitting = points * std::pow(kMaxContractionWork / work, 2.0 / 3.0);
          what << "a closed, rounded surface (a ball, a torus) fills the factorisation more than limbs do; give a "
                  "skeleton, or skeleton.max_points="
               << std::setprecision(0) << std::fixed << std::floor(fitting / 1000) * 1000 << " or fewer";
        }
        throw InputError(what.str());
      }
    }
    solver.factorize(system);
    if (solver.info() != Eigen::Success) break;  // keeps the last good positions
    solution = solver.solve(rhs);
    if (!solution.allFinite()) break;
    std::vector<Vec3> candidate(n);
    for (int i = 0; i < n; ++i) candidate[i] = solution.row(i).transpose();
    const std::vector<double> area = ringAreas(candidate, rings);
    const double ratio = std::accumulate(area.begin(), area.end(), 0.0) / totalArea0;
    // The authors' code watches the mean shortest 1-ring edge: it stops once an iteration shrinks it by less than
    // a set share of its initial value, and drops a step that grows it (a sign of the contraction going wrong).
    const std::vector<double> size = ringSizes(candidate, rings);
    const double sizeRatio = std::accumulate(size.begin(), size.end(), 0.0) / totalSize0;
    if (sizeRatio > out.sizeRatio) break;
    const double decrease = out.sizeRatio - sizeRatio;
    out.positions = std::move(candidate);
    out.areaRatio = ratio;
    out.sizeRatio = sizeRatio;
    out.iterations = iteration + 1;
    if (iteration >= 2 && decrease < options.stallDecrease) break;
    if (out.areaRatio < options.areaRatio) break;
    wl = std::min(wl * options.contractionGrowth, options.maxContraction);
    for (int i = 0; i < n; ++i) {
      const double growth = area[i] > 0 ? std::sqrt(area0[i] / area[i]) : std::numeric_limits<double>::infinity();
      wh[i] = area0[i] > 0 ? std::min(options.attraction * growth, options.maxAttraction) : options.attraction;
    }
  }
  return out;
}

}  // namespace symskel::core::extraction_detail
