// Writes a map onto the cylinder as a binary little-endian PLY file that carries data:
// per vertex x y z, u, v and every attribute (a vector attribute NAME as NAME_0 ...
// NAME_k, which `read_PLY_vertex_attributes()` joins again), per face the vertex
// indices, the per-corner texture coordinates with lifted u (MeshLab's `texcoord`
// list: a face across the seam has corners like 0.98 and 1.03) and the symmetric stretch.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_CYLINDRICAL_PLY_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_CYLINDRICAL_PLY_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/IO/Vertex_attributes.h>

#include <CGAL/boost/graph/helpers.h>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace IO {

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief writes `tm` with its map `(uvmap, turns_map)` onto the cylinder of height
/// `height` and its `attributes` (in the order of `vertices(tm)`) to `os` as binary PLY.
/// \pre every attribute has one value per vertex
/// \return `os.good()` after writing
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap>
bool write_cylindrical_PLY(std::ostream& os, const TriangleMesh& tm, VertexUVMap uvmap, HalfedgeTurnsMap turns_map,
                           double height, const std::vector<Vertex_attribute>& attributes)
{
  static_assert(sizeof(double) == 8 && sizeof(float) == 4, "PLY double and float");
  const auto vpm = get_const_property_map(CGAL::vertex_point, tm);
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment cylindrical map, cylinder_height " +
                       std::to_string(height) + "\nelement vertex " + std::to_string(num_vertices(tm)) +
                       "\nproperty double x\nproperty double y\nproperty double z\nproperty double u\nproperty double v\n";
  for(const Vertex_attribute& a : attributes)
  {
    // a PLY name is one word: VTK's "Wall Shear Stress" becomes Wall_Shear_Stress
    std::string name = a.name.empty() ? std::string("attribute") : a.name;
    for(char& c : name)
      if(std::isspace(static_cast<unsigned char>(c)) || !std::isprint(static_cast<unsigned char>(c)))
        c = '_';
    if(a.components == 1)
      header += "property double " + name + "\n";
    else
      for(std::size_t c = 0; c < a.components; ++c)
        header += "property double " + name + "_" + std::to_string(c) + "\n";
  }
  header += "element face " + std::to_string(num_faces(tm)) +
            "\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\n"
            "property double symmetric_stretch\nend_header\n";
  os.write(header.data(), static_cast<std::streamsize>(header.size()));

  // little-endian on the machines this is built for; the bytes of each number in order
  std::string buffer;
  auto append = [&buffer](auto x) {
    char bytes[sizeof(x)];
    std::memcpy(bytes, &x, sizeof(x));
    buffer.append(bytes, sizeof(x));
  };
  auto index = get(CGAL::dynamic_vertex_property_t<std::int32_t>(), tm);
  std::int32_t i = 0;
  for(auto vd : vertices(tm))
  {
    const auto& p = get(vpm, vd);
    const auto t = get(uvmap, vd);
    append(CGAL::to_double(p.x()));
    append(CGAL::to_double(p.y()));
    append(CGAL::to_double(p.z()));
    append(CGAL::to_double(t.x()));
    append(CGAL::to_double(t.y()));
    for(const Vertex_attribute& a : attributes)
      for(std::size_t c = 0; c < a.components; ++c)
        append(a.values[a.components * static_cast<std::size_t>(i) + c]);
    put(index, vd, i++);
  }
  const std::vector<double> stretch = cylindrical_face_symmetric_stretch(tm, uvmap, turns_map, height);
  std::size_t f = 0;
  for(auto fd : faces(tm))
  {
    const auto h0 = halfedge(fd, tm);
    const decltype(h0) hs[3] = {h0, next(h0, tm), next(next(h0, tm), tm)};
    append(std::uint8_t(3));
    for(int c = 0; c < 3; ++c)
      append(get(index, source(hs[c], tm)));
    append(std::uint8_t(6));
    double lifted = CGAL::to_double(get(uvmap, source(hs[0], tm)).x());
    for(int c = 0; c < 3; ++c)
    {
      const auto t = get(uvmap, source(hs[c], tm));
      if(c > 0)
        lifted = Cylinder_domain_traits::lift(lifted, CGAL::to_double(get(uvmap, source(hs[c - 1], tm)).x()),
                                              CGAL::to_double(t.x()), get(turns_map, hs[c - 1]));
      append(static_cast<float>(lifted));
      append(static_cast<float>(CGAL::to_double(t.y())));
    }
    append(stretch[f++]);
  }
  os.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  return os.good();
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_CYLINDRICAL_PLY_H
