// A texture that shows a map onto the cylinder the way the paper's figures do: lines of
// constant u in one colour, lines of constant v in another, on a light background, with
// the material file and a textured OBJ that MeshLab and Blender display as they are.
// Texture coordinates are (s, t) = (u, v / h): the texture covers the cylinder once, and
// the lifted u of a face across the seam (s slightly above 1) uses the viewers' default
// repeat wrapping, which the texture supports by being periodic in s.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ISO_LINE_TEXTURE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ISO_LINE_TEXTURE_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/IO/Geometry_image_files.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Vertex_point_map.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace IO {

/// \ingroup PkgCylindricalParameterizationIO
/// What `make_iso_line_texture()` draws.
struct Iso_line_texture_parameters
{
  int width = 2048;      ///< pixels around the cylinder
  int height = 0;        ///< pixels along it; 0: square pixels on the unrolled cylinder, `width h / 2π`
  int u_lines = 24;      ///< lines of constant u, at `u = k / u_lines`
  int v_lines = 0;       ///< strips between lines of constant v (`v = h k / v_lines`, both boundaries
                         ///< drawn); 0: as many as make square cells on the unrolled cylinder
  double line_width = 3; ///< in pixels across the cylinder; lines around it are as wide on the surface
  std::array<unsigned char, 3> background{{250, 248, 240}}; ///< the colour between the lines
  std::array<unsigned char, 3> u_colour{{200, 30, 35}};  ///< lines of constant u (along the tube)
  std::array<unsigned char, 3> v_colour{{25, 70, 190}};  ///< lines of constant v (around it)
};

/// \ingroup PkgCylindricalParameterizationIO
/// An 8-bit RGB picture, rows from top to bottom: row 0 is `t = 1` (`v = h`).
struct Iso_line_texture
{
  int width = 0;   ///< pixels around the cylinder
  int height = 0;  ///< pixels along it
  int u_lines = 0; ///< lines of constant u drawn
  int v_lines = 0; ///< strips between lines of constant v
  std::vector<unsigned char> rgb; ///< `3 width height` bytes, rows from top (`v = h`) to bottom
};

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief draws the iso-line texture of the cylinder of height `cylinder_height`,
/// anti-aliased and periodic in `u` (its left and right edges join without a seam).
inline Iso_line_texture make_iso_line_texture(double cylinder_height,
                                              const Iso_line_texture_parameters& parameters = {})
{
  using Traits = Cylinder_domain_traits;
  Iso_line_texture t;
  const double aspect = cylinder_height / Traits::unrolled_period();
  t.width = std::max(8, parameters.width);
  t.height = parameters.height > 0 ? parameters.height
                                   : static_cast<int>(std::min(8192.0, std::max(8.0, std::round(t.width * aspect))));
  t.u_lines = std::max(1, parameters.u_lines);
  t.v_lines = parameters.v_lines > 0 ? parameters.v_lines
                                     : std::max(1, static_cast<int>(std::lround(t.u_lines * aspect)));
  t.rgb.resize(3 * static_cast<std::size_t>(t.width) * t.height);
  // lines of both kinds as wide on the unrolled cylinder, also when the height is clamped
  const double half_u = 0.5 * parameters.line_width;
  const double half_v = std::max(0.5, half_u * t.height / (t.width * aspect));
  // coverage of a pixel whose centre is `d` pixels from the centre of a line `2 half` wide
  auto coverage = [](double d, double half) { return std::min(1.0, std::max(0.0, half + 0.5 - d)); };
  // distance in pixels from `x` (in line units) to the nearest line, lines `spacing` pixels apart
  auto distance = [](double x, double spacing) {
    const double f = Traits::wrap(x);
    return std::min(f, 1 - f) * spacing;
  };
  const double u_spacing = static_cast<double>(t.width) / t.u_lines;
  const double v_spacing = static_cast<double>(t.height) / t.v_lines;
  for(int y = 0; y < t.height; ++y)
  {
    const double tv = 1.0 - (y + 0.5) / t.height; // t of the pixel centre
    // the lines at t = 0 and t = 1 are the boundaries, half of each line inside
    const double cv = coverage(distance(tv * t.v_lines, v_spacing), half_v);
    for(int x = 0; x < t.width; ++x)
    {
      const double cu = coverage(distance((x + 0.5) / t.width * t.u_lines, u_spacing), half_u);
      unsigned char* px = &t.rgb[3 * (static_cast<std::size_t>(x) + static_cast<std::size_t>(t.width) * y)];
      for(int c = 0; c < 3; ++c)
      {
        double value = parameters.background[c];
        value += cu * (parameters.u_colour[c] - value);
        value += cv * (parameters.v_colour[c] - value);
        px[c] = static_cast<unsigned char>(std::lround(value));
      }
    }
  }
  return t;
}

/// \ingroup PkgCylindricalParameterizationIO
/// \brief writes `texture` as an 8-bit RGB PNG.
inline bool write_iso_line_texture_PNG(std::ostream& os, const Iso_line_texture& texture)
{
  return Surface_mesh_parameterization::internal::Cylindrical::write_rgb8_png(os, texture.width, texture.height,
                                                                            texture.rgb.data());
}

/// \ingroup PkgCylindricalParameterizationIO
/// \brief writes a Wavefront material library with one unlit-looking material `material`
/// whose diffuse map is `texture_file` (a path relative to the MTL file).
inline bool write_iso_line_MTL(std::ostream& os, const std::string& material, const std::string& texture_file)
{
  os << "# iso-lines of a map onto the cylinder\n"
     << "newmtl " << material << "\n"
     << "Ka 1 1 1\nKd 1 1 1\nKs 0 0 0\nNs 1\nd 1\nillum 1\n"
     << "map_Kd " << texture_file << "\n";
  return os.good();
}

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief writes `tm` as an OBJ textured by its map onto the cylinder of height
/// `height`: `v x y z` per vertex, `vt u v/h` per face corner with `u` lifted along the
/// face (a face across the seam has corners like 0.98 and 1.03), `mtllib
/// material_library`, `usemtl material`, `f a/ta b/tb c/tc`. With the MTL of
/// `write_iso_line_MTL()` a viewer shows the iso-lines on the surface.
/// \param os the output stream
/// \param tm the tube
/// \param uvmap `(u, v)` per vertex
/// \param turns_map the turns of every halfedge
/// \param height the height `h` of the cylinder
/// \param material_library the MTL file named by `mtllib`, relative to the OBJ
/// \param material the material named by `usemtl`
/// \param np optional `vertex_point_map`
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap,
          class NamedParameters = parameters::Default_named_parameters>
bool write_textured_cylindrical_OBJ(std::ostream& os, const TriangleMesh& tm, VertexUVMap uvmap,
                                    HalfedgeTurnsMap turns_map, double height,
                                    const std::string& material_library,
                                    const std::string& material = "cylindrical_isolines",
                                    const NamedParameters& np = parameters::default_values())
{
  const auto vpm = internal::Cylindrical::const_vertex_point_map(tm, np);
  Surface_mesh_parameterization::internal::Cylindrical::Tube_mesh_view<TriangleMesh> view(tm, vpm);
  const auto map = Surface_mesh_parameterization::internal::Cylindrical::read_cylindrical_map(view, uvmap, turns_map, height);
  const auto& mesh = view.mesh();
  os.precision(std::numeric_limits<double>::max_digits10);
  os << "# textured by a map onto the cylinder: vt u v/h, u lifted per face\n"
     << "mtllib " << material_library << "\n";
  for(const auto& p : mesh.points)
    os << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  os.precision(10);
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    const auto lifted = Surface_mesh_parameterization::internal::Cylindrical::lifted_face_u(mesh, map, f);
    for(int i = 0; i < 3; ++i)
      os << "vt " << lifted[i] << ' ' << map.v[mesh.faces[f][i]] / height << '\n';
  }
  os << "usemtl " << material << "\n";
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    os << 'f';
    for(int i = 0; i < 3; ++i)
      os << ' ' << mesh.faces[f][i] + 1 << '/' << 3 * f + i + 1;
    os << '\n';
  }
  return os.good();
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ISO_LINE_TEXTURE_H
