// Batches of consecutive vertex splits that can be settled at the same time. The region
// of a split is the 2-ring of its split vertex just before it, and its new vertex: it
// holds every vertex that placing and optimizing the new vertex with its neighbours
// reads or writes, and the corners of every face they touch, and the split changes the
// stars of its region's vertices only. Splits with disjoint regions therefore change
// nothing of each other's regions: settled in any order, or in parallel, they give the
// map of one split at a time, bit for bit.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPLIT_BATCHER_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPLIT_BATCHER_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_mesh.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Split_prefetch.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

class Split_batcher
{
public:
  /// The splits of `replay`'s progressive mesh from index `first` on (the next one to
  /// apply), up to `limit` of them, as long as their regions stay disjoint. Reads the
  /// topology only, so it may run while the batch before is settled: each region is
  /// that of the current topology, which the batch's earlier splits, being disjoint,
  /// would not change.
  const std::vector<std::size_t>& claim(const Progressive_mesh_replay& replay, std::size_t first, std::size_t limit)
  {
    const std::vector<Vertex_split>& splits = replay.progressive_mesh().splits;
    m_batch.clear();
    if(limit > 1 && m_claimed.size() < static_cast<std::size_t>(replay.progressive_mesh().number_of_vertices))
      m_claimed.assign(replay.progressive_mesh().number_of_vertices, 0);
    const std::uint64_t first_claim = m_claims + 1;
    for(std::size_t i = first; i < splits.size() && m_batch.size() < limit; ++i)
    {
      if(limit > 1)
      {
        prefetch_split_regions(replay, i, [this](int x) { prefetch(&m_claimed[x]); });
        if(!claim_region(replay, splits[i], first_claim))
          break;
      }
      m_batch.push_back(i);
    }
    return m_batch;
  }

  /// the last batch claimed
  const std::vector<std::size_t>& batch() const { return m_batch; }

private:
  /// Claims the region of `s` for a split of the batch whose first claim is
  /// `first_claim`; false if a split before it in the batch holds one of its vertices.
  /// Its split vertex may be the new vertex of one of those: not in the topology yet.
  bool claim_region(const Progressive_mesh_replay& replay, const Vertex_split& s, std::uint64_t first_claim)
  {
    const std::uint64_t claim = ++m_claims;
    if(m_claimed[s.kept] >= first_claim)
      return false;
    m_claimed[s.kept] = claim;
    m_claimed[s.removed] = claim;
    m_ring_1.clear();
    for(int f : replay.incident_faces(s.kept))
      for(int x : replay.face(f))
      {
        if(m_claimed[x] == claim)
          continue;
        if(m_claimed[x] >= first_claim)
          return false;
        m_claimed[x] = claim;
        m_ring_1.push_back(x);
      }
    for(int x : m_ring_1)
      prefetch_face_list(replay, x);
    for(int x : m_ring_1)
      prefetch_faces(replay, x);
    for(int x : m_ring_1)
      for(int f : replay.incident_faces(x))
        for(int y : replay.face(f))
          if(m_claimed[y] != claim)
          {
            if(m_claimed[y] >= first_claim)
              return false;
            m_claimed[y] = claim;
          }
    return true;
  }

  std::vector<std::size_t> m_batch;
  std::vector<std::uint64_t> m_claimed; // per vertex: the last claim of a region holding it
  std::uint64_t m_claims = 0;
  std::vector<int> m_ring_1;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPLIT_BATCHER_H
