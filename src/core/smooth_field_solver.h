// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_SMOOTH_FIELD_SOLVER_H
#define PROMINENT_SRC_CORE_SMOOTH_FIELD_SOLVER_H

// The smoothest tangent field equal to given directions on constrained vertices (paper Eq. 3, 5, 6 with
// the corrections of doc/method.md §7): one complex unknown per vertex, z_p = e^{i m phi_p} with m = 2 for a
// line field (doubled angle: s and -s are the same direction) and m = 1 for the paper's vector field.
// The Dirichlet energy sum_edges w_pj |z_p - e^{i m theta_pj} z_j|^2 gives the Hermitian positive
// semi-definite connection Laplacian L (L_pp = sum_j w_pj, L_pj = -w_pj e^{i m theta_pj}). Hard
// constraints solve L_FF z_F = -L_FK z_K; soft ones minimise the energy plus
// lambda sum_p beta_p |z_p - e^{i m psi_p}|^2 d_p with d_p the vertex's total weight. A connected component
// without any constraint gets a tiny pull towards the given directions instead of a singular system.

#include <prominent/core/array_mesh.h>
#include <prominent/core/smooth_field.h>
#include "core/aggregation_multigrid.h"
#include "core/connection_laplacian.h"
#include "core/parallel.h"

#include <CGAL/Eigen_solver_traits.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <complex>
#include <deque>
#include <utility>
#include <vector>

namespace prominent {

namespace internal {

using Complex = std::complex<double>;
using Complex_matrix = Eigen::SparseMatrix<Complex>;
using Complex_vector = Eigen::Matrix<Complex, Eigen::Dynamic, 1>;

/// relative weight of the pull towards the given directions in components without constraints: the
/// field there is r smoothed over ~1/sqrt(pull) ~ 30 edges. The pull is also the smallest eigenvalue of
/// such a component's block, which bounds CG's convergence: on the dragon (437k vertices, 138 components
/// without features) 1e-6 took 66 iterations and 1e-3 takes 25 (13 on a one-component relief).
constexpr double unconstrained_pull = 1e-3;
/// below this fraction of the typical magnitude, a solved z carries no reliable direction.
constexpr double vanishing_magnitude = 1e-9;

/// Input per vertex: unit normal, tangent direction r (any length; zero means none), and beta in [0, 1].
struct Field_input {
  std::vector<Eigen::Vector3d> normals, directions;
  std::vector<double> betas;
};

class Smooth_field_solver {
 public:
  Smooth_field_solver(const Array_mesh& flat, const Field_input& input, const Smooth_field_settings& settings)
      : flat_(flat),
        input_(input),
        settings_(settings),
        m_(settings.representation == Field_representation::line ? 2 : 1) {
    const std::size_t n = flat.size();
    u_.resize(n);
    for (std::size_t i = 0; i < n; ++i) u_[i] = any_orthogonal(input.normals[i]);
    connection_ = make_connection(flat, input.normals, u_);
    result_.number_of_degenerate_corners = connection_.number_of_degenerate_corners;
  }

  /// solves; writes unit tangent directions into `field` (one per vertex).
  Smooth_field_result run(std::vector<Eigen::Vector3d>& field) {
    const std::size_t n = flat_.size();
    std::vector<Complex> target(n, Complex(0));
    std::vector<char> has_direction(n, 0);
    for (std::size_t p = 0; p < n; ++p) {
      const Eigen::Vector3d& r = input_.directions[p];
      const double tangential = (r - r.dot(input_.normals[p]) * input_.normals[p]).norm();
      if (tangential > 0 && std::isfinite(tangential)) {
        has_direction[p] = 1;
        target[p] = std::polar(1., m_ * frame_angle(u_[p], input_.normals[p], r));
      }
    }
    if (m_ == 1) orient_consistently(target, has_direction);

    std::vector<char> is_constrained(n, 0);
    for (std::size_t p = 0; p < n; ++p) is_constrained[p] = has_direction[p] && input_.betas[p] > 0.5;
    std::vector<double> pull = component_pulls(is_constrained);

    // unknowns: every vertex with soft constraints, else the free ones
    const bool soft = settings_.constraint_weight > 0;
    std::vector<long> unknown(n, -1);
    std::vector<Index> unknowns;
    std::vector<Complex> z(target);
    for (std::size_t p = 0; p < n; ++p) {
      if (!soft && is_constrained[p]) continue;
      if (degree(p) == 0) continue;  // isolated: keeps its own direction
      unknown[p] = long(unknowns.size());
      unknowns.push_back(Index(p));
    }
    for (std::size_t p = 0; p < n; ++p) result_.number_of_constrained += is_constrained[p];
    result_.number_of_free = n - result_.number_of_constrained;
    if (!unknowns.empty())
      solve(unknowns, unknown, target, is_constrained, pull, z);
    else
      result_.is_solved = true;

    field.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
      Complex value = z[p];
      if (!(std::abs(value) > vanishing_magnitude) || !std::isfinite(std::abs(value))) {
        if (unknown[p] >= 0) ++result_.number_of_vanishing;
        value = has_direction[p] ? target[p] : Complex(1);
      }
      const double phi = std::arg(value) / m_;
      const Eigen::Vector3d v = input_.normals[p].cross(u_[p]);
      field[p] = std::cos(phi) * u_[p] + std::sin(phi) * v;
    }
    return result_;
  }

 private:
  double degree(std::size_t p) const {
    double sum = 0;
    for (Index k = flat_.neighbor_offsets[p]; k < flat_.neighbor_offsets[p + 1]; ++k)
      sum += connection_.weights[k];
    return sum;
  }

  Complex transport_factor(Index k) const { return std::polar(1., m_ * connection_.angles[k]); }

  /// flips vector constraints so that neighbours agree, by a breadth-first traversal of each component.
  void orient_consistently(std::vector<Complex>& target, const std::vector<char>& has_direction) const {
    const std::size_t n = flat_.size();
    std::vector<Complex> reference(n, Complex(0));
    std::vector<char> seen(n, 0);
    for (std::size_t seed = 0; seed < n; ++seed) {
      if (seen[seed]) continue;
      seen[seed] = 1;
      reference[seed] = has_direction[seed] ? target[seed] : Complex(1);
      std::deque<Index> queue{Index(seed)};
      while (!queue.empty()) {
        const Index p = queue.front();
        queue.pop_front();
        for (Index k = flat_.neighbor_offsets[p]; k < flat_.neighbor_offsets[p + 1]; ++k) {
          const Index j = flat_.neighbors[k];
          if (seen[j]) continue;
          seen[j] = 1;
          // p's reference expressed in j's frame: the inverse transport of edge (p, j)
          const Complex expected = reference[p] * std::conj(transport_factor(Index(k)));
          if (has_direction[j] && std::real(target[j] * std::conj(expected)) < 0) target[j] = -target[j];
          reference[j] = has_direction[j] ? target[j] : expected;
          queue.push_back(j);
        }
      }
    }
  }

  /// per vertex: the pull weight of its component (0 where the component has a constraint).
  std::vector<double> component_pulls(const std::vector<char>& is_constrained) {
    const std::size_t n = flat_.size();
    std::vector<double> pull(n, 0.);
    std::vector<char> seen(n, 0);
    std::vector<Index> component;
    for (std::size_t seed = 0; seed < n; ++seed) {
      if (seen[seed]) continue;
      component.assign(1, Index(seed));
      seen[seed] = 1;
      bool constrained = false;
      for (std::size_t k = 0; k < component.size(); ++k) {
        const Index p = component[k];
        constrained = constrained || is_constrained[p];
        for (Index e = flat_.neighbor_offsets[p]; e < flat_.neighbor_offsets[p + 1]; ++e)
          if (!seen[flat_.neighbors[e]])
            seen[flat_.neighbors[e]] = 1, component.push_back(flat_.neighbors[e]);
      }
      if (constrained || component.size() < 2) continue;
      ++result_.number_of_unconstrained_components;
      for (Index p : component) pull[p] = unconstrained_pull;
    }
    return pull;
  }

  void solve(const std::vector<Index>& unknowns, const std::vector<long>& unknown,
             const std::vector<Complex>& target, const std::vector<char>& is_constrained,
             const std::vector<double>& pull, std::vector<Complex>& z) {
    const bool soft = settings_.constraint_weight > 0;
    using Solver_traits_cg =
        CGAL::Eigen_solver_traits<Eigen::ConjugateGradient<Complex_matrix, Eigen::Lower | Eigen::Upper,
                                                           Aggregation_multigrid<Complex_matrix>>>;
    using Solver_traits_direct = CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Complex_matrix>>;
    // Assembled in place in compressed columns, straight from the adjacency (no triplets, no copy): column
    // p of the Hermitian matrix holds the conjugates of row p's entries, the diagonal and the unknown
    // neighbours joined by a non-zero weight, sorted by row. Columns are independent, so in parallel.
    const Eigen::Index size = Eigen::Index(unknowns.size());
    // the int constructor: CGAL 5.5's size_t one reads its is-symmetric flag before setting it (UBSan)
    typename Solver_traits_cg::Matrix matrix(static_cast<int>(size), static_cast<int>(size));
    Complex_matrix& A = matrix.eigen_object();
    A.resize(size, size);
    int* outer = A.outerIndexPtr();
    outer[0] = 0;
    for (std::size_t column = 0; column < unknowns.size(); ++column) {
      const Index p = unknowns[column];
      int count = 1;
      for (Index k = flat_.neighbor_offsets[p]; k < flat_.neighbor_offsets[p + 1]; ++k)
        count += connection_.weights[k] != 0 && unknown[flat_.neighbors[k]] >= 0;
      outer[column + 1] = outer[column] + count;
    }
    A.resizeNonZeros(outer[size]);
    int* inner = A.innerIndexPtr();
    Complex* values = A.valuePtr();
    Complex_vector b = Complex_vector::Zero(size);
    parallel_for_each_index(unknowns.size(), 0, {}, [&](std::size_t column) {
      const Index p = unknowns[column];
      const double d = degree(p);
      double diagonal = d * (1 + pull[p]);
      Complex right_side = d * pull[p] * target[p];
      if (soft && is_constrained[p]) {
        const double weight = settings_.constraint_weight * input_.betas[p] * d;
        diagonal += weight;
        right_side += weight * target[p];
      }
      const int first = outer[column];
      int entry = first;
      inner[entry] = int(column), values[entry] = Complex(diagonal), ++entry;
      for (Index k = flat_.neighbor_offsets[p]; k < flat_.neighbor_offsets[p + 1]; ++k) {
        if (connection_.weights[k] == 0) continue;
        const Index j = flat_.neighbors[k];
        const Complex off = -connection_.weights[k] * transport_factor(k);  // entry (p, j)
        if (unknown[j] >= 0)
          inner[entry] = int(unknown[j]), values[entry] = std::conj(off), ++entry;
        else
          right_side -= off * z[j];  // a known value: constrained, or isolated
      }
      b[Eigen::Index(column)] = right_side;
      for (int a = first + 1; a < entry; ++a)  // insertion sort: a handful of entries
        for (int c = a; c > first && inner[c - 1] > inner[c]; --c)
          std::swap(inner[c - 1], inner[c]), std::swap(values[c - 1], values[c]);
    });
    Complex_vector x(b.size());
    const Complex_vector guess = warm_start(unknowns, unknown, is_constrained, z);
    Complex scale = 1;
    if (settings_.solver == Field_solver::direct) {
      Solver_traits_direct traits;
      typename Solver_traits_direct::Vector right_side(std::size_t(b.size())),
          solution(std::size_t(b.size()));
      right_side = b;
      result_.is_solved = traits.factor(matrix, scale) && traits.linear_solver(right_side, solution);
      x = solution;
    } else {
      Solver_traits_cg traits;
      traits.solver().setTolerance(settings_.tolerance);
      traits.solver().setMaxIterations(settings_.maximal_iterations);
      if (traits.factor(matrix, scale)) {
        x = traits.solver().solveWithGuess(b, guess);
        result_.iterations = std::size_t(traits.solver().iterations());
        result_.is_solved = traits.solver().info() == Eigen::Success;
      }
    }
    const double b_norm = b.norm();
    result_.relative_residual =
        b_norm > 0 ? (matrix.eigen_object() * x - b).norm() / b_norm : (matrix.eigen_object() * x).norm();
    for (std::size_t row = 0; row < unknowns.size(); ++row) z[unknowns[row]] = x[Eigen::Index(row)];
  }

  /// a start for the iterative solver: each unknown takes the value of the nearest known vertex (in
  /// hops), transported along the traversal.
  Complex_vector warm_start(const std::vector<Index>& unknowns, const std::vector<long>& unknown,
                            const std::vector<char>& is_constrained, const std::vector<Complex>& z) const {
    const std::size_t n = flat_.size();
    std::vector<Complex> value(n, Complex(0));
    std::vector<char> reached(n, 0);
    std::deque<Index> queue;
    for (std::size_t p = 0; p < n; ++p)
      if (is_constrained[p] || (unknown[p] < 0 && std::abs(z[p]) > 0)) {
        value[p] = z[p], reached[p] = 1, queue.push_back(Index(p));
      }
    while (!queue.empty()) {
      const Index p = queue.front();
      queue.pop_front();
      for (Index k = flat_.neighbor_offsets[p]; k < flat_.neighbor_offsets[p + 1]; ++k) {
        const Index j = flat_.neighbors[k];
        if (reached[j]) continue;
        reached[j] = 1;
        value[j] = value[p] * std::conj(transport_factor(k));
        queue.push_back(j);
      }
    }
    Complex_vector guess(Eigen::Index(unknowns.size()));
    for (std::size_t row = 0; row < unknowns.size(); ++row)
      guess[Eigen::Index(row)] = reached[unknowns[row]] ? value[unknowns[row]] : z[unknowns[row]];
    return guess;
  }

  const Array_mesh& flat_;
  const Field_input& input_;
  Smooth_field_settings settings_;
  int m_;
  std::vector<Eigen::Vector3d> u_;
  Connection connection_;
  Smooth_field_result result_;
};

}  // namespace internal
}  // namespace prominent

#endif  // PROMINENT_SRC_CORE_SMOOTH_FIELD_SOLVER_H
