// The paper's method: a progressive mesh of half-edge collapses, the base prism on the
// cylinder, each vertex split placed in the kernel of its lifted 1-ring, and
// symmetric-stretch optimization of the new vertex and its neighbours, with global
// passes whenever the vertex count has grown by the refresh factor. Never folds over.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZER_3_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZER_3_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_named_parameters.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_base.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_parameterization.h>

#include <functional>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationMethods
///
/// \brief maps a tube onto the cylinder of radius 1 and height `h`, minimizing the
/// symmetric stretch, by the progressive method of \cgalCite{cylindrical-tubular}.
///
/// The boundary of the given border halfedge maps to `v = 0`, the other to `v = h`.
/// Every vertex is placed and moved only inside the kernel of its lifted 1-ring, with
/// exact orientation predicates, so no level of the progressive mesh folds over; the
/// final map is checked by `check_cylindrical_parameterization()` before the user's maps
/// are written.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam HalfedgeTurnsMap a `ReadWritePropertyMap`, key `halfedge_descriptor`, value
///         `int`; by default a dynamic halfedge property of the mesh
///
/// Usable through `CGAL::Surface_mesh_parameterization::parameterize()`; a parameterizer
/// is a value, reusable on any number of meshes (`Cylindrical_parameterizer_base`).
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{cylinder_height}
///     \cgalParamDescription{the height `h` of the cylinder of radius 1}
///     \cgalParamType{`double`} \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{automatic_cylinder_height}
///     \cgalParamDescription{the height from the conformal modulus of the tube, overriding `cylinder_height`}
///     \cgalParamType{`bool`} \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{optimal_cylinder_height}
///     \cgalParamDescription{find the height that minimizes the symmetric stretch, as one
///       more unknown of the optimization (starting from the conformal modulus of a coarse level of the progressive mesh); `report().height`
///       is the height found. Overrides `cylinder_height`, overridden by `automatic_cylinder_height(true)`}
///     \cgalParamType{`bool`} \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{refresh_factor}
///     \cgalParamDescription{a pass over all vertices whenever their count has grown by this factor}
///     \cgalParamType{`double` > 1} \cgalParamDefault{1.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_final_sweeps}
///     \cgalParamDescription{the most final passes over all vertices}
///     \cgalParamType{`int` >= 0} \cgalParamDefault{10}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress_callback}
///     \cgalParamDescription{called with the fraction done; returning `false` cancels with `ERROR_CANCELLED`}
///     \cgalParamType{`std::function<bool(double)>`} \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{verify_each_split}
///     \cgalParamDescription{check the whole map after every vertex split (slow; for tests)}
///     \cgalParamType{`bool`} \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{the threads of the passes over all vertices (the map is the same for any number); 0: all the cores}
///     \cgalParamType{`int` >= 0} \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the vertex points, valid for every mesh the object maps}
///     \cgalParamType{a `ReadablePropertyMap` from `vertex_descriptor` to a CGAL `Point_3`}
///     \cgalParamDefault{`get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class HalfedgeTurnsMap = CGAL::Default>
class Cylindrical_parameterizer_3
  : public Cylindrical_parameterizer_base<Cylindrical_parameterizer_3<TriangleMesh, HalfedgeTurnsMap>,
                                                      TriangleMesh, HalfedgeTurnsMap>
{
  using Base = Cylindrical_parameterizer_base<Cylindrical_parameterizer_3, TriangleMesh, HalfedgeTurnsMap>;
  friend Base;

public:
  using typename Base::Turns_map;

  /// writes the turns into a new `Halfedge_turns_map` per run (or fails with
  /// `ERROR_WRONG_PARAMETER` when `HalfedgeTurnsMap` is another type)
  /// \param np the named parameters of the class
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Cylindrical_parameterizer_3(const NamedParameters& np = parameters::default_values())
    : Base(np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    m_options.refresh_factor = choose_parameter(get_parameter(np, internal_np::refresh_factor), 1.5);
    m_options.max_final_sweeps = choose_parameter(get_parameter(np, internal_np::max_final_sweeps), 10);
    m_options.verify_each_split = choose_parameter(get_parameter(np, internal_np::verify_each_split), false);
    m_options.threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), 0);
    m_options.progress = choose_parameter(get_parameter(np, internal_np::progress_callback),
                                          std::function<bool(double)>());
  }

  /// writes the turns into `turns` at every run
  /// \param turns the turns map
  /// \param np the named parameters of the class
  template <class NamedParameters = parameters::Default_named_parameters>
  Cylindrical_parameterizer_3(Turns_map turns, const NamedParameters& np = parameters::default_values())
    : Cylindrical_parameterizer_3(np)
  {
    this->set_turns_map(turns);
  }

private:
  // The method computes both heights itself: the optimal height starts from the conformal
  // modulus of a coarse level, and the input's conformal modulus is solved while the
  // progressive mesh is built.
  static bool finds_height(const internal::Cylindrical::Height_choice& h) { return h.conformal_start(); }

  Error_code compute(const internal::Cylindrical::Tube_mesh& tube, const std::vector<int>&,
                     internal::Cylindrical::Cylindrical_map& map, Cylindrical_parameterization_report& report,
                     internal::Cylindrical::Phase_timer& timer) const
  {
    if(!(m_options.refresh_factor > 1) || m_options.max_final_sweeps < 0)
    {
      report.message = "the refresh factor must be greater than 1 and the final sweeps at least 0";
      return ERROR_WRONG_PARAMETER;
    }
    if(m_options.threads < 0)
    {
      report.message = "the number of threads must be at least 0 (0: all the cores)";
      return ERROR_WRONG_PARAMETER;
    }
    internal::Cylindrical::Progressive_options options = m_options;
    options.optimize_height = this->height_choice().method_finds_height();
    options.conformal_height = this->height_choice().conformal_start() && !options.optimize_height;
    internal::Cylindrical::Progressive_parameterization method(tube, options);
    return method.run(map, report.message, [&timer](const char* phase) { timer.end_phase(phase); });
  }

  internal::Cylindrical::Progressive_options m_options;
};

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZER_3_H
