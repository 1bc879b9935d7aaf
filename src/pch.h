// Precompiled header of the compiled targets: the heavy, stable third-party includes only.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <string>
#include <vector>
