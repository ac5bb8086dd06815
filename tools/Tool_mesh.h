// The mesh type and maps of the command-line tool, which its VTK module and the Python
// module share: the three must agree for the module's entry points and for bit-equal maps.
#ifndef CYLINDRICAL_PARAMETERIZATION_TOOL_MESH_H
#define CYLINDRICAL_PARAMETERIZATION_TOOL_MESH_H

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

namespace tool_mesh {

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;

} // namespace tool_mesh

#endif // CYLINDRICAL_PARAMETERIZATION_TOOL_MESH_H
