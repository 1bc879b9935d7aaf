// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/surface_mesh/enhance.h>

#include <CGAL/property_map.h>

namespace prominent::surface_mesh {

namespace {

/// A readable vertex map of booleans over a vector indexed by vertex index (false past its end).
struct Constraint_map {
  using key_type = Mesh::Vertex_index;
  using value_type = bool;
  using reference = bool;
  using category = boost::readable_property_map_tag;
  const std::vector<std::uint8_t>* flags = nullptr;
  friend bool get(const Constraint_map& map, key_type v) {
    return std::size_t(v) < map.flags->size() && (*map.flags)[std::size_t(v)] != 0;
  }
};

}  // namespace

Enhancement_result enhance(Mesh& mesh, const Enhance_settings& settings) {
  CGAL_precondition(!mesh.has_garbage());
  CGAL_precondition(settings.is_constrained.empty() ||
                    settings.is_constrained.size() == mesh.number_of_vertices());
  const Field_settings& field = settings.field;
  const auto np = parameters::neighborhood_rings(field.jets.rings)
                      .jet_degree(field.jets.degree)
                      .base_scale(field.base_scale)
                      .fit_radius(field.fit_radius)
                      .curvature_threshold(field.curvature_threshold)
                      .residual_threshold(field.residual_threshold)
                      .strength_threshold(field.strength_threshold)
                      .literal_edge_threshold(field.literal_edge_threshold)
                      .constraint_weight(field.smooth.constraint_weight)
                      .field_representation(field.smooth.representation)
                      .field_solver(field.smooth.solver)
                      .filter_kind(settings.filter)
                      .filter_scale(settings.filter_scale)
                      .inflation_factor(settings.inflation_factor)
                      .bilateral_iterations(settings.bilateral_iterations)
                      .flow_iterations(settings.flow_iterations)
                      .pre_smoothing_iterations(settings.pre_smoothing_iterations)
                      .flow_step(settings.flow_step)
                      .flow_step_cap(settings.flow_step_cap)
                      .height_range_radius(settings.height_range_radius)
                      .do_safety_check(settings.do_safety_check)
                      .number_of_threads(settings.threads)
                      .vertex_is_constrained_map(Constraint_map{&settings.is_constrained});
  return enhance_relief(mesh, np);
}

}  // namespace prominent::surface_mesh
