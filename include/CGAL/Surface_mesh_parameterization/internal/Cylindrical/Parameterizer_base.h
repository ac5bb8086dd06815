// What the package's parameterizer classes share: the turns map (the user's, or a
// dynamic halfedge property of the mesh), state shared by copies (CGAL's `parameterize()`
// takes a parameterizer by value), and the two `parameterize()` signatures.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PARAMETERIZER_BASE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PARAMETERIZER_BASE_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_named_parameters.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Parameterizer_driver.h>

#include <CGAL/Default.h>
#include <CGAL/boost/graph/properties.h>

#include <memory>
#include <type_traits>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// `Derived` provides `compute(tube, opposite, map, report, timer)`.
template <class Derived, class TriangleMesh, class HalfedgeTurnsMap>
class Parameterizer_base
{
public:
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using Dynamic_turns_map =
    typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<int>>::const_type;
  using Turns_map = typename CGAL::Default::Get<HalfedgeTurnsMap, Dynamic_turns_map>::type;

  /// \brief computes the map; the signature of CGAL's parameterizers.
  /// \param bhd a border halfedge of the boundary that maps to `v = 0`
  /// \param uvmap receives `(u, v)` per vertex, `u` in `[0, 1)`
  /// \param vpmap receives `true` for every vertex parameterized
  template <class VertexUVmap, class VertexIndexMap, class VertexParameterizedMap>
  Error_code parameterize(TriangleMesh& mesh, halfedge_descriptor bhd, VertexUVmap uvmap,
                          VertexIndexMap /* vimap */, VertexParameterizedMap vpmap)
  {
    const Error_code code = parameterize(mesh, bhd, uvmap);
    if(code == OK)
      for(auto v : vertices(mesh))
        put(vpmap, v, true);
    return code;
  }

  /// \brief computes the map, without CGAL's index and "parameterized" maps.
  template <class VertexUVmap>
  Error_code parameterize(const TriangleMesh& mesh, halfedge_descriptor bhd, VertexUVmap uvmap)
  {
    if(!m_state->turns)
    {
      if constexpr(std::is_same<Turns_map, Dynamic_turns_map>::value)
        m_state->turns.reset(new Turns_map(get(CGAL::dynamic_halfedge_property_t<int>(), mesh)));
      else
        return fail(m_state->report, ERROR_WRONG_PARAMETER, "no turns map was given to the parameterizer");
    }
    Derived& self = static_cast<Derived&>(*this);
    return run_parameterizer(mesh, bhd, get(CGAL::vertex_point, mesh), uvmap, *m_state->turns, m_height,
                             m_state->report,
                             [&self](const Tube_mesh& tube, const std::vector<int>& opposite, Cylindrical_map& map,
                                     Cylindrical_parameterization_report& report, Phase_timer& timer) {
                               return self.compute(tube, opposite, map, report, timer);
                             },
                             Derived::finds_automatic_height);
  }

  /// the turns of every halfedge written by the last successful run
  Turns_map turns_map() const { return *m_state->turns; }
  /// what the last run did
  const Cylindrical_parameterization_report& report() const { return m_state->report; }

protected:
  template <class NamedParameters>
  explicit Parameterizer_base(const NamedParameters& np)
    : m_height(height_choice(np)), m_state(std::make_shared<Shared_run_state<Turns_map>>())
  {}
  void set_turns_map(Turns_map turns) { m_state->turns.reset(new Turns_map(turns)); }

private:
  Height_choice m_height;
  std::shared_ptr<Shared_run_state<Turns_map>> m_state;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PARAMETERIZER_BASE_H
