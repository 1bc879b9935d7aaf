// Interpolates directions given on a few vertices into the smoothest tangent line field.
// Usage: compute_smooth_field   (a sphere built in code, constrained along its equator)
#include <prominent/compute_smooth_field.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Vertex = Mesh::Vertex_index;

int main() {
  Mesh mesh;
  CGAL::make_icosahedron(mesh, Kernel::Point_3(0, 0, 0), 1.);
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(4));
  auto directions = mesh.add_property_map<Vertex, Kernel::Vector_3>("v:directions").first;
  auto betas = mesh.add_property_map<Vertex, double>("v:betas").first;
  for (Vertex v : mesh.vertices()) {
    const Kernel::Vector_3 p = mesh.point(v) - CGAL::ORIGIN;
    mesh.point(v) = CGAL::ORIGIN + p / std::sqrt(p.squared_length());
    directions[v] = CGAL::cross_product(Kernel::Vector_3(0, 0, 1), p);  // along the parallels
    betas[v] = std::abs(p.z()) < 0.1 ? 1. : 0.;                         // known near the equator only
  }
  auto field = mesh.add_property_map<Vertex, Kernel::Vector_3>("v:field").first;
  const prominent::Smooth_field_result result =
      prominent::compute_smooth_field(mesh, directions, betas, field);
  std::cout << (result.is_solved ? "solved" : "NOT solved") << " in " << result.iterations
            << " iterations, relative residual " << result.relative_residual << ", "
            << result.number_of_constrained << " constrained and " << result.number_of_free
            << " free vertices\n";
  return result.is_solved ? EXIT_SUCCESS : EXIT_FAILURE;
}
