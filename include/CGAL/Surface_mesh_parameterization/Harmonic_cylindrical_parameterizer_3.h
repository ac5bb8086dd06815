// The fast linear map of a tube onto the cylinder: v harmonic between the two boundary
// rows, u a harmonic one-form of period 1 around the tube. One or two sparse Cholesky
// factorizations; bijective by construction with the default (positive) weights.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_HARMONIC_CYLINDRICAL_PARAMETERIZER_3_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_HARMONIC_CYLINDRICAL_PARAMETERIZER_3_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_named_parameters.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_base.h>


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
/// Usable through `CGAL::Surface_mesh_parameterization::parameterize()`; a parameterizer
/// is a value, reusable on any number of meshes (`Cylindrical_parameterizer_base`).
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam HalfedgeTurnsMap a `ReadWritePropertyMap`, key `halfedge_descriptor`, value
///         `int`; by default a dynamic halfedge property of the mesh
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{cylinder_height}
///     \cgalParamDescription{the height `h` of the cylinder of radius 1}
///     \cgalParamType{`double`} \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{automatic_cylinder_height}
///     \cgalParamDescription{the height from the conformal modulus of the tube, overriding
///       `cylinder_height`; solved with this map's own factorization as preconditioner}
///     \cgalParamType{`bool`} \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{optimal_cylinder_height}
///     \cgalParamDescription{the method's best height: for the linear map the conformal
///       modulus (the map is harmonic, the height is its conformal modulus)}
///     \cgalParamType{`bool`} \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{cylindrical_weights}
///     \cgalParamDescription{the edge weights}
///     \cgalParamType{`Cylindrical_weights`} \cgalParamDefault{`Cylindrical_weights::Mean_value`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the vertex points, valid for every mesh the object maps}
///     \cgalParamType{a `ReadablePropertyMap` from `vertex_descriptor` to a CGAL `Point_3`}
///     \cgalParamDefault{`get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class HalfedgeTurnsMap = CGAL::Default>
class Harmonic_cylindrical_parameterizer_3
  : public Cylindrical_parameterizer_base<Harmonic_cylindrical_parameterizer_3<TriangleMesh, HalfedgeTurnsMap>,
                                                      TriangleMesh, HalfedgeTurnsMap>
{
  using Base = Cylindrical_parameterizer_base<Harmonic_cylindrical_parameterizer_3, TriangleMesh,
                                                         HalfedgeTurnsMap>;
  friend Base;

public:
  using typename Base::Turns_map;

  /// writes the turns into a new `Halfedge_turns_map` per run (or fails with
  /// `ERROR_WRONG_PARAMETER` when `HalfedgeTurnsMap` is another type)
  /// \param np the named parameters of the class
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Harmonic_cylindrical_parameterizer_3(const NamedParameters& np = parameters::default_values())
    : Base(np),
      m_weights(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::cylindrical_weights),
                                                   Cylindrical_weights::Mean_value))
  {}

  /// writes the turns into `turns` at every run
  /// \param turns the turns map
  /// \param np the named parameters of the class
  template <class NamedParameters = parameters::Default_named_parameters>
  Harmonic_cylindrical_parameterizer_3(Turns_map turns, const NamedParameters& np = parameters::default_values())
    : Harmonic_cylindrical_parameterizer_3(np)
  {
    this->set_turns_map(turns);
  }

private:
  // The automatic height is computed with this map's factorization as preconditioner.
  static bool finds_height(const internal::Cylindrical::Height_choice&) { return true; }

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
