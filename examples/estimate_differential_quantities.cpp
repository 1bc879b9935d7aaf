// Estimates normals, principal curvatures and directions of every vertex of a mesh by jet fitting.
// Usage: estimate_differential_quantities [mesh.off]   (default: a unit sphere built in code)
#include <prominent/estimate_differential_quantities.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>

#include <cstdlib>
#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Vertex = Mesh::Vertex_index;

int main(int argc, char* argv[]) {
  Mesh mesh;
  if (argc > 1) {
    if (!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh)) {
      std::cerr << "Invalid input file." << std::endl;
      return EXIT_FAILURE;
    }
  } else {  // a unit sphere: a subdivided icosahedron projected onto the sphere
    CGAL::make_icosahedron(mesh, Kernel::Point_3(0, 0, 0), 1.);
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(4));
    for (Vertex v : mesh.vertices())
      mesh.point(v) = CGAL::ORIGIN + (mesh.point(v) - CGAL::ORIGIN) /
                                         std::sqrt((mesh.point(v) - CGAL::ORIGIN).squared_length());
  }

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
