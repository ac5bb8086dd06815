// A copy of a tube renumbered so that neighbours lie close in memory: the vertices in
// breadth-first order from the first boundary, the faces by their first vertex in that
// order. The progressive method visits the mesh in the order of its collapses, all over
// the surface; on a large mesh whose file order scatters neighbours (a Loop-subdivided
// scan, a shuffled file) most of its time was then spent waiting for memory. On the
// copy its time no longer depends on the order of the file.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_BREADTH_FIRST_ORDER_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_BREADTH_FIRST_ORDER_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// `mesh` is `original` renumbered: its vertex `v` is `original`'s vertex
/// `original_vertex[v]`, its face `f` is `original`'s face `original_face[f]` with the same
/// corners in the same rotation (so corner `3 * f + i` is corner `3 * original_face[f] + i`).
struct Renumbered_tube
{
  Tube_mesh mesh;
  std::vector<int> original_vertex;
  std::vector<int> original_face;
};

/// Vertices in breadth-first order (through faces, in face order) from the
/// lowest-numbered vertex of the first boundary, then every vertex the search did not
/// reach, each as the start of a search of its own; faces by their lowest new vertex,
/// ties in their original order. Deterministic, O(n).
inline Renumbered_tube renumber_breadth_first(const Tube_mesh& original)
{
  const int nv = original.number_of_vertices();
  const int nf = original.number_of_faces();

  // faces of each vertex, in face order
  std::vector<int> first_face(nv + 1, 0), vertex_faces(3 * static_cast<std::size_t>(nf));
  for(const Triangle& t : original.faces)
    for(int v : t)
      ++first_face[v + 1];
  for(int v = 0; v < nv; ++v)
    first_face[v + 1] += first_face[v];
  std::vector<int> filled(first_face.begin(), first_face.end() - 1);
  for(int f = 0; f < nf; ++f)
    for(int v : original.faces[f])
      vertex_faces[filled[v]++] = f;

  Renumbered_tube r;
  r.original_vertex.reserve(nv);
  std::vector<int> new_vertex(nv, -1);
  const auto search_from = [&](int start) {
    std::size_t head = r.original_vertex.size();
    new_vertex[start] = static_cast<int>(r.original_vertex.size());
    r.original_vertex.push_back(start);
    for(; head < r.original_vertex.size(); ++head)
    {
      const int v = r.original_vertex[head];
      for(int k = first_face[v]; k < first_face[v + 1]; ++k)
        for(int w : original.faces[vertex_faces[k]])
          if(new_vertex[w] < 0)
          {
            new_vertex[w] = static_cast<int>(r.original_vertex.size());
            r.original_vertex.push_back(w);
          }
    }
  };
  const auto first_boundary = std::find(original.boundary.begin(), original.boundary.end(), FIRST_BOUNDARY);
  if(first_boundary != original.boundary.end())
    search_from(static_cast<int>(first_boundary - original.boundary.begin()));
  for(int v = 0; v < nv; ++v)
    if(new_vertex[v] < 0)
      search_from(v);

  // faces bucketed by their lowest new vertex (a stable counting sort)
  std::vector<int> first_of_key(nv + 1, 0), key(nf);
  for(int f = 0; f < nf; ++f)
  {
    const Triangle& t = original.faces[f];
    key[f] = std::min(new_vertex[t[0]], std::min(new_vertex[t[1]], new_vertex[t[2]]));
    ++first_of_key[key[f] + 1];
  }
  for(int v = 0; v < nv; ++v)
    first_of_key[v + 1] += first_of_key[v];
  r.original_face.resize(nf);
  for(int f = 0; f < nf; ++f)
    r.original_face[first_of_key[key[f]]++] = f;

  r.mesh.points.resize(nv);
  r.mesh.boundary.resize(nv);
  for(int v = 0; v < nv; ++v)
  {
    r.mesh.points[v] = original.points[r.original_vertex[v]];
    r.mesh.boundary[v] = original.boundary[r.original_vertex[v]];
  }
  r.mesh.faces.resize(nf);
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      r.mesh.faces[f][i] = new_vertex[original.faces[r.original_face[f]][i]];
  return r;
}

/// `map`, a map of `renumbered.mesh`, as the same map of the original mesh.
inline Cylindrical_map map_of_original(const Renumbered_tube& renumbered, const Cylindrical_map& map)
{
  Cylindrical_map original;
  original.height = map.height;
  const std::size_t nv = renumbered.original_vertex.size();
  original.u.resize(nv);
  original.v.resize(nv);
  for(std::size_t v = 0; v < nv; ++v)
  {
    original.u[renumbered.original_vertex[v]] = map.u[v];
    original.v[renumbered.original_vertex[v]] = map.v[v];
  }
  original.turns.resize(map.turns.size());
  for(std::size_t f = 0; f < renumbered.original_face.size(); ++f)
    for(int i = 0; i < 3; ++i)
      original.turns[3 * static_cast<std::size_t>(renumbered.original_face[f]) + i] = map.turns[3 * f + i];
  return original;
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_BREADTH_FIRST_ORDER_H
