// A reproducible orientation of a map onto the cylinder, so that the maps of different
// tubes line up: which boundary maps to v = 0 (the one nearest a given point, e.g. an
// inlet) and where u = 0 lies (the vertex of that boundary nearest a landmark). The
// first is a choice of the border halfedge given to a parameterizer; the second a
// rotation of a computed map, which changes no distortion: the turns are fixed so every
// edge keeps its unrolled length.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_ORIENTATION_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_ORIENTATION_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Vertex_point_map.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Surface_mesh_parameterization {

#ifndef DOXYGEN_RUNNING
namespace internal {
namespace Cylindrical {

/// squared distance from `q` to the segment `[a, b]`, in doubles (any point type)
template <class Point, class Query>
double squared_distance_to_segment(const Point& a, const Point& b, const Query& q)
{
  const double ax = CGAL::to_double(a.x()), ay = CGAL::to_double(a.y()), az = CGAL::to_double(a.z());
  const double d[3] = {CGAL::to_double(b.x()) - ax, CGAL::to_double(b.y()) - ay, CGAL::to_double(b.z()) - az};
  const double w[3] = {CGAL::to_double(q.x()) - ax, CGAL::to_double(q.y()) - ay, CGAL::to_double(q.z()) - az};
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  double t = dd > 0 ? (w[0] * d[0] + w[1] * d[1] + w[2] * d[2]) / dd : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  const double r[3] = {w[0] - t * d[0], w[1] - t * d[1], w[2] - t * d[2]};
  return r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
}

} // namespace Cylindrical
} // namespace internal
#endif

/// \ingroup PkgCylindricalParameterizationDomain
///
/// \brief the border halfedge of the boundary of `tm` nearest to `query` (by the
/// distance to its edges), to give a parameterizer so that this boundary maps to
/// `v = 0`. Of two boundaries at the same distance, the one met first in the order of
/// `halfedges(tm)` wins. A null halfedge if `tm` has no border.
///
/// \tparam Query a point type with `x()`, `y()`, `z()`
/// \param tm the tube
/// \param query the point, e.g. the centre of the inlet
/// \param np optional `vertex_point_map`
template <class TriangleMesh, class Query, class NamedParameters = parameters::Default_named_parameters>
typename boost::graph_traits<TriangleMesh>::halfedge_descriptor
nearest_border_halfedge(const TriangleMesh& tm, const Query& query,
                        const NamedParameters& np = parameters::default_values())
{
  using GT = boost::graph_traits<TriangleMesh>;
  const auto vpm = internal::Cylindrical::const_vertex_point_map(tm, np);
  typename GT::halfedge_descriptor best = GT::null_halfedge();
  double best_distance = std::numeric_limits<double>::infinity();
  for(typename GT::halfedge_descriptor h : halfedges(tm))
  {
    if(!is_border(h, tm))
      continue;
    const double d = internal::Cylindrical::squared_distance_to_segment(get(vpm, source(h, tm)),
                                                                        get(vpm, target(h, tm)), query);
    if(d < best_distance)
    {
      best_distance = d;
      best = h;
    }
  }
  return best;
}

/// \ingroup PkgCylindricalParameterizationDomain
///
/// \brief the vertex of the boundary of the border halfedge `bhd` nearest to `query`
/// (the first in the loop's order on a tie): the vertex to give `u = 0` with
/// `rotate_cylindrical_map()`.
///
/// \param tm the tube
/// \param bhd a border halfedge of the boundary, e.g. the one mapped to `v = 0`
/// \param query the landmark
/// \param np optional `vertex_point_map`
template <class TriangleMesh, class Query, class NamedParameters = parameters::Default_named_parameters>
typename boost::graph_traits<TriangleMesh>::vertex_descriptor
nearest_boundary_vertex(const TriangleMesh& tm, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor bhd,
                        const Query& query, const NamedParameters& np = parameters::default_values())
{
  using GT = boost::graph_traits<TriangleMesh>;
  const auto vpm = internal::Cylindrical::const_vertex_point_map(tm, np);
  typename GT::vertex_descriptor best = GT::null_vertex();
  double best_distance = std::numeric_limits<double>::infinity();
  for(typename GT::halfedge_descriptor h : CGAL::halfedges_around_face(bhd, tm))
  {
    const auto& p = get(vpm, target(h, tm));
    const double d[3] = {CGAL::to_double(p.x()) - CGAL::to_double(query.x()),
                         CGAL::to_double(p.y()) - CGAL::to_double(query.y()),
                         CGAL::to_double(p.z()) - CGAL::to_double(query.z())};
    const double s = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if(s < best_distance)
    {
      best_distance = s;
      best = target(h, tm);
    }
  }
  return best;
}

/// \ingroup PkgCylindricalParameterizationDomain
///
/// \brief rotates the map `(uvmap, turns_map)` of `tm` about the cylinder's axis so
/// that `origin` lands at `u = 0` exactly: every `u` becomes `wrap(u - u(origin))` and
/// the turns of every halfedge change by the turns that wrapping added or removed at its
/// ends, so every lifted face is only translated. No distortion changes (up to the
/// rounding of `u`), and a valid map stays valid.
///
/// \tparam VertexUVMap a `ReadWritePropertyMap`, key `vertex_descriptor`, value a `Point_2`
/// \tparam HalfedgeTurnsMap a `ReadWritePropertyMap`, key `halfedge_descriptor`, value `int`
/// \param tm the tube
/// \param uvmap `(u, v)` of every vertex, `u` in `[0, 1)`
/// \param turns_map the turns of every halfedge, border halfedges included
/// \param origin the vertex to put at `u = 0`
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap>
void rotate_cylindrical_map(const TriangleMesh& tm, VertexUVMap uvmap, HalfedgeTurnsMap turns_map,
                            typename boost::graph_traits<TriangleMesh>::vertex_descriptor origin)
{
  using GT = boost::graph_traits<TriangleMesh>;
  using Point_2 = typename boost::property_traits<VertexUVMap>::value_type;
  using Traits = Cylinder_domain_traits;
  const double shift = CGAL::to_double(get(uvmap, origin).x());
  // u - shift = wrap(u - shift) + whole(v): the turns each vertex's u crossed. From the
  // wrapped value, not floor(): wrap() maps a tiny negative number to 0, not to 1.
  auto whole = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  for(typename GT::vertex_descriptor v : vertices(tm))
  {
    const Point_2 uv = get(uvmap, v);
    const double moved = CGAL::to_double(uv.x()) - shift;
    const double wrapped = v == origin ? 0.0 : Traits::wrap(moved);
    put(whole, v, static_cast<int>(std::lround(moved - wrapped)));
    put(uvmap, v, Point_2(wrapped, uv.y()));
  }
  // u(t) - u(s) + k is unchanged: k' = k + whole(t) - whole(s)
  for(typename GT::halfedge_descriptor h : halfedges(tm))
    put(turns_map, h, get(turns_map, h) + get(whole, target(h, tm)) - get(whole, source(h, tm)));
}

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_ORIENTATION_H
