// A program of another project, built against the installed prominent: the curvature of a sphere.
#include <prominent/estimate_differential_quantities.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <cmath>
#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main() {
  Mesh mesh;
  CGAL::make_icosahedron(mesh, Kernel::Point_3(0, 0, 0), 2.);
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(3));
  for (auto v : mesh.vertices()) {
    const auto d = mesh.point(v) - CGAL::ORIGIN;
    mesh.point(v) = CGAL::ORIGIN + d * (2. / std::sqrt(d.squared_length()));
  }
  auto map =
      mesh.add_property_map<Mesh::Vertex_index, prominent::Differential_quantities<Kernel>>("v:dq").first;
  prominent::estimate_differential_quantities(mesh, map);
  double worst = 0;
  for (auto v : mesh.vertices()) worst = std::max(worst, std::abs(map[v].k1 * 2. - 1.));
  std::cout << "worst relative curvature error on a sphere of radius 2: " << worst << std::endl;
  return worst < 0.05 ? 0 : 1;
}
