// The fast linear map of a tube onto the cylinder: v harmonic between the two boundary
// rows, u a harmonic one-form of period 1 around the tube. One or two sparse Cholesky
// factorizations; bijective by construction with the default (positive) weights.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_HARMONIC_CYLINDRICAL_PARAMETERIZER_3_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_HARMONIC_CYLINDRICAL_PARAMETERIZER_3_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_named_parameters.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Parameterizer_driver.h>

#include <CGAL/Default.h>
#include <CGAL/boost/graph/properties.h>

#include <memory>
#include <type_traits>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationMethods
///
/// \brief maps a tube onto the cylinder of radius 1 and height `h` by a linear solve.
///
/// `v` is harmonic with `v = 0` on the boundary of the given border halfedge and `v = h`
/// on the other; `u` is a harmonic one-form with period 1 around the tube (the solve
/// uses a path of faces between the boundaries, the result has no cut). With
/// `Cylindrical_weights::Mean_value` (the default, positive weights) the boundaries are
/// parameterized by arc length with the twist of least energy, and the map is bijective;
/// with `Cylindrical_weights::Cotangent` it is the discrete conformal map with free
/// boundaries, which can fold on meshes with obtuse triangles: such a result is
/// reported as `ERROR_NO_1_TO_1_MAPPING`, never returned as a success.
///
/// Usable through `CGAL::Surface_mesh_parameterization::parameterize()`. Since that
/// function copies the parameterizer, the turns and the report live in state shared by
/// all copies: read them from the original object afterwards.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam HalfedgeTurnsMap a `ReadWritePropertyMap`, key `halfedge_descriptor`, value
///         `int`; by default a dynamic halfedge property of the mesh
///
/// Named parameters: `cylinder_height`, `automatic_cylinder_height`, `cylindrical_weights`.
template <class TriangleMesh, class HalfedgeTurnsMap = CGAL::Default>
class Harmonic_cylindrical_parameterizer_3
{
public:
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using Dynamic_turns_map =
    typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<int>>::const_type;
  using Turns_map = typename CGAL::Default::Get<HalfedgeTurnsMap, Dynamic_turns_map>::type;

  /// uses the mesh's own dynamic halfedge property for the turns
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Harmonic_cylindrical_parameterizer_3(const NamedParameters& np = parameters::default_values())
    : m_height(internal::Cylindrical::height_choice(np)),
      m_weights(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::cylindrical_weights),
                                             Cylindrical_weights::Mean_value)),
      m_state(std::make_shared<State>())
  {}

  /// writes the turns into `turns`
  template <class NamedParameters = parameters::Default_named_parameters>
  Harmonic_cylindrical_parameterizer_3(Turns_map turns, const NamedParameters& np = parameters::default_values())
    : Harmonic_cylindrical_parameterizer_3(np)
  {
    m_state->turns.reset(new Turns_map(turns));
  }

  /// \brief computes the map; the signature of CGAL's parameterizers.
  /// \param bhd a border halfedge of the boundary that maps to `v = 0`
  /// \param uvmap receives `(u, v)` per vertex, `u` in `[0, 1)`
  /// \param vpmap receives `true` for every vertex parameterized
  /// \return `OK`, an input error of `check_tubular_mesh()`, `ERROR_WRONG_PARAMETER`,
  ///         `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM` or `ERROR_NO_1_TO_1_MAPPING`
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
        return internal::Cylindrical::fail(m_state->report, ERROR_WRONG_PARAMETER,
                                           "no turns map was given to the parameterizer");
    }
    const Cylindrical_weights weights = m_weights;
    return internal::Cylindrical::run_parameterizer(
      mesh, bhd, get(CGAL::vertex_point, mesh), uvmap, *m_state->turns, m_height, m_state->report,
      [weights](const internal::Cylindrical::Tube_mesh& tube, const std::vector<int>& opposite,
                internal::Cylindrical::Cylindrical_map& map, Cylindrical_parameterization_report&,
                internal::Cylindrical::Phase_timer& timer) {
        return internal::Cylindrical::harmonic_cylindrical_map(
          tube, opposite, weights, map.height, map, [&timer](const char* phase) { timer.end_phase(phase); });
      });
  }

  /// the turns of every halfedge written by the last successful run
  Turns_map turns_map() const { return *m_state->turns; }
  /// what the last run did
  const Cylindrical_parameterization_report& report() const { return m_state->report; }

private:
  using State = internal::Cylindrical::Shared_run_state<Turns_map>;

  internal::Cylindrical::Height_choice m_height;
  Cylindrical_weights m_weights;
  std::shared_ptr<State> m_state;
};

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_HARMONIC_CYLINDRICAL_PARAMETERIZER_3_H
