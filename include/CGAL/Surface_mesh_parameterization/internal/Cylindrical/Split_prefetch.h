// Fetching the regions of the next vertex splits into the cache ahead of time. The splits
// follow their costs, not the mesh, so consecutive ones lie far apart in memory, and each
// step of finding a region waits for the one before: a vertex's list of faces, the list
// itself, the faces, their vertices' lists, and so on. Started a few splits ahead, one step
// per split, the waits of several splits overlap. Only a hint to the processor: what is
// read and computed does not change. (832k-face armadillo, in-process: claiming the
// batches on two threads about 1.05 s -> 0.5 s; applying and settling the splits on one
// thread 4.0 s -> 3.45 s.)
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPLIT_PREFETCH_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPLIT_PREFETCH_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_mesh.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// Asks the processor to fetch the cache line of `p`; nothing where the compiler has no
/// such hint.
inline void prefetch(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
  asm volatile("" : : "r"(p)); // a side effect: else GCC may drop loops of prefetches as dead code
#else
  (void)p;
#endif
}

/// Called once per split `i` of `replay`'s progressive mesh, as it is taken: starts
/// fetching what finding the regions of the splits after it reads, one step further for
/// the nearer ones, in the topology of the moment (the splits in between may change it a
/// little: only the hint is off then). `vertex_data(x)` prefetches what the caller reads
/// of a vertex of split `i + 1`'s 1-ring.
template <class VertexData>
void prefetch_split_regions(const Progressive_mesh_replay& replay, std::size_t i, const VertexData& vertex_data)
{
  const std::vector<Vertex_split>& splits = replay.progressive_mesh().splits;
  if(i + 8 < splits.size())
    prefetch(&replay.incident_faces(splits[i + 8].kept));
  if(i + 4 < splits.size() && !replay.incident_faces(splits[i + 4].kept).empty())
    prefetch(replay.incident_faces(splits[i + 4].kept).data());
  if(i + 2 < splits.size())
    for(int f : replay.incident_faces(splits[i + 2].kept))
      prefetch(&replay.face(f));
  if(i + 1 < splits.size())
    for(int f : replay.incident_faces(splits[i + 1].kept))
      for(int x : replay.face(f))
      {
        prefetch(&replay.incident_faces(x));
        vertex_data(x);
      }
}

/// The last step for the vertices of a 1-ring: their lists of faces, and, with
/// `with_faces`, the faces themselves.
template <class Vertices>
void prefetch_faces_of(const Progressive_mesh_replay& replay, const Vertices& vertices, bool with_faces)
{
  for(int x : vertices)
    if(!replay.incident_faces(x).empty())
      prefetch(replay.incident_faces(x).data());
  if(with_faces)
    for(int x : vertices)
      for(int f : replay.incident_faces(x))
        prefetch(&replay.face(f));
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPLIT_PREFETCH_H
