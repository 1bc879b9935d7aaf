// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_NORMAL_EQUATIONS_SVD_TRAITS_H
#define PROMINENT_NORMAL_EQUATIONS_SVD_TRAITS_H

#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include <cmath>
#include <limits>

namespace prominent {

/// A model of CGAL's `SvdTraits` concept for `CGAL::Monge_via_jet_fitting` that solves the jet's
/// least-squares system through its normal equations (a Cholesky factorisation of the small
/// `M^T M`: 6 x 6, 10 x 10 or 15 x 15 for jets of degree 2, 3 or 4) instead of a Jacobi SVD of the tall
/// `M`.
///
/// The normal equations square the condition number, so they are used only when an upper bound of
/// their 1-norm condition number, `|A|_1 |L^-1|_1 |L^-1|_inf` from the Cholesky factor `L` of
/// `A = M^T M`, stays below 1 / `minimal_reciprocal_condition`: the error then stays below ~1e-9
/// relative. Otherwise (boundary corners, nearly collinear neighbourhoods) the system is solved by
/// column-pivoting Householder QR of `M`, which is as accurate as the SVD on full-rank systems. The
/// bound costs one small triangular inverse, a third of Eigen's iterative `rcond()` estimate, and unlike
/// that estimate it never under-states the condition number.
class Normal_equations_svd_traits {
 public:
  using FT = double;
  using Vector = CGAL::Eigen_vector<FT>;
  using Matrix = CGAL::Eigen_matrix<FT>;

  /// below this reciprocal condition number of M^T M, QR is used (eps / 1e-6 ~ 2e-10 relative error).
  static constexpr double minimal_reciprocal_condition = 1e-6;

  /// solves `M X = B` in the least-squares sense; the solution is stored in `B`.
  /// \return an estimate of the condition number of `M` (an upper bound where the normal equations
  ///         were used)
  static FT solve(const Matrix& M, Vector& B) {
    FT condition = 0;
    switch (M.eigen_object().cols()) {
      case 6:
        if (solve_normal_equations<6>(M, B, condition)) return condition;
        break;
      case 10:
        if (solve_normal_equations<10>(M, B, condition)) return condition;
        break;
      case 15:
        if (solve_normal_equations<15>(M, B, condition)) return condition;
        break;
      default:
        break;
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(M.eigen_object());
    const Eigen::VectorXd solution = qr.solve(B.eigen_object());
    B.eigen_object() = solution;
    const auto diagonal = qr.matrixR().diagonal().cwiseAbs();
    return diagonal.minCoeff() > 0 ? diagonal.maxCoeff() / diagonal.minCoeff()
                                   : std::numeric_limits<double>::infinity();
  }

 private:
  /// solves by the normal equations of the N unknowns if they are well conditioned; returns whether
  /// it did, with the bound of the condition number of `M` (the square root of that of `M^T M`).
  template <int N>
  static bool solve_normal_equations(const Matrix& M, Vector& B, FT& condition) {
    using Normal_matrix = Eigen::Matrix<double, N, N>;
    const auto& A = M.eigen_object();
    Normal_matrix normal_matrix = Normal_matrix::Zero();
    normal_matrix.template selfadjointView<Eigen::Lower>().rankUpdate(A.adjoint());
    const Eigen::LLT<Normal_matrix> cholesky(normal_matrix);
    if (cholesky.info() != Eigen::Success) return false;
    const Normal_matrix inverse_factor = cholesky.matrixL().solve(Normal_matrix::Identity());
    const double normal_norm = Normal_matrix(normal_matrix.template selfadjointView<Eigen::Lower>())
                                   .cwiseAbs()
                                   .colwise()
                                   .sum()
                                   .maxCoeff();
    const double inverse_norm = inverse_factor.cwiseAbs().colwise().sum().maxCoeff() *
                                inverse_factor.cwiseAbs().rowwise().sum().maxCoeff();
    const double reciprocal_condition = 1. / (normal_norm * inverse_norm);
    if (!(reciprocal_condition > minimal_reciprocal_condition)) return false;
    const Eigen::Matrix<double, N, 1> right_side = A.adjoint() * B.eigen_object();
    B.eigen_object() = cholesky.solve(right_side);
    condition = std::sqrt(1. / reciprocal_condition);
    return true;
  }
};

}  // namespace prominent

#endif  // PROMINENT_NORMAL_EQUATIONS_SVD_TRAITS_H
