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
/// `M^T M`, at most 15 x 15) instead of a Jacobi SVD of the tall `M`.
///
/// The normal equations square the condition number, so the Cholesky factor's reciprocal condition
/// estimate is checked: above `minimal_reciprocal_condition` the error stays below ~1e-9 relative; below
/// it (boundary corners, nearly collinear neighbourhoods) the system is solved by column-pivoting
/// Householder QR of `M`, which is as accurate as the SVD on full-rank systems.
class Normal_equations_svd_traits {
 public:
  using FT = double;
  using Vector = CGAL::Eigen_vector<FT>;
  using Matrix = CGAL::Eigen_matrix<FT>;

  /// below this reciprocal condition number of M^T M, QR is used (eps / 1e-6 ~ 2e-10 relative error).
  static constexpr double minimal_reciprocal_condition = 1e-6;

  /// solves `M X = B` in the least-squares sense; the solution is stored in `B`.
  /// \return an estimate of the condition number of `M`
  static FT solve(const Matrix& M, Vector& B) {
    using Small_matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 15, 15>;
    using Small_vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 15, 1>;
    const auto& A = M.eigen_object();
    const Eigen::Index m = A.cols();
    if (m <= 15) {
      Small_matrix normal_matrix = Small_matrix::Zero(m, m);
      normal_matrix.selfadjointView<Eigen::Lower>().rankUpdate(A.adjoint());
      const Small_vector right_side = A.adjoint() * B.eigen_object();
      const Eigen::LLT<Small_matrix> cholesky(normal_matrix);
      if (cholesky.info() == Eigen::Success) {
        const double reciprocal_condition = cholesky.rcond();
        if (reciprocal_condition > minimal_reciprocal_condition) {
          B.eigen_object() = cholesky.solve(right_side);
          return std::sqrt(1. / reciprocal_condition);
        }
      }
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    const Eigen::VectorXd solution = qr.solve(B.eigen_object());
    B.eigen_object() = solution;
    const auto diagonal = qr.matrixR().diagonal().cwiseAbs();
    return diagonal.minCoeff() > 0 ? diagonal.maxCoeff() / diagonal.minCoeff()
                                   : std::numeric_limits<double>::infinity();
  }
};

}  // namespace prominent

#endif  // PROMINENT_NORMAL_EQUATIONS_SVD_TRAITS_H
