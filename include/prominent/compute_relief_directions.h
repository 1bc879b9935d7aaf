// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_COMPUTE_RELIEF_DIRECTIONS_H
#define PROMINENT_COMPUTE_RELIEF_DIRECTIONS_H

#include <prominent/core/relief_directions.h>
#include <prominent/compute_base_normals.h>
#include <prominent/internal/height_image_fit.h>
#include <prominent/internal/mesh_arrays.h>
#include <prominent/internal/mesh_scale.h>
#include <prominent/internal/parallel.h>
#include <prominent/internal/step_edge_fit.h>
#include <prominent/length.h>
#include <prominent/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

namespace prominent {


namespace internal {

/// default R in units of l: a 3.5 l disk holds ~40 neighbours, which averages scanner noise of 0.3 l
/// out of the step fit while staying inside a feature's width; chosen by the field benchmark (a 2.5 l
/// disk gave a 2 degrees larger median error at noise 0.3 l, benchmark/RESULTS.md).
constexpr double default_fit_radius_factor = 3.5;
/// a neighbourhood too small for a cubic grows by this factor, at most this many times.
constexpr double fit_radius_widening_factor = 1.5;
constexpr int maximal_fit_radius_widenings = 2;
/// below this |<nbar, n>| (the surface at more than ~89.9 degrees from its base), the lift along nbar
/// divides by almost zero and is replaced by the orthogonal projection on the tangent plane.
constexpr double minimal_lift_denominator = 1e-3;

inline Length default_fit_radius() {
  return edge_lengths(default_fit_radius_factor);
}

/// returns a unit vector orthogonal to the unit vector `n`.
inline Eigen::Vector3d orthogonal_unit_vector(const Eigen::Vector3d& n) {
  const Eigen::Vector3d axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(axis).normalized();
}

/// The relief direction of one vertex.
struct Relief_direction {
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double residual = 1, strength = 0, curvature = 0;
  bool is_widened = false, is_quadratic = false, is_failed = false, is_projected = false;
};

/// Relief direction g and step-edge residual eps_r (Kolomenkin et al., IJCV 2011, §3 and Eq. 4, after
/// their CVPR 2009 relief edges; METHOD.md §2-3): at each vertex p, the neighbours within R (by
/// connectivity) give the height image over the base plane (e1, e2, nbar_p); a bivariate cubic is fitted
/// to it, the best step edge on the disk of radius R gives the direction n_phi across the step, oriented
/// uphill, and g is n_phi lifted along nbar onto the tangent plane of the surface:
///   g = normalize(u - (<u, n_p> / <nbar_p, n_p>) nbar_p),  u = cos(phi) e1 + sin(phi) e2.
/// The fit runs in units of R (coordinates / R): it is well conditioned and scale invariant.
template <typename FlatMesh>
class Relief_direction_estimator {
 public:
  Relief_direction_estimator(const FlatMesh& flat, const std::vector<Eigen::Vector3d>& base_normals,
                             const std::vector<Eigen::Vector3d>& normals, double radius)
      : flat_(flat), base_normals_(base_normals), normals_(normals), radius_(radius) {}

  /// computes every vertex's relief direction with at most `threads` threads.
  std::vector<Relief_direction> run(int threads, const std::function<void(double)>& progress,
                                    Relief_directions_result& result) const {
    std::vector<Relief_direction> directions(flat_.size());
    Thread_local<Scratch> scratch([this] { return Scratch(flat_.size()); });
    const std::vector<Index> order =
        morton_order(flat_.points);  // for the cache; results do not depend on it
    parallel_for_each_index(flat_.size(), threads, progress, [&](std::size_t k) {
      directions[order[k]] = estimate(order[k], scratch.local());
    });
    for (const Relief_direction& d : directions) {
      result.number_of_widened += d.is_widened;
      result.number_of_quadratic_fits += d.is_quadratic;
      result.number_of_failures += d.is_failed;
      result.number_of_projected += d.is_projected;
    }
    result.number_of_vertices = flat_.size();
    result.fit_radius = radius_;
    return directions;
  }

 private:
  struct Scratch {
    explicit Scratch(std::size_t n) : gatherer(n) {}
    Neighborhood_gatherer gatherer;
    std::vector<Index> neighborhood;
    std::vector<Eigen::Vector3d> points;
  };

  Relief_direction estimate(Index i, Scratch& scratch) const {
    const Eigen::Vector3d& base_normal = base_normals_[i];
    const Eigen::Vector3d& normal = normals_[i];
    Relief_direction relief;
    if (base_normal.squaredNorm() == 0 || normal.squaredNorm() == 0)
      return failure(relief, base_normal, normal);
    const Eigen::Vector3d e1 = orthogonal_unit_vector(base_normal), e2 = base_normal.cross(e1);

    double radius = radius_;
    scratch.gatherer.gather_ball(flat_, i, radius, scratch.neighborhood);
    for (int step = 0;
         step < maximal_fit_radius_widenings && scratch.neighborhood.size() < minimal_cubic_fit_points;
         ++step) {
      radius *= fit_radius_widening_factor;
      scratch.gatherer.gather_ball(flat_, i, radius, scratch.neighborhood);
      relief.is_widened = true;
    }
    const Eigen::Vector3d& p = flat_.points[i];
    scratch.points.clear();
    for (Index j : scratch.neighborhood) {
      const Eigen::Vector3d q = (flat_.points[j] - p) / radius;
      scratch.points.emplace_back(q.dot(e1), q.dot(e2), q.dot(base_normal));
    }
    const Height_image_fit fit = fit_height_image(scratch.points.data(), scratch.points.size());
    if (!fit.is_valid()) return failure(relief, base_normal, normal);
    relief.is_quadratic = fit.degree < 3;

    const Step_edge_fit step = fit_step_edge(fit.image, 1.);
    const Eigen::Vector3d u = std::cos(step.angle) * e1 + std::sin(step.angle) * e2;
    const double denominator = base_normal.dot(normal);
    Eigen::Vector3d lifted;
    if (std::abs(denominator) >= minimal_lift_denominator) {
      lifted = u - (u.dot(normal) / denominator) * base_normal;
    } else {
      lifted = u - u.dot(normal) * normal;
      relief.is_projected = true;
    }
    const double length = lifted.norm();
    if (!(length > 0) || !std::isfinite(length)) return failure(relief, base_normal, normal);
    relief.direction = lifted / length;
    relief.residual = step.relative_residual;
    relief.strength = step.height_variation * radius;
    relief.curvature = normal_curvature(fit.image, step.angle) / radius;
    return relief;
  }

  // an arbitrary unit tangent that can never pass for a step: residual 1, strength 0
  static Relief_direction failure(Relief_direction relief, const Eigen::Vector3d& base_normal,
                                  const Eigen::Vector3d& normal) {
    relief.is_failed = true;
    relief.is_quadratic = relief.is_projected = false;
    relief.residual = 1, relief.strength = 0, relief.curvature = 0;
    relief.direction = Eigen::Vector3d::Zero();
    const Eigen::Vector3d& tangent_plane_normal = normal.squaredNorm() > 0 ? normal : base_normal;
    if (tangent_plane_normal.squaredNorm() > 0)
      relief.direction = orthogonal_unit_vector(tangent_plane_normal);
    return relief;
  }

  const FlatMesh& flat_;
  const std::vector<Eigen::Vector3d>& base_normals_;
  const std::vector<Eigen::Vector3d>& normals_;
  double radius_;
};

/// reads a vertex map of vectors into unit double vectors indexed like `flat` (zero stays zero).
template <typename FlatMesh, typename VertexVectorMap>
std::vector<Eigen::Vector3d> read_unit_vectors(const FlatMesh& flat, VertexVectorMap map) {
  std::vector<Eigen::Vector3d> values(flat.size());
  for (std::size_t i = 0; i < flat.size(); ++i) {
    const auto& v = get(map, flat.vertices[i]);
    const Eigen::Vector3d value(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
    const double norm = value.norm();
    values[i] = norm > 0 && std::isfinite(norm) ? Eigen::Vector3d(value / norm) : Eigen::Vector3d::Zero();
  }
  return values;
}

/// Unpacks the optional inputs and outputs of `compute_relief_directions` and runs the estimator.
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters>
class Relief_directions_run {
 public:
  template <typename VertexPointMap>
  Relief_directions_run(const TriangleMesh& tmesh, VertexPointMap vpm, const NamedParameters& np)
      : np_(np), arrays_(mesh_arrays(tmesh, vpm, np)), flat_(arrays_->flat) {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    result_.median_edge_length = arrays_->median_edge_length;
    const Length radius = choose_parameter(get_parameter(np, internal_np::fit_radius), default_fit_radius());
    result_.fit_radius = radius.resolve(result_.median_edge_length);
    CGAL_precondition(result_.fit_radius > 0);
    threads_ = choose_parameter(get_parameter(np, internal_np::number_of_threads), 0);
    progress_ =
        choose_parameter(get_parameter(np, internal_np::progress_callback), std::function<void(double)>());
  }

  template <typename VertexVectorMap>
  Relief_directions_result run(VertexVectorMap relief_direction_map) {
    using parameters::get_parameter;
    const std::vector<Eigen::Vector3d> base_normals = base_normals_input();
    const std::vector<Eigen::Vector3d> normals = normals_input();
    const Relief_direction_estimator<Flat_mesh<TriangleMesh>> estimator(flat_, base_normals, normals,
                                                                        result_.fit_radius);
    const std::vector<Relief_direction> reliefs = estimator.run(threads_, progress_, result_);
    using Vector_3 = typename GeomTraits::Vector_3;
    using FT = typename GeomTraits::FT;
    for (std::size_t i = 0; i < reliefs.size(); ++i) {
      const auto v = flat_.vertices[i];
      const Eigen::Vector3d& g = reliefs[i].direction;
      put(relief_direction_map, v, Vector_3(g.x(), g.y(), g.z()));
      if constexpr (has<internal_np::relief_residual_map_t>())
        put(get_parameter(np_, internal_np::relief_residual_map), v, FT(reliefs[i].residual));
      if constexpr (has<internal_np::relief_strength_map_t>())
        put(get_parameter(np_, internal_np::relief_strength_map), v, FT(reliefs[i].strength));
      if constexpr (has<internal_np::relief_curvature_map_t>())
        put(get_parameter(np_, internal_np::relief_curvature_map), v, FT(reliefs[i].curvature));
    }
    return result_;
  }

 private:
  template <typename Tag>
  static constexpr bool has() {
    return !CGAL::parameters::is_default_parameter<NamedParameters, Tag>::value;
  }

  std::vector<Eigen::Vector3d> base_normals_input() {
    if constexpr (has<internal_np::base_normal_map_t>()) {
      return read_unit_vectors(flat_, parameters::get_parameter(np_, internal_np::base_normal_map));
    } else {
      const Length scale = parameters::choose_parameter(
          parameters::get_parameter(np_, internal_np::base_scale), default_base_scale());
      result_.has_computed_base_normals = true;
      result_.base_normals.median_edge_length = result_.median_edge_length;
      const Base_normal_estimator<Flat_mesh<TriangleMesh>> estimator(
          flat_, scale.resolve(result_.median_edge_length));
      return estimator.run(threads_, progress_, result_.base_normals);
    }
  }

  std::vector<Eigen::Vector3d> normals_input() {
    if constexpr (has<CGAL::internal_np::vertex_normal_map_t>()) {
      return read_unit_vectors(flat_, parameters::get_parameter(np_, CGAL::internal_np::vertex_normal_map));
    } else {
      std::vector<Eigen::Vector3d> normals(flat_.size());
      for (std::size_t i = 0; i < flat_.size(); ++i)
        normals[i] = area_weighted_vertex_normal(flat_, Index(i));
      return normals;
    }
  }

  const NamedParameters& np_;
  std::shared_ptr<const Mesh_arrays<TriangleMesh>> arrays_;
  const Flat_mesh<TriangleMesh>& flat_;
  Relief_directions_result result_;
  int threads_ = 0;
  std::function<void(double)> progress_;
};

}  // namespace internal

/// computes the relief direction g of every vertex of `tmesh` into `relief_direction_map` (METHOD.md
/// §2-3): the unit tangent direction across the best-fitting step edge of the local height image,
/// oriented uphill (towards the side the base normal points to). g is meaningful on relief edges only:
/// the relative step residual eps_r and the step strength tell where (low eps_r and a strength above the
/// noise level). Base normals and surface normals are computed unless given as maps.
/// \tparam TriangleMesh a model of `FaceListGraph`; triangles only
/// \tparam VertexVectorMap a writable vertex property map with value type `Vector_3` of the kernel
/// \param np accepts `vertex_point_map`, `geom_traits`, `fit_radius`, `base_normal_map` (input),
///        `base_scale` (when the base normals are computed), `vertex_normal_map` (input, CGAL's tag),
///        `relief_residual_map`, `relief_strength_map`, `relief_curvature_map` (outputs),
///        `number_of_threads`, `progress_callback` (see parameters.h)
/// \pre `tmesh` is a triangle mesh and the resolved `fit_radius` (and `base_scale`) are positive
/// \return a `Relief_directions_result` with the resolved radius and the counts of widened, quadratic,
///         failed and projected vertices
template <typename TriangleMesh, typename VertexVectorMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Relief_directions_result compute_relief_directions(
    const TriangleMesh& tmesh, VertexVectorMap relief_direction_map,
    const NamedParameters& np = CGAL::parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Geom_traits = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tmesh));
  internal::Relief_directions_run<TriangleMesh, Geom_traits, NamedParameters> run(tmesh, vpm, np);
  return run.run(relief_direction_map);
}

}  // namespace prominent

#endif  // PROMINENT_COMPUTE_RELIEF_DIRECTIONS_H
