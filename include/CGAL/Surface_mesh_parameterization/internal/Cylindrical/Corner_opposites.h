// Edge adjacency of a `Tube_mesh`: for each corner halfedge, the corner of its twin in
// the neighbouring face, or -1 on the boundary. Built once in O(n) by sorting.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_CORNER_OPPOSITES_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_CORNER_OPPOSITES_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// `opposite[c]` is the corner whose halfedge is the twin of corner c's, or -1.
/// Assumes a manifold, consistently oriented mesh.
inline std::vector<int> corner_opposites(const Tube_mesh& mesh)
{
  const int nc = 3 * mesh.number_of_faces();
  struct Key { std::uint64_t edge; int corner; };
  std::vector<Key> keys(nc);
  for(int c = 0; c < nc; ++c)
  {
    const std::uint64_t s = static_cast<std::uint32_t>(corner_source(mesh, c));
    const std::uint64_t t = static_cast<std::uint32_t>(corner_target(mesh, c));
    keys[c] = {(std::min(s, t) << 32) | std::max(s, t), c};
  }
  std::sort(keys.begin(), keys.end(),
            [](const Key& x, const Key& y) { return x.edge < y.edge || (x.edge == y.edge && x.corner < y.corner); });
  std::vector<int> opposite(nc, -1);
  for(int i = 0; i + 1 < nc; ++i)
    if(keys[i].edge == keys[i + 1].edge)
    {
      opposite[keys[i].corner] = keys[i + 1].corner;
      opposite[keys[i + 1].corner] = keys[i].corner;
      ++i;
    }
  return opposite;
}

/// The boundary corners (corners with no twin) grouped in loops, each loop in the order
/// of its halfedges (each corner's target is the next corner's source).
inline std::vector<std::vector<int>> boundary_corner_loops(const Tube_mesh& mesh,
                                                           const std::vector<int>& opposite)
{
  const int nc = static_cast<int>(opposite.size());
  std::vector<int> boundary_corner_from(mesh.number_of_vertices(), -1);
  for(int c = 0; c < nc; ++c)
    if(opposite[c] == -1)
      boundary_corner_from[corner_source(mesh, c)] = c;
  std::vector<char> used(nc, 0);
  std::vector<std::vector<int>> loops;
  for(int c = 0; c < nc; ++c)
  {
    if(opposite[c] != -1 || used[c])
      continue;
    loops.emplace_back();
    for(int d = c; d != -1 && !used[d]; d = boundary_corner_from[corner_target(mesh, d)])
    {
      used[d] = 1;
      loops.back().push_back(d);
    }
  }
  return loops;
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_CORNER_OPPOSITES_H
