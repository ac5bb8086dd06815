// What the package's parameterizer classes share: the two `parameterize()` signatures,
// the vertex points they read, the turns map they write and the report of their last
// run. Each run works on its own data and publishes its result at the end, so one
// object maps any number of meshes, in any order and from any thread.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZER_BASE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZER_BASE_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_named_parameters.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_report.h>
#include <CGAL/Surface_mesh_parameterization/Halfedge_turns_map.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Parameterizer_driver.h>

#include <CGAL/Default.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/property_map/function_property_map.hpp>

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationMethods
///
/// \brief the members every cylindrical parameterizer of the package has: the two
/// `parameterize()` signatures, `turns_map()` and `report()`.
///
/// A parameterizer is a value: it can map any number of meshes of any sizes, in any
/// order. Each run reads the mesh through the vertex point map, writes the user's `(u, v)`
/// map and a turns map only when it succeeds, and then publishes its turns map and its
/// report. Copies share what was published (`CGAL::Surface_mesh_parameterization::parameterize()`
/// takes the parameterizer by value: the original object must see what the copy did);
/// publishing is guarded by a mutex, so copies used from several threads are safe, the
/// last run to end being the one reported. Different objects share nothing.
///
/// \tparam Derived the parameterizer class (it provides the computation)
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam HalfedgeTurnsMap a `ReadWritePropertyMap` with key `halfedge_descriptor` and
///         value `int`, or `CGAL::Default` for `Halfedge_turns_map<TriangleMesh>`
template <class Derived, class TriangleMesh, class HalfedgeTurnsMap>
class Cylindrical_parameterizer_base
{
public:
  /// a vertex of the mesh
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// a halfedge of the mesh
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  /// the default turns map: storage of its own, a new one per run
  using Default_turns_map = Halfedge_turns_map<TriangleMesh>;
  /// the turns map written by every successful run
  using Turns_map = typename CGAL::Default::Get<HalfedgeTurnsMap, Default_turns_map>::type;

  /// \brief computes the map; the signature of CGAL's parameterizers, through which
  /// `CGAL::Surface_mesh_parameterization::parameterize()` calls it.
  /// \param mesh the tube
  /// \param bhd a border halfedge of the boundary that maps to `v = 0`
  /// \param uvmap receives `(u, v)` per vertex, `u` in `[0, 1)` (on success only)
  /// \param vimap unused (the package indexes the mesh itself)
  /// \param vpmap receives `true` for every vertex parameterized (on success only)
  /// \return `OK`, or the error code of the first failure (`report()` says why)
  template <class VertexUVmap, class VertexIndexMap, class VertexParameterizedMap>
  Error_code parameterize(TriangleMesh& mesh, halfedge_descriptor bhd, VertexUVmap uvmap,
                          VertexIndexMap vimap, VertexParameterizedMap vpmap)
  {
    CGAL_USE(vimap);
    const Error_code code = parameterize(static_cast<const TriangleMesh&>(mesh), bhd, uvmap);
    if(code == OK)
      for(auto v : vertices(mesh))
        put(vpmap, v, true);
    return code;
  }

  /// \brief computes the map, without CGAL's index and "parameterized" maps.
  /// \param mesh the tube
  /// \param bhd a border halfedge of the boundary that maps to `v = 0`
  /// \param uvmap a `WritablePropertyMap` with key `vertex_descriptor` and a `Point_2` as
  ///        value: receives `(u, v)` per vertex, `u` in `[0, 1)`, on success only
  /// \return `OK`, or the error code of the first failure (`report()` says why)
  template <class VertexUVmap>
  Error_code parameterize(const TriangleMesh& mesh, halfedge_descriptor bhd, VertexUVmap uvmap)
  {
    std::optional<Turns_map> turns = turns_for_run(mesh);
    Cylindrical_parameterization_report report;
    Error_code code = ERROR_WRONG_PARAMETER;
    if(!turns)
      code = internal::Cylindrical::fail(report, code, "no turns map was given to the parameterizer");
    else if(m_points) // the user's vertex point map, erased
      code = run(mesh, bhd, Vertex_points(m_points), uvmap, *turns, report);
    else // the mesh's own points, read directly: no indirect call per point on the common path
      code = run(mesh, bhd, get(CGAL::vertex_point, mesh), uvmap, *turns, report);
    std::lock_guard<std::mutex> lock(m_state->mutex);
    m_state->report = std::move(report);
    if(code == OK)
      m_state->turns = std::move(turns);
    return code;
  }

  /// \brief the turns of every halfedge written by the last successful run (of this
  /// object or of a copy): the map given to the constructor, or the default map of that
  /// run. Before any successful run with the default map: an empty map (0 turns everywhere).
  Turns_map turns_map() const
  {
    std::lock_guard<std::mutex> lock(m_state->mutex);
    if(m_state->turns)
      return *m_state->turns;
    if constexpr(std::is_default_constructible<Turns_map>::value)
      return Turns_map();
    else
      CGAL_unreachable(); // a user's map is set by the constructor
  }

  /// \brief what the last run (of this object or of a copy) did; before any run, the
  /// code `ERROR_EMPTY_MESH` and the message "not run yet".
  Cylindrical_parameterization_report report() const
  {
    std::lock_guard<std::mutex> lock(m_state->mutex);
    return m_state->report;
  }

protected:
  /// reads the height and the vertex point map from the named parameters
  template <class NamedParameters>
  explicit Cylindrical_parameterizer_base(const NamedParameters& np)
    : m_height(internal::Cylindrical::height_choice(np)), m_state(std::make_shared<Shared_state>())
  {
    using CGAL::parameters::get_parameter;
    using CGAL::parameters::is_default_parameter;
    if constexpr(!is_default_parameter<NamedParameters, CGAL::internal_np::vertex_point_t>::value)
    {
      const auto vpm = get_parameter(np, CGAL::internal_np::vertex_point);
      m_points = [vpm](vertex_descriptor v) {
        const auto& p = get(vpm, v);
        return Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      };
    }
  }
  /// the height the named parameters ask for
  const internal::Cylindrical::Height_choice& height_choice() const { return m_height; }
  /// the map every run writes the turns into
  void set_turns_map(Turns_map turns) { m_state->turns = std::move(turns); m_state->user_turns = true; }

private:
  using Point_3 = CGAL::Simple_cartesian<double>::Point_3;
  using Point_function = std::function<Point_3(vertex_descriptor)>;
  using Vertex_points = boost::function_property_map<Point_function, vertex_descriptor, Point_3>;

  struct Shared_state
  {
    mutable std::mutex mutex;
    std::optional<Turns_map> turns; // the user's map, or the last successful run's
    bool user_turns = false;
    Cylindrical_parameterization_report report;
  };

  template <class VertexPointMap, class VertexUVmap>
  Error_code run(const TriangleMesh& mesh, halfedge_descriptor bhd, VertexPointMap points, VertexUVmap uvmap,
                 Turns_map turns, Cylindrical_parameterization_report& report) const
  {
    const Derived& self = static_cast<const Derived&>(*this);
    return internal::Cylindrical::run_parameterizer(
      mesh, bhd, points, uvmap, turns, m_height, report,
      [&self](const internal::Cylindrical::Tube_mesh& tube, const std::vector<int>& opposite,
              internal::Cylindrical::Cylindrical_map& map, Cylindrical_parameterization_report& run_report,
              internal::Cylindrical::Phase_timer& timer) { return self.compute(tube, opposite, map, run_report, timer); },
      Derived::finds_height(m_height));
  }

  std::optional<Turns_map> turns_for_run(const TriangleMesh& mesh) const
  {
    {
      std::lock_guard<std::mutex> lock(m_state->mutex);
      if(m_state->user_turns)
        return m_state->turns;
    }
    if constexpr(std::is_same<Turns_map, Default_turns_map>::value)
      return Turns_map(mesh);
    else
      return std::nullopt;
  }

  internal::Cylindrical::Height_choice m_height;
  Point_function m_points; // empty: the mesh's own points
  std::shared_ptr<Shared_state> m_state;
};

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZER_BASE_H
