// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Per-vertex jet fitting (doc/method.md §2) with CGAL::Monge_via_jet_fitting, and the conversion of CGAL's
// Monge form to prominent's conventions (doc/method.md §1): CGAL orders the principal curvatures by signed
// value and counts them positive when the surface bends towards the Monge normal; prominent orders them
// by magnitude and counts them positive on convex bulges, i.e. k = -k_CGAL once the Monge normal agrees
// with the mesh's area-weighted normal.

#include <prominent/Normal_equations_svd_traits.h>
#include <prominent/core/differential_quantities.h>
#include "core/neighborhood.h"
#include "core/parallel.h"

#include "core/jet_fitting.h"
#include "core/tangent_frame.h"

#include <CGAL/Eigen_svd.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <numeric>
#include <vector>

namespace prominent::internal {

/// how much a neighbourhood too small for the jet may grow: extra rings, or radius factor per step.
constexpr int maximal_widening_steps = 3;
constexpr double radius_widening_factor = 1.5;
/// fits with a condition number above this are counted as ill-conditioned.
constexpr double ill_conditioned_threshold = 1e12;

/// The per-vertex fit, in prominent's conventions, and how it went.
struct Local_fit {
  Jet_quantities quantities;
  bool is_widened = false;
  bool is_ill_conditioned = false;
};

template <typename SvdTraits>
class Differential_quantities_estimator {
  using Local_kernel = CGAL::Simple_cartesian<double>;
  using Local_point = Local_kernel::Point_3;

 public:
  Differential_quantities_estimator(const Array_mesh& mesh, const Differential_quantities_settings& settings)
      : settings_(settings), flat_(mesh) {
    CGAL_precondition(settings.degree >= 2 && settings.degree <= 4);
    CGAL_precondition(settings.rings >= 1 || settings.radius.value > 0);
    result_.number_of_vertices = flat_.size();
    result_.median_edge_length = mesh.median_edge_length;
    result_.jet_degree = settings.degree;
    if (settings.radius.value > 0)
      result_.neighborhood_radius = settings.radius.resolve(result_.median_edge_length);
    else
      result_.neighborhood_rings = settings.rings;
  }

  /// fits every vertex into `out`.
  Differential_quantities_result run(std::vector<Jet_quantities>& out) {
    std::vector<Index> every(flat_.size());
    std::iota(every.begin(), every.end(), Index(0));
    return run(every, out);
  }

  /// fits the vertices `only` into `out` (sized to the vertex count).
  Differential_quantities_result run(const std::vector<Index>& only, std::vector<Jet_quantities>& out) {
    std::vector<Local_fit> fits(only.size());
    Thread_local<Scratch> scratch([this] { return Scratch(flat_.size()); });
    parallel_for_each_index(only.size(), settings_.threads, settings_.progress,
                            [&](std::size_t k) { fits[k] = fit_vertex(only[k], scratch.local()); });
    out.assign(flat_.size(), Jet_quantities{});
    for (std::size_t k = 0; k < only.size(); ++k) take(fits[k], out[only[k]]);
    return result_;
  }

 private:
  struct Scratch {
    explicit Scratch(std::size_t n) : gatherer(n) {}
    Neighborhood_gatherer gatherer;
    std::vector<Index> neighborhood;
    std::vector<Local_point> points;
    Jet_fitting<SvdTraits> fitting;
  };

  std::size_t number_of_jet_coefficients() const {
    return std::size_t((settings_.degree + 1) * (settings_.degree + 2) / 2);
  }

  void gather(Index i, int step, Scratch& scratch) const {
    if (result_.neighborhood_radius > 0)
      scratch.gatherer.gather_ball(flat_, i,
                                   result_.neighborhood_radius * std::pow(radius_widening_factor, step),
                                   scratch.neighborhood);
    else
      scratch.gatherer.gather_rings(flat_, i, settings_.rings + step, scratch.neighborhood);
  }

  Local_fit fit_vertex(Index i, Scratch& scratch) const {
    Local_fit fit;
    const Eigen::Vector3d mesh_normal = area_weighted_vertex_normal(flat_, i);
    // a margin over the number of unknowns keeps the least-squares problem overdetermined
    const std::size_t needed = number_of_jet_coefficients() + 1;
    int step = 0;
    for (gather(i, step, scratch); scratch.neighborhood.size() < needed && step < maximal_widening_steps;)
      gather(i, ++step, scratch);
    if (scratch.neighborhood.size() < needed || mesh_normal.squaredNorm() == 0) return fallback(mesh_normal);
    fit.is_widened = step > 0;

    scratch.points.clear();
    for (Index j : scratch.neighborhood) {
      const Eigen::Vector3d& p = flat_.points[j];
      scratch.points.emplace_back(p.x(), p.y(), p.z());
    }
    Jet_fitting<SvdTraits>& fitting = scratch.fitting;
    const int monge_degree = std::min(settings_.degree, 3);
    auto form = fitting.fit(scratch.points.begin(), scratch.points.end(), std::size_t(settings_.degree),
                            std::size_t(monge_degree));
    form.comply_wrt_given_normal(Local_kernel::Vector_3(mesh_normal.x(), mesh_normal.y(), mesh_normal.z()));
    fit.is_ill_conditioned = !(fitting.condition_number() < ill_conditioned_threshold);

    auto to_eigen = [](const Local_kernel::Vector_3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); };
    const Eigen::Vector3d d1 = to_eigen(form.maximal_principal_direction());
    const Eigen::Vector3d d2 = to_eigen(form.minimal_principal_direction());
    const double kappa1 = -form.principal_curvatures(0), kappa2 = -form.principal_curvatures(1);
    std::array<double, 4> cubic{};
    if (monge_degree >= 3)
      for (int k = 0; k < 4; ++k) cubic[k] = -form.third_order_coefficients(k);
    Jet_quantities& q = fit.quantities;
    q.normal = to_eigen(form.normal_direction());
    if (std::abs(kappa1) >= std::abs(kappa2)) {
      q.t1 = d1, q.t2 = d2, q.k1 = kappa1, q.k2 = kappa2, q.b = cubic;
    } else {
      // new frame (x, y) = (Y, -X) of the Monge frame (X, Y): t1 = d2, t2 = normal x d2 = -d1
      q.t1 = d2, q.t2 = -d1, q.k1 = kappa2, q.k2 = kappa1;
      q.b = {cubic[3], -cubic[2], cubic[1], -cubic[0]};
    }
    const bool finite = q.normal.allFinite() && q.t1.allFinite() && q.t2.allFinite() && std::isfinite(q.k1) &&
                        std::isfinite(q.k2);
    return finite ? fit : fallback(mesh_normal);
  }

  /// writes `fit` to `out` and counts it.
  void take(const Local_fit& fit, Jet_quantities& out) {
    out = fit.quantities;
    result_.number_of_fallbacks += fit.quantities.is_fallback;
    result_.number_of_widened += fit.is_widened;
    result_.number_of_ill_conditioned += fit.is_ill_conditioned;
  }

  static Local_fit fallback(const Eigen::Vector3d& mesh_normal) {
    Local_fit fit;
    Jet_quantities& q = fit.quantities;
    q.is_fallback = true;
    q.normal = mesh_normal.squaredNorm() > 0 ? mesh_normal : Eigen::Vector3d::UnitZ();
    q.t1 = any_orthogonal(q.normal);
    q.t2 = q.normal.cross(q.t1);
    return fit;
  }

  Differential_quantities_settings settings_;
  const Array_mesh& flat_;
  Differential_quantities_result result_;
};

}  // namespace prominent::internal

namespace prominent::core {

Differential_quantities_result estimate_differential_quantities(
    const Array_mesh& mesh, const Differential_quantities_settings& settings,
    std::vector<Jet_quantities>& out) {
  if (settings.solver == Jet_solver::cgal_svd)
    return internal::Differential_quantities_estimator<CGAL::Eigen_svd>(mesh, settings).run(out);
  return internal::Differential_quantities_estimator<Normal_equations_svd_traits>(mesh, settings).run(out);
}

Differential_quantities_result estimate_differential_quantities_at(
    const Array_mesh& mesh, const Differential_quantities_settings& settings, const std::vector<Index>& only,
    std::vector<Jet_quantities>& out) {
  if (settings.solver == Jet_solver::cgal_svd)
    return internal::Differential_quantities_estimator<CGAL::Eigen_svd>(mesh, settings).run(only, out);
  return internal::Differential_quantities_estimator<Normal_equations_svd_traits>(mesh, settings)
      .run(only, out);
}

}  // namespace prominent::core
