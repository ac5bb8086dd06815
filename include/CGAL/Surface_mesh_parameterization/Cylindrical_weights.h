// The edge weights of the linear cylindrical map, in a header of their own: the named
// parameter `cylindrical_weights` and the solver both need the type.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_WEIGHTS_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_WEIGHTS_H

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationEnums
/// Edge weights of the linear cylindrical map.
enum class Cylindrical_weights
{
  /// Floater's mean value weights, symmetrized: always positive, so the map is
  /// bijective (a Tutte embedding of the annulus with both boundaries on lines).
  Mean_value,
  /// Cotangent weights: the discrete conformal map, boundaries free to slide along their
  /// lines. Negative weights on obtuse meshes can fold; such a result is an error.
  Cotangent
};

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_WEIGHTS_H
