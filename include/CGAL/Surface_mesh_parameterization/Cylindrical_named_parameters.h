// Named parameters of the cylindrical parameterization package, in CGAL's style.
// CGAL 5.5 generates its setters from a fixed list, so this package adds its own tags
// and a thin class derived from `CGAL::Named_function_parameters` that carries the
// package's setters, and also the setters of the CGAL parameters the package reads
// (`vertex_point_map`), so a chain of them can come in any order.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_NAMED_PARAMETERS_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Surface_mesh_parameterization {

namespace internal_np {
enum cylinder_height_t { cylinder_height };
enum automatic_cylinder_height_t { automatic_cylinder_height };
enum optimal_cylinder_height_t { optimal_cylinder_height };
enum cylindrical_weights_t { cylindrical_weights };
enum refresh_factor_t { refresh_factor };
enum max_final_sweeps_t { max_final_sweeps };
enum progress_callback_t { progress_callback };
enum verify_each_split_t { verify_each_split };
enum number_of_threads_t { number_of_threads };
} // namespace internal_np

/// \ingroup PkgCylindricalParameterizationNamedParameters
///
/// \brief a CGAL named-parameter pack (`CGAL::Named_function_parameters`) that also has
/// the setters of the package's parameters.
///
/// Start a pack with a function of `CGAL::Surface_mesh_parameterization::parameters`
/// and chain the setters in any order, e.g.
/// `parameters::vertex_point_map(vpm).cylinder_height(5.0).refresh_factor(2.0)`.
/// The package's parameters and `vertex_point_map` return this class, so any of them
/// can follow; CGAL's other setters return CGAL's own pack, after which only CGAL's
/// setters can follow. Pass a pack to a CGAL function as `CGAL_parameters`.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{cylinder_height}
///     \cgalParamDescription{the height `h` of the cylinder of radius 1: the domain is
///       `[0, 1) × [0, h]`}
///     \cgalParamType{`double`, positive and finite}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{automatic_cylinder_height}
///     \cgalParamDescription{whether the height is the conformal modulus of the tube
///       (`2π / E` with `E` the Dirichlet energy of the harmonic function that is 0 on one
///       boundary and 1 on the other); overrides `cylinder_height`}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{optimal_cylinder_height}
///     \cgalParamDescription{whether the height is each method's best: the progressive
///       method finds the height that minimizes the symmetric stretch of its map, as one
///       more unknown of its optimization; the linear map and the cut-and-glue baseline
///       take the conformal modulus. `report().height` is the height found. Overrides
///       `cylinder_height`; `automatic_cylinder_height(true)` overrides it}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{cylindrical_weights}
///     \cgalParamDescription{the edge weights of the linear map}
///     \cgalParamType{`Cylindrical_weights`}
///     \cgalParamDefault{`Cylindrical_weights::Mean_value` (positive: always bijective)}
///   \cgalParamNEnd
///   \cgalParamNBegin{refresh_factor}
///     \cgalParamDescription{progressive method: the vertex count grows by this factor
///       between two optimization passes over all vertices}
///     \cgalParamType{`double`, greater than 1}
///     \cgalParamDefault{1.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_final_sweeps}
///     \cgalParamDescription{progressive method: the most passes over all vertices at the
///       end, which stop earlier when the energy no longer decreases}
///     \cgalParamType{`int`, at least 0}
///     \cgalParamDefault{10}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress_callback}
///     \cgalParamDescription{called with the fraction of the work done, in `[0, 1]`;
///       returning `false` cancels the run with `ERROR_CANCELLED`, the user's maps untouched}
///     \cgalParamType{`std::function<bool(double)>`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{verify_each_split}
///     \cgalParamDescription{progressive method: check the whole map after every vertex
///       split (slow; for tests)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{progressive method: the threads of its passes over all
///       vertices, which optimize the vertices of one colour of a fixed colouring at the
///       same time, and of its vertex splits, settled in batches of consecutive splits
///       whose regions are disjoint; the map is the same for any number; 0: all the
///       cores. Without TBB (`CGAL_LINKED_WITH_TBB` undefined) everything runs on the
///       calling thread}
///     \cgalParamType{`int`, at least 0}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices, read instead of the mesh's own}
///     \cgalParamType{a `ReadablePropertyMap` with key `vertex_descriptor` and a `Point_3`
///       of a CGAL kernel as value}
///     \cgalParamDefault{`get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Cylindrical_named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// the CGAL pack this class extends; pass packs to CGAL functions as this type
  using CGAL_parameters = CGAL::Named_function_parameters<T, Tag, Base>;
  using CGAL_parameters::CGAL_parameters;

#define CGAL_CYLINDRICAL_ADD_SETTER(NAME, TAG)                                                  \
  template <typename K>                                                                         \
  Cylindrical_named_parameters<K, TAG, CGAL_parameters> NAME(const K& k) const                  \
  {                                                                                             \
    return Cylindrical_named_parameters<K, TAG, CGAL_parameters>(k, *this);                     \
  }
  /// sets `cylinder_height`: the height `h` of the cylinder of radius 1
  CGAL_CYLINDRICAL_ADD_SETTER(cylinder_height, internal_np::cylinder_height_t)
  /// sets `automatic_cylinder_height`: whether the height is the tube's conformal modulus
  CGAL_CYLINDRICAL_ADD_SETTER(automatic_cylinder_height, internal_np::automatic_cylinder_height_t)
  /// sets `optimal_cylinder_height`: whether the height is the method's best (least stretch)
  CGAL_CYLINDRICAL_ADD_SETTER(optimal_cylinder_height, internal_np::optimal_cylinder_height_t)
  /// sets `cylindrical_weights`: the edge weights of the linear map
  CGAL_CYLINDRICAL_ADD_SETTER(cylindrical_weights, internal_np::cylindrical_weights_t)
  /// sets `refresh_factor`: the growth of the vertex count between two global passes
  CGAL_CYLINDRICAL_ADD_SETTER(refresh_factor, internal_np::refresh_factor_t)
  /// sets `max_final_sweeps`: the most passes over all vertices at the end
  CGAL_CYLINDRICAL_ADD_SETTER(max_final_sweeps, internal_np::max_final_sweeps_t)
  /// sets `progress_callback`: called with the fraction done, returns `false` to cancel
  CGAL_CYLINDRICAL_ADD_SETTER(progress_callback, internal_np::progress_callback_t)
  /// sets `verify_each_split`: check the whole map after every vertex split
  CGAL_CYLINDRICAL_ADD_SETTER(verify_each_split, internal_np::verify_each_split_t)
  /// sets `number_of_threads`: the threads of the progressive method's passes and splits (0: all the cores)
  CGAL_CYLINDRICAL_ADD_SETTER(number_of_threads, internal_np::number_of_threads_t)
  /// sets CGAL's `vertex_point_map`: the points of the vertices
  CGAL_CYLINDRICAL_ADD_SETTER(vertex_point_map, CGAL::internal_np::vertex_point_t)
#undef CGAL_CYLINDRICAL_ADD_SETTER
};

/// \ingroup PkgCylindricalParameterizationNamedParameters
/// Starters of named-parameter packs with the package's setters
/// (`Cylindrical_named_parameters`, which documents each parameter).
namespace parameters {
#define CGAL_CYLINDRICAL_ADD_STARTER(NAME, TAG)                                                 \
  template <typename K>                                                                         \
  Cylindrical_named_parameters<K, TAG> NAME(const K& k)                                         \
  {                                                                                             \
    return Cylindrical_named_parameters<K, TAG>(k);                                             \
  }
/// starts a pack with `cylinder_height`: the height `h` of the cylinder of radius 1
CGAL_CYLINDRICAL_ADD_STARTER(cylinder_height, internal_np::cylinder_height_t)
/// starts a pack with `automatic_cylinder_height`: whether the height is the tube's conformal modulus
CGAL_CYLINDRICAL_ADD_STARTER(automatic_cylinder_height, internal_np::automatic_cylinder_height_t)
/// starts a pack with `optimal_cylinder_height`: whether the height is the method's best (least stretch)
CGAL_CYLINDRICAL_ADD_STARTER(optimal_cylinder_height, internal_np::optimal_cylinder_height_t)
/// starts a pack with `cylindrical_weights`: the edge weights of the linear map
CGAL_CYLINDRICAL_ADD_STARTER(cylindrical_weights, internal_np::cylindrical_weights_t)
/// starts a pack with `refresh_factor`: the growth of the vertex count between two global passes
CGAL_CYLINDRICAL_ADD_STARTER(refresh_factor, internal_np::refresh_factor_t)
/// starts a pack with `max_final_sweeps`: the most passes over all vertices at the end
CGAL_CYLINDRICAL_ADD_STARTER(max_final_sweeps, internal_np::max_final_sweeps_t)
/// starts a pack with `progress_callback`: called with the fraction done, returns `false` to cancel
CGAL_CYLINDRICAL_ADD_STARTER(progress_callback, internal_np::progress_callback_t)
/// starts a pack with `verify_each_split`: check the whole map after every vertex split
CGAL_CYLINDRICAL_ADD_STARTER(verify_each_split, internal_np::verify_each_split_t)
/// starts a pack with `number_of_threads`: the threads of the progressive method's passes and splits (0: all the cores)
CGAL_CYLINDRICAL_ADD_STARTER(number_of_threads, internal_np::number_of_threads_t)
/// starts a pack with CGAL's `vertex_point_map`: the points of the vertices
CGAL_CYLINDRICAL_ADD_STARTER(vertex_point_map, CGAL::internal_np::vertex_point_t)
#undef CGAL_CYLINDRICAL_ADD_STARTER

using CGAL::parameters::default_values;
using CGAL::parameters::Default_named_parameters;
} // namespace parameters

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_NAMED_PARAMETERS_H
