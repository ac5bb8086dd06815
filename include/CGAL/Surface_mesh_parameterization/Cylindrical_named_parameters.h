// Named parameters of the cylindrical parameterization package, in CGAL's style.
// CGAL 5.5 generates its setters from a fixed list, so this package adds its own tags
// and a thin class derived from `CGAL::Named_function_parameters` that carries the
// package's setters. Order rule: the package's parameters first, CGAL's after, e.g.
// `parameters::cylinder_height(3.0).refresh_factor(1.5).vertex_point_map(vpm)`.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_NAMED_PARAMETERS_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Surface_mesh_parameterization {

namespace internal_np {
enum cylinder_height_t { cylinder_height };
enum automatic_cylinder_height_t { automatic_cylinder_height };
enum cylindrical_weights_t { cylindrical_weights };
enum refresh_factor_t { refresh_factor };
enum max_final_sweeps_t { max_final_sweeps };
enum progress_callback_t { progress_callback };
enum verify_each_split_t { verify_each_split };
} // namespace internal_np

/// \ingroup PkgCylindricalParameterizationNamedParameters
/// A CGAL named-parameter pack that also has the package's setters.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Cylindrical_named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// the CGAL pack this class extends; pass packs to CGAL functions as this type
  using CGAL_parameters = CGAL::Named_function_parameters<T, Tag, Base>;
  using CGAL_parameters::CGAL_parameters;

#define CGAL_CYLINDRICAL_ADD_NAMED_PARAMETER(NAME)                                          \
  template <typename K>                                                                     \
  Cylindrical_named_parameters<K, internal_np::NAME##_t, CGAL_parameters> NAME(const K& k) const \
  {                                                                                         \
    return Cylindrical_named_parameters<K, internal_np::NAME##_t, CGAL_parameters>(k, *this); \
  }
  /// adds the height `h` of the cylinder of radius 1 (`double`, default 1)
  CGAL_CYLINDRICAL_ADD_NAMED_PARAMETER(cylinder_height)
  /// adds whether the height comes from the conformal modulus of the tube (`bool`, default false); overrides `cylinder_height`
  CGAL_CYLINDRICAL_ADD_NAMED_PARAMETER(automatic_cylinder_height)
  /// adds the edge weights of the linear map (`Cylindrical_weights`, default `Mean_value`)
  CGAL_CYLINDRICAL_ADD_NAMED_PARAMETER(cylindrical_weights)
  /// adds progressive method: a pass over all vertices whenever their count has grown by this factor (`double` > 1, default 1.5)
  CGAL_CYLINDRICAL_ADD_NAMED_PARAMETER(refresh_factor)
  /// adds progressive method: the bound on the final optimization passes (`int`, default 10)
  CGAL_CYLINDRICAL_ADD_NAMED_PARAMETER(max_final_sweeps)
  /// adds called with the fraction done in [0, 1]; returning false cancels with `ERROR_CANCELLED` (`std::function<bool(double)>`)
  CGAL_CYLINDRICAL_ADD_NAMED_PARAMETER(progress_callback)
  /// adds progressive method: check the whole map after every vertex split, for tests (`bool`, default false)
  CGAL_CYLINDRICAL_ADD_NAMED_PARAMETER(verify_each_split)
#undef CGAL_CYLINDRICAL_ADD_NAMED_PARAMETER
};

/// \ingroup PkgCylindricalParameterizationNamedParameters
/// Starters of the package's named parameters.
///
/// - `cylinder_height(double h)`: the height of the cylinder of radius 1 (default 1).
/// - `automatic_cylinder_height(bool)`: take the height from the conformal modulus of the
///   tube, overriding `cylinder_height` (default false).
/// - `cylindrical_weights(Cylindrical_weights)`: weights of the linear map (default `Mean_value`).
/// - `refresh_factor(double)`: a global pass whenever the vertex count has grown by this
///   factor (progressive method, default 1.5).
/// - `max_final_sweeps(int)`: bound on the final passes over all vertices (default 10).
/// - `progress_callback(std::function<bool(double)>)`: called with the fraction done;
///   returning false cancels with `ERROR_CANCELLED`.
/// - `verify_each_split(bool)`: check the whole map after every vertex split (slow, for tests).
namespace parameters {
#define CGAL_CYLINDRICAL_ADD_STARTER(NAME)                                           \
  template <typename K>                                                              \
  Cylindrical_named_parameters<K, internal_np::NAME##_t> NAME(const K& k)            \
  {                                                                                  \
    return Cylindrical_named_parameters<K, internal_np::NAME##_t>(k);                \
  }
/// starts a pack with the height `h` of the cylinder of radius 1 (`double`, default 1)
CGAL_CYLINDRICAL_ADD_STARTER(cylinder_height)
/// starts a pack with whether the height comes from the conformal modulus of the tube (`bool`, default false); overrides `cylinder_height`
CGAL_CYLINDRICAL_ADD_STARTER(automatic_cylinder_height)
/// starts a pack with the edge weights of the linear map (`Cylindrical_weights`, default `Mean_value`)
CGAL_CYLINDRICAL_ADD_STARTER(cylindrical_weights)
/// starts a pack with progressive method: a pass over all vertices whenever their count has grown by this factor (`double` > 1, default 1.5)
CGAL_CYLINDRICAL_ADD_STARTER(refresh_factor)
/// starts a pack with progressive method: the bound on the final optimization passes (`int`, default 10)
CGAL_CYLINDRICAL_ADD_STARTER(max_final_sweeps)
/// starts a pack with called with the fraction done in [0, 1]; returning false cancels with `ERROR_CANCELLED` (`std::function<bool(double)>`)
CGAL_CYLINDRICAL_ADD_STARTER(progress_callback)
/// starts a pack with progressive method: check the whole map after every vertex split, for tests (`bool`, default false)
CGAL_CYLINDRICAL_ADD_STARTER(verify_each_split)
#undef CGAL_CYLINDRICAL_ADD_STARTER

using CGAL::parameters::default_values;
using CGAL::parameters::Default_named_parameters;
} // namespace parameters

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_NAMED_PARAMETERS_H
