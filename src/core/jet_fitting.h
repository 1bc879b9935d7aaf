// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_JET_FITTING_H
#define PROMINENT_SRC_CORE_JET_FITTING_H

// CGAL's jet fitting (CGAL::Monge_via_jet_fitting) with a leaner filling of its least-squares matrix.
// The fit runs CGAL's own steps in CGAL's order (PCA frame, preconditioned Vandermonde matrix, SvdTraits
// solve, Monge basis and coefficients); only the filling step is ours: CGAL's computes every monomial
// x^(k-i) y^i / ((k-i)! i! h^k) with three calls to std::pow, which measured 35 % of the whole fit once
// the solve is fast; here the powers come from running products, and the matrices and the transformed
// points are kept between calls instead of reallocated. The result differs from CGAL's by rounding only.

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <array>
#include <vector>

namespace prominent::internal {

template <typename SvdTraits>
class Jet_fitting : public CGAL::Monge_via_jet_fitting<CGAL::Simple_cartesian<double>,
                                                       CGAL::Simple_cartesian<double>, SvdTraits> {
  using Base =
      CGAL::Monge_via_jet_fitting<CGAL::Simple_cartesian<double>, CGAL::Simple_cartesian<double>, SvdTraits>;
  using Point_3 = typename Base::Point_3;
  using Aff_transformation = typename Base::Aff_transformation;

 public:
  using Monge_form = typename Base::Monge_form;
  static constexpr int maximal_degree = 4;

  /// fits a jet of degree `d` to the points [begin, end), the first being the point of interest, and
  /// returns its Monge form of degree `dprime`, as `CGAL::Monge_via_jet_fitting::operator()` does.
  /// \pre 1 <= dprime <= d <= 4, and at least (d+1)(d+2)/2 points
  template <typename InputIterator>
  Monge_form fit(InputIterator begin, InputIterator end, std::size_t d, std::size_t dprime) {
    CGAL_precondition(dprime >= 1 && dprime <= d && d <= std::size_t(maximal_degree));
    this->deg = int(d);
    this->deg_monge = int(dprime);
    this->nb_d_jet_coeff = int((d + 1) * (d + 2) / 2);
    this->nb_input_pts = int(end - begin);
    CGAL_precondition(this->nb_input_pts >= this->nb_d_jet_coeff);
    Monge_form monge_form;
    monge_form.set_up(dprime);
    matrix_.resize(std::size_t(this->nb_input_pts), std::size_t(this->nb_d_jet_coeff));
    heights_.resize(std::size_t(this->nb_input_pts));
    this->compute_PCA(begin, end);
    fill_matrix(begin, end, int(d));
    this->solve_linear_system(matrix_, heights_);
    this->compute_Monge_basis(heights_.vector(), monge_form);
    if (dprime >= 3) this->compute_Monge_coefficients(heights_.vector(), dprime, monge_form);
    return monge_form;
  }

 private:
  // the same matrix as CGAL's fill_matrix: row per point, column k(k+1)/2 + i holds
  // x^(k-i) y^i / ((k-i)! i! h^k) in the PCA frame centred on the first point, h the mean |x|,|y|
  template <typename InputIterator>
  void fill_matrix(InputIterator begin, InputIterator end, int d) {
    this->translate_p0 = Aff_transformation(CGAL::TRANSLATION, CGAL::ORIGIN - *begin);
    const Aff_transformation to_fitting = this->change_world2fitting * this->translate_p0;
    fitted_.clear();
    double precondition = 0;
    for (InputIterator it = begin; it != end; ++it) {
      fitted_.push_back(to_fitting(*it));
      precondition += std::abs(fitted_.back().x()) + std::abs(fitted_.back().y());
    }
    precondition /= 2 * this->nb_input_pts;
    this->preconditionning = precondition;
    std::array<double, maximal_degree + 1> inverse_factorial{1, 1, 1. / 2, 1. / 6, 1. / 24};
    for (std::size_t row = 0; row < fitted_.size(); ++row) {
      const double x = fitted_[row].x() / precondition, y = fitted_[row].y() / precondition;
      std::array<double, maximal_degree + 1> x_power{1}, y_power{1};
      for (int k = 1; k <= d; ++k) x_power[k] = x_power[k - 1] * x, y_power[k] = y_power[k - 1] * y;
      heights_.set(row, fitted_[row].z());
      for (int k = 0; k <= d; ++k)
        for (int i = 0; i <= k; ++i)
          matrix_.set(row, std::size_t(k * (k + 1) / 2 + i),
                      x_power[k - i] * y_power[i] * inverse_factorial[k - i] * inverse_factorial[i]);
    }
  }

  typename SvdTraits::Matrix matrix_;
  typename SvdTraits::Vector heights_;
  std::vector<Point_3> fitted_;
};

}  // namespace prominent::internal

#endif  // PROMINENT_SRC_CORE_JET_FITTING_H
