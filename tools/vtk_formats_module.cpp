// The module behind VTK_formats.h: the library's VTK reader and writer for the tool's
// mesh type, compiled once, linked to VTK, loaded by the tool only when it needs them.
#include "VTK_formats.h"

#include <CGAL/Surface_mesh_parameterization/IO/VTK_tubular_mesh.h>

namespace SMP = CGAL::Surface_mesh_parameterization;

namespace {

SMP::IO::Tubular_mesh_reading read(const std::string& path, vtk_formats::Mesh& mesh,
                                   std::vector<SMP::IO::Vertex_attribute>& attributes)
{
  return SMP::IO::read_VTK_tubular_mesh(path, mesh, attributes);
}

bool write(std::ostream& os, const vtk_formats::Mesh& mesh, vtk_formats::UV_map uv, vtk_formats::Turns_map turns,
           double height, const std::vector<SMP::IO::Vertex_attribute>& attributes, std::string& error)
{
  return SMP::IO::write_cylindrical_VTP(os, mesh, uv, turns, height, attributes, error);
}

} // namespace

extern "C" __attribute__((visibility("default"))) const vtk_formats::Functions* cylindrical_vtk_formats()
{
  static const vtk_formats::Functions functions{&read, &write};
  return &functions;
}
