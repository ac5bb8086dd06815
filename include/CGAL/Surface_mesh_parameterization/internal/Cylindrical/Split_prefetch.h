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

/// The steps of finding a region, for vertex `v`: the entry of its list of faces, the
/// list itself (where the entry points), the faces (where the list points).
inline void prefetch_face_entry(const Progressive_mesh_replay& replay, int v) { prefetch(&replay.incident_faces(v)); }

inline void prefetch_face_list(const Progressive_mesh_replay& replay, int v)
{
  if(!replay.incident_faces(v).empty())
    prefetch(replay.incident_faces(v).data());
}

inline void prefetch_faces(const Progressive_mesh_replay& replay, int v)
{
  for(int f : replay.incident_faces(v))
    prefetch(&replay.face(f));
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
    prefetch_face_entry(replay, splits[i + 8].kept);
  if(i + 4 < splits.size())
    prefetch_face_list(replay, splits[i + 4].kept);
  if(i + 2 < splits.size())
    prefetch_faces(replay, splits[i + 2].kept);
  if(i + 1 < splits.size())
    for(int f : replay.incident_faces(splits[i + 1].kept))
      for(int x : replay.face(f))
      {
        prefetch_face_entry(replay, x);
        vertex_data(x);
      }
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPLIT_PREFETCH_H
