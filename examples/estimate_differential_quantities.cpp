// Estimates normals, principal curvatures and directions of every vertex of a mesh by jet fitting.
// Usage: estimate_differential_quantities [mesh.off]   (default: a unit sphere built in code)
#include <prominent/estimate_differential_quantities.h>

#include "example_mesh.h"

#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/generators.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[]) {
  Mesh mesh;
  // without a file: a unit sphere: a subdivided icosahedron projected onto the sphere
  const auto make_default = [](Mesh& mesh) {
    CGAL::make_icosahedron(mesh, Kernel::Point_3(0, 0, 0), 1.);
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(4));
    for (Vertex v : mesh.vertices())
      mesh.point(v) = CGAL::ORIGIN + (mesh.point(v) - CGAL::ORIGIN) /
                                         std::sqrt((mesh.point(v) - CGAL::ORIGIN).squared_length());
  };
  if (!read_or_make_mesh(argc, argv, mesh, make_default)) return EXIT_FAILURE;

  auto dq_map =
      mesh.add_property_map<Vertex, prominent::Differential_quantities<Kernel>>("v:differential_quantities")
          .first;
  const prominent::Differential_quantities_result result = prominent::estimate_differential_quantities(
      mesh, dq_map, prominent::parameters::neighborhood_rings(2).jet_degree(3));

  std::cout << result.number_of_vertices << " vertices, median edge length " << result.median_edge_length
            << ", " << result.number_of_fallbacks << " fallbacks, " << result.number_of_widened
            << " widened\n";
  double mean_curvature_sum = 0;
  for (Vertex v : mesh.vertices()) mean_curvature_sum += (dq_map[v].k1 + dq_map[v].k2) / 2;
  std::cout << "average mean curvature " << mean_curvature_sum / mesh.number_of_vertices() << '\n';
  const auto& first = dq_map[*mesh.vertices().begin()];
  std::cout << "first vertex: k1 " << first.k1 << " along (" << first.t1 << "), k2 " << first.k2
            << ", normal (" << first.normal << ")\n";
  return EXIT_SUCCESS;
}
