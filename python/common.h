// The types every part of the module shares: the mesh the command-line tool maps (so
// the module and the tool run the same instantiation and agree to the last bit), its
// (u, v) and turns maps, and the soup that NumPy arrays are read into.
#ifndef CYLINDRICAL_PYTHON_COMMON_H
#define CYLINDRICAL_PYTHON_COMMON_H

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "Tool_mesh.h" // tools/

#include <CGAL/Surface_mesh_parameterization/Cylindrical_error_code.h>

#include <array>
#include <cstdint>
#include <vector>

namespace cylindrical_python {

namespace py = pybind11;
namespace SMP = CGAL::Surface_mesh_parameterization;
using tool_mesh::Kernel; // the tool's types: the module's maps are the tool's to the last bit
using tool_mesh::Mesh;
using tool_mesh::Turns_map;
using tool_mesh::UV_map;

/// The arrays as the package's soup functions take them (indices already range-checked).
struct Soup
{
  std::vector<Kernel::Point_3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

} // namespace cylindrical_python

#endif // CYLINDRICAL_PYTHON_COMMON_H
