// Conversion between a user's FaceGraph (any CGAL halfedge mesh with property maps) and
// the package's index-based `Tube_mesh`. Vertices and faces keep the order in which the
// graph lists them, so the output of every algorithm follows the input's vertex order.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TUBE_MESH_CONVERSION_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TUBE_MESH_CONVERSION_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/property_map.h>

#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// A `Tube_mesh` built from a FaceGraph, with the descriptors of its vertices and faces
/// so results can be written back through the user's property maps.
template <class TriangleMesh>
class Tube_mesh_view
{
public:
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using Vertex_index_map = typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<int>>::const_type;
  using Face_index_map = typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<int>>::const_type;

  /// Copies the points and faces of `tm`. Boundary labels are left INTERIOR; call
  /// `label_boundaries` once the two boundary loops are known.
  template <class VertexPointMap>
  Tube_mesh_view(const TriangleMesh& tm, VertexPointMap vpm)
    : m_tm(tm),
      m_vimap(get(CGAL::dynamic_vertex_property_t<int>(), tm)),
      m_fimap(get(CGAL::dynamic_face_property_t<int>(), tm))
  {
    m_vertices.reserve(num_vertices(tm));
    for(vertex_descriptor vd : vertices(tm))
    {
      put(m_vimap, vd, static_cast<int>(m_vertices.size()));
      m_vertices.push_back(vd);
      const auto& p = get(vpm, vd);
      m_mesh.points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
    }
    m_mesh.boundary.assign(m_vertices.size(), INTERIOR);
    m_faces.reserve(num_faces(tm));
    m_mesh.faces.reserve(num_faces(tm));
    for(face_descriptor fd : faces(tm))
    {
      put(m_fimap, fd, static_cast<int>(m_faces.size()));
      m_faces.push_back(fd);
      const halfedge_descriptor h = halfedge(fd, tm);
      m_mesh.faces.push_back({index(source(h, tm)), index(target(h, tm)),
                              index(target(next(h, tm), tm))});
    }
  }

  /// Labels the loop of border halfedge `first` as FIRST_BOUNDARY and every other border
  /// vertex as SECOND_BOUNDARY.
  void label_boundaries(halfedge_descriptor first)
  {
    for(halfedge_descriptor h : halfedges(m_tm))
      if(is_border(h, m_tm))
        m_mesh.boundary[index(target(h, m_tm))] = SECOND_BOUNDARY;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(first, m_tm))
      m_mesh.boundary[index(target(h, m_tm))] = FIRST_BOUNDARY;
  }

  int index(vertex_descriptor vd) const { return get(m_vimap, vd); }
  int index(face_descriptor fd) const { return get(m_fimap, fd); }

  /// The corner (3*f + i) whose halfedge is `h`; `h` must not be a border halfedge.
  int corner(halfedge_descriptor h) const
  {
    const int f = index(face(h, m_tm));
    const int s = index(source(h, m_tm));
    const Triangle& t = m_mesh.faces[f];
    return 3 * f + (t[0] == s ? 0 : (t[1] == s ? 1 : 2));
  }

  /// The turns of any halfedge, border ones included, from per-corner turns.
  int turns(halfedge_descriptor h, const std::vector<int>& corner_turns) const
  {
    if(is_border(h, m_tm))
      return -corner_turns[corner(opposite(h, m_tm))];
    return corner_turns[corner(h)];
  }

  const Tube_mesh& mesh() const { return m_mesh; }
  Tube_mesh& mesh() { return m_mesh; }
  const std::vector<vertex_descriptor>& vertex_descriptors() const { return m_vertices; }
  const std::vector<face_descriptor>& face_descriptors() const { return m_faces; }
  const TriangleMesh& graph() const { return m_tm; }

private:
  const TriangleMesh& m_tm;
  Vertex_index_map m_vimap;
  Face_index_map m_fimap;
  std::vector<vertex_descriptor> m_vertices;
  std::vector<face_descriptor> m_faces;
  Tube_mesh m_mesh;
};

/// Reads a map from the user's maps: (u, v) from `uvmap` (a `Point_2` per vertex), turns
/// per face halfedge from `turns_map`.
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap>
Cylindrical_map read_cylindrical_map(const Tube_mesh_view<TriangleMesh>& view, VertexUVMap uvmap,
                                     HalfedgeTurnsMap turns_map, double height)
{
  const TriangleMesh& tm = view.graph();
  Cylindrical_map map;
  map.height = height;
  for(auto vd : view.vertex_descriptors())
  {
    const auto& uv = get(uvmap, vd);
    map.u.push_back(CGAL::to_double(uv.x()));
    map.v.push_back(CGAL::to_double(uv.y()));
  }
  map.turns.assign(3 * view.face_descriptors().size(), 0);
  for(auto fd : view.face_descriptors())
    for(auto h : CGAL::halfedges_around_face(halfedge(fd, tm), tm))
      map.turns[view.corner(h)] = static_cast<int>(get(turns_map, h));
  return map;
}

/// Writes a map to the user's maps: (u, v) per vertex, turns on every halfedge (border
/// halfedges get the negated turns of their twin).
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap>
void write_cylindrical_map(const Tube_mesh_view<TriangleMesh>& view, const Cylindrical_map& map,
                           VertexUVMap uvmap, HalfedgeTurnsMap turns_map)
{
  using Point_2 = typename boost::property_traits<VertexUVMap>::value_type;
  const TriangleMesh& tm = view.graph();
  for(std::size_t i = 0; i < view.vertex_descriptors().size(); ++i)
    put(uvmap, view.vertex_descriptors()[i], Point_2(map.u[i], map.v[i]));
  for(auto h : halfedges(tm))
    put(turns_map, h, view.turns(h, map.turns));
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TUBE_MESH_CONVERSION_H
