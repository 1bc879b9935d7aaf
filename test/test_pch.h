// Precompiled header of the test executable: the heavy, stable third-party includes only.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>
#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <algorithm>
#include <string>
#include <vector>
