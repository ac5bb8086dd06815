// The default turns map of the cylindrical parameterizers: the turns of every halfedge
// in storage of its own, not a property of the mesh. A map outlives its mesh, a new run
// never writes into the map of an earlier one, and copies share the values (as CGAL's
// property maps do), so one parameterizer can map any number of meshes in any order.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_HALFEDGE_TURNS_MAP_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_HALFEDGE_TURNS_MAP_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Turns_storage.h>

#include <CGAL/assertions.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <memory>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationDomain
///
/// \brief the turns of every halfedge of one mesh, in storage of the map's own: the
/// default `HalfedgeTurnsMap` of the cylindrical parameterizers.
///
/// Each run of a parameterizer with the default turns map writes a new map sized for its
/// mesh; the maps of earlier runs stay valid and unchanged, and none depends on the
/// lifetime of its mesh. Copies of a map share its values. A default-constructed map
/// (what `turns_map()` returns before the first successful run) is empty: it reads 0
/// turns for every halfedge.
///
/// \cgalModels `ReadWritePropertyMap` with key `boost::graph_traits<TriangleMesh>::halfedge_descriptor`
/// and value `int`
///
/// \tparam TriangleMesh a model of `HalfedgeGraph`
template <class TriangleMesh>
class Halfedge_turns_map
{
public:
  /// the key: a halfedge of `TriangleMesh`
  using key_type = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  /// the turns of the helix of the halfedge
  using value_type = int;
  /// values are returned by copy
  using reference = int;
  /// the property map category
  using category = boost::read_write_property_map_tag;

  /// an empty map: 0 turns for every halfedge
  Halfedge_turns_map() = default;
  /// a map of 0 turns for every halfedge of `tm`, with room for all of them
  explicit Halfedge_turns_map(const TriangleMesh& tm) : m_storage(std::make_shared<Storage>(tm)) {}

  /// false for the empty map
  bool is_empty() const { return !m_storage; }

  /// the turns of `h`
  friend int get(const Halfedge_turns_map& map, const key_type& h)
  {
    return map.m_storage ? map.m_storage->get(h) : 0;
  }
  /// sets the turns of `h` (copies share the values)
  /// \pre the map is not empty
  friend void put(const Halfedge_turns_map& map, const key_type& h, int turns)
  {
    CGAL_precondition(!map.is_empty());
    if(map.m_storage) // an empty map has nowhere to write: release builds ignore the write
      map.m_storage->put(h, turns);
  }

private:
  using Storage = internal::Cylindrical::Turns_storage<key_type>;
  std::shared_ptr<Storage> m_storage;
};

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_HALFEDGE_TURNS_MAP_H
