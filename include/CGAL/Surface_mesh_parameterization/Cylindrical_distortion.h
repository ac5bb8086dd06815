// Distortion measures of a map onto the cylinder, computed in the unrolled plane with the
// surface scaled to the domain's area (doc/design.md): L2, L-infinity, inverse L2 and
// symmetric stretch, area and angle distortion, and the count of flipped faces.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_DISTORTION_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_DISTORTION_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Face_metric.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Vertex_point_map.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationChecks
/// Distortion of a map onto the cylinder. All stretch values are 1 for an isometry up to
/// uniform scale. Faces that are flipped or degenerate in the domain make the symmetric,
/// inverse and L-infinity stretch infinite; they are counted in `flipped_faces`.
struct Cylindrical_distortion
{
  double l2_stretch = 0;          ///< 3D-area-weighted RMS of sqrt((a+c)/2) (Sander et al.)
  double linf_stretch = 0;        ///< largest singular value over all faces
  double inverse_l2_stretch = 0;  ///< 3D-area-weighted RMS of sqrt((a+c)/(2(ac-b^2)))
  double symmetric_stretch = 0;   ///< 3D-area-weighted mean of (G^2+g^2+G^-2+g^-2)/4: the energy minimized
  double area_distortion = 0;     ///< largest over smallest face area scale (surface / domain)
  double area_distortion_95 = 0;  ///< the same between the 95th and the 5th percentile
  double angle_distortion = 0;    ///< 3D-area-weighted mean of G/g (1 for a conformal map)
  std::size_t flipped_faces = 0;  ///< faces of non-positive area in the domain
};

namespace internal {
namespace Cylindrical {

/// The factor that scales the surface to the domain's area 2*pi*h (unrolled units).
inline double surface_scale(double surface_area, double height)
{
  return std::sqrt(Cylinder_domain_traits::unrolled_period() * height / surface_area);
}

inline Cylindrical_distortion measure_distortion(const Tube_mesh& mesh, const Cylindrical_map& map)
{
  const double inf = std::numeric_limits<double>::infinity();
  Cylindrical_distortion d;
  const double scale = surface_scale(surface_area(mesh), map.height);
  double weight = 0, l2 = 0, inverse = 0, symmetric = 0, angle = 0;
  std::vector<double> area_scale;
  area_scale.reserve(mesh.faces.size());
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    const Triangle& t = mesh.faces[f];
    const auto p = unrolled_face(mesh, map, f);
    const Face_metric m = face_metric(p[0], p[1], p[2], mesh.points[t[0]], mesh.points[t[1]],
                                      mesh.points[t[2]], scale);
    const double w = m.surface_area;
    weight += w;
    l2 += w * 0.5 * (m.a + m.c);
    // G^2 g^2 = ac - b^2 = (surface area / parameter area)^2: from the areas, since the
    // difference cancels to zero or below on a nearly degenerate surface triangle.
    const double area_ratio = m.surface_area / m.parameter_area;
    const double det = area_ratio * area_ratio;
    // Flipped is decided exactly, as the checker decides it; a positive face whose area
    // rounds to zero has no finite measure and is left out of the averages.
    if(lifted_face_orientation(mesh, map, f) != CGAL::POSITIVE)
    {
      ++d.flipped_faces;
      continue;
    }
    if(!(m.parameter_area > 0) || !(det > 0) || !std::isfinite(m.a + m.c))
      continue;
    inverse += w * 0.5 * (m.a + m.c) / det;
    symmetric += w * 0.25 * (m.a + m.c) * (1 + 1 / det);
    const double big = m.largest_singular_value(), small = m.smallest_singular_value();
    d.linf_stretch = std::max(d.linf_stretch, big);
    angle += w * big / small;
    area_scale.push_back(m.surface_area / m.parameter_area);
  }
  d.l2_stretch = std::sqrt(l2 / weight);
  if(d.flipped_faces > 0)
  {
    d.linf_stretch = d.inverse_l2_stretch = d.symmetric_stretch = d.angle_distortion = inf;
    d.area_distortion = d.area_distortion_95 = inf;
    return d;
  }
  d.inverse_l2_stretch = std::sqrt(inverse / weight);
  d.symmetric_stretch = symmetric / weight;
  d.angle_distortion = angle / weight;
  std::sort(area_scale.begin(), area_scale.end());
  d.area_distortion = area_scale.back() / area_scale.front();
  const std::size_t n = area_scale.size();
  d.area_distortion_95 = area_scale[(95 * (n - 1)) / 100] / area_scale[(5 * (n - 1)) / 100];
  return d;
}

} // namespace Cylindrical
} // namespace internal

/// \ingroup PkgCylindricalParameterizationChecks
///
/// \brief measures the distortion of the map `(uvmap, turns_map)` of `tm` onto the
/// cylinder of height `height`, as defined in the user manual.
///
/// \tparam VertexUVMap a `ReadablePropertyMap`, key `vertex_descriptor`, value a `Point_2`
/// \tparam HalfedgeTurnsMap a `ReadablePropertyMap`, key `halfedge_descriptor`, value `int`
/// \param tm the tube
/// \param uvmap `(u, v)` of every vertex
/// \param turns_map the turns of every halfedge
/// \param height the height `h` of the cylinder
/// \param np optional `vertex_point_map`
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap,
          class NamedParameters = parameters::Default_named_parameters>
Cylindrical_distortion measure_cylindrical_distortion(const TriangleMesh& tm, VertexUVMap uvmap,
                                                      HalfedgeTurnsMap turns_map, double height,
                                                      const NamedParameters& np = parameters::default_values())
{
  const auto vpm = internal::Cylindrical::const_vertex_point_map(tm, np);
  internal::Cylindrical::Tube_mesh_view<TriangleMesh> view(tm, vpm);
  const auto map = internal::Cylindrical::read_cylindrical_map(view, uvmap, turns_map, height);
  return internal::Cylindrical::measure_distortion(view.mesh(), map);
}

/// \ingroup PkgCylindricalParameterizationChecks
///
/// \brief the symmetric stretch `(G^2 + g^2 + G^-2 + g^-2)/4` of every face of the map,
/// in the order of `faces(tm)`, with the surface scaled as in
/// `measure_cylindrical_distortion()` (whose `symmetric_stretch` is their
/// 3D-area-weighted mean); infinity for a flipped or degenerate face. For files that
/// show where a map stretches.
/// \param tm the tube
/// \param uvmap `(u, v)` of every vertex
/// \param turns_map the turns of every halfedge
/// \param height the height `h` of the cylinder
/// \param np optional `vertex_point_map`
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap,
          class NamedParameters = parameters::Default_named_parameters>
std::vector<double> cylindrical_face_symmetric_stretch(const TriangleMesh& tm, VertexUVMap uvmap,
                                                       HalfedgeTurnsMap turns_map, double height,
                                                       const NamedParameters& np = parameters::default_values())
{
  const auto vpm = internal::Cylindrical::const_vertex_point_map(tm, np);
  internal::Cylindrical::Tube_mesh_view<TriangleMesh> view(tm, vpm);
  const auto map = internal::Cylindrical::read_cylindrical_map(view, uvmap, turns_map, height);
  const auto& mesh = view.mesh();
  const double scale = internal::Cylindrical::surface_scale(internal::Cylindrical::surface_area(mesh), height);
  std::vector<double> stretch(mesh.faces.size(), std::numeric_limits<double>::infinity());
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    const auto& t = mesh.faces[f];
    const auto p = internal::Cylindrical::unrolled_face(mesh, map, f);
    const auto m = internal::Cylindrical::face_metric(p[0], p[1], p[2], mesh.points[t[0]], mesh.points[t[1]],
                                                      mesh.points[t[2]], scale);
    // as measure_distortion(): the determinant from the areas
    const double area_ratio = m.surface_area / m.parameter_area;
    const double det = area_ratio * area_ratio;
    if(m.parameter_area > 0 && det > 0 && std::isfinite(m.a + m.c))
      stretch[f] = 0.25 * (m.a + m.c) * (1 + 1 / det);
  }
  return stretch;
}

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_DISTORTION_H
