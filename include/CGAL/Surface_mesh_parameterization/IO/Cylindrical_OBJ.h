// Writes a map onto the cylinder as a Wavefront OBJ for other tools: `v x y z` per vertex
// in the mesh's vertex order, `vt u v` per face corner with u lifted along the face's
// halfedges (a face across the seam has corners like 0.98 and 1.03), `f a/ta b/tb c/tc`.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_CYLINDRICAL_OBJ_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_CYLINDRICAL_OBJ_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Vertex_point_map.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <charconv>
#include <ostream>
#include <string>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace IO {

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief writes `tm` with its map onto the cylinder `(uvmap, turns_map)` to `os` as OBJ.
///
/// \param os the output stream
/// \param tm the tube
/// \param uvmap `(u, v)` of every vertex
/// \param turns_map the turns of every halfedge
/// \param material_library if not empty, an `mtllib` line naming it and a `usemtl`
///        line for `material` are written, so viewers show a texture.
/// \param material the material name used with `material_library`
/// \param np optional `vertex_point_map`
/// \return `os.good()` after writing
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap,
          class NamedParameters = parameters::Default_named_parameters>
bool write_cylindrical_OBJ(std::ostream& os, const TriangleMesh& tm, VertexUVMap uvmap,
                           HalfedgeTurnsMap turns_map, const std::string& material_library = std::string(),
                           const std::string& material = "cylindrical_texture",
                           const NamedParameters& np = parameters::default_values())
{
  const auto vpm = internal::Cylindrical::const_vertex_point_map(tm, np);
  internal::Cylindrical::Tube_mesh_view<TriangleMesh> view(tm, vpm);
  const auto map = internal::Cylindrical::read_cylindrical_map(view, uvmap, turns_map, 1.0);
  const auto& mesh = view.mesh();

  // Shortest round-trip formatting (std::to_chars) into a buffer: exact and several
  // times faster than iostream formatting on million-face meshes.
  std::string buffer;
  buffer.reserve(1 << 20);
  auto flush_if_full = [&]() {
    if(buffer.size() > (1 << 20) - 256)
    {
      os.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  };
  auto put_number = [&buffer](auto x) {
    char digits[32];
    const auto end = std::to_chars(digits, digits + sizeof(digits), x).ptr;
    buffer.append(digits, end);
  };
  buffer += "# map onto the cylinder: vt u v, u in turns (lifted per face), v in [0, h]\n";
  if(!material_library.empty())
    buffer += "mtllib " + material_library + "\n";
  for(const auto& p : mesh.points)
  {
    buffer += "v ";
    put_number(p[0]), buffer += ' ', put_number(p[1]), buffer += ' ', put_number(p[2]), buffer += '\n';
    flush_if_full();
  }
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    const auto lifted = internal::Cylindrical::lifted_face_u(mesh, map, f);
    for(int i = 0; i < 3; ++i)
    {
      buffer += "vt ";
      put_number(lifted[i]), buffer += ' ', put_number(map.v[mesh.faces[f][i]]), buffer += '\n';
    }
    flush_if_full();
  }
  if(!material_library.empty())
    buffer += "usemtl " + material + "\n";
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    buffer += 'f';
    for(int i = 0; i < 3; ++i)
    {
      buffer += ' ', put_number(mesh.faces[f][i] + 1), buffer += '/', put_number(3 * f + i + 1);
    }
    buffer += '\n';
    flush_if_full();
  }
  os.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  return os.good();
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_CYLINDRICAL_OBJ_H
