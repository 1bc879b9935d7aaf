// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// The normal-equations SvdTraits against CGAL's default Eigen_svd: the same least-squares solutions,
// and a condition number that never under-states the true one where the normal equations were used.

#include <prominent/Normal_equations_svd_traits.h>

#include <CGAL/Eigen_svd.h>
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <random>

namespace {

using Traits = prominent::Normal_equations_svd_traits;

/// the design matrix of a bivariate polynomial of `degree` at `count` points of the box
/// [-1, 1] x [-aspect, aspect], and a random right side.
std::pair<Traits::Matrix, Traits::Vector> jet_system(int degree, int count, double aspect, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1, 1);
  const int unknowns = (degree + 1) * (degree + 2) / 2;
  Traits::Matrix M(count, unknowns);
  Traits::Vector B(count);
  for (int row = 0; row < count; ++row) {
    const double x = uniform(random), y = aspect * uniform(random);
    int column = 0;
    for (int d = 0; d <= degree; ++d)
      for (int j = 0; j <= d; ++j) M.set(row, column++, std::pow(x, d - j) * std::pow(y, j));
    B.set(row, uniform(random));
  }
  return {M, B};
}

/// the 2-norm condition number of M, from its singular values.
double condition_number(const Traits::Matrix& M) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M.eigen_object());
  const auto& s = svd.singularValues();
  return s[0] / s[s.size() - 1];
}

TEST(NormalEquationsSvdTraits, SolvesLikeTheSvdAndBoundsTheCondition) {
  for (int degree : {2, 3, 4}) {
    const int unknowns = (degree + 1) * (degree + 2) / 2;
    for (unsigned seed = 1; seed <= 20; ++seed) {
      auto [M, B] = jet_system(degree, unknowns + 2 + int(seed % 9), 1., seed);
      Traits::Vector reference = B;
      CGAL::Eigen_svd::solve(M, reference);
      const double condition = Traits::solve(M, B);
      EXPECT_LT((B.eigen_object() - reference.eigen_object()).norm(), 1e-8 * reference.eigen_object().norm())
          << "degree " << degree << " seed " << seed;
      // the 1-norm bound of cond(M^T M) is at least cond_2(M^T M) / N, so its root at least
      // cond_2(M) / sqrt(N)
      EXPECT_GE(condition * std::sqrt(double(unknowns)), condition_number(M) * (1 - 1e-9));
    }
  }
}

TEST(NormalEquationsSvdTraits, FallsBackToQrOnIllConditionedSystems) {
  // points squeezed onto a thin strip: M^T M is too ill-conditioned for the normal equations
  auto [M, B] = jet_system(3, 40, 1e-4, 7);
  ASSERT_GT(condition_number(M), 1e3);
  Traits::Vector reference = B;
  CGAL::Eigen_svd::solve(M, reference);
  const double condition = Traits::solve(M, B);
  EXPECT_GT(condition, 1e3);
  // both minimise |M x - B|: the residual norms agree even where the solutions spread
  const auto [M2, B2] = jet_system(3, 40, 1e-4, 7);
  const double ours = (M2.eigen_object() * B.eigen_object() - B2.eigen_object()).norm();
  const double svd = (M2.eigen_object() * reference.eigen_object() - B2.eigen_object()).norm();
  EXPECT_NEAR(ours, svd, 1e-9 * B2.eigen_object().norm());
}

TEST(NormalEquationsSvdTraits, SolvesOtherSizesByQr) {
  // 4 unknowns: not a jet size, always QR
  auto [M, B] = jet_system(3, 30, 1., 3);
  Traits::Matrix narrow(30, 4);
  for (int row = 0; row < 30; ++row)
    for (int column = 0; column < 4; ++column) narrow.set(row, column, M.eigen_object()(row, column));
  Traits::Vector reference = B;
  CGAL::Eigen_svd::solve(narrow, reference);
  Traits::solve(narrow, B);
  EXPECT_LT((B.eigen_object().head(4) - reference.eigen_object().head(4)).norm(), 1e-10);
}

}  // namespace
