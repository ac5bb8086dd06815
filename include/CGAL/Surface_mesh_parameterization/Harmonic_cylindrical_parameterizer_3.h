// The fast linear map of a tube onto the cylinder: v harmonic between the two boundary
// rows, u a harmonic one-form of period 1 around the tube. One or two sparse Cholesky
// factorizations; bijective by construction with the default (positive) weights.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_HARMONIC_CYLINDRICAL_PARAMETERIZER_3_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_HARMONIC_CYLINDRICAL_PARAMETERIZER_3_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_named_parameters.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Parameterizer_base.h>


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
  : public internal::Cylindrical::Parameterizer_base<Harmonic_cylindrical_parameterizer_3<TriangleMesh, HalfedgeTurnsMap>,
                                                      TriangleMesh, HalfedgeTurnsMap>
{
  using Base = internal::Cylindrical::Parameterizer_base<Harmonic_cylindrical_parameterizer_3, TriangleMesh,
                                                         HalfedgeTurnsMap>;
  friend Base;

public:
  using typename Base::Turns_map;

  /// uses the mesh's own dynamic halfedge property for the turns
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Harmonic_cylindrical_parameterizer_3(const NamedParameters& np = parameters::default_values())
    : Base(np),
      m_weights(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::cylindrical_weights),
                                                   Cylindrical_weights::Mean_value))
  {}

  /// writes the turns into `turns`
  template <class NamedParameters = parameters::Default_named_parameters>
  Harmonic_cylindrical_parameterizer_3(Turns_map turns, const NamedParameters& np = parameters::default_values())
    : Harmonic_cylindrical_parameterizer_3(np)
  {
    this->set_turns_map(turns);
  }

private:
  // The automatic height is computed with this map's factorization as preconditioner.
  static constexpr bool finds_automatic_height = true;

  Error_code compute(const internal::Cylindrical::Tube_mesh& tube, const std::vector<int>& opposite,
                     internal::Cylindrical::Cylindrical_map& map, Cylindrical_parameterization_report&,
                     internal::Cylindrical::Phase_timer& timer) const
  {
    return internal::Cylindrical::harmonic_cylindrical_map(
      tube, opposite, m_weights, map.height, map, [&timer](const char* phase) { timer.end_phase(phase); });
  }

  Cylindrical_weights m_weights;
};

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_HARMONIC_CYLINDRICAL_PARAMETERIZER_3_H
