// The public checker of a map onto the cylinder: it verifies every invariant that makes
// the map a homeomorphism (doc/design.md: positive lifted faces, face and boundary windings,
// boundary rows, total area h) and reports the first failure in words.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZATION_CHECKER_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZATION_CHECKER_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Corner_opposites.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Vertex_point_map.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationChecks
/// The outcome of `check_cylindrical_parameterization()`.
struct Cylindrical_map_check
{
  bool valid = true;                  ///< all invariants hold (also `is_valid()`)
  std::string message = "valid map";  ///< "valid map", or the first invariant that fails, in words
  std::size_t non_positive_faces = 0; ///< faces whose lifted triangle is not strictly positive
  double total_area = 0;              ///< sum of the lifted face areas in (u, v) units; h when valid

  /// true when all invariants hold, as `Tube_check_result::is_valid()`
  bool is_valid() const { return valid; }
  /// same as `is_valid()`
  explicit operator bool() const { return valid; }
};

namespace internal {
namespace Cylindrical {

inline int count_non_positive_faces(const Tube_mesh& mesh, const Cylindrical_map& map)
{
  int count = 0;
  for(int f = 0; f < mesh.number_of_faces(); ++f)
    if(lifted_face_orientation(mesh, map, f) != CGAL::POSITIVE)
      ++count;
  return count;
}

/// Checks every invariant of doc/design.md on the arrays. `opposite` from `corner_opposites`.
inline Cylindrical_map_check check_map(const Tube_mesh& mesh, const Cylindrical_map& map,
                                       const std::vector<int>& opposite)
{
  Cylindrical_map_check result;
  auto fail = [&result](const std::string& why) {
    if(result.valid)
      result.message = why;
    result.valid = false;
  };
  const double h = map.height;
  if(!(h > 0) || !std::isfinite(h))
    fail("the cylinder height is not a positive number");
  if(map.u.size() != mesh.points.size() || map.v.size() != mesh.points.size() ||
     map.turns.size() != 3 * mesh.faces.size())
  {
    fail("the map does not have one (u, v) per vertex and one turn count per halfedge");
    return result;
  }
  for(int i = 0; i < mesh.number_of_vertices() && result.valid; ++i)
  {
    std::ostringstream why;
    why.precision(17); // a v one ulp off its row must not print as the row
    if(!(map.u[i] >= 0 && map.u[i] < 1))
      why << "vertex " << i << " has u = " << map.u[i] << " outside [0, 1)";
    else if(!(map.v[i] >= 0 && map.v[i] <= h))
      why << "vertex " << i << " has v = " << map.v[i] << " outside [0, h]";
    else if(mesh.boundary[i] == FIRST_BOUNDARY && map.v[i] != 0)
      why << "vertex " << i << " of the first boundary has v = " << map.v[i] << ", not 0";
    else if(mesh.boundary[i] == SECOND_BOUNDARY && map.v[i] != h)
      why << "vertex " << i << " of the second boundary has v = " << map.v[i] << ", not h = " << h;
    if(!why.str().empty())
      fail(why.str());
  }
  for(std::size_t c = 0; c < opposite.size() && result.valid; ++c)
    if(opposite[c] != -1 && map.turns[c] != -map.turns[opposite[c]])
      fail("halfedge " + std::to_string(c) + " and its twin have turns that do not cancel");
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    const int winding = map.turns[3 * f] + map.turns[3 * f + 1] + map.turns[3 * f + 2];
    if(winding != 0)
      fail("face " + std::to_string(f) + " winds " + std::to_string(winding) + " times around the cylinder");
    if(lifted_face_orientation(mesh, map, f) != CGAL::POSITIVE)
    {
      ++result.non_positive_faces;
      fail("face " + std::to_string(f) + " is not positively oriented (fold-over or degenerate)");
    }
    const auto p = unrolled_face(mesh, map, f);
    result.total_area += 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                                (p[2][0] - p[0][0]) * (p[1][1] - p[0][1])) /
                         Cylinder_domain_traits::unrolled_period();
  }
  const auto loops = boundary_corner_loops(mesh, opposite);
  if(loops.size() != 2)
    fail("the mesh has " + std::to_string(loops.size()) + " boundary loops, not 2");
  else
  {
    int winding[2] = {0, 0};
    for(int l = 0; l < 2; ++l)
      for(int c : loops[l])
        winding[l] += map.turns[c];
    if(std::abs(winding[0]) != 1 || std::abs(winding[1]) != 1)
      fail("a boundary winds " + std::to_string(winding[0]) + " and the other " +
           std::to_string(winding[1]) + " times; each must wind once");
    else if(winding[0] != -winding[1])
      fail("the two boundaries wind the same way around the cylinder; they must wind opposite ways");
  }
  if(result.valid && std::abs(result.total_area - h) > 1e-9 * std::max(1.0, h))
  {
    std::ostringstream why;
    why.precision(17);
    why << "the faces cover an area of " << result.total_area << ", not h = " << h
        << ": they overlap or leave a gap";
    fail(why.str());
  }
  return result;
}

} // namespace Cylindrical
} // namespace internal

/// \ingroup PkgCylindricalParameterizationChecks
///
/// \brief checks that `(uvmap, turns_map)` is a valid map of the tube `tm` onto the
/// cylinder of height `height`: every lifted face strictly positive (exact predicate),
/// the turns of each face summing to 0 and of each boundary to ±1 (in the same
/// direction around the cylinder), twins' turns cancelling, `u` in `[0,1)`, the boundary
/// of `first_border` at `v = 0` and the other at `v = height` exactly, and the lifted
/// areas summing to `height`. Together these make the map a homeomorphism.
///
/// \tparam VertexUVMap a `ReadablePropertyMap`, key `vertex_descriptor`, value a `Point_2`
/// \tparam HalfedgeTurnsMap a `ReadablePropertyMap`, key `halfedge_descriptor`, value `int`
/// \param tm the tube
/// \param first_border a border halfedge of the boundary mapped to `v = 0`
/// \param uvmap `(u, v)` of every vertex
/// \param turns_map the turns of every halfedge
/// \param height the height `h` of the cylinder
/// \param np optional `vertex_point_map`
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap,
          class NamedParameters = parameters::Default_named_parameters>
Cylindrical_map_check check_cylindrical_parameterization(
  const TriangleMesh& tm, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor first_border,
  VertexUVMap uvmap, HalfedgeTurnsMap turns_map, double height,
  const NamedParameters& np = parameters::default_values())
{
  const auto vpm = internal::Cylindrical::const_vertex_point_map(tm, np);
  internal::Cylindrical::Tube_mesh_view<TriangleMesh> view(tm, vpm);
  view.label_boundaries(first_border);
  const auto map = internal::Cylindrical::read_cylindrical_map(view, uvmap, turns_map, height);
  return internal::Cylindrical::check_map(view.mesh(), map, internal::Cylindrical::corner_opposites(view.mesh()));
}

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZATION_CHECKER_H
