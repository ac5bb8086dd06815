// The storage of a `Halfedge_turns_map`: a vector indexed by the halfedge's index where
// the descriptor is one (`CGAL::Surface_mesh`), a hash map otherwise (handles, as in
// `Polyhedron_3`). Halfedges never written read 0 turns.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TURNS_STORAGE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TURNS_STORAGE_H

#include <boost/functional/hash.hpp>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

// Halfedge descriptors that are indices (`CGAL::Surface_mesh`) key a vector; others
// (handles, as in `Polyhedron_3`) a hash map.
template <class H, class = void>
struct Has_index : std::false_type {};
template <class H>
struct Has_index<H, std::void_t<decltype(static_cast<std::size_t>(std::declval<const H&>().idx()))>>
  : std::true_type {};

template <class Halfedge, bool by_index = Has_index<Halfedge>::value>
class Turns_storage
{
public:
  template <class TriangleMesh>
  explicit Turns_storage(const TriangleMesh& tm)
  {
    std::size_t size = 0;
    for(auto h : halfedges(tm))
      size = (std::max)(size, static_cast<std::size_t>(h.idx()) + 1);
    m_turns.assign(size, 0);
  }
  int get(const Halfedge& h) const
  {
    const std::size_t i = static_cast<std::size_t>(h.idx());
    return i < m_turns.size() ? m_turns[i] : 0;
  }
  void put(const Halfedge& h, int turns)
  {
    const std::size_t i = static_cast<std::size_t>(h.idx());
    if(i >= m_turns.size())
      m_turns.resize(i + 1, 0);
    m_turns[i] = turns;
  }

private:
  std::vector<int> m_turns;
};

template <class Halfedge>
class Turns_storage<Halfedge, false>
{
public:
  template <class TriangleMesh>
  explicit Turns_storage(const TriangleMesh& tm) { m_turns.reserve(num_halfedges(tm)); }
  int get(const Halfedge& h) const
  {
    const auto it = m_turns.find(h);
    return it == m_turns.end() ? 0 : it->second;
  }
  void put(const Halfedge& h, int turns) { m_turns[h] = turns; }

private:
  std::unordered_map<Halfedge, int, boost::hash<Halfedge>> m_turns;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TURNS_STORAGE_H
