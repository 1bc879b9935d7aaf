// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_PARAMETERS_H
#define PROMINENT_PARAMETERS_H

// The library's own named parameters, declared once. A chain may start with a prominent tag and be
// continued by CGAL's own tags (`prominent::parameters::jet_degree(3).vertex_point_map(vpm)`), or be a
// plain CGAL chain (`CGAL::parameters::vertex_point_map(vpm)`); every algorithm reads both kinds.
//
// Every length parameter takes a `prominent::Length` (see length.h): `edge_lengths(2.5)` is 2.5 times
// the median edge length `l` of the mesh, `absolute_length(0.1)` is in mesh units; a plain number is
// taken as absolute.

#include <prominent/length.h>

#include <CGAL/Named_function_parameters.h>

namespace prominent {
namespace internal_np {

// ---- differential quantities (estimate_differential_quantities.h) ----
/// number of rings of the jet-fitting neighbourhood; default 2. Ignored when `neighborhood_radius` > 0.
enum neighborhood_rings_t { neighborhood_rings };
/// radius of the jet-fitting neighbourhood (vertices reached by connectivity within it); default none.
enum neighborhood_radius_t { neighborhood_radius };
/// degree of the fitted jet, 2 to 4; default 3 (3 is needed for `b0..b3`).
enum jet_degree_t { jet_degree };
/// a model of CGAL's `SvdTraits` used to solve the jet least-squares system; default
/// `prominent::Normal_equations_svd_traits` (CGAL's own is `CGAL::Eigen_svd`).
enum svd_traits_t { svd_traits };

// ---- execution (every algorithm) ----
/// number of threads; 0 (default) lets TBB choose, 1 runs sequentially. Results do not depend on it.
enum number_of_threads_t { number_of_threads };
/// a callable `void(double fraction_done)` invoked from the calling thread between blocks of work.
enum progress_callback_t { progress_callback };

// ---- prominent field (compute_prominent_field.h and its parts) ----
// (tags of the field issue are added here)

}  // namespace internal_np

/// A named-parameter chain that starts with a prominent tag; CGAL's own tags continue it.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base> {
  using Cgal_base = CGAL::Named_function_parameters<T, Tag, Base>;
  using self = Named_parameters<T, Tag, Base>;
  using Cgal_base::Cgal_base;

  template <typename NewTag, typename K>
  Named_parameters<K, NewTag, self> add(const K& k) const {
    return Named_parameters<K, NewTag, self>(k, *this);
  }

  template <typename K> auto neighborhood_rings(const K& k) const { return add<internal_np::neighborhood_rings_t>(k); }
  template <typename K> auto neighborhood_radius(const K& k) const { return add<internal_np::neighborhood_radius_t>(k); }
  template <typename K> auto jet_degree(const K& k) const { return add<internal_np::jet_degree_t>(k); }
  template <typename K> auto svd_traits(const K& k) const { return add<internal_np::svd_traits_t>(k); }
  template <typename K> auto number_of_threads(const K& k) const { return add<internal_np::number_of_threads_t>(k); }
  template <typename K> auto progress_callback(const K& k) const { return add<internal_np::progress_callback_t>(k); }
};

namespace internal {
/// the function object behind each `prominent::parameters::X(value)`.
template <typename Tag>
struct Parameter_name {
  template <typename K>
  Named_parameters<K, Tag> operator()(const K& k) const {
    return Named_parameters<K, Tag>(k);
  }
};
}  // namespace internal

namespace parameters {
using CGAL::parameters::choose_parameter;
using CGAL::parameters::default_values;
using CGAL::parameters::get_parameter;

inline constexpr internal::Parameter_name<internal_np::neighborhood_rings_t> neighborhood_rings{};
inline constexpr internal::Parameter_name<internal_np::neighborhood_radius_t> neighborhood_radius{};
inline constexpr internal::Parameter_name<internal_np::jet_degree_t> jet_degree{};
inline constexpr internal::Parameter_name<internal_np::svd_traits_t> svd_traits{};
inline constexpr internal::Parameter_name<internal_np::number_of_threads_t> number_of_threads{};
inline constexpr internal::Parameter_name<internal_np::progress_callback_t> progress_callback{};
}  // namespace parameters

}  // namespace prominent

#endif  // PROMINENT_PARAMETERS_H
