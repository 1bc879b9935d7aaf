// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "core/aggregation_multigrid.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <cmath>
#include <complex>
#include <random>
#include <vector>

namespace {

using Complex = std::complex<double>;
using Complex_matrix = Eigen::SparseMatrix<Complex>;
using Complex_vector = Eigen::VectorXcd;
using Real_matrix = Eigen::SparseMatrix<double>;
using prominent::internal::Aggregation_multigrid;

template <typename Matrix>
using Multigrid_cg =
    Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper, Aggregation_multigrid<Matrix>>;

/// relative distance allowed between the multigrid-CG and the direct solutions.
constexpr double solution_tolerance = 1e-8;
/// relative residual asked of CG when its solution is compared with the direct one.
constexpr double tight_residual = 1e-13;
/// relative asymmetry allowed in <x, M^-1 y> = <M^-1 x, y>: rounding only.
constexpr double hermitian_tolerance = 1e-10;
/// grid side of the comparisons: 10^4 unknowns, several levels and several smoothing blocks.
constexpr int grid_side = 100;

/// How the phases of a test connection relate to each other.
enum class Phases {
  consistent,  ///< theta_ij = phi_j - phi_i: a flat connection, parallel fields exist
  curved,      ///< consistent plus a small error per edge, as on a curved surface
  random       ///< independent per edge: a frustrated connection, well conditioned already
};

/// largest error per edge of the curved connection (radians).
constexpr double edge_curvature = 0.2;

/// returns a connection Laplacian on a side x side triangulated grid: off-diagonals -w e^{i theta},
/// diagonal the sum of the row's weights, plus a Dirichlet-like term on the left column.
Complex_matrix make_connection_laplacian(int side, Phases phases, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> weight(0.2, 2.), angle(-M_PI, M_PI),
      error(-edge_curvature, edge_curvature);
  const int n = side * side;
  std::vector<double> potential(static_cast<std::size_t>(n));
  for (double& phi : potential) phi = angle(random);
  std::vector<Eigen::Triplet<Complex>> entries;
  std::vector<double> diagonal(std::size_t(n), 0.);
  auto connect = [&](int i, int j) {
    const double w = weight(random);
    double theta = potential[j] - potential[i];
    if (phases == Phases::curved) theta += error(random);
    if (phases == Phases::random) theta = angle(random);
    entries.emplace_back(i, j, -w * std::polar(1., theta));
    entries.emplace_back(j, i, -w * std::polar(1., -theta));
    diagonal[i] += w, diagonal[j] += w;
  };
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const int i = y * side + x;
      if (x + 1 < side) connect(i, i + 1);
      if (y + 1 < side) connect(i, i + side);
      if (x + 1 < side && y + 1 < side) connect(i, i + side + 1);
      if (x == 0) diagonal[i] += weight(random);
    }
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, diagonal[i]);
  Complex_matrix a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

Complex_vector make_random_vector(Eigen::Index n, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  Complex_vector v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = Complex(normal(random), normal(random));
  return v;
}

/// returns the CG iterations needed with preconditioner Preconditioner to reach `tolerance` on a z = b.
template <typename Preconditioner>
Eigen::Index count_iterations(const Complex_matrix& a, const Complex_vector& b, double tolerance) {
  Eigen::ConjugateGradient<Complex_matrix, Eigen::Lower | Eigen::Upper, Preconditioner> cg(a);
  cg.setTolerance(tolerance);
  const Complex_vector z = cg.solve(b);
  EXPECT_EQ(cg.info(), Eigen::Success);
  return cg.iterations();
}

/// checks that multigrid CG (at least two levels, and an operator complexity below `complexity` when it is
/// given) solves a x = b to the direct solution.
void expect_multigrid_solves_like_direct(const Complex_matrix& a, const Complex_vector& b,
                                         double complexity = 0) {
  Eigen::SimplicialLDLT<Complex_matrix> direct(a);
  ASSERT_EQ(direct.info(), Eigen::Success);
  const Complex_vector expected = direct.solve(b);
  Multigrid_cg<Complex_matrix> cg(a);
  ASSERT_EQ(cg.info(), Eigen::Success);
  EXPECT_GE(cg.preconditioner().number_of_levels(), 2u);
  if (complexity > 0) {
    EXPECT_LT(cg.preconditioner().operator_complexity(), complexity);
  }
  cg.setTolerance(tight_residual);
  const Complex_vector z = cg.solveWithGuess(b, Complex_vector::Zero(a.rows()));
  EXPECT_EQ(cg.info(), Eigen::Success);
  EXPECT_LT((z - expected).norm(), solution_tolerance * expected.norm());
}

class AggregationMultigridPhases : public ::testing::TestWithParam<Phases> {};
INSTANTIATE_TEST_SUITE_P(AggregationMultigrid, AggregationMultigridPhases,
                         ::testing::Values(Phases::consistent, Phases::curved, Phases::random));

TEST_P(AggregationMultigridPhases, ConvergesToTheDirectSolution) {
  const Complex_matrix a = make_connection_laplacian(grid_side, GetParam(), 1);
  const Complex_vector b = make_random_vector(a.rows(), 2);
  expect_multigrid_solves_like_direct(a, b);
}

TEST(AggregationMultigrid, NeedsFarFewerIterationsThanJacobiOnSmoothConnections) {
  for (const Phases phases : {Phases::consistent, Phases::curved}) {
    const Complex_matrix a = make_connection_laplacian(grid_side, phases, 3);
    const Complex_vector b = make_random_vector(a.rows(), 4);
    constexpr double tolerance = 1e-8;
    const Eigen::Index multigrid = count_iterations<Aggregation_multigrid<Complex_matrix>>(a, b, tolerance);
    const Eigen::Index jacobi = count_iterations<Eigen::DiagonalPreconditioner<Complex>>(a, b, tolerance);
    EXPECT_LT(4 * multigrid, jacobi) << multigrid << " multigrid vs " << jacobi << " Jacobi iterations";
  }
}

TEST_P(AggregationMultigridPhases, IsHermitianPositiveDefinite) {
  const Complex_matrix a = make_connection_laplacian(grid_side, GetParam(), 5);
  const Aggregation_multigrid<Complex_matrix> multigrid(a);
  for (unsigned trial = 0; trial < 3; ++trial) {
    const Complex_vector x = make_random_vector(a.rows(), 10 + 2 * trial);
    const Complex_vector y = make_random_vector(a.rows(), 11 + 2 * trial);
    const Complex_vector mx = multigrid.solve(x), my = multigrid.solve(y);
    EXPECT_LT(std::abs(x.dot(my) - mx.dot(y)), hermitian_tolerance * x.norm() * my.norm());
    EXPECT_GT(x.dot(mx).real(), 0);
    EXPECT_LT(std::abs(x.dot(mx).imag()), hermitian_tolerance * x.norm() * mx.norm());
  }
}

TEST(AggregationMultigrid, SolvesARealLaplacianWithDirichletRows) {
  const Complex_matrix connection = make_connection_laplacian(grid_side, Phases::consistent, 6);
  const Real_matrix a = Real_matrix(connection.cwiseAbs());  // same graph, off-diagonals -> +w
  Real_matrix laplacian = a;
  for (int k = 0; k < laplacian.outerSize(); ++k)
    for (Real_matrix::InnerIterator it(laplacian, k); it; ++it)
      if (it.row() != it.col()) it.valueRef() = -it.value();
  const Eigen::VectorXd b = make_random_vector(a.rows(), 7).real();
  const Eigen::VectorXd expected = Eigen::SimplicialLDLT<Real_matrix>(laplacian).solve(b);
  Multigrid_cg<Real_matrix> cg(laplacian);
  cg.setTolerance(tight_residual);
  const Eigen::VectorXd z = cg.solve(b);
  EXPECT_EQ(cg.info(), Eigen::Success);
  EXPECT_LT((z - expected).norm(), solution_tolerance * expected.norm());
}

TEST(AggregationMultigrid, ResultDoesNotDependOnThreadCount) {
  const Complex_matrix a = make_connection_laplacian(grid_side, Phases::random, 8);
  const Complex_vector b = make_random_vector(a.rows(), 9);
  auto apply = [&] {
    const Aggregation_multigrid<Complex_matrix> multigrid(a);
    return Complex_vector(multigrid.solve(b));
  };
  const Complex_vector parallel = apply();
#ifdef CGAL_LINKED_WITH_TBB
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
#endif
  const Complex_vector sequential = apply();
  EXPECT_EQ((parallel - sequential).cwiseAbs().maxCoeff(), 0.);
}

TEST(AggregationMultigrid, AVertexOfVeryHighDegreeKeepsTheCoarseLevelsSparse) {
  // The connection Laplacian of a disk of 20,000 triangles around one vertex: the centre's row has 20,000
  // entries. Smoothed, its prolongator row reached every aggregate and the coarse levels were dense: the
  // operators held 500 times the entries of the fine one, and this test took 233 s and 5.3 GB (`prominent
  // field` on such a disk: 3.4 GB). Unsmoothed, the levels stay sparse, and the solution is the direct one.
  constexpr int rim = 20000;
  std::mt19937 random(10);
  std::uniform_real_distribution<double> weight(0.2, 2.), angle(-M_PI, M_PI);
  std::vector<double> potential(rim + 1);
  for (double& phi : potential) phi = angle(random);
  std::vector<Eigen::Triplet<Complex>> entries;
  std::vector<double> diagonal(rim + 1, 0.);
  const auto connect = [&](int i, int j, double w) {
    const double theta = potential[std::size_t(j)] - potential[std::size_t(i)];
    entries.emplace_back(i, j, -w * std::polar(1., theta));
    entries.emplace_back(j, i, -w * std::polar(1., -theta));
    diagonal[std::size_t(i)] += w, diagonal[std::size_t(j)] += w;
  };
  for (int k = 0; k < rim; ++k) {
    connect(0, 1 + k, weight(random));
    connect(1 + k, 1 + (k + 1) % rim, 100 * weight(random));  // rim edges: large cotangent weights
  }
  diagonal[1] += 1;  // a Dirichlet-like term: definite
  for (int i = 0; i <= rim; ++i) entries.emplace_back(i, i, diagonal[std::size_t(i)]);
  Complex_matrix a(rim + 1, rim + 1);
  a.setFromTriplets(entries.begin(), entries.end());
  const Complex_vector b = make_random_vector(a.rows(), 11);
  expect_multigrid_solves_like_direct(a, b, 3.);
}

}  // namespace
