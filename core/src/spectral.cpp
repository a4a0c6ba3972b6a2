// §3.6 symmetry extraction through spectral analysis: SFE of the SCM, the cluster count by self-tuning
// spectral clustering (Zelnik-Manor & Perona 2004, "ZP") or the eigengap, and k-means in SFE space.
//
// Decisions beyond the paper (measured on block SCMs, see tests/core/spectral_test.cpp):
// - Eigenpairs are computed per connected component of the matrix's graph and merged. A graph with K
//   components has the eigenvalue 1 K times; Lanczos from one start vector can silently miss copies of a
//   repeated eigenvalue, while per component every leading eigenvalue is simple, the eigenvectors are exact
//   component indicators (which is what the ZP rotation wants to find) and each solve is smaller. The reference
//   path (`dense`) decomposes the SCM whole, as the paper did, and so checks that this split changes no result.
// - Normalised SCM: ψ_k = D^-1/2 v_k, the right eigenvectors of the random walk D^-1 C (as in diffusion maps),
//   constant on a connected component rather than proportional to √degree. The constant ψ_1 of a connected
//   SCM is kept: it adds 0 to every SFD, so dropping it would change no distance, only free one slot of n.
// - λ^t for a negative λ is sign(λ)|λ|^t; the sign of a column changes no distance, so this is a convention.
// - k-means runs on the SFE scaled by one global factor (its RMS), not per column: a per-column std
//   normalisation divides out λ_k^t, i.e. undoes the diffusion time and gives the noise eigenvectors the same
//   weight as the leading ones (it mis-clustered the weakly coupled block SCM of the tests).
// - The ZP objective is minimised by Jacobi sweeps: one Givens rotation at a time applied to the current
//   rotated vectors, its angle found by a grid plus golden-section search. Same objective and quality as ZP's
//   gradient descent over all angles, but O(n·c) per angle and no step size to tune.
#include "symskel/core/spectral.h"
#include "symskel/core/parallel.h"

#include "symskel/core/error.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymEigsSolver.h>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <string>
#include <string_view>

namespace symskel::core {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Eigen::Index;

constexpr std::string_view kStage = "spectral";
constexpr Index kDenseBelow = 60;          // components smaller than this use the dense solver directly
constexpr Index kDenseFallbackMax = 3000;  // largest component the dense solver may take when Lanczos fails
constexpr double kCountTolerance = 1e-3;   // ZP: the largest count whose quality is within this of the best
constexpr int kKMeansIterations = 300;
constexpr double kInertiaTieTolerance = 1e-9;  // k-means distances and inertias closer than this (relative) tie
constexpr double kTolerance = 1e-6;
constexpr double kShiftGap = 1e-4;  // σ − (upper bound of the eigenvalues); 1e-3 / 1e-5: 12% / 10% more work at 2K
constexpr double kShiftTolerance = 1e-10;       // on the shifted-inverted eigenvalues (cheap there: few restarts)
constexpr double kMaxFillRatio = 40;            // Cholesky fill beyond this many times A's non-zeros: plain Lanczos
constexpr double kMaxFactorWork = 4e9;          // Σ c_k² of the factor beyond this (some seconds): plain Lanczos
constexpr Eigen::Index kTieLookahead = 4;       // extra eigenpairs computed to move the SFE's cut off a degenerate one
constexpr double kTieTolerance = 1e-8;          // eigenvalues closer than this (relative) count as one eigenvalue
constexpr Index kParallelComponentsFrom = 200;  // matrices smaller than this solve their components in one thread

struct Eigenpairs {
  Eigen::VectorXd values;   // descending
  Eigen::MatrixXd vectors;  // rows by values.size(), orthonormal columns
};

// A symmetric matrix read in place from a square sparse one, without a copy: the rows and columns i of `matrix`
// with group[i] == id (without a group: with position[i] ≥ 0), numbered position[i] (the members' ranks in ascending
// order), each entry scaled by scale[i]·scale[j] when a scale is given (D^-1/2 C D^-1/2). Which zeros it holds is what
// the copies it replaces held, as the zeros are part of the pattern the factorisation's ordering reads: `zeros` says.
// The spectral stage reads the SCM's covered samples, normalised, and each connected component of them this
// way. As copies they were new memory of some MB in a fresh process, whose pages cost a fault each at their
// first touch (microseconds on a virtual machine).
struct SubMatrix {
  enum class Zeros {
    Kept,           // every stored entry, zero or not (a whole matrix, as it is stored)
    StoredDropped,  // not the stored zeros; an entry that scaling makes zero stays (the covered SCM, normalised)
    Dropped,        // not the entries that are zero after scaling (a connected component)
  };
  const SparseMatrix* matrix = nullptr;
  std::vector<Index> members;               // the indices of `matrix` taken, ascending
  const std::vector<int>* group = nullptr;  // nullptr: the members are the rows with a position ≥ 0
  int id = 0;
  const std::vector<Index>* position = nullptr;
  const Eigen::VectorXd* scale = nullptr;  // indexed like `matrix`; nullptr: unscaled
  Zeros zeros = Zeros::Dropped;

  /// All of `a`: `identity` holds 0, 1, …, a.rows() − 1 (the members and their positions).
  static SubMatrix whole(const SparseMatrix& a, const std::vector<Index>& identity) {
    return {&a, identity, nullptr, 0, &identity, nullptr, Zeros::Kept};
  }

  [[nodiscard]] Index size() const { return static_cast<Index>(members.size()); }
  /// visit(row, value) for the entries of `column`, rows ascending.
  template <class Visit>
  void forEachIn(Index column, Visit&& visit) const {
    const Index j = members[column];
    for (SparseMatrix::InnerIterator it(*matrix, j); it; ++it) {
      const Index at = (*position)[it.row()];
      if ((group != nullptr ? (*group)[it.row()] != id : at < 0) || (zeros == Zeros::StoredDropped && it.value() == 0))
        continue;
      const double value = scale != nullptr ? it.value() * ((*scale)[it.row()] * (*scale)[j]) : it.value();
      if (zeros != Zeros::Dropped || value != 0) visit(at, value);
    }
  }
  [[nodiscard]] Index nonZeros() const {
    Index count = 0;
    for (Index j = 0; j < size(); ++j) forEachIn(j, [&](Index, double) { ++count; });
    return count;
  }
  [[nodiscard]] SparseMatrix toSparse() const {
    SparseMatrix out(size(), size());
    out.resizeNonZeros(nonZeros());
    Index next = 0;
    for (Index j = 0; j < size(); ++j) {
      out.outerIndexPtr()[j] = static_cast<int>(next);
      forEachIn(j, [&](Index row, double value) {
        out.innerIndexPtr()[next] = static_cast<int>(row);
        out.valuePtr()[next++] = value;
      });
    }
    out.outerIndexPtr()[size()] = static_cast<int>(next);
    return out;
  }
  [[nodiscard]] Eigen::MatrixXd toDense() const {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(size(), size());
    for (Index j = 0; j < size(); ++j) forEachIn(j, [&](Index row, double value) { out(row, j) = value; });
    return out;
  }
};

// Component of each vertex of the graph of the off-diagonal non-zeros of the symmetric `a`, numbered in the
// order of their smallest vertex.
std::vector<int> connectedComponents(const SubMatrix& a, int& count) {
  const Index n = a.size();
  std::vector<int> label(static_cast<std::size_t>(n), -1);
  std::vector<Index> stack;
  count = 0;
  for (Index seed = 0; seed < n; ++seed) {
    if (label[seed] >= 0) continue;
    label[seed] = count;
    stack.push_back(seed);
    while (!stack.empty()) {
      const Index j = stack.back();
      stack.pop_back();
      a.forEachIn(j, [&](Index row, double value) {
        if (value != 0 && label[row] < 0) {
          label[row] = count;
          stack.push_back(row);
        }
      });
    }
    ++count;
  }
  return label;
}

Eigenpairs denseLeading(const Eigen::MatrixXd& a, Index count) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(a);  // ascending
  count = std::min(count, a.rows());
  return {solver.eigenvalues().reverse().head(count), solver.eigenvectors().rowwise().reverse().leftCols(count)};
}

// Eigen's sparse LDLᵀ (AMD ordering), with what its symbolic analysis tells about the numeric factorisation to
// come. It reads SimplicialLDLT's protected members (the elimination tree, the non-zeros per column), which are not
// an API: checked against the Eigen it was written for.
static_assert(EIGEN_WORLD_VERSION == 3 && EIGEN_MAJOR_VERSION == 4,
              "CostedLdlt uses SimplicialLDLT's protected members as Eigen 3.4 has them: check them for this Eigen");
class CostedLdlt : public Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> {
 public:
  using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

  /// Orders and analyses `lower` (a lower triangle with its diagonal) and factorises it when `affordable(*this)`
  /// accepts the analysis. False when not affordable or not factorisable (a zero pivot: the LDLᵀ does not
  /// check definiteness). `lower`'s rows must ascend in each column. What compute() does, with less
  /// new memory (in a fresh process each new page costs; on this project's build machine ~8 µs):
  /// - the ordering: Eigen's forms the full symmetric matrix, then Aᵀ + A from a transposed copy and a sum, and
  ///   the AMD routine first grows its input by a fifth (a copy); here the full symmetric pattern is formed once,
  ///   one byte per value (AMD reads only the pattern), at the capacity AMD grows it to. For ascending rows the
  ///   same pattern in the same order as SimplicialCholeskyBase::ordering's, so the same permutation;
  /// - analyzePattern and factorize permute the matrix twice, this once.
  template <class Affordable>
  bool factorizeIf(const SparseMatrix& lower, Affordable affordable) {
    m_Pinv = amdOrdering(lower);  // the ordering methods compute the inverse permutation
    m_P = m_Pinv.inverse();
    CholMatrixType permuted(lower.rows(), lower.cols());
    permuted.selfadjointView<Eigen::Upper>() = lower.selfadjointView<Eigen::Lower>().twistedBy(m_P);
    analyzePattern_preordered(permuted, true);
    if (info() != Eigen::Success || !affordable(*this)) return false;
    factorize_preordered<true>(permuted);
    return info() == Eigen::Success;
  }
  /// out = −M⁻¹ in for the factorised M = P⁻¹ L D Lᵀ P, `work` n values of scratch: the arithmetic of solve()
  /// (the permutation, L's unit lower solve by columns, the reciprocals of D, Lᵀ's solve by rows, the inverse
  /// permutation) in the same order, without its temporaries and generic iterators: the Lanczos steps of the
  /// elephant's 2,000-sample spectral stage ~1 ms faster. L holds its strictly lower part, rows ascending.
  void solveNegated(const double* in, double* out, double* work) const {
    const Index n = m_matrix.cols();
    const int* start = m_matrix.outerIndexPtr();
    const int* row = m_matrix.innerIndexPtr();
    const double* value = m_matrix.valuePtr();
    const int* forward = m_P.indices().data();
    for (Index i = 0; i < n; ++i) work[forward[i]] = in[i];
    for (Index j = 0; j < n; ++j) {
      const double x = work[j];
      if (x == 0) continue;
      for (int k = start[j]; k < start[j + 1]; ++k) work[row[k]] -= x * value[k];
    }
    for (Index i = 0; i < n; ++i) work[i] = (1.0 / m_diag[i]) * work[i];
    for (Index j = n - 1; j >= 0; --j) {
      double x = work[j];
      for (int k = start[j]; k < start[j + 1]; ++k) x -= value[k] * work[row[k]];
      work[j] = x;
    }
    const int* backward = m_Pinv.indices().data();
    for (Index i = 0; i < n; ++i) out[backward[i]] = -work[i];
  }
  /// After analyzePattern: Σ_k c_k² over the column counts c_k of L, the factorisation's work up to a constant.
  [[nodiscard]] double work() const {
    const auto* start = m_matrix.outerIndexPtr();
    double sum = 0;
    for (Index k = 0; k < m_matrix.outerSize(); ++k) {
      const auto count = static_cast<double>(start[k + 1] - start[k]);
      sum += count * count;
    }
    return sum;
  }
  /// After analyzePattern: the non-zeros L will have.
  [[nodiscard]] Index factorNonZeros() const { return m_matrix.nonZeros(); }

 private:
  // AMD on the full symmetric pattern of `lower`, formed as Eigen's permute_symm_to_fullsymm forms it: scanning
  // the columns j in order, a diagonal entry goes to column j, an entry (i, j) below it to column j as row i and
  // to column i as row j.
  static Permutation amdOrdering(const SparseMatrix& lower) {
    const Index n = lower.cols();
    Eigen::SparseMatrix<char, Eigen::ColMajor, int> pattern(n, n);
    int* outer = pattern.outerIndexPtr();
    for (Index j = 0; j < n; ++j) {
      for (SparseMatrix::InnerIterator it(lower, j); it; ++it) {
        if (it.row() < j) continue;
        ++outer[j + 1];
        if (it.row() > j) ++outer[it.row() + 1];
      }
    }
    std::partial_sum(outer, outer + n + 1, outer);
    const int entries = outer[n];
    pattern.reserve(entries + entries / 5 + 2 * static_cast<int>(n));  // minimum_degree_ordering's elbow room
    pattern.resizeNonZeros(entries);
    int* inner = pattern.innerIndexPtr();
    std::vector<int> next(outer, outer + n);
    for (Index j = 0; j < n; ++j) {
      for (SparseMatrix::InnerIterator it(lower, j); it; ++it) {
        if (it.row() < j) continue;
        inner[next[j]++] = static_cast<int>(it.row());
        if (it.row() > j) inner[next[it.row()]++] = static_cast<int>(j);
      }
    }
    Permutation inverse;
    Eigen::internal::minimum_degree_ordering(pattern, inverse);
    return inverse;
  }
};

// y = (A − σI)^-1 x for a σ above A's largest eigenvalue, by a sparse Cholesky factorisation of the positive
// definite σI − A (Spectra's SparseSymShiftSolve uses a general LU). The interface Spectra's shift-invert
// solver expects: rows, cols, set_shift, perform_op. The factorisation is only done when its symbolic analysis
// promises at most kMaxFillRatio × A's non-zeros and kMaxFactorWork: the 50K-sample SCM of a 1M-point elephant
// (78M non-zeros) ran for over 4 minutes in the factorisation at 7 GB before this guard.
class ShiftInvertAbove {
 public:
  using Scalar = double;
  explicit ShiftInvertAbove(const SubMatrix& a) : m_a(a) {}
  [[nodiscard]] Index rows() const { return m_a.size(); }
  [[nodiscard]] Index cols() const { return m_a.size(); }
  void set_shift(double sigma) {
    const double limit = kMaxFillRatio * static_cast<double>(m_a.nonZeros());
    m_ok = m_factor.factorizeIf(shiftedLowerTriangle(sigma), [limit](const CostedLdlt& factor) {
      return static_cast<double>(factor.factorNonZeros()) <= limit && factor.work() <= kMaxFactorWork;
    });
  }
  void perform_op(const double* in, double* out) const { m_factor.solveNegated(in, out, m_work.data()); }
  [[nodiscard]] bool ok() const { return m_ok; }

 private:
  // The lower triangle of σI − A, the part the LDLᵀ reads, written in compressed columns at its final size
  // (A's rows ascend in each column, so the diagonal comes first). Eigen's sum σI − A held both triangles and
  // grew by reallocation: in a fresh process 6 ms of the bundled elephant's 2,000-sample spectral stage. Every
  // entry A holds is kept, zeros too (the pattern decides the ordering; which zeros A holds: SubMatrix::Zeros), and
  // each value is what that sum computed: σ − a_jj on the diagonal (σ where A has none) and 0 − a_ij below it.
  [[nodiscard]] SparseMatrix shiftedLowerTriangle(double sigma) const {
    const Index n = m_a.size();
    Index entries = n;
    for (Index j = 0; j < n; ++j) m_a.forEachIn(j, [&](Index row, double) { entries += row > j ? 1 : 0; });
    SparseMatrix lower(n, n);
    lower.resizeNonZeros(entries);
    int* outer = lower.outerIndexPtr();
    int* inner = lower.innerIndexPtr();
    double* values = lower.valuePtr();
    int next = 0;
    for (Index j = 0; j < n; ++j) {
      const int diagonal = next;
      outer[j] = diagonal;
      inner[diagonal] = static_cast<int>(j);
      values[diagonal] = sigma;
      m_a.forEachIn(j, [&](Index row, double value) {
        if (row == j) values[diagonal] = sigma - value;
        if (row <= j) return;
        inner[++next] = static_cast<int>(row);
        values[next] = 0.0 - value;
      });
      ++next;
    }
    outer[n] = next;
    return lower;
  }

  const SubMatrix& m_a;
  CostedLdlt m_factor;
  mutable std::vector<double> m_work = std::vector<double>(static_cast<std::size_t>(m_a.size()));
  bool m_ok = false;
};

// The `count` largest (algebraic) eigenpairs of the symmetric `a`, for huge or unbounded matrices: restarted
// Lanczos with growing subspaces, then the dense solver, and at last a looser tolerance keeping only the
// converged pairs.
Eigenpairs lanczosLeading(const SparseMatrix& a, Index count) {
  const Index n = a.rows();
  using Solver = Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>>;
  Spectra::SparseSymMatProd<double> op(a);
  Index ncv = std::min(n, std::max<Index>(2 * count + 1, 40));
  for (int attempt = 0; attempt < 3; ++attempt) {
    Solver solver(op, count, ncv);
    solver.init();
    solver.compute(Spectra::SortRule::LargestAlge, 1000, kTolerance, Spectra::SortRule::LargestAlge);
    if (solver.info() == Spectra::CompInfo::Successful) return {solver.eigenvalues(), solver.eigenvectors()};
    if (ncv == n) break;
    ncv = std::min(n, 2 * ncv);
  }
  if (n <= kDenseFallbackMax) return denseLeading(Eigen::MatrixXd(a), count);
  Solver solver(op, count, ncv);
  solver.init();
  solver.compute(Spectra::SortRule::LargestAlge, 10000, 1e-6, Spectra::SortRule::LargestAlge);
  return {solver.eigenvalues(), solver.eigenvectors()};
}

// The `count` largest (algebraic) eigenpairs of the symmetric `a`. `bound`: an upper bound of its eigenvalues
// (1 for a normalised matrix D^-1/2 W D^-1/2, NaN when unknown).
// Why shift-invert: the leading eigenvalues of a normalised SCM sit within 1e-3 of 1 (one per nearly separate
// orbit), and plain Lanczos on A converges at the rate of those relative gaps: ~200 restarts at 2K samples,
// and at its 1e-6 residual tolerance the eigenvectors of that packed cluster were still mixed (SFE distances off
// by 65–140% against the dense solver, clusters ARI 0.57–0.99). Lanczos on (A − σI)^-1 with σ = bound + δ (kShiftGap)
// maps λ to 1/(λ − σ): the cluster near 1 spreads over [−1/δ, −1/(δ + gap)] and converges in a few restarts to vectors
// that agree with the dense solver's (tests/core/dense_reference_test.cpp). The factorisation of σI − A (sparse
// Cholesky, AMD ordering) is done only when it is affordable (ShiftInvertAbove); beyond that the plain Lanczos above.
Eigenpairs sparseLeading(const SubMatrix& a, Index count, double bound) {
  const Index n = a.size();
  if (n < kDenseBelow || (count >= n - 1 && n <= kDenseFallbackMax)) return denseLeading(a.toDense(), count);
  count = std::min(count, n - 2);
  if (std::isfinite(bound)) {
    ShiftInvertAbove op(a);
    const double sigma = bound + kShiftGap;
    using Solver = Spectra::SymEigsShiftSolver<ShiftInvertAbove>;
    Solver solver(op, count, std::min(n, std::max<Index>(2 * count + 1, 40)), sigma);
    if (op.ok()) {
      solver.init();
      // Largest magnitude of 1/(λ − σ) = the λ nearest σ = the largest λ; then sorted by λ, descending.
      solver.compute(Spectra::SortRule::LargestMagn, 1000, kShiftTolerance, Spectra::SortRule::LargestAlge);
      if (solver.info() == Spectra::CompInfo::Successful) return {solver.eigenvalues(), solver.eigenvectors()};
    }
  }
  return lanczosLeading(a.toSparse(), count);
}

// Eigenvector signs are arbitrary; make the largest-magnitude entry of each column positive for reproducible
// embeddings.
void fixSigns(Eigen::MatrixXd& vectors) {
  for (Index k = 0; k < vectors.cols(); ++k) {
    Index at = 0;
    vectors.col(k).cwiseAbs().maxCoeff(&at);
    if (vectors(at, k) < 0) vectors.col(k) *= -1.0;
  }
}

// The `count` leading eigenpairs of the symmetric `a`, computed per connected component and merged (ties in
// order of the components' smallest vertex). `dense`: each component by the dense solver (the reference path's
// affinity). `bound`: an upper bound of the eigenvalues, NaN when unknown (see sparseLeading). The components
// are read from `a`'s matrix in place (SubMatrix).
Eigenpairs leadingEigenpairs(const SubMatrix& a, Index count, bool dense, double bound) {
  const auto solve = [dense, bound](const SubMatrix& sub, Index wanted) {
    return dense ? denseLeading(sub.toDense(), wanted) : sparseLeading(sub, wanted, bound);
  };
  int components = 0;
  const std::vector<int> component = connectedComponents(a, components);
  Eigenpairs out;
  if (components == 1) {
    out = solve(a, count);
    fixSigns(out.vectors);
    return out;
  }
  const Index n = a.size();
  std::vector<std::vector<Index>> members(static_cast<std::size_t>(components));
  for (Index i = 0; i < n; ++i) members[component[i]].push_back(i);
  // Each component as a SubMatrix of a's matrix: its group and positions indexed like that matrix.
  const auto outer = static_cast<std::size_t>(a.matrix->rows());
  std::vector<int> group(outer, -1);
  std::vector<Index> position(outer, -1);
  std::vector<SubMatrix> subs(static_cast<std::size_t>(components));
  for (int c = 0; c < components; ++c) {
    SubMatrix& sub = subs[c];
    sub = {a.matrix, {}, &group, c, &position, a.scale, SubMatrix::Zeros::Dropped};
    sub.members.reserve(members[c].size());
    for (const Index i : members[c]) {
      const Index original = a.members[i];
      group[original] = c;
      position[original] = static_cast<Index>(sub.members.size());
      sub.members.push_back(original);
    }
  }

  struct Candidate {
    double value;
    int component;
    Index column;
  };
  // The components are independent: solved in parallel, largest first (the solvers themselves are serial), each
  // into its own slot, so that the result does not depend on the threads.
  std::vector<int> order(static_cast<std::size_t>(components));
  for (int c = 0; c < components; ++c) order[c] = c;
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return members[x].size() > members[y].size(); });
  // An exception must not leave an OpenMP region (it would terminate the program): the first one is kept and
  // rethrown after it.
  std::vector<Eigenpairs> parts(static_cast<std::size_t>(components));
  std::vector<std::exception_ptr> failures(static_cast<std::size_t>(components));
#pragma omp parallel for schedule(dynamic, 1) if (n >= kParallelComponentsFrom)
  for (int rank = 0; rank < components; ++rank) {
    const int c = order[rank];
    try {
      parts[c] = solve(subs[c], std::min(count, subs[c].size()));
    } catch (...) {
      failures[c] = std::current_exception();
    }
  }
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
  std::vector<Candidate> candidates;
  for (int c = 0; c < components; ++c)
    for (Index k = 0; k < parts[c].values.size(); ++k) candidates.push_back({parts[c].values[k], c, k});
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.value > y.value; });
  const Index kept = std::min(count, static_cast<Index>(candidates.size()));
  out.values.resize(kept);
  out.vectors = Eigen::MatrixXd::Zero(n, kept);
  for (Index k = 0; k < kept; ++k) {
    const Candidate& pick = candidates[k];
    out.values[k] = pick.value;
    const auto& rows = members[pick.component];
    for (std::size_t r = 0; r < rows.size(); ++r)
      out.vectors(rows[r], k) = parts[pick.component].vectors(r, pick.column);
  }
  fixSigns(out.vectors);
  return out;
}

// The reference path's decomposition of the SCM (§3.6 as the paper did it): the dense solver on the whole
// matrix at once, its components not separated. Within an eigenvalue repeated across components the basis is
// the solver's, not the components' indicators; no SFE distance depends on that basis.
Eigenpairs wholeDenseLeading(const SubMatrix& a, Index count) {
  Eigenpairs out = denseLeading(a.toDense(), count);
  fixSigns(out.vectors);
  return out;
}

// The size of the largest connected component of the graph of `a`'s off-diagonal non-zeros.
Index largestComponentSize(const SubMatrix& a) {
  int count = 0;
  const std::vector<int> component = connectedComponents(a, count);
  std::vector<Index> size(static_cast<std::size_t>(count), 0);
  for (const int c : component) ++size[c];
  return size.empty() ? 0 : *std::max_element(size.begin(), size.end());
}

// The number of leading eigenvalues to keep: `wanted`, or the nearest count that does not split a group of
// eigenvalues equal to within kTieTolerance (`values` descending): the last gap before `wanted`, else the first
// one after it.
Index degeneracyFreeCut(const Eigen::VectorXd& values, Index wanted) {
  const Index available = values.size();
  if (wanted >= available) return available;
  const auto gapAfter = [&](Index k) {
    return values[k - 1] - values[k] > kTieTolerance * std::max(1.0, std::abs(values[k - 1]));
  };
  if (gapAfter(wanted)) return wanted;
  for (Index k = wanted - 1; k >= 1; --k)
    if (gapAfter(k)) return k;
  for (Index k = wanted + 1; k < available; ++k)
    if (gapAfter(k)) return k;
  return wanted;
}

double signedPower(double value, double exponent) {
  return value < 0 ? -std::pow(-value, exponent) : std::pow(value, exponent);
}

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

struct Alignment {
  double quality = 1.0;
  RowMatrix rotated;
};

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

// Portable draws from the engine (the std distributions differ between standard libraries).
Index drawIndex(std::mt19937_64& rng, Index n) { return static_cast<Index>(rng() % static_cast<std::uint64_t>(n)); }
double drawUnit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Clustering {
  std::vector<int> labels;
  double inertia = std::numeric_limits<double>::infinity();
};

double squaredDistance(const RowMatrix& x, Index i, const RowMatrix& centres, Index c) {
  double sum = 0;
  for (Index d = 0; d < x.cols(); ++d) {
    const double diff = x(i, d) - centres(c, d);
    sum += diff * diff;
  }
  return sum;
}

// One k-means++ seeding followed by Lloyd iterations until no label changes.
Clustering lloyd(const RowMatrix& x, Index k, std::mt19937_64& rng) {
  const Index n = x.rows();
  const bool parallel = n * k * x.cols() > 2000000;  // below this a fork per Lloyd step costs more than it saves
  RowMatrix centres(k, x.cols());
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  centres.row(0) = x.row(drawIndex(rng, n));
  for (Index c = 1; c < k; ++c) {
#pragma omp parallel for schedule(static) if (parallel)
    for (Index i = 0; i < n; ++i) nearest[i] = std::min(nearest[i], squaredDistance(x, i, centres, c - 1));
    double total = 0;
    for (const double d : nearest) total += d;
    Index pick = n - 1;
    if (total > 0) {
      const double target = drawUnit(rng) * total;
      double sum = 0;
      for (Index i = 0; i < n; ++i) {
        sum += nearest[i];
        if (sum > target) {
          pick = i;
          break;
        }
      }
    } else {
      pick = drawIndex(rng, n);
    }
    centres.row(c) = x.row(pick);
  }

  Clustering out;
  out.labels.assign(static_cast<std::size_t>(n), -1);
  std::vector<double> distance(static_cast<std::size_t>(n));
  double previousInertia = std::numeric_limits<double>::infinity();
  Index reseeds = 0;  // bounded, so that clusters emptied again and again cannot keep Lloyd going
  for (int iteration = 0; iteration < kKMeansIterations; ++iteration) {
    Index changed = 0;
#pragma omp parallel for schedule(static) reduction(+ : changed) if (parallel)
    for (Index i = 0; i < n; ++i) {
      // Ties keep the current cluster, so that Lloyd's inertia strictly falls and the loop ends; distances equal
      // up to rounding are ties (a sample on the mirror plane of a symmetric embedding is equidistant from two
      // mirror centres, and the last digit must not choose).
      Index best = out.labels[i] >= 0 ? out.labels[i] : 0;
      double bestDistance = squaredDistance(x, i, centres, best);
      for (Index c = 0; c < k; ++c) {
        const double d = squaredDistance(x, i, centres, c);
        if (d < bestDistance * (1 - kInertiaTieTolerance)) bestDistance = d, best = c;
      }
      distance[i] = bestDistance;
      if (out.labels[i] != best) out.labels[i] = static_cast<int>(best), ++changed;
    }
    double inertia = 0;
    for (const double d : distance) inertia += d;
    // Lloyd's inertia never rises; stop when it no longer falls noticeably (reseeding empty clusters could cycle,
    // and near-coincident SFE points otherwise creep for hundreds of iterations).
    if (changed == 0 || inertia >= previousInertia * (1 - 1e-6)) break;
    previousInertia = inertia;
    centres.setZero();
    std::vector<Index> members(static_cast<std::size_t>(k), 0);
    for (Index i = 0; i < n; ++i) {
      centres.row(out.labels[i]) += x.row(i);
      ++members[out.labels[i]];
    }
    for (Index c = 0; c < k; ++c) {
      if (members[c] > 0) {
        centres.row(c) /= static_cast<double>(members[c]);
        continue;
      }
      // An empty cluster takes the point farthest from its centre (from a cluster that can spare it).
      Index far = -1;
      for (Index i = 0; i < n; ++i)
        if (members[out.labels[i]] > 1 && distance[i] > 0 && (far < 0 || distance[i] > distance[far])) far = i;
      if (far < 0 || reseeds == k) continue;
      ++reseeds;
      centres.row(c) = x.row(far);
      --members[out.labels[far]];
      ++members[c];
      out.labels[far] = static_cast<int>(c);
      distance[far] = 0;
    }
  }
  out.inertia = 0;
  for (const double d : distance) out.inertia += d;
  return out;
}

// Labels renumbered in order of first appearance, so that the smallest sample of cluster 0 precedes that of 1…
int relabelByFirstSample(std::vector<int>& labels) {
  std::vector<int> map;
  for (int& label : labels) {
    if (label < 0) continue;
    if (static_cast<std::size_t>(label) >= map.size()) map.resize(static_cast<std::size_t>(label) + 1, -1);
    if (map[label] < 0)
      map[label] = static_cast<int>(std::count_if(map.begin(), map.end(), [](int m) { return m >= 0; }));
    label = map[label];
  }
  return static_cast<int>(std::count_if(map.begin(), map.end(), [](int m) { return m >= 0; }));
}

// Seeded k-means++ with restarts; false when cancelled between restarts.
bool kMeansRows(const RowMatrix& x, int clusters, int restarts, std::uint64_t seed, ProgressSink* sink,
                std::vector<int>& labels) {
  const Index n = x.rows();
  labels.clear();
  if (n == 0) return true;
  const Index k = std::min<Index>(clusters, n);
  // The restarts run in parallel, each from its own engine (seeded by the seed and the restart's number), so
  // that the result does not depend on the threads; the winner is chosen in restart order afterwards.
  std::vector<Clustering> runs(static_cast<std::size_t>(restarts));
  std::vector<char> done(static_cast<std::size_t>(restarts), 0);
  ParallelFailure failure;
#pragma omp parallel for schedule(dynamic, 1) if (n * k * x.cols() > 20000)
  for (int r = 0; r < restarts; ++r) {
    if (isCancelled(sink)) continue;
    failure.run([&] {
      std::mt19937_64 rng(seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(r));
      runs[r] = lloyd(x, k, rng);
      done[r] = 1;
    });
  }
  failure.rethrow();
  Clustering best;
  for (int r = 0; r < restarts; ++r) {
    if (done[r] == 0) return false;
    // A restart must be lower by more than rounding: a mirror-symmetric embedding has optima in symmetric
    // pairs of equal inertia, and a last-digit difference would pick between them (the dense and the sparse
    // spectral paths, isometric to 1e-11, then disagreed on 28 of 300 samples).
    if (runs[r].inertia < best.inertia * (1 - kInertiaTieTolerance)) best = std::move(runs[r]);
  }
  labels = std::move(best.labels);
  relabelByFirstSample(labels);
  return true;
}

void validate(const SpectralOptions& o) {
  const auto fail = [](const std::string& what) { throw ParameterError("spectral analysis: " + what); };
  if (!std::isfinite(o.diffusionTime) || o.diffusionTime < 0) fail("the diffusion time must be ≥ 0");
  if (o.eigenpairs < 1) fail("at least one eigenpair is needed");
  if (o.countMethod == ClusterCount::Manual && o.clusterCount < 1) fail("a manual cluster count must be ≥ 1");
  if (o.maxClusters < 1) fail("the largest cluster count must be ≥ 1");
  if (o.localScaleNeighbour < 1) fail("the local-scale neighbour must be ≥ 1");
  if (o.affinityNeighbours < 1) fail("the affinity needs at least one neighbour");
  if (o.kmeansRestarts < 1) fail("k-means needs at least one restart");
}

// 1. The covered samples (a non-zero off-diagonal SCM entry in their row), ascending; `local` receives each
// sample's position among them (-1: not covered). Throws InputError for a negative or non-finite entry.
std::vector<Index> coveredSamples(const SparseMatrix& scm, std::vector<Index>& local) {
  const Index m = scm.rows();
  std::vector<char> covered(static_cast<std::size_t>(m), 0);
  for (Index j = 0; j < m; ++j) {
    for (SparseMatrix::InnerIterator it(scm, j); it; ++it) {
      if (!std::isfinite(it.value()) || it.value() < 0)
        throw InputError("spectral analysis: SCM entries must be finite and non-negative");
      if (it.row() != j && it.value() != 0) covered[it.row()] = 1;
    }
  }
  std::vector<Index> samples;
  local.assign(static_cast<std::size_t>(m), -1);
  for (Index i = 0; i < m; ++i)
    if (covered[i]) local[i] = static_cast<Index>(samples.size()), samples.push_back(i);
  return samples;
}

// The row sums of the covered sub-matrix of the SCM (`samples`, `local` from coveredSamples), in the order the
// normalisation has always summed them: column by column, each column's rows ascending.
Eigen::VectorXd coveredDegrees(const SparseMatrix& scm, const std::vector<Index>& samples,
                               const std::vector<Index>& local) {
  Eigen::VectorXd degree = Eigen::VectorXd::Zero(static_cast<Index>(samples.size()));
  for (const Index j : samples)
    for (SparseMatrix::InnerIterator it(scm, j); it; ++it)
      if (local[it.row()] >= 0 && it.value() != 0) degree[local[it.row()]] += it.value();
  return degree;
}

// D^-1/2 by SCM sample (0 for the samples not covered), the scale of the normalised covered sub-matrix.
Eigen::VectorXd scaleBySample(const Eigen::VectorXd& invSqrtDegree, const std::vector<Index>& samples, Index m) {
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(m);
  for (std::size_t i = 0; i < samples.size(); ++i) scale[samples[i]] = invSqrtDegree[static_cast<Index>(i)];
  return scale;
}

// The covered samples' sub-matrix of the SCM as a SubMatrix, its stored zeros left out (`samples`, `local` from
// coveredSamples); with `scale` (scaleBySample) normalised, its entries D^-1/2 C D^-1/2 (2.).
SubMatrix coveredSubMatrix(const SparseMatrix& scm, const std::vector<Index>& samples, const std::vector<Index>& local,
                           const Eigen::VectorXd* scale) {
  return {&scm, samples, nullptr, 0, &local, scale, SubMatrix::Zeros::StoredDropped};
}

SpectralResult cancelledResult() {
  SpectralResult out;
  out.status = Status::Cancelled;
  return out;
}

}  // namespace

// Every option sfeBasis reads, and only those: what it reads and this list must change together.
SfeBasisOptions basisOptions(const SpectralOptions& options) {
  return {options.eigenpairs, options.normalise, options.dense};
}

SfeBasis sfeBasis(const Eigen::SparseMatrix<double>& scm, const SpectralOptions& options, ProgressSink* sink) {
  validate(options);
  if (scm.rows() != scm.cols()) throw InputError("spectral analysis: the SCM must be square");
  SfeBasis basis;
  basis.sampleCount = scm.rows();
  basis.options = basisOptions(options);
  report(sink, 0.0, kStage);
  if (isCancelled(sink)) {
    basis.status = Status::Cancelled;
    return basis;
  }
  std::vector<Index> local;
  basis.covered = coveredSamples(scm, local);
  const auto mc = static_cast<Index>(basis.covered.size());
  if (mc < 2) return basis;
  basis.invSqrtDegree = coveredDegrees(scm, basis.covered, local).cwiseSqrt().cwiseInverse();
  const Eigen::VectorXd scale =
      options.normalise ? scaleBySample(basis.invSqrtDegree, basis.covered, scm.rows()) : Eigen::VectorXd();
  const SubMatrix a = coveredSubMatrix(scm, basis.covered, local, options.normalise ? &scale : nullptr);
  report(sink, 0.1, kStage);
  if (isCancelled(sink)) {
    basis.status = Status::Cancelled;
    return basis;
  }

  // 3. The leading eigenpairs of the (normalised) SCM.
  // n is moved off a degenerate eigenvalue: an eigenspace cut in two leaves the SFE depending on which basis the
  // solver returned (the humanoid at 2K: λ_20 = λ_21 = λ_22 to 1e-10, and the dense and sparse solvers' SFE
  // distances differed by 83%). The cut moves before the group of eigenvalues tied with the n-th, not after
  // it: Lanczos from one start vector finds an exactly repeated eigenvalue's copies only through rounding and
  // returned one of the three there. kTieLookahead more eigenpairs tell whether the n-th is tied with the next.
  const Index wanted = std::min<Index>(options.eigenpairs, mc - 1);
  const Index computed = std::min<Index>(wanted + kTieLookahead, mc - 1);
  const Eigenpairs sfe =
      options.dense
          ? wholeDenseLeading(a, computed)
          : leadingEigenpairs(a, computed, false, options.normalise ? 1.0 : std::numeric_limits<double>::quiet_NaN());
  const Index n = degeneracyFreeCut(sfe.values, wanted);
  basis.eigenvalues = sfe.values.head(n);
  basis.eigenvectors = sfe.vectors.leftCols(n);
  report(sink, 0.5, kStage);
  return basis;
}

SpectralResult spectralAnalysis(const Eigen::SparseMatrix<double>& scm, const SpectralOptions& options,
                                ProgressSink* sink) {
  const SfeBasis basis = sfeBasis(scm, options, sink);
  return spectralAnalysis(scm, basis, options, sink);
}

SpectralResult spectralAnalysis(const Eigen::SparseMatrix<double>& scm, const SfeBasis& basis,
                                const SpectralOptions& options, ProgressSink* sink) {
  validate(options);
  const auto mismatch = [] {
    return InputError("spectral analysis: the SFE basis was computed from another SCM or with other options");
  };
  if (scm.rows() != scm.cols() || basis.sampleCount != scm.rows() || !(basis.options == basisOptions(options)) ||
      (!basis.covered.empty() && basis.covered.back() >= scm.rows()))
    throw mismatch();
  if (basis.status == Status::Cancelled || isCancelled(sink)) return cancelledResult();

  const Index m = scm.rows();
  const std::vector<Index>& samples = basis.covered;
  const auto mc = static_cast<Index>(samples.size());
  SpectralResult result;
  result.labels.assign(static_cast<std::size_t>(m), -1);
  result.embedding = Eigen::MatrixXd::Zero(m, 0);
  if (mc < 2) {
    if (mc == 1) result.labels[samples[0]] = 0, result.clusterCount = 1;
    report(sink, 1.0, kStage);
    return result;
  }
  // The covered sub-matrix again, read in place: the self-tuning affinity's candidate neighbours are its
  // non-zeros.
  std::vector<Index> local(static_cast<std::size_t>(m), -1);
  for (Index i = 0; i < mc; ++i) local[samples[i]] = i;
  // The same arithmetic as in sfeBasis: a basis of another SCM with the same covered samples differs here.
  if (coveredDegrees(scm, samples, local).cwiseSqrt().cwiseInverse() != basis.invSqrtDegree) throw mismatch();
  const Eigen::VectorXd scale = options.normalise ? scaleBySample(basis.invSqrtDegree, samples, m) : Eigen::VectorXd();
  const SubMatrix a = coveredSubMatrix(scm, samples, local, options.normalise ? &scale : nullptr);

  // 4. SFE^t(x_i) = (λ_1^t ψ_1(x_i), …, λ_n^t ψ_n(x_i)) (§3.6; the printed SFE has a stray "b" and the SFD
  // sum lacks the square on |ψ_k(x_i) − ψ_k(x_j)|: SFD is the Euclidean distance in SFE space).
  const Eigen::VectorXd& eigenvalues = basis.eigenvalues;
  const Eigen::MatrixXd& eigenvectors = basis.eigenvectors;
  const Eigen::VectorXd& invSqrtDegree = basis.invSqrtDegree;
  const Index n = eigenvalues.size();
  result.eigenvalues.assign(eigenvalues.data(), eigenvalues.data() + n);
  result.embedding = Eigen::MatrixXd::Zero(m, n);
  RowMatrix points(mc, n);
  for (Index k = 0; k < n; ++k) {
    const double weight = signedPower(eigenvalues[k], options.diffusionTime);
    for (Index i = 0; i < mc; ++i) {
      const double psi = eigenvectors(i, k) * (options.normalise ? invSqrtDegree[i] : 1.0);
      points(i, k) = weight * psi;
      result.embedding(samples[i], k) = points(i, k);
    }
  }
  report(sink, 0.55, kStage);
  if (isCancelled(sink)) return cancelledResult();

  // λ^20 leaves coordinates of order 1e-10 and below; one global factor (no effect on kNN ranks, on the
  // self-tuning affinity or on k-means) keeps the arithmetic away from subnormals.
  const double rms = std::sqrt(points.squaredNorm() / static_cast<double>(points.size() > 0 ? points.size() : 1));
  if (rms > 0) points /= rms;

  // 5. Cluster count. The affinity spectrum is computed in every mode: it is what one looks at to pick a manual
  // count.
  int count = 1;
  const Index maxCount = std::min<Index>(options.maxClusters, mc - 1);  // c = M' would trivially align
  if (n > 0) {
    SparseMatrix affinity = selfTuningAffinity(a, points, options.affinityNeighbours, options.localScaleNeighbour);
    report(sink, 0.6, kStage);
    if (isCancelled(sink)) return cancelledResult();
    std::vector<Index> identity(static_cast<std::size_t>(mc));
    std::iota(identity.begin(), identity.end(), Index{0});
    const Eigenpairs spectrum = leadingEigenpairs(SubMatrix::whole(affinity, identity),
                                                  std::min<Index>(options.maxClusters + 1, mc), options.dense, 1.0);
    result.affinityEigenvalues.assign(spectrum.values.data(), spectrum.values.data() + spectrum.values.size());
    report(sink, 0.75, kStage);
    if (isCancelled(sink)) return cancelledResult();

    if (options.countMethod == ClusterCount::SelfTuning) {
      const Index candidates = std::min<Index>(maxCount, spectrum.vectors.cols());
      result.countScores.assign(static_cast<std::size_t>(candidates), 1.0);  // c = 1: one column aligns trivially
      // ZP's recursion: the rotated c − 1 vectors plus the next eigenvector start the search for c.
      RowMatrix rotated = spectrum.vectors.leftCols(1);
      double best = -1;
      for (Index c = 2; c <= candidates; ++c) {
        RowMatrix start(mc, c);
        start.leftCols(c - 1) = rotated;
        start.col(c - 1) = spectrum.vectors.col(c - 1);
        Alignment alignment = alignRotation(std::move(start));
        rotated = std::move(alignment.rotated);
        result.countScores[c - 1] = alignment.quality;
        best = std::max(best, alignment.quality);
        report(sink, 0.75 + 0.15 * static_cast<double>(c) / static_cast<double>(candidates), kStage);
        if (isCancelled(sink)) return cancelledResult();
      }
      // Each exactly separate component of the SCM graph (eigenvalue 1 of the normalised SCM) aligns
      // perfectly on its own, so up to their number every count scores 1 and the alignment says nothing about
      // how to split a component that holds the connected body. Beyond the paper: then the components are
      // taken as given and the alignment chooses among the larger counts (measured: K = 2 with 84% of a
      // humanoid in one cluster otherwise).
      const auto components = static_cast<Index>(componentColumns(result.eigenvalues, options.normalise));
      // Only when one component holds most of the samples (the connected body) is it split further; separate
      // blocks of similar size are the clusters. The component sizes come from the SCM's graph, not from the
      // supports of the eigenvectors of eigenvalue 1: the reference path's whole-matrix solver returns any basis
      // of that eigenspace, not the components' indicators.
      const Index largestComponent = components > 0 ? largestComponentSize(a) : 0;
      constexpr double kDominantShare = 0.75;
      const bool dominant = static_cast<double>(largestComponent) >= kDominantShare * static_cast<double>(mc);
      // Fewer clusters than separate components would join blocks that share no symmetry.
      const Index separate = std::clamp<Index>(components, 2, std::max<Index>(candidates, 2));
      const Index smallest = dominant && components >= 2 && components < candidates ? components + 1
                             : options.fewestOnTies                                 ? separate
                                                                                    : 2;
      constexpr double kFlatAlignment = 0.01;  // every count aligns to within this of perfectly
      double bestAllowed = -1;
      for (Index c = smallest; c <= candidates; ++c) bestAllowed = std::max(bestAllowed, result.countScores[c - 1]);
      if (smallest > 2) best = bestAllowed;
      // Among the counts that align as well as the best: the most (Zelnik-Manor & Perona), or, where every count
      // aligns (almost) perfectly (the affinity graph falls apart into more pieces than any count considered, so
      // the criterion says nothing), the fewest.
      bool uninformative = options.fewestOnTies && candidates >= smallest;
      for (Index c = smallest; c <= candidates && uninformative; ++c)
        uninformative = result.countScores[c - 1] >= 1.0 - kFlatAlignment;
      for (Index k = 0; k <= candidates - smallest; ++k) {
        const Index c = uninformative ? smallest + k : candidates - k;
        if (result.countScores[c - 1] >= best - kCountTolerance) {
          count = static_cast<int>(c);
          break;
        }
      }
    } else if (options.countMethod == ClusterCount::Eigengap) {
      const Index candidates = std::min<Index>(maxCount, spectrum.values.size() - 1);
      double best = -std::numeric_limits<double>::infinity();
      for (Index c = 1; c <= candidates; ++c) {
        result.countScores.push_back(spectrum.values[c - 1] - spectrum.values[c]);
        if (c >= 2 && result.countScores.back() > best) best = result.countScores.back(), count = static_cast<int>(c);
      }
    } else {
      count = static_cast<int>(std::min<Index>(options.clusterCount, mc));
    }
  }
  report(sink, 0.9, kStage);
  if (isCancelled(sink)) return cancelledResult();

  // 6. "Standard K-means clustering in the space of SFE" (§3.6), optionally on unit rows.
  if (options.rowNormalise) {
    for (Index i = 0; i < mc; ++i) {
      const double norm = points.row(i).norm();
      if (norm > 0) points.row(i) /= norm;
    }
  }
  std::vector<int> labels;
  if (!kMeansRows(points, count, options.kmeansRestarts, options.seed, sink, labels)) return cancelledResult();
  for (Index i = 0; i < mc; ++i) result.labels[samples[i]] = labels[i];
  result.clusterCount = relabelByFirstSample(result.labels);
  report(sink, 1.0, kStage);
  return result;
}

std::size_t componentColumns(const std::vector<double>& eigenvalues, bool normalised) {
  if (!normalised) return 0;
  std::size_t count = 0;
  while (count < eigenvalues.size() && eigenvalues[count] >= 1.0 - 1e-9) ++count;
  return count;
}

std::vector<int> kMeans(const Eigen::MatrixXd& data, int clusters, int restarts, std::uint64_t seed) {
  if (clusters < 1) throw ParameterError("k-means: the cluster count must be ≥ 1");
  if (restarts < 1) throw ParameterError("k-means: at least one restart is needed");
  std::vector<int> labels;
  kMeansRows(RowMatrix(data), clusters, restarts, seed, nullptr, labels);
  return labels;
}

double rotationAlignmentQuality(const Eigen::MatrixXd& vectors) { return alignRotation(RowMatrix(vectors)).quality; }

}  // namespace symskel::core
