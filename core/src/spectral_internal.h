// The parts of the spectral stage (§3.6, spectral.cpp) that its files share: the eigensolvers of symmetric sparse
// matrices read in place (spectral_eigen.cpp), Zelnik-Manor & Perona's self-tuning affinity and rotation search
// (self_tuning.cpp) and seeded k-means (kmeans.cpp). Internal to core: not installed.
#pragma once

#include "symskel/core/progress.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstdint>
#include <vector>

namespace symskel::core::spectral_detail {

using SparseMatrix = Eigen::SparseMatrix<double>;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Eigen::Index;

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

// ---- spectral_eigen.cpp ----

// Component of each vertex of the graph of the off-diagonal non-zeros of the symmetric `a`, numbered in the
// order of their smallest vertex.
std::vector<int> connectedComponents(const SubMatrix& a, int& count);

// The `count` leading eigenpairs of the symmetric `a`, computed per connected component and merged (ties in
// order of the components' smallest vertex). `dense`: each component by the dense solver (the reference path's
// affinity). `bound`: an upper bound of the eigenvalues, NaN when unknown.
Eigenpairs leadingEigenpairs(const SubMatrix& a, Index count, bool dense, double bound);

// The reference path: the dense solver on the whole matrix at once, its components not separated.
Eigenpairs wholeDenseLeading(const SubMatrix& a, Index count);

// The size of the largest connected component of the graph of `a`'s off-diagonal non-zeros.
Index largestComponentSize(const SubMatrix& a);

// ---- self_tuning.cpp ----

// ZP's affinity on the SFE (`points`, one row per covered sample) among each sample's SCM neighbours; returns
// L = D^-1/2 A D^-1/2.
SparseMatrix selfTuningAffinity(const SubMatrix& scm, const RowMatrix& points, int neighbours, int localScale);

struct Alignment {
  double quality = 1.0;
  RowMatrix rotated;
};

// ZP's rotation of the columns of `z` that best aligns its rows with the axes, and its quality in [0, 1].
Alignment alignRotation(RowMatrix z);

// ---- kmeans.cpp ----

// Renumbers `labels` in the order of each cluster's first sample (−1 kept); returns the cluster count.
int relabelByFirstSample(std::vector<int>& labels);

// Seeded k-means++ with restarts on the rows of `x`; false when cancelled between restarts.
bool kMeansRows(const RowMatrix& x, int clusters, int restarts, std::uint64_t seed, ProgressSink* sink,
                std::vector<int>& labels);

}  // namespace symskel::core::spectral_detail
