// The types every part of the module shares: the mesh the command-line tool maps (so
// the module and the tool run the same instantiation and agree to the last bit), its
// (u, v) and turns maps, and the soup that NumPy arrays are read into.
#ifndef CYLINDRICAL_PYTHON_COMMON_H
#define CYLINDRICAL_PYTHON_COMMON_H

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_error_code.h>

#include <array>
#include <cstdint>
#include <vector>

namespace cylindrical_python {

namespace py = pybind11;
namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;

/// The arrays as the package's soup functions take them (indices already range-checked).
struct Soup
{
  std::vector<Kernel::Point_3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

} // namespace cylindrical_python

#endif // CYLINDRICAL_PYTHON_COMMON_H
