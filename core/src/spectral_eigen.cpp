// The eigensolvers of the spectral stage (§3.6): the leading eigenpairs of a symmetric sparse matrix read in place
// (SubMatrix), per connected component, by shift-invert Lanczos on a sparse LDLᵀ factorisation where that is
// affordable, plain restarted Lanczos otherwise and the dense solver for small components (spectral.cpp says why).
#include "spectral_internal.h"

#include "symskel/core/parallel.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymEigsSolver.h>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <vector>

namespace symskel::core::spectral_detail {

namespace {

constexpr Index kDenseBelow = 60;          // components smaller than this use the dense solver directly
constexpr Index kDenseFallbackMax = 3000;  // largest component the dense solver may take when Lanczos fails
constexpr double kTolerance = 1e-6;
constexpr double kShiftGap = 1e-4;  // σ − (upper bound of the eigenvalues); 1e-3 / 1e-5: 12% / 10% more work at 2K
constexpr double kShiftTolerance = 1e-10;       // on the shifted-inverted eigenvalues (cheap there: few restarts)
constexpr double kMaxFillRatio = 40;            // Cholesky fill beyond this many times A's non-zeros: plain Lanczos
constexpr double kMaxFactorWork = 4e9;          // Σ c_k² of the factor beyond this (some seconds): plain Lanczos
constexpr Index kParallelComponentsFrom = 200;  // matrices smaller than this solve their components in one thread

}  // namespace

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

}  // namespace symskel::core::spectral_detail
