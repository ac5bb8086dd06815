// The baseline the paper argues against, after Zöckler et al. 2000: cut the tube open
// along a shortest path between its boundaries, map the cut disk onto a rectangle with
// CGAL's planar parameterizers (mean value coordinates or ARAP), glue the cut, and
// optimize the symmetric stretch on the cylinder with the progressive method's own
// optimizers. A parameterizer class for the final map, and a function that returns every
// stage with its measures, so the benchmark can show where the baseline folds or loses.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CUT_AND_GLUE_CYLINDRICAL_PARAMETERIZER_3_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CUT_AND_GLUE_CYLINDRICAL_PARAMETERIZER_3_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_named_parameters.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Cut_and_glue.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_base.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Vertex_point_map.h>

#include <new>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationMethods
///
/// \brief maps a tube onto the cylinder of radius 1 and height `h` by cutting and gluing
/// (Zöckler, Stalling and Hege 2000): a shortest path of edges from the boundary of the
/// given border halfedge to the other boundary is cut open (`CGAL::Seam_mesh`); the cut
/// disk is mapped onto the rectangle `[0, 1] × [0, h]` by a CGAL planar parameterizer
/// with a fixed border: the first boundary on `v = 0`, the second on `v = h` (both by arc
/// length), the two sides of the cut on `u = 0` and `u = 1`, each cut vertex at the same
/// `v` on both (its arc length along the cut); the cut is glued, and the symmetric
/// stretch is minimized on the cylinder by the optimizers of the final passes of
/// `Cylindrical_parameterizer_3`, with its default options: the global fold-free Newton
/// method on the whole mesh, then a sweep of the local optimizer over every vertex.
///
/// This is the baseline of the benchmark, not a recommended method: the cut constrains
/// the first stage, and ARAP may fold. A folded planar map cannot be optimized without
/// folds: `parameterize()` then returns `ERROR_NO_1_TO_1_MAPPING` and says so in
/// `report().message`, and leaves the user's maps untouched, as for any error. To
/// measure each stage, folded ones included, use `cut_and_glue_cylindrical_stages()`.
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
///     \cgalParamDescription{the height from the conformal modulus of the tube, overriding `cylinder_height`}
///     \cgalParamType{`bool`} \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{optimal_cylinder_height}
///     \cgalParamDescription{the method's best height: for this baseline the conformal
///       modulus, which fixes the planar rectangle's aspect before the stretch is optimized}
///     \cgalParamType{`bool`} \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the vertex points, valid for every mesh the object maps}
///     \cgalParamType{a `ReadablePropertyMap` from `vertex_descriptor` to a CGAL `Point_3`}
///     \cgalParamDefault{`get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// Usable through `CGAL::Surface_mesh_parameterization::parameterize()`; a parameterizer
/// is a value, reusable on any number of meshes (`Cylindrical_parameterizer_base`).
template <class TriangleMesh, class HalfedgeTurnsMap = CGAL::Default>
class Cut_and_glue_cylindrical_parameterizer_3
  : public Cylindrical_parameterizer_base<Cut_and_glue_cylindrical_parameterizer_3<TriangleMesh, HalfedgeTurnsMap>,
                                                      TriangleMesh, HalfedgeTurnsMap>
{
  using Base = Cylindrical_parameterizer_base<Cut_and_glue_cylindrical_parameterizer_3, TriangleMesh,
                                                         HalfedgeTurnsMap>;
  friend Base;

public:
  using typename Base::Turns_map;

  /// writes the turns into a new `Halfedge_turns_map` per run (or fails with
  /// `ERROR_WRONG_PARAMETER` when `HalfedgeTurnsMap` is another type)
  /// \param method the planar parameterizer of the first stage
  /// \param np the named parameters of the class
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Cut_and_glue_cylindrical_parameterizer_3(
    Cut_and_glue_planar_method method = Cut_and_glue_planar_method::Mean_value_coordinates,
    const NamedParameters& np = parameters::default_values())
    : Base(np), m_method(method)
  {}

  /// writes the turns into `turns` at every run
  /// \param turns the turns map
  /// \param method the planar parameterizer of the first stage
  /// \param np the named parameters of the class
  template <class NamedParameters = parameters::Default_named_parameters>
  Cut_and_glue_cylindrical_parameterizer_3(Turns_map turns,
                                           Cut_and_glue_planar_method method = Cut_and_glue_planar_method::Mean_value_coordinates,
                                           const NamedParameters& np = parameters::default_values())
    : Cut_and_glue_cylindrical_parameterizer_3(method, np)
  {
    this->set_turns_map(turns);
  }

private:
  static bool finds_height(const internal::Cylindrical::Height_choice&) { return false; } // the driver computes it first

  Error_code compute(const internal::Cylindrical::Tube_mesh& tube, const std::vector<int>& opposite,
                     internal::Cylindrical::Cylindrical_map& map, Cylindrical_parameterization_report& report,
                     internal::Cylindrical::Phase_timer& timer) const
  {
    Cut_and_glue_stages stages;
    const Error_code code = internal::Cylindrical::cut_and_glue(tube, opposite, map.height, m_method, stages,
                                                                [&timer](const char* phase) { timer.end_phase(phase); });
    if(code != OK)
    {
      report.message = stages.planar.produced_map() ? "optimization: " + stages.optimized.message
                                                    : "planar map: " + stages.planar.message;
      return code;
    }
    map = stages.optimized.map;
    return OK;
  }

  Cut_and_glue_planar_method m_method;
};

/// \ingroup PkgCylindricalParameterizationChecks
///
/// \brief runs the cut-and-glue baseline of `Cut_and_glue_cylindrical_parameterizer_3`
/// on `tm` and returns every stage, measured: the cut, the planar map glued onto the
/// cylinder (stage 1, as a map with turns across the cut, flipped faces counted) and the
/// optimized map (stage 2), each with its `Cylindrical_distortion`, the verdict of the
/// public checker and its time. The maps follow the order of `vertices(tm)`.
///
/// A stage that fails has a code other than `OK` and a message; the later stages are
/// not run. An input that is not a tube fails in stage 1 with the input check's code.
///
/// \param tm the tube
/// \param first_border a border halfedge of the boundary mapped to `v = 0`
/// \param method the planar parameterizer
/// \param np optional `cylinder_height` (default 1), `automatic_cylinder_height`, `vertex_point_map`
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Cut_and_glue_stages cut_and_glue_cylindrical_stages(
  const TriangleMesh& tm, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor first_border,
  Cut_and_glue_planar_method method, const NamedParameters& np = parameters::default_values())
{
  namespace CI = internal::Cylindrical;
  Cut_and_glue_stages stages;
  stages.method = method;
  auto fail = [&stages](Error_code code, const std::string& message) {
    stages.planar.code = code;
    stages.planar.message = message;
    stages.optimized.message = "not run: an earlier stage failed";
    return stages;
  };
  const auto vpm = internal::Cylindrical::const_vertex_point_map(tm, np);
  try
  {
    const Tube_check_result input = check_tubular_mesh(tm, CGAL::parameters::vertex_point_map(vpm));
    if(!input.is_valid())
      return fail(input.code, "input: " + input.message);
    if(first_border == boost::graph_traits<TriangleMesh>::null_halfedge() || !is_border(first_border, tm))
      return fail(ERROR_WRONG_PARAMETER, "the given halfedge is not a border halfedge");
    const CI::Height_choice choice = CI::height_choice(np);
    CI::Tube_mesh_view<TriangleMesh> view(tm, vpm);
    view.label_boundaries(first_border);
    const CI::Tube_mesh& mesh = view.mesh();
    double height = choice.value;
    if(choice.conformal_start())
      height = CI::conformal_height(mesh);
    if(!(height > 0) || !std::isfinite(height))
      return fail(choice.conformal_start() ? ERROR_CANNOT_SOLVE_LINEAR_SYSTEM : ERROR_WRONG_PARAMETER,
                  "the cylinder height must be a positive number");
    CI::cut_and_glue(mesh, CI::corner_opposites(mesh), height, method, stages, [](const char*) {});
  }
  catch(const std::bad_alloc&)
  {
    return fail(ERROR_OUT_OF_MEMORY, "out of memory");
  }
  return stages;
}

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CUT_AND_GLUE_CYLINDRICAL_PARAMETERIZER_3_H
