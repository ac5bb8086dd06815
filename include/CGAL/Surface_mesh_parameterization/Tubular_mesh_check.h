// The input contract of the package: is a mesh (or a polygon soup read from a file) a
// tube, that is a triangulated sphere with two holes, and if not, exactly why. Also the
// paper's repair: interior edges joining two vertices of one boundary are split.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_TUBULAR_MESH_CHECK_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_TUBULAR_MESH_CHECK_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_error_code.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Vertex_point_map.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationEnums
/// The reason a mesh is not a valid tube, one value per failed condition.
enum class Tube_defect
{
  None,                        ///< a valid tube
  Empty_mesh,                  ///< no faces
  Not_triangle_mesh,           ///< a face with other than 3 vertices
  Invalid_face,                ///< a face refers to a missing vertex or repeats one
  Duplicate_face,              ///< two faces on the same three vertices
  Non_manifold_edge,           ///< an edge shared by more than two faces
  Non_manifold_vertex,         ///< a vertex whose faces form more than one fan
  Inconsistent_orientation,    ///< neighbouring faces are oriented oppositely (or non-orientable)
  Non_finite_point,            ///< a coordinate is NaN or infinite (or beyond 1e150: its square overflows)
  Multiple_components,         ///< more than one connected component
  Wrong_boundary_count,        ///< a number of boundary loops other than two
  Boundary_too_short,          ///< a boundary loop with fewer than 3 vertices
  Not_genus_zero,              ///< Euler characteristic below 0: the tube has handles
  Degenerate_face,             ///< a face of zero area
  Isolated_vertex,             ///< a vertex that belongs to no face
  Edge_joins_one_boundary      ///< an interior edge joins two vertices of one boundary (repairable)
};

/// \ingroup PkgCylindricalParameterizationInput
/// What `check_tubular_mesh()` found: a code, the precise defect and a message that
/// says which condition failed and with which numbers.
struct Tube_check_result
{
  Error_code code = OK;                            ///< `OK` or the error of the first failed condition
  Tube_defect defect = Tube_defect::None;          ///< which condition failed
  std::string message = "valid tube";              ///< the condition and its numbers, in words
  std::size_t number_of_boundaries = 0;          ///< boundary loops found (when counted)
  std::vector<std::size_t> boundary_sizes;        ///< vertices of each loop
  std::size_t number_of_components = 0;           ///< connected components (when counted)
  long euler_characteristic = 0;                  ///< V - E + F (when counted)
  std::size_t number_of_offenders = 0;            ///< how many elements have the defect

  /// true for a valid tube
  bool is_valid() const { return code == OK; }
  /// true when `repair_tubular_mesh()` makes the mesh valid
  bool is_repairable() const { return defect == Tube_defect::Edge_joins_one_boundary; }
  /// same as `is_valid()`
  explicit operator bool() const { return is_valid(); }
};

namespace internal {
namespace Cylindrical {

inline Tube_check_result make_defect(Error_code code, Tube_defect defect, std::string message,
                                     std::size_t offenders = 1)
{
  Tube_check_result r;
  r.code = code;
  r.defect = defect;
  r.message = std::move(message);
  r.number_of_offenders = offenders;
  return r;
}

/// The largest coordinate magnitude the package computes with: squared lengths and
/// cross products of larger coordinates overflow a double.
constexpr double largest_coordinate() { return 1e150; }

inline bool is_finite_coordinate(double x) { return std::isfinite(x) && std::abs(x) <= largest_coordinate(); }

/// finite and not too large to square (see `largest_coordinate()`)
inline bool is_finite_point(const std::array<double, 3>& p)
{
  return is_finite_coordinate(p[0]) && is_finite_coordinate(p[1]) && is_finite_coordinate(p[2]);
}

template <class Point>
bool is_finite_point(const Point& p)
{
  return is_finite_coordinate(CGAL::to_double(p.x())) && is_finite_coordinate(CGAL::to_double(p.y())) &&
         is_finite_coordinate(CGAL::to_double(p.z()));
}

/// The boundary loop id of every vertex (-1 off the boundary), and each loop's size.
template <class TriangleMesh, class VertexIntMap>
std::vector<std::size_t> label_boundary_loops(const TriangleMesh& tm, VertexIntMap loop_of)
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  for(auto v : vertices(tm))
    put(loop_of, v, -1);
  std::vector<std::size_t> sizes;
  for(halfedge_descriptor h : halfedges(tm))
  {
    if(!is_border(h, tm) || get(loop_of, target(h, tm)) != -1)
      continue;
    const int id = static_cast<int>(sizes.size());
    std::size_t n = 0;
    for(halfedge_descriptor b : CGAL::halfedges_around_face(h, tm))
    {
      put(loop_of, target(b, tm), id);
      ++n;
    }
    sizes.push_back(n);
  }
  return sizes;
}

template <class TriangleMesh>
std::size_t count_connected_components(const TriangleMesh& tm)
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  auto seen = get(CGAL::dynamic_face_property_t<bool>(), tm);
  for(face_descriptor f : faces(tm))
    put(seen, f, false);
  std::size_t components = 0;
  std::vector<face_descriptor> stack;
  for(face_descriptor seed : faces(tm))
  {
    if(get(seen, seed))
      continue;
    ++components;
    put(seen, seed, true);
    stack.push_back(seed);
    while(!stack.empty())
    {
      const face_descriptor f = stack.back();
      stack.pop_back();
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      {
        const auto g = face(opposite(h, tm), tm);
        if(g != boost::graph_traits<TriangleMesh>::null_face() && !get(seen, g))
        {
          put(seen, g, true);
          stack.push_back(g);
        }
      }
    }
  }
  return components;
}

/// Vertices where the faces form more than one fan: all halfedges pointing to such a
/// vertex are more than those of the one fan around it, or, when the border links the
/// fans into one cycle (two open fans), more than one of them is a border halfedge.
/// Linear time (CGAL's `is_non_manifold_vertex` is linear per vertex).
template <class TriangleMesh>
std::size_t count_non_manifold_vertices(const TriangleMesh& tm)
{
  auto incoming = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  auto incoming_border = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  for(auto v : vertices(tm))
  {
    put(incoming, v, 0);
    put(incoming_border, v, 0);
  }
  for(auto h : halfedges(tm))
  {
    put(incoming, target(h, tm), get(incoming, target(h, tm)) + 1);
    if(is_border(h, tm))
      put(incoming_border, target(h, tm), get(incoming_border, target(h, tm)) + 1);
  }
  std::size_t count = 0;
  for(auto v : vertices(tm))
    if(get(incoming_border, v) > 1 || halfedges_around_target(halfedge(v, tm), tm).size() != get(incoming, v))
      ++count;
  return count;
}

} // namespace Cylindrical
} // namespace internal

/// \ingroup PkgCylindricalParameterizationInput
///
/// \brief checks that `tm` is a tube this package can parameterize, and if not, why.
///
/// The conditions, in the order they are tested: at least one face; only triangles;
/// manifold vertices; finite coordinates (at most 1e150 in magnitude); one connected
/// component; exactly two boundary loops; at least 3 vertices on each; Euler
/// characteristic 0 (genus 0); no face of zero area; no interior edge joining two
/// vertices of one boundary (such a mesh is repairable with `repair_tubular_mesh()`).
/// The mesh is not modified.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \param tm the mesh to check
/// \param np optional `vertex_point_map` and `geom_traits`
/// \return `OK`, or `ERROR_EMPTY_MESH`, `ERROR_NON_TRIANGULAR_MESH`, `ERROR_NOT_A_TUBE`,
///         `ERROR_DEGENERATE_INPUT`, `ERROR_BORDER_TOO_SHORT` or
///         `ERROR_EDGE_JOINS_ONE_BOUNDARY`, with the defect and a message.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Tube_check_result check_tubular_mesh(const TriangleMesh& tm,
                                     const NamedParameters& np = parameters::default_values())
{
  using namespace internal::Cylindrical;
  const auto vpm = internal::Cylindrical::const_vertex_point_map(tm, np);

  if(num_faces(tm) == 0)
    return make_defect(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh, "the mesh has no faces");

  std::size_t non_triangles = 0;
  for(auto f : faces(tm))
    if(CGAL::halfedges_around_face(halfedge(f, tm), tm).size() != 3)
      ++non_triangles;
  if(non_triangles > 0)
    return make_defect(ERROR_NON_TRIANGULAR_MESH, Tube_defect::Not_triangle_mesh,
                       std::to_string(non_triangles) + " faces are not triangles", non_triangles);

  const std::size_t non_manifold = count_non_manifold_vertices(tm);
  if(non_manifold > 0)
    return make_defect(ERROR_NOT_A_TUBE, Tube_defect::Non_manifold_vertex,
                       "not manifold: " + std::to_string(non_manifold) +
                         " vertices where the faces form more than one fan", non_manifold);

  std::size_t non_finite = 0;
  for(auto v : vertices(tm))
    if(!is_finite_point(get(vpm, v)))
      ++non_finite;
  if(non_finite > 0)
    return make_defect(ERROR_DEGENERATE_INPUT, Tube_defect::Non_finite_point,
                       std::to_string(non_finite) +
                         " vertices have NaN or infinite coordinates (or beyond 1e150, too large to square)",
                       non_finite);

  Tube_check_result counts;
  counts.number_of_components = count_connected_components(tm);
  auto loop_of = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  counts.boundary_sizes = label_boundary_loops(tm, loop_of);
  counts.number_of_boundaries = counts.boundary_sizes.size();
  counts.euler_characteristic = static_cast<long>(num_vertices(tm)) -
                                static_cast<long>(num_edges(tm)) + static_cast<long>(num_faces(tm));
  auto fail = [&counts](Error_code code, Tube_defect defect, const std::string& message,
                        std::size_t offenders) {
    Tube_check_result r = counts;
    r.code = code;
    r.defect = defect;
    r.message = message;
    r.number_of_offenders = offenders;
    return r;
  };

  if(counts.number_of_components != 1)
    return fail(ERROR_NOT_A_TUBE, Tube_defect::Multiple_components,
                "the mesh has " + std::to_string(counts.number_of_components) +
                  " connected components; a tube has 1", counts.number_of_components);
  if(counts.number_of_boundaries != 2)
    return fail(ERROR_NOT_A_TUBE, Tube_defect::Wrong_boundary_count,
                "the mesh has " + std::to_string(counts.number_of_boundaries) +
                  " boundary loops; a tube has exactly 2", counts.number_of_boundaries);
  for(std::size_t i = 0; i < 2; ++i)
    if(counts.boundary_sizes[i] < 3)
      return fail(ERROR_BORDER_TOO_SHORT, Tube_defect::Boundary_too_short,
                  "boundary " + std::to_string(i) + " has " +
                    std::to_string(counts.boundary_sizes[i]) + " vertices; at least 3 are needed", 1);
  if(counts.euler_characteristic != 0)
  {
    const long genus = -counts.euler_characteristic / 2;
    return fail(ERROR_NOT_A_TUBE, Tube_defect::Not_genus_zero,
                "Euler characteristic is " + std::to_string(counts.euler_characteristic) +
                  " (genus " + std::to_string(genus) + "); a tube has 0 (genus 0)", 1);
  }

  std::size_t degenerate = 0;
  for(auto f : faces(tm))
    if(CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, tm, np))
      ++degenerate;
  if(degenerate > 0)
    return fail(ERROR_DEGENERATE_INPUT, Tube_defect::Degenerate_face,
                std::to_string(degenerate) + " faces have zero area", degenerate);

  std::size_t one_boundary_edges = 0;
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    if(is_border_edge(h, tm))
      continue;
    const int a = get(loop_of, source(h, tm)), b = get(loop_of, target(h, tm));
    if(a != -1 && a == b)
      ++one_boundary_edges;
  }
  if(one_boundary_edges > 0)
    return fail(ERROR_EDGE_JOINS_ONE_BOUNDARY, Tube_defect::Edge_joins_one_boundary,
                std::to_string(one_boundary_edges) +
                  " interior edges join two vertices of one boundary (repair_tubular_mesh() splits them)",
                one_boundary_edges);

  counts.message = "valid tube";
  return counts;
}

/// \ingroup PkgCylindricalParameterizationInput
///
/// \brief the paper's repair: splits, at its midpoint, every interior edge that joins
/// two vertices of one boundary (a triangle with its three vertices on one boundary is
/// one case), and the two triangles beside it. New vertices come after the existing ones.
///
/// \pre `check_tubular_mesh(tm, np)` returns `OK` or `ERROR_EDGE_JOINS_ONE_BOUNDARY`.
/// \return the number of edges split.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::size_t repair_tubular_mesh(TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_property_map(CGAL::vertex_point, tm));

  auto loop_of = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  internal::Cylindrical::label_boundary_loops(tm, loop_of);
  std::vector<halfedge_descriptor> to_split;
  for(auto e : edges(tm))
  {
    const halfedge_descriptor h = halfedge(e, tm);
    if(is_border_edge(h, tm))
      continue;
    const int a = get(loop_of, source(h, tm)), b = get(loop_of, target(h, tm));
    if(a != -1 && a == b)
      to_split.push_back(h);
  }
  for(halfedge_descriptor h : to_split)
  {
    const auto p = get(vpm, source(h, tm));
    const auto q = get(vpm, target(h, tm));
    // split_edge inserts the new vertex as the target of the returned halfedge.
    const halfedge_descriptor hnew = CGAL::Euler::split_edge(h, tm);
    put(vpm, target(hnew, tm), CGAL::midpoint(p, q));
    const halfedge_descriptor hopp = opposite(hnew, tm);
    CGAL::Euler::split_face(hnew, next(next(hnew, tm), tm), tm);
    const halfedge_descriptor after = next(hopp, tm);
    CGAL::Euler::split_face(after, next(next(after, tm), tm), tm);
  }
  return to_split.size();
}

/// \ingroup PkgCylindricalParameterizationInput
///
/// \brief checks a polygon soup, as read from a file, before it becomes a mesh:
/// triangles only, valid indices, finite coordinates, no duplicate faces, manifold
/// edges and vertices, consistent orientation. A soup that passes can be turned into a
/// mesh with `CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh()` and then
/// checked with `check_tubular_mesh()`.
///
/// \tparam PointRange a random-access range of points with `x()`, `y()`, `z()`
/// \tparam PolygonRange a range of ranges of indices into `points`
template <class PointRange, class PolygonRange>
Tube_check_result check_tubular_polygon_soup(const PointRange& points, const PolygonRange& polygons)
{
  using namespace internal::Cylindrical;
  if(polygons.empty())
    return make_defect(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh, "the file has no faces");
  std::size_t non_triangles = 0, invalid = 0;
  for(const auto& polygon : polygons)
  {
    if(polygon.size() != 3)
    {
      ++non_triangles;
      continue;
    }
    const std::size_t a = polygon[0], b = polygon[1], c = polygon[2];
    if(a >= points.size() || b >= points.size() || c >= points.size() || a == b || b == c || a == c)
      ++invalid;
  }
  if(non_triangles > 0)
    return make_defect(ERROR_NON_TRIANGULAR_MESH, Tube_defect::Not_triangle_mesh,
                       std::to_string(non_triangles) + " faces are not triangles", non_triangles);
  if(invalid > 0)
    return make_defect(ERROR_DEGENERATE_INPUT, Tube_defect::Invalid_face,
                       std::to_string(invalid) + " faces refer to a missing vertex or repeat a vertex",
                       invalid);
  std::size_t non_finite = 0;
  for(const auto& p : points)
    if(!is_finite_point(p))
      ++non_finite;
  if(non_finite > 0)
    return make_defect(ERROR_DEGENERATE_INPUT, Tube_defect::Non_finite_point,
                       std::to_string(non_finite) +
                         " vertices have NaN or infinite coordinates (or beyond 1e150, too large to square)",
                       non_finite);

  // Faces on the same vertex set, then directed-edge multiplicities.
  std::vector<std::array<std::size_t, 3>> sorted;
  sorted.reserve(polygons.size());
  for(const auto& polygon : polygons)
  {
    std::array<std::size_t, 3> t{polygon[0], polygon[1], polygon[2]};
    std::sort(t.begin(), t.end());
    sorted.push_back(t);
  }
  std::sort(sorted.begin(), sorted.end());
  const std::size_t duplicates =
    sorted.size() - static_cast<std::size_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
  if(duplicates > 0)
    return make_defect(ERROR_NOT_A_TUBE, Tube_defect::Duplicate_face,
                       std::to_string(duplicates) + " faces repeat another face's three vertices",
                       duplicates);

  // Corners sorted by undirected edge: an edge has one corner (boundary) or two of
  // opposite directions; anything else is non-manifold or misoriented.
  const std::size_t nc = 3 * polygons.size();
  struct Corner_key { std::uint64_t edge; std::uint32_t corner; };
  std::vector<Corner_key> keys(nc);
  auto corner_vertex = [&polygons](std::size_t c, int shift) -> std::uint64_t {
    return polygons[c / 3][(c % 3 + shift) % 3];
  };
  for(std::size_t c = 0; c < nc; ++c)
  {
    const std::uint64_t a = corner_vertex(c, 0), b = corner_vertex(c, 1);
    keys[c] = {(std::min(a, b) << 32) | std::max(a, b), static_cast<std::uint32_t>(c)};
  }
  std::sort(keys.begin(), keys.end(), [](const Corner_key& x, const Corner_key& y) {
    return x.edge < y.edge || (x.edge == y.edge && x.corner < y.corner);
  });
  std::vector<std::uint32_t> twin(nc, std::numeric_limits<std::uint32_t>::max());
  std::size_t non_manifold_edges = 0, misoriented = 0;
  for(std::size_t i = 0; i < nc;)
  {
    std::size_t j = i + 1;
    while(j < nc && keys[j].edge == keys[i].edge)
      ++j;
    if(j - i > 2)
      ++non_manifold_edges;
    else if(j - i == 2)
    {
      const std::uint32_t c = keys[i].corner, d = keys[i + 1].corner;
      if(corner_vertex(c, 0) == corner_vertex(d, 0))
        ++misoriented;
      else
      {
        twin[c] = d;
        twin[d] = c;
      }
    }
    i = j;
  }
  if(non_manifold_edges > 0)
    return make_defect(ERROR_NOT_A_TUBE, Tube_defect::Non_manifold_edge,
                       "not manifold: " + std::to_string(non_manifold_edges) +
                         " edges are shared by more than two faces", non_manifold_edges);
  if(misoriented > 0)
    return make_defect(ERROR_NOT_A_TUBE, Tube_defect::Inconsistent_orientation,
                       std::to_string(misoriented) +
                         " edges have neighbouring faces of opposite orientation", misoriented);

  // Fans around each vertex: corner c (at vertex v, edge v -> w) continues through its
  // twin (w -> v) to the twin face's corner at v. More than one fan is non-manifold.
  std::vector<std::uint32_t> parent(nc);
  for(std::size_t c = 0; c < nc; ++c)
    parent[c] = static_cast<std::uint32_t>(c);
  auto find = [&parent](std::uint32_t c) {
    while(parent[c] != c)
      c = parent[c] = parent[parent[c]];
    return c;
  };
  for(std::size_t c = 0; c < nc; ++c)
    if(twin[c] != std::numeric_limits<std::uint32_t>::max())
    {
      const std::uint32_t t = twin[c];
      const std::uint32_t next_around = 3 * (t / 3) + (t % 3 + 1) % 3;
      parent[find(static_cast<std::uint32_t>(c))] = find(next_around);
    }
  std::vector<std::uint32_t> fan_of_vertex(points.size(), std::numeric_limits<std::uint32_t>::max());
  std::size_t non_manifold_vertices = 0, isolated = 0;
  std::vector<char> counted(points.size(), 0);
  for(std::size_t c = 0; c < nc; ++c)
  {
    const std::size_t v = corner_vertex(c, 0);
    const std::uint32_t root = find(static_cast<std::uint32_t>(c));
    if(fan_of_vertex[v] == std::numeric_limits<std::uint32_t>::max())
      fan_of_vertex[v] = root;
    else if(fan_of_vertex[v] != root && !counted[v])
    {
      counted[v] = 1;
      ++non_manifold_vertices;
    }
  }
  for(std::size_t v = 0; v < points.size(); ++v)
    if(fan_of_vertex[v] == std::numeric_limits<std::uint32_t>::max())
      ++isolated;
  if(non_manifold_vertices > 0)
    return make_defect(ERROR_NOT_A_TUBE, Tube_defect::Non_manifold_vertex,
                       "not manifold: " + std::to_string(non_manifold_vertices) +
                         " vertices where the faces form more than one fan", non_manifold_vertices);
  if(isolated > 0)
    return make_defect(ERROR_NOT_A_TUBE, Tube_defect::Isolated_vertex,
                       std::to_string(isolated) + " vertices belong to no face", isolated);
  return Tube_check_result();
}

/// \ingroup PkgCylindricalParameterizationChecks
///
/// \brief the border halfedge whose target is the first border vertex of `mesh`, in the
/// order of `vertices(mesh)`, or a null halfedge if `mesh` has no border. A deterministic
/// choice of the boundary mapped to `v = 0`: the one holding the lowest-numbered boundary
/// vertex of a file, and for the tubes of `Tubular_surface_generators.h` their start
/// boundary (`t = 0`, e.g. `z = 0` of the straight tube).
/// \tparam Mesh a model of `FaceGraph`.
template <class Mesh>
typename boost::graph_traits<Mesh>::halfedge_descriptor first_boundary_halfedge(const Mesh& mesh)
{
  typedef boost::graph_traits<Mesh> GT;
  for(typename GT::vertex_descriptor v : vertices(mesh))
  {
    if(halfedge(v, mesh) == GT::null_halfedge())
      continue;
    for(typename GT::halfedge_descriptor h : halfedges_around_target(v, mesh))
      if(is_border(h, mesh))
        return h;
  }
  return GT::null_halfedge();
}

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_TUBULAR_MESH_CHECK_H
