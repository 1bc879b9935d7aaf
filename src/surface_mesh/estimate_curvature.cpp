// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#include <prominent/surface_mesh/estimate_curvature.h>

#include <prominent/estimate_differential_quantities.h>

#include <CGAL/Eigen_svd.h>
#include <CGAL/property_map.h>

namespace prominent::surface_mesh {

std::vector<Differential_quantities<Kernel>> estimate_curvature(const Mesh& mesh,
                                                                const Curvature_settings& settings,
                                                                Differential_quantities_result& result) {
  std::vector<Differential_quantities<Kernel>> quantities(mesh.number_of_vertices());
  auto map = CGAL::make_property_map(quantities);
  auto np = parameters::neighborhood_rings(settings.rings)
                .neighborhood_radius(settings.radius)
                .jet_degree(settings.degree)
                .number_of_threads(settings.threads)
                .progress_callback(settings.progress);
  // Vertex indices of a Surface_mesh without garbage are 0..n-1, so the vector is in vertex order.
  CGAL_precondition(!mesh.has_garbage());
  if (settings.use_cgal_svd)
    result = estimate_differential_quantities(mesh, map, np.svd_traits(CGAL::Eigen_svd()));
  else
    result = estimate_differential_quantities(mesh, map, np);
  return quantities;
}

}  // namespace prominent::surface_mesh
