// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_AGGREGATION_MULTIGRID_H
#define PROMINENT_SRC_CORE_AGGREGATION_MULTIGRID_H

// Smoothed-aggregation algebraic multigrid (Vanek, Mandel and Brezina, Computing 56, 1996) as a
// preconditioner of Eigen's iterative solvers, for Hermitian positive (semi-)definite sparse matrices,
// real or complex, such as the connection Laplacian of smooth_field_solver.h.
// - Aggregates are grown greedily on the graph of strong connections (|a_ij| large against
//   sqrt(a_ii a_jj)). Each member of an aggregate takes the phase -a_pq / |a_pq| of the connection to the
//   member q it joined through, composed up to the root, so the coarse space holds locally parallel
//   fields (for a real M-matrix every phase is 1: the classic piecewise constant prolongator).
// - The tentative prolongator is smoothed by one damped Jacobi step and coarse operators are Galerkin
//   products P^H A P; the coarsest level is factorised.
// - One application is one V-cycle whose smoother is l1 hybrid Gauss-Seidel (Baker, Falgout, Kolev and
//   Yang, SISC 33, 2011): Gauss-Seidel inside fixed blocks of rows, Jacobi between them, with the
//   couplings leaving the block added to the diagonal so it converges for any Hermitian positive
//   definite matrix. The forward sweep before the coarse correction and the backward sweep after it are
//   adjoint, so the preconditioner is Hermitian positive definite, as conjugate gradients require.
// Blocks depend on row indices only: the result is the same for any number of threads.
// The matrix handed to compute() must store both triangles (use `Eigen::Lower | Eigen::Upper` in CG) and,
// like Eigen's ConjugateGradient, the preconditioner keeps a view of it: it must outlive the solves. A
// compressed column-major matrix is read in place, as the rows of its conjugate (it is Hermitian).

#include "core/parallel.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "core/parallel.h"

namespace prominent::internal {

/// j is a strong neighbour of i when |a_ij| >= this * sqrt(a_ii a_jj): Vanek et al.'s value for
/// isotropic problems; it keeps near-zero cotangent weights (obtuse corners) from gluing aggregates.
constexpr double multigrid_strength_threshold = 0.08;
/// levels with at most this many unknowns are factorised: the factorisation is cheaper than another level.
constexpr Eigen::Index multigrid_coarsest_size = 2000;
/// coarsening that keeps more than this fraction of the unknowns is not worth a level.
constexpr double multigrid_minimal_coarsening = 0.8;
/// bounds the hierarchy whatever the coarsening rate.
constexpr std::size_t multigrid_maximal_levels = 25;
/// damping of the prolongator smoothing, times 1 / rho(D^-1 A): the standard 4/3 of smoothed aggregation.
constexpr double multigrid_prolongator_damping = 4. / 3.;
/// rows per Gauss-Seidel block and per parallel task: fixed so results do not depend on thread count,
/// large enough that few couplings cross blocks on a mesh in a locality-preserving order.
constexpr Eigen::Index multigrid_block_size = 4096;
/// relative diagonal shift of the coarsest factorisation, so a semi-definite operator factorises.
constexpr double multigrid_coarsest_shift = 1e-12;
/// a row with more entries than this, and than `multigrid_dense_row_factor` times the mean of its level,
/// is dense: a vertex of very high degree, such as the centre of a disk of triangles around one vertex.
/// Smoothed, its prolongator row would reach every aggregate around it and the Galerkin products would
/// couple them all: dense coarse levels (a 20,000-triangle disk: 500 times the fine operator's entries,
/// 3.4 GB in `prominent field`). Such a row keeps its tentative entry, unsmoothed. On meshes the longest
/// rows stay within a few times the mean at every level (1M-vertex relief: 9 to 94 entries, 1.4 to 1.7
/// times the mean): nothing changes there.
constexpr int multigrid_dense_row_length = 1000;
constexpr double multigrid_dense_row_factor = 20;

/// calls `body(begin, end)` on the fixed blocks of [0, n), in parallel.
template <typename Body>
void for_each_multigrid_block(Eigen::Index n, const Body& body) {
  const Eigen::Index blocks = (n + multigrid_block_size - 1) / multigrid_block_size;
  auto run = [&](Eigen::Index block) {
    body(block * multigrid_block_size, std::min(n, (block + 1) * multigrid_block_size));
  };
  if (blocks > 1) {
    parallel_for_each_index(
        std::size_t(blocks), 0, {}, [&](std::size_t block) { run(Eigen::Index(block)); }, 1);
    return;
  }
  for (Eigen::Index block = 0; block < blocks; ++block) run(block);
}

/// Smoothed-aggregation multigrid V-cycle; a model of Eigen's preconditioner concept (hence the
/// Eigen-style member names), e.g. `Eigen::ConjugateGradient<A, Eigen::Lower | Eigen::Upper,
/// Aggregation_multigrid<A>>`. `solve` uses workspace owned by the object: one solve at a time.
template <typename MatrixType>
class Aggregation_multigrid {
 public:
  using Scalar = typename MatrixType::Scalar;
  using RealScalar = typename Eigen::NumTraits<Scalar>::Real;
  using StorageIndex = typename MatrixType::StorageIndex;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

  Aggregation_multigrid() = default;

  /// builds the hierarchy of `matrix`.
  template <typename Matrix>
  explicit Aggregation_multigrid(const Matrix& matrix) {
    compute(matrix);
  }

  /// returns the number of rows of the fine operator.
  Eigen::Index rows() const { return levels_.empty() ? 0 : levels_.front().a.size; }
  /// returns the number of columns of the fine operator.
  Eigen::Index cols() const { return rows(); }

  /// does nothing: aggregation depends on the values, so all the work is in factorize().
  template <typename Matrix>
  Aggregation_multigrid& analyzePattern(const Matrix&) {
    return *this;
  }

  /// builds the hierarchy: aggregates, prolongators, Galerkin operators, coarsest factorisation.
  template <typename Matrix>
  Aggregation_multigrid& factorize(const Matrix& matrix) {
    levels_.clear();
    levels_.reserve(multigrid_maximal_levels);  // Eigen's sparse matrices would be copied, not moved
    levels_.emplace_back();
    set_fine_operator(matrix, levels_.back());
    while (true) {
      Level& level = levels_.back();
      set_smoother(level);
      if (level.a.size <= multigrid_coarsest_size || levels_.size() == multigrid_maximal_levels) break;
      Row_matrix prolongation = make_prolongation(level.a);
      if (prolongation.cols() == 0 ||
          double(prolongation.cols()) > multigrid_minimal_coarsening * double(level.a.size))
        break;
      level.restriction = prolongation.adjoint();
      Row_matrix coarse = multiply_galerkin(level.restriction, level.a, prolongation);
      level.prolongation = std::move(prolongation);
      levels_.emplace_back();
      levels_.back().owned = std::move(coarse);
      levels_.back().a = Rows(levels_.back().owned);
    }
    factorize_coarsest();
    for (std::size_t l = 0; l < levels_.size(); ++l) {
      if (l > 0) levels_[l].x.resize(levels_[l].a.size), levels_[l].b.resize(levels_[l].a.size);
      if (l + 1 < levels_.size()) levels_[l].r.resize(levels_[l].a.size);
    }
    return *this;
  }

  /// builds the hierarchy of `matrix`.
  template <typename Matrix>
  Aggregation_multigrid& compute(const Matrix& matrix) {
    return factorize(matrix);
  }

  /// \internal applies one V-cycle to `b`.
  template <typename Rhs, typename Dest>
  void _solve_impl(const Rhs& b, Dest& x) const {
    const Eigen::Ref<const Vector> right_side(b);
    if constexpr (std::is_same_v<Dest, Vector>) {
      if (x.data() == right_side.data()) {  // in place: the sweeps read b while writing x
        const Vector copy = right_side;
        cycle(0, copy.data(), x.data());
        return;
      }
      x.resize(rows());
      cycle(0, right_side.data(), x.data());
    } else {
      Vector solution(rows());
      cycle(0, right_side.data(), solution.data());
      x = solution;
    }
  }

  /// returns the V-cycle applied to `b` (an approximation of A^-1 b).
  template <typename Rhs>
  const Eigen::Solve<Aggregation_multigrid, Rhs> solve(const Eigen::MatrixBase<Rhs>& b) const {
    eigen_assert(!levels_.empty() && rows() == b.rows());
    return Eigen::Solve<Aggregation_multigrid, Rhs>(*this, b.derived());
  }

  /// returns Success, or NumericalIssue when the coarsest factorisation failed.
  Eigen::ComputationInfo info() const { return info_; }

  /// returns the number of levels of the hierarchy, the factorised one included.
  std::size_t number_of_levels() const { return levels_.size(); }

  /// returns the number of unknowns of level `l` (0 is the finest).
  Eigen::Index level_size(std::size_t l) const { return levels_[l].a.size; }

  /// returns the total number of nonzeros of all operators over that of the fine one.
  double operator_complexity() const {
    double total = 0;
    for (const Level& level : levels_) total += double(level.a.nonzeros());
    return levels_.empty() ? 0 : total / double(levels_.front().a.nonzeros());
  }

 private:
  using Row_matrix = Eigen::SparseMatrix<Scalar, Eigen::RowMajor, int>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Real_vector = Eigen::Matrix<RealScalar, Eigen::Dynamic, 1>;

  /// The rows of a compressed sparse matrix: a row-major one, or a column-major Hermitian one read as the
  /// rows of its conjugate.
  struct Rows {
    Eigen::Index size = 0;  ///< number of rows
    const int* outer = nullptr;
    const int* inner = nullptr;
    const Scalar* values = nullptr;
    bool is_conjugated = false;

    Rows() = default;
    explicit Rows(const Row_matrix& m)
        : size(m.rows()), outer(m.outerIndexPtr()), inner(m.innerIndexPtr()), values(m.valuePtr()) {}
    /// returns the value of stored entry `k`.
    Scalar value(int k) const { return is_conjugated ? Scalar(Eigen::numext::conj(values[k])) : values[k]; }
    /// returns the number of stored entries.
    Eigen::Index nonzeros() const { return size > 0 ? outer[size] : 0; }
  };

  /// calls `body(value)` where `value(k)` reads entry k of `a`: the conjugation is decided once, outside
  /// the loops of `body`.
  template <typename Body>
  static void with_entries(const Rows& a, const Body& body) {
    if (a.is_conjugated)
      body([&a](int k) { return Scalar(Eigen::numext::conj(a.values[k])); });
    else
      body([&a](int k) { return a.values[k]; });
  }

  struct Level {
    Row_matrix owned;              ///< the operator, unless it is the caller's fine matrix
    Rows a;                        ///< the operator of this level
    Real_vector inverse_diagonal;  ///< 1 / (a_ii + sum of |a_ij| leaving i's block)
    Row_matrix prolongation;       ///< from the next coarser level to this one
    Row_matrix restriction;        ///< its adjoint
    mutable Vector x, b, r;        ///< workspace: solution and right side (coarse levels), residual
  };

  /// views `matrix` as the fine operator when its storage allows, else copies it.
  template <typename Matrix>
  static void set_fine_operator(const Matrix& matrix, Level& level) {
    if constexpr (std::is_base_of_v<Eigen::SparseCompressedBase<Matrix>, Matrix> &&
                  std::is_same_v<typename Matrix::Scalar, Scalar> &&
                  std::is_same_v<typename Matrix::StorageIndex, int>) {
      if (matrix.isCompressed()) {
        level.a.size = matrix.outerSize();
        level.a.outer = matrix.outerIndexPtr();
        level.a.inner = matrix.innerIndexPtr();
        level.a.values = matrix.valuePtr();
        level.a.is_conjugated = !Matrix::IsRowMajor;
        return;
      }
    }
    level.owned = matrix;
    level.owned.makeCompressed();
    level.a = Rows(level.owned);
  }

  /// returns the `rows` x `cols` matrix whose row i sums the terms that `add_terms(i, add)` passes to
  /// `add(j, value)`; rows are built in parallel blocks, each with sorted columns.
  template <typename Terms>
  static Row_matrix assemble_rows(Eigen::Index rows, Eigen::Index cols, const Terms& add_terms) {
    const Eigen::Index blocks = (rows + multigrid_block_size - 1) / multigrid_block_size;
    struct Block_rows {
      std::vector<int> sizes, columns;
      std::vector<Scalar> values;
    };
    std::vector<Block_rows> parts(static_cast<std::size_t>(blocks));
    struct Accumulator {
      std::vector<Scalar> sums;
      std::vector<char> is_used;
    };
    Thread_local<Accumulator> accumulators([cols] {
      return Accumulator{std::vector<Scalar>(std::size_t(cols)), std::vector<char>(std::size_t(cols), 0)};
    });
    for_each_multigrid_block(rows, [&](Eigen::Index begin, Eigen::Index end) {
      Accumulator& accumulator = accumulators.local();
      Block_rows& part = parts[std::size_t(begin / multigrid_block_size)];
      part.sizes.reserve(std::size_t(end - begin));
      auto add = [&](int j, const Scalar& value) {
        if (!accumulator.is_used[j]) {
          accumulator.is_used[j] = 1, accumulator.sums[j] = value;
          part.columns.push_back(j);
        } else {
          accumulator.sums[j] += value;
        }
      };
      for (Eigen::Index i = begin; i < end; ++i) {
        const std::size_t first = part.columns.size();
        add_terms(i, add);
        std::sort(part.columns.begin() + std::ptrdiff_t(first), part.columns.end());
        for (std::size_t k = first; k < part.columns.size(); ++k) {
          part.values.push_back(accumulator.sums[part.columns[k]]);
          accumulator.is_used[part.columns[k]] = 0;
        }
        part.sizes.push_back(int(part.columns.size() - first));
      }
    });
    std::vector<int> offsets(std::size_t(blocks) + 1, 0);
    for (std::size_t block = 0; block < std::size_t(blocks); ++block)
      offsets[block + 1] = offsets[block] + int(parts[block].columns.size());
    Row_matrix matrix(rows, cols);
    matrix.makeCompressed();
    matrix.resizeNonZeros(offsets.back());
    int* outer = matrix.outerIndexPtr();
    for_each_multigrid_block(rows, [&](Eigen::Index begin, Eigen::Index) {
      const std::size_t block = std::size_t(begin / multigrid_block_size);
      const Block_rows& part = parts[block];
      int offset = offsets[block];
      for (std::size_t r = 0; r < part.sizes.size(); ++r) {
        outer[begin + Eigen::Index(r)] = offset;
        offset += part.sizes[r];
      }
      std::copy(part.columns.begin(), part.columns.end(), matrix.innerIndexPtr() + offsets[block]);
      std::copy(part.values.begin(), part.values.end(), matrix.valuePtr() + offsets[block]);
    });
    outer[rows] = offsets.back();
    return matrix;
  }

  /// returns the Galerkin operator `restriction (a prolongation)`. Storing `a prolongation` (about as many
  /// entries as `a` times a prolongator row) costs memory but computes each of its rows once instead of
  /// once per restriction entry reading it: on the 100k-vertex relief the three levels' products took
  /// 70 ms the other way.
  static Row_matrix multiply_galerkin(const Row_matrix& restriction, const Rows& a,
                                      const Row_matrix& prolongation) {
    const Rows p(prolongation);
    Row_matrix a_p;
    with_entries(a, [&](const auto& value) {
      a_p = assemble_rows(a.size, prolongation.cols(), [&](Eigen::Index i, auto& add) {
        for (int l = a.outer[i]; l < a.outer[i + 1]; ++l) {
          const Scalar factor = value(l);
          const int j = a.inner[l];
          for (int m = p.outer[j]; m < p.outer[j + 1]; ++m) add(p.inner[m], factor * p.values[m]);
        }
      });
    });
    const Rows r(restriction), q(a_p);
    return assemble_rows(r.size, a_p.cols(), [&](Eigen::Index c, auto& add) {
      for (int k = r.outer[c]; k < r.outer[c + 1]; ++k) {
        const Scalar factor = r.values[k];
        const int i = r.inner[k];
        for (int m = q.outer[i]; m < q.outer[i + 1]; ++m) add(q.inner[m], factor * q.values[m]);
      }
    });
  }

  /// returns the phase turning the value of q into the parallel value at p across entry a_pq.
  static Scalar alignment(const Scalar& a_pq) {
    const RealScalar modulus = std::sqrt(std::norm(a_pq));
    return modulus > 0 ? Scalar(-a_pq / modulus) : Scalar(1);
  }

  /// sets the l1 Gauss-Seidel diagonal of `level`.
  static void set_smoother(Level& level) {
    const Rows& a = level.a;
    level.inverse_diagonal.resize(a.size);
    for_each_multigrid_block(a.size, [&](Eigen::Index begin, Eigen::Index end) {
      for (Eigen::Index i = begin; i < end; ++i) {
        RealScalar diagonal = 0;
        for (int k = a.outer[i]; k < a.outer[i + 1]; ++k) {
          if (a.inner[k] == i)
            diagonal += std::real(a.values[k]);
          else if (a.inner[k] < begin || a.inner[k] >= end)
            diagonal += std::sqrt(std::norm(a.values[k]));
        }
        level.inverse_diagonal[i] = diagonal > 0 ? 1 / diagonal : 0;
      }
    });
  }

  /// returns the smoothed prolongator of `a` (no columns when nothing aggregates).
  static Row_matrix make_prolongation(const Rows& a) {
    const Eigen::Index n = a.size;
    Real_vector diagonal = Real_vector::Zero(n);
    RealScalar spectral_bound = 0;  // Gershgorin: rho(D^-1 A) <= max_i sum_j |a_ij| / a_ii
    for (Eigen::Index i = 0; i < n; ++i) {
      RealScalar row = 0;
      for (int k = a.outer[i]; k < a.outer[i + 1]; ++k) {
        row += std::sqrt(std::norm(a.values[k]));
        if (a.inner[k] == i) diagonal[i] = std::real(a.values[k]);
      }
      if (diagonal[i] > 0) spectral_bound = std::max(spectral_bound, row / diagonal[i]);
    }
    const RealScalar threshold2 = RealScalar(multigrid_strength_threshold * multigrid_strength_threshold);
    auto is_strong = [&](Eigen::Index i, int k) {
      const int j = a.inner[k];
      return j != i && std::norm(a.values[k]) >= threshold2 * diagonal[i] * diagonal[j];
    };

    // greedy aggregation: roots with untouched neighbourhoods, then stragglers join, then the rest
    std::vector<int> aggregate(std::size_t(n), -1);
    std::vector<Scalar> phase(std::size_t(n), Scalar(0));  // z_i = phase_i z_root: parallel to the root
    int count = 0;
    auto grow_from = [&](Eigen::Index root) {
      aggregate[root] = count, phase[root] = Scalar(1);
      for (int k = a.outer[root]; k < a.outer[root + 1]; ++k)
        if (is_strong(root, k) && aggregate[a.inner[k]] < 0)  // a_{j root} is the conjugate of a_{root j}
          aggregate[a.inner[k]] = count, phase[a.inner[k]] = alignment(Eigen::numext::conj(a.value(k)));
      ++count;
    };
    for (Eigen::Index i = 0; i < n; ++i) {
      if (aggregate[i] >= 0) continue;
      bool is_free = false;
      for (int k = a.outer[i]; k < a.outer[i + 1]; ++k) {
        if (!is_strong(i, k)) continue;
        if (aggregate[a.inner[k]] >= 0) {
          is_free = false;
          break;
        }
        is_free = true;
      }
      if (is_free) grow_from(i);
    }
    std::vector<char> is_rooted(std::size_t(n), 0);
    for (Eigen::Index i = 0; i < n; ++i) is_rooted[i] = aggregate[i] >= 0;
    // joins the aggregate of the strongest neighbour that is in one (and rooted if `rooted_only`)
    auto join_strongest = [&](Eigen::Index i, bool rooted_only) {
      RealScalar best = 0;
      int via = -1;
      Scalar entry(0);
      for (int k = a.outer[i]; k < a.outer[i + 1]; ++k) {
        const int j = a.inner[k];
        if (is_strong(i, k) && aggregate[j] >= 0 && (is_rooted[j] || !rooted_only) &&
            std::norm(a.values[k]) > best)
          best = std::norm(a.values[k]), via = j, entry = a.value(k);
      }
      if (via < 0) return false;
      aggregate[i] = aggregate[via], phase[i] = alignment(entry) * phase[via];
      return true;
    };
    for (Eigen::Index i = 0; i < n; ++i)
      if (aggregate[i] < 0) join_strongest(i, true);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (aggregate[i] >= 0) continue;
      bool has_strong = false, has_free_neighbour = false;
      for (int k = a.outer[i]; k < a.outer[i + 1]; ++k)
        if (is_strong(i, k)) has_strong = true, has_free_neighbour |= aggregate[a.inner[k]] < 0;
      if (has_free_neighbour || (has_strong && !join_strongest(i, false))) grow_from(i);
    }
    if (count == 0) return Row_matrix(n, 0);

    // tentative prolongator (unit columns) smoothed by damped Jacobi: P = (I - omega D^-1 A) T
    std::vector<int> sizes(std::size_t(count), 0);
    for (Eigen::Index i = 0; i < n; ++i)
      if (aggregate[i] >= 0) ++sizes[aggregate[i]];
    for (Eigen::Index i = 0; i < n; ++i)
      if (aggregate[i] >= 0) phase[i] /= std::sqrt(RealScalar(sizes[aggregate[i]]));
    const RealScalar omega =
        RealScalar(multigrid_prolongator_damping) / std::max(spectral_bound, RealScalar(1));
    const double dense_length = std::max(double(multigrid_dense_row_length),
                                         multigrid_dense_row_factor * double(a.nonzeros()) / double(n));
    return assemble_rows(n, count, [&](Eigen::Index i, auto& add) {
      if (aggregate[i] >= 0) add(aggregate[i], phase[i]);
      if (!(diagonal[i] > 0) || double(a.outer[i + 1] - a.outer[i]) > dense_length) return;
      const RealScalar scale = omega / diagonal[i];
      for (int k = a.outer[i]; k < a.outer[i + 1]; ++k)
        if (aggregate[a.inner[k]] >= 0) add(aggregate[a.inner[k]], -scale * a.value(k) * phase[a.inner[k]]);
    });
  }

  /// factorises the last level.
  void factorize_coarsest() {
    const Rows& rows = levels_.back().a;
    Row_matrix a(rows.size, rows.size);
    a.resizeNonZeros(int(rows.nonzeros()));
    std::copy(rows.outer, rows.outer + rows.size + 1, a.outerIndexPtr());
    std::copy(rows.inner, rows.inner + rows.nonzeros(), a.innerIndexPtr());
    for (Eigen::Index i = 0; i < rows.size; ++i)
      for (int k = rows.outer[i]; k < rows.outer[i + 1]; ++k)
        a.valuePtr()[k] = rows.value(k) + (rows.inner[k] == i ? RealScalar(multigrid_coarsest_shift) *
                                                                    std::abs(std::real(rows.values[k]))
                                                              : RealScalar(0));
    coarsest_.compute(Eigen::SparseMatrix<Scalar>(a));
    info_ = coarsest_.info() == Eigen::Success ? Eigen::Success : Eigen::NumericalIssue;
  }

  /// sets x to the V-cycle of level `l` applied to b.
  void cycle(std::size_t l, const Scalar* b_data, Scalar* x_data) const {
    const Level& level = levels_[l];
    const Rows& a = level.a;
    const Eigen::Index n = a.size;
    Eigen::Map<const Vector> b(b_data, n);
    Eigen::Map<Vector> x(x_data, n);
    if (l + 1 == levels_.size()) {
      x = coarsest_.solve(b);
      return;
    }
    const Level& coarse = levels_[l + 1];
    const RealScalar* inverse_diagonal = level.inverse_diagonal.data();
    Scalar* r = level.r.data();
    with_entries(a, [&](const auto& value) {
      // forward sweep from x = 0: couplings leaving the block meet zeros
      for_each_multigrid_block(n, [&](Eigen::Index begin, Eigen::Index end) {
        for (Eigen::Index i = begin; i < end; ++i) {
          Scalar sum = b_data[i];
          for (int k = a.outer[i]; k < a.outer[i + 1]; ++k)
            if (a.inner[k] >= begin && a.inner[k] < i) sum -= value(k) * x_data[a.inner[k]];
          x_data[i] = sum * inverse_diagonal[i];
        }
      });
      for_each_multigrid_block(n, [&](Eigen::Index begin, Eigen::Index end) {
        for (Eigen::Index i = begin; i < end; ++i) {
          Scalar sum = b_data[i];
          for (int k = a.outer[i]; k < a.outer[i + 1]; ++k) sum -= value(k) * x_data[a.inner[k]];
          r[i] = sum;
        }
      });
    });
    multiply_add(Rows(level.restriction), r, coarse.b.data(), false);
    cycle(l + 1, coarse.b.data(), coarse.x.data());
    multiply_add(Rows(level.prolongation), coarse.x.data(), x_data, true);
    std::copy(x_data, x_data + n, r);  // the values of the other blocks before the sweep
    with_entries(a, [&](const auto& value) {
      for_each_multigrid_block(n, [&](Eigen::Index begin, Eigen::Index end) {
        for (Eigen::Index i = end - 1; i >= begin; --i) {
          Scalar sum = b_data[i];
          for (int k = a.outer[i]; k < a.outer[i + 1]; ++k) {
            const int j = a.inner[k];
            sum -= value(k) * (j >= begin && j < end ? x_data[j] : r[j]);
          }
          x_data[i] += sum * inverse_diagonal[i];
        }
      });
    });
  }

  /// y = m x, or y += m x when `is_adding`.
  static void multiply_add(const Rows& m, const Scalar* x, Scalar* y, bool is_adding) {
    for_each_multigrid_block(m.size, [&](Eigen::Index begin, Eigen::Index end) {
      for (Eigen::Index i = begin; i < end; ++i) {
        Scalar sum(0);
        for (int k = m.outer[i]; k < m.outer[i + 1]; ++k) sum += m.values[k] * x[m.inner[k]];
        y[i] = is_adding ? Scalar(y[i] + sum) : sum;
      }
    });
  }

  std::vector<Level> levels_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Scalar>> coarsest_;
  Eigen::ComputationInfo info_ = Eigen::Success;
};

}  // namespace prominent::internal

#endif  // PROMINENT_SRC_CORE_AGGREGATION_MULTIGRID_H
