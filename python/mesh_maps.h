// Between the mesh and the arrays of a map. Row f of the arrays is face f of the soup the
// mesh was built from, corner j its j-th index; the mesh's face f may start at another
// corner, so each row is matched to its face by vertex. `corner_uv` is lifted exactly as
// the OBJ writer lifts its `vt` (from the face's first corner in the mesh, along its
// halfedges), so the two agree to the last bit.
#ifndef CYLINDRICAL_PYTHON_MESH_MAPS_H
#define CYLINDRICAL_PYTHON_MESH_MAPS_H

#include "common.h"

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>

#include <limits>
#include <stdexcept>

namespace cylindrical_python {

/// The map of a mesh as arrays; `points` and `faces` are filled only for a repaired mesh
/// (whose rows are the mesh's own).
struct Map_arrays
{
  std::vector<double> uv, corner_uv;
  std::vector<std::int32_t> turns;
  std::vector<double> points;
  std::vector<std::int64_t> faces;
};

/// The corner of `row` holding vertex `v`; a row that is not its face is a bug of ours.
inline int corner_of(const std::array<std::size_t, 3>& row, std::size_t v)
{
  for(int j = 0; j < 3; ++j)
    if(row[j] == v)
      return j;
  throw std::logic_error("internal error: a face of the mesh is not the row of its number");
}

/// `rows`: the soup the mesh was built from, or null when the mesh was repaired.
inline Map_arrays map_arrays(const Mesh& mesh, UV_map uvmap, Turns_map turns, double height, const Soup* rows)
{
  namespace ic = SMP::internal::Cylindrical;
  const ic::Tube_mesh_view<Mesh> view(mesh, get(CGAL::vertex_point, mesh));
  const ic::Cylindrical_map map = ic::read_cylindrical_map(view, uvmap, turns, height);
  const ic::Tube_mesh& tube = view.mesh();
  const std::size_t n = tube.points.size(), m = tube.faces.size();
  if(rows && (rows->points.size() != n || rows->triangles.size() != m))
    throw std::logic_error("internal error: the mesh and its soup differ in size");
  Map_arrays out;
  out.uv.resize(2 * n);
  for(std::size_t i = 0; i < n; ++i)
    out.uv[2 * i] = map.u[i], out.uv[2 * i + 1] = map.v[i];
  out.corner_uv.resize(6 * m);
  out.turns.resize(3 * m);
  if(!rows)
  {
    for(const auto& p : tube.points)
      out.points.insert(out.points.end(), p.begin(), p.end());
    out.faces.resize(3 * m);
  }
  for(std::size_t f = 0; f < m; ++f)
  {
    const std::array<double, 3> lifted = ic::lifted_face_u(tube, map, static_cast<int>(f));
    const auto& t = tube.faces[f];
    for(int j = 0; j < 3; ++j)
    {
      // corner i of the mesh's face is corner j of the row
      const int i = rows ? corner_of({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])}, rows->triangles[f][j]) : j;
      out.corner_uv[6 * f + 2 * j] = lifted[i];
      out.corner_uv[6 * f + 2 * j + 1] = map.v[t[i]];
      out.turns[3 * f + j] = map.turns[3 * f + i];
      if(!rows)
        out.faces[3 * f + j] = t[j];
    }
  }
  return out;
}

/// Writes the arrays of a map (`uv` 2 per vertex, `turns` 3 per row) into the mesh built
/// from `soup` without repair; border halfedges get the negated turns of their twin.
inline void put_map_arrays(const Mesh& mesh, const Soup& soup, const std::vector<double>& uv,
                           const std::vector<std::int64_t>& turns, UV_map uvmap, Turns_map turns_map)
{
  for(Mesh::Vertex_index v : vertices(mesh))
    put(uvmap, v, Kernel::Point_2(uv[2 * v.idx()], uv[2 * v.idx() + 1]));
  for(Mesh::Face_index f : faces(mesh))
    for(Mesh::Halfedge_index h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
    {
      const int j = corner_of(soup.triangles[f.idx()], source(h, mesh).idx());
      const int k = static_cast<int>(turns[3 * f.idx() + j]);
      put(turns_map, h, k);
      if(is_border(opposite(h, mesh), mesh))
        put(turns_map, opposite(h, mesh), -k);
    }
}

/// A border halfedge of the boundary at the smallest v: the one a valid map puts at v = 0.
inline Mesh::Halfedge_index lowest_border_halfedge(const Mesh& mesh, UV_map uvmap)
{
  Mesh::Halfedge_index best;
  double lowest = std::numeric_limits<double>::infinity();
  for(Mesh::Halfedge_index h : halfedges(mesh))
    if(is_border(h, mesh) && !(get(uvmap, target(h, mesh)).y() >= lowest))
      best = h, lowest = get(uvmap, target(h, mesh)).y();
  return best;
}

} // namespace cylindrical_python

#endif // CYLINDRICAL_PYTHON_MESH_MAPS_H
