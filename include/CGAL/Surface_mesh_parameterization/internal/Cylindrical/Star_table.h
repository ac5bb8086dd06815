// The ordered 1-rings of all active vertices of a replayed progressive mesh in flat
// arrays, and a colouring of the vertices in which no two neighbours share a colour:
// the vertices of one colour can be optimized at the same time, each one's ring being
// made of vertices of other colours only, and the result does not depend on how many
// threads do it (the colouring is greedy in vertex order, so it is always the same).
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_STAR_TABLE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_STAR_TABLE_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Parallel_loop.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_mesh.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Split_prefetch.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// A range of ints in an array, read like the vectors of `Vertex_star`.
struct Int_range
{
  const int* first = nullptr;
  const int* last = nullptr;
  const int* begin() const { return first; }
  const int* end() const { return last; }
  std::size_t size() const { return static_cast<std::size_t>(last - first); }
  bool empty() const { return first == last; }
  int operator[](std::size_t i) const { return first[i]; }
  int back() const { return last[-1]; }
};

/// A `Vertex_star` stored in a `Star_table`.
struct Star_view
{
  Int_range neighbors;
  Int_range faces;
  bool closed = false;
};

class Star_table
{
public:
  /// The stars of the active vertices of `replay` (inactive vertices get empty stars),
  /// and their colour classes, each in increasing vertex order. The stars are found on
  /// the threads of `loop`, a block of vertices at a time; the table is the same for any
  /// number of threads.
  void build(const Progressive_mesh_replay& replay, int number_of_vertices, const Parallel_loop& loop)
  {
    const std::size_t n = static_cast<std::size_t>(number_of_vertices);
    m_blocks.resize(Parallel_loop::blocks(n, block_size));
    m_scratch.resize(loop.slots());
    m_closed.assign(n, 0);
    m_first_neighbor.assign(n + 1, 0);
    m_first_face.assign(n + 1, 0);
    // each block's stars in its own arrays; a vertex's counts at its end in the firsts
    loop.run_blocks(n, block_size, [&](std::size_t b, std::size_t begin, std::size_t end, int slot) {
      Block& block = m_blocks[b];
      block.neighbors.clear();
      block.faces.clear();
      Slot_scratch& scratch = m_scratch[slot];
      for(std::size_t v = begin; v < end; ++v)
      {
        prefetch_faces_ahead(replay, v, end);
        if(!replay.is_active_vertex(static_cast<int>(v)))
          continue;
        replay.ordered_star(static_cast<int>(v), scratch.star, scratch.arrays);
        block.neighbors.insert(block.neighbors.end(), scratch.star.neighbors.begin(), scratch.star.neighbors.end());
        block.faces.insert(block.faces.end(), scratch.star.faces.begin(), scratch.star.faces.end());
        m_first_neighbor[v + 1] = static_cast<int>(scratch.star.neighbors.size());
        m_first_face[v + 1] = static_cast<int>(scratch.star.faces.size());
        m_closed[v] = scratch.star.closed;
      }
    });
    for(std::size_t v = 0; v < n; ++v)
    {
      m_first_neighbor[v + 1] += m_first_neighbor[v];
      m_first_face[v + 1] += m_first_face[v];
    }
    m_neighbors.resize(m_first_neighbor.back());
    m_faces.resize(m_first_face.back());
    loop.run_blocks(n, block_size, [&](std::size_t b, std::size_t begin, std::size_t, int) {
      const Block& block = m_blocks[b];
      std::copy(block.neighbors.begin(), block.neighbors.end(), m_neighbors.begin() + m_first_neighbor[begin]);
      std::copy(block.faces.begin(), block.faces.end(), m_faces.begin() + m_first_face[begin]);
    });
    colour(number_of_vertices);
  }

  Star_view star(int v) const
  {
    Star_view s;
    s.neighbors = {m_neighbors.data() + m_first_neighbor[v], m_neighbors.data() + m_first_neighbor[v + 1]};
    s.faces = {m_faces.data() + m_first_face[v], m_faces.data() + m_first_face[v + 1]};
    s.closed = m_closed[v] != 0;
    return s;
  }

  /// The vertices with a star, by colour: no two vertices of a class are neighbours.
  const std::vector<std::vector<int>>& colour_classes() const { return m_classes; }

private:
  // A vertex's list of faces and its faces were allocated and numbered as the splits
  // went, away from the vertex: their reads start a few vertices ahead (Split_prefetch.h;
  // the 832k-face armadillo on one thread: its passes and final sweeps 0.1 to 0.3 s
  // faster, of 6.5 s).
  static void prefetch_faces_ahead(const Progressive_mesh_replay& replay, std::size_t v, std::size_t end)
  {
    if(v + 8 < end)
      prefetch_face_list(replay, static_cast<int>(v + 8));
    if(v + 4 < end)
      prefetch_faces(replay, static_cast<int>(v + 4));
  }

  // Greedy: each vertex in turn takes the smallest colour none of its coloured
  // neighbours has (at most its degree + 1 colours; 6 to 8 on ordinary meshes).
  void colour(int number_of_vertices)
  {
    std::vector<int> colour_of(number_of_vertices, -1);
    std::vector<int> taken_by; // taken_by[c] == v: colour c is taken around v
    m_classes.clear();
    for(int v = 0; v < number_of_vertices; ++v)
    {
      const Star_view s = star(v);
      if(s.faces.empty())
        continue;
      for(int n : s.neighbors)
        if(colour_of[n] >= 0)
        {
          if(static_cast<std::size_t>(colour_of[n]) >= taken_by.size())
            taken_by.resize(colour_of[n] + 1, -1);
          taken_by[colour_of[n]] = v;
        }
      int c = 0;
      while(static_cast<std::size_t>(c) < taken_by.size() && taken_by[c] == v)
        ++c;
      colour_of[v] = c;
      if(static_cast<std::size_t>(c) >= m_classes.size())
        m_classes.resize(c + 1);
      m_classes[c].push_back(v);
    }
  }

  static constexpr std::size_t block_size = 4096;
  struct Block
  {
    std::vector<int> neighbors, faces;
  };
  struct Slot_scratch
  {
    Vertex_star star;
    Star_scratch arrays;
  };

  std::vector<int> m_first_neighbor, m_first_face, m_neighbors, m_faces;
  std::vector<char> m_closed;
  std::vector<std::vector<int>> m_classes;
  std::vector<Block> m_blocks;          // of the build under way
  std::vector<Slot_scratch> m_scratch;  // one per thread of the build
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_STAR_TABLE_H
