// Heavy headers shared by the test files, precompiled once.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <Eigen/Sparse>
#include <gtest/gtest.h>
