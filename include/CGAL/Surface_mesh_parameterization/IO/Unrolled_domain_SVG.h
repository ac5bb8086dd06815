// A picture of a map onto the cylinder: the unrolled strip (x = 2 pi u, y = v) with every
// lifted face drawn and coloured by its symmetric stretch, the energy the package
// minimizes (1 for an isometry, doc/design.md). Faces across the seam appear at both ends,
// clipped to the strip. Plain SVG, no library: any browser or rsvg-convert shows it.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_UNROLLED_DOMAIN_SVG_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_UNROLLED_DOMAIN_SVG_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Face_metric.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Vertex_point_map.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
#ifndef DOXYGEN_RUNNING
namespace internal {
namespace Cylindrical {

/// The viridis colour map at `t` in [0, 1] (nine stops, linear in between).
inline std::array<int, 3> viridis(double t)
{
  static const int stops[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
                                  {39, 173, 129}, {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  t = std::min(1.0, std::max(0.0, t)) * 8;
  const int k = std::min(7, static_cast<int>(t));
  const double f = t - k;
  std::array<int, 3> c;
  for(int i = 0; i < 3; ++i)
    c[i] = static_cast<int>(std::lround(stops[k][i] + f * (stops[k + 1][i] - stops[k][i])));
  return c;
}

inline std::string hex_colour(const std::array<int, 3>& c)
{
  char s[8];
  std::snprintf(s, sizeof s, "#%02x%02x%02x", c[0], c[1], c[2]);
  return s;
}

/// The symmetric stretch of every face, the surface scaled to the domain's area; infinite
/// for a face that is flipped or degenerate in the domain.
inline std::vector<double> face_symmetric_stretch(const Tube_mesh& mesh, const Cylindrical_map& map)
{
  const double scale = surface_scale(surface_area(mesh), map.height);
  std::vector<double> stretch(mesh.faces.size());
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    const Triangle& t = mesh.faces[f];
    const auto p = unrolled_face(mesh, map, f);
    const Face_metric m =
      face_metric(p[0], p[1], p[2], mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], scale);
    const double det = m.a * m.c - m.b * m.b;
    stretch[f] = (m.parameter_area > 0 && det > 0) ? 0.25 * (m.a + m.c) * (1 + 1 / det)
                                                   : std::numeric_limits<double>::infinity();
  }
  return stretch;
}

} // namespace Cylindrical
} // namespace internal
#endif // DOXYGEN_RUNNING

namespace IO {

/// \ingroup PkgCylindricalParameterizationIO
/// How `write_unrolled_domain_SVG()` draws.
struct Unrolled_domain_SVG_parameters
{
  double width = 800;          ///< pixels of the strip's width (one turn, 2π); its height is `width h / 2π`
  std::size_t edge_limit = 20000; ///< face edges are drawn for meshes with at most this many faces
  /// the stretch given the brightest colour; 0: the 98th percentile of the faces' values
  double stretch_range = 0;
};

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief writes the unrolled domain of the map `(uvmap, turns_map)` of `tm` onto the
/// cylinder of height `height` as SVG: `u` to the right (one turn), `v` upward, each face
/// filled by its symmetric stretch on a logarithmic viridis scale from 1 (dark) to the
/// range (bright), with a labelled colour bar. Flipped faces, if any, are drawn red.
/// \param os the output stream
/// \param tm the tube
/// \param uvmap `(u, v)` per vertex
/// \param turns_map the turns of every halfedge
/// \param height the height `h` of the cylinder
/// \param drawing sizes and colour range
/// \param np optional `vertex_point_map`
/// \return `os.good()`
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap,
          class NamedParameters = parameters::Default_named_parameters>
bool write_unrolled_domain_SVG(std::ostream& os, const TriangleMesh& tm, VertexUVMap uvmap,
                               HalfedgeTurnsMap turns_map, double height,
                               const Unrolled_domain_SVG_parameters& drawing = {},
                               const NamedParameters& np = parameters::default_values())
{
  namespace ic = Surface_mesh_parameterization::internal::Cylindrical;
  const auto vpm = internal::Cylindrical::const_vertex_point_map(tm, np);
  ic::Tube_mesh_view<TriangleMesh> view(tm, vpm);
  const ic::Cylindrical_map map = ic::read_cylindrical_map(view, uvmap, turns_map, height);
  const ic::Tube_mesh& mesh = view.mesh();

  const std::vector<double> stretch = ic::face_symmetric_stretch(mesh, map);
  double range = drawing.stretch_range;
  if(!(range > 1))
  {
    std::vector<double> finite;
    for(double s : stretch)
      if(std::isfinite(s))
        finite.push_back(s);
    range = 1.05;
    if(!finite.empty())
    {
      const std::size_t k = (98 * (finite.size() - 1)) / 100;
      std::nth_element(finite.begin(), finite.begin() + k, finite.end());
      range = std::max(range, finite[k]);
    }
  }

  const double scale = drawing.width / Cylinder_domain_traits::unrolled_period();
  const double W = drawing.width, H = height * scale, margin = 30, left = 72, bar = 18;
  const double total_width = left + W + 20 + bar + 70, total_height = H + 2 * margin;
  auto X = [&](double lifted_u) { return left + W * lifted_u; };
  auto Y = [&](double v) { return margin + (height - v) * scale; };

  char buffer[64];
  auto number = [&buffer](double x) {
    std::snprintf(buffer, sizeof buffer, "%.2f", x);
    return std::string(buffer);
  };
  auto coordinate = [&buffer](double x) { // a tenth of a pixel
    std::snprintf(buffer, sizeof buffer, "%.1f", x);
    return std::string(buffer);
  };
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << number(total_width) << "\" height=\""
     << number(total_height) << "\" viewBox=\"0 0 " << number(total_width) << ' ' << number(total_height) << "\">\n"
     << "<title>Unrolled cylinder domain, faces coloured by symmetric stretch</title>\n"
     << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
     << "<defs><clipPath id=\"strip\"><rect x=\"" << number(left) << "\" y=\"" << number(margin) << "\" width=\""
     << number(W) << "\" height=\"" << number(H) << "\"/></clipPath>\n"
     << "<linearGradient id=\"bar\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for(int k = 0; k <= 8; ++k)
    os << "<stop offset=\"" << k / 8.0 << "\" stop-color=\"" << ic::hex_colour(ic::viridis(k / 8.0)) << "\"/>";
  os << "</linearGradient></defs>\n";

  const bool edges = mesh.faces.size() <= drawing.edge_limit;
  os << "<g clip-path=\"url(#strip)\" stroke-linejoin=\"round\"";
  if(edges)
    os << " stroke=\"black\" stroke-opacity=\"0.35\" stroke-width=\"0.4\"";
  os << ">\n";
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    const std::array<double, 3> lu = ic::lifted_face_u(mesh, map, f);
    const double low = std::min({lu[0], lu[1], lu[2]}), high = std::max({lu[0], lu[1], lu[2]});
    const std::string fill = std::isfinite(stretch[f])
                               ? ic::hex_colour(ic::viridis(std::log(stretch[f]) / std::log(range)))
                               : std::string("#ff0000");
    // the face itself, and its copy one turn over where it crosses the seam
    for(int shift = -1; shift <= 1; ++shift)
    {
      if((shift == -1 && !(high > 1)) || (shift == 1 && !(low < 0)))
        continue;
      os << "<polygon fill=\"" << fill << "\"";
      if(!edges)
        os << " stroke=\"" << fill << "\" stroke-width=\"0.3\""; // hides hairline gaps
      os << " points=\"";
      for(int i = 0; i < 3; ++i)
        os << (i ? " " : "") << coordinate(X(lu[i] + shift)) << ',' << coordinate(Y(map.v[mesh.faces[f][i]]));
      os << "\"/>\n";
    }
  }
  os << "</g>\n<rect x=\"" << number(left) << "\" y=\"" << number(margin) << "\" width=\"" << number(W)
     << "\" height=\"" << number(H) << "\" fill=\"none\" stroke=\"black\" stroke-width=\"1\"/>\n";

  // axis labels and the colour bar
  const std::string text = "<text font-family=\"sans-serif\" font-size=\"12\" ";
  os << text << "x=\"" << number(left) << "\" y=\"" << number(margin + H + 18) << "\">u = 0</text>\n"
     << text << "x=\"" << number(left + W) << "\" y=\"" << number(margin + H + 18)
     << "\" text-anchor=\"end\">u = 1</text>\n"
     << text << "x=\"" << number(left - 4) << "\" y=\"" << number(margin + H)
     << "\" text-anchor=\"end\">v = 0</text>\n"
     << text << "x=\"" << number(left - 4) << "\" y=\"" << number(margin + 10) << "\" text-anchor=\"end\">"
     << "h = " << number(height) << "</text>\n"
     << text << "x=\"4\" y=\"" << number(margin - 12)
     << "\">unrolled cylinder, faces coloured by symmetric stretch</text>\n";
  const double bx = left + W + 20;
  os << "<rect x=\"" << number(bx) << "\" y=\"" << number(margin) << "\" width=\"" << bar << "\" height=\""
     << number(H) << "\" fill=\"url(#bar)\" stroke=\"black\" stroke-width=\"0.5\"/>\n";
  for(int k = 0; k <= 4; ++k)
  {
    const double t = k / 4.0;
    os << text << "x=\"" << number(bx + bar + 4) << "\" y=\"" << number(margin + (1 - t) * H + 4) << "\">"
       << number(std::exp(t * std::log(range))) << (k == 4 ? "+" : "") << "</text>\n";
  }
  os << "</svg>\n";
  return os.good();
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_UNROLLED_DOMAIN_SVG_H
