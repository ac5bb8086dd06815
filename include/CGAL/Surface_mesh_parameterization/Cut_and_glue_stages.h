// The public types of the cut-and-glue baseline: which planar parameterizer of CGAL maps
// the cut tube, and the measured stages that `cut_and_glue_cylindrical_stages()` returns.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CUT_AND_GLUE_STAGES_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CUT_AND_GLUE_STAGES_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_error_code.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationEnums
/// The planar parameterizer of CGAL that maps the cut tube onto the rectangle.
enum class Cut_and_glue_planar_method
{
  /// `Mean_value_coordinates_parameterizer_3` with the rectangle as fixed border: linear,
  /// one-to-one (Floater's theorem: positive weights, convex border).
  Mean_value_coordinates,
  /// `ARAP_parameterizer_3` (Liu et al. 2008, λ = 1000) with the rectangle as fixed
  /// border, started from the mean value map. Not guaranteed one-to-one; CGAL itself
  /// post-processes a folded result with `MVC_post_processor_3`.
  ARAP
};

/// \ingroup PkgCylindricalParameterizationEnums
/// \brief the lower-case name of `method` (`"mvc"`, `"arap"`).
inline const char* cut_and_glue_planar_method_name(Cut_and_glue_planar_method method)
{
  return method == Cut_and_glue_planar_method::ARAP ? "arap" : "mvc";
}

/// \ingroup PkgCylindricalParameterizationChecks
/// One measured stage of the cut-and-glue baseline.
struct Cut_and_glue_stage
{
  /// `OK` when the stage produced a map (which may still be invalid: see `check`); the
  /// error otherwise, `ERROR_EMPTY_MESH` while the stage has not run
  Error_code code = ERROR_EMPTY_MESH;
  std::string message;                ///< why it failed or did not run, or what it did
  double seconds = 0;                 ///< wall time of the stage alone
  /// The stage's map onto the cylinder, vertices in the order of `vertices(tm)`.
  internal::Cylindrical::Cylindrical_map map;
  Cylindrical_distortion distortion;  ///< its measures (flipped faces counted, never hidden)
  Cylindrical_map_check check;        ///< the public checker's verdict on `map`

  /// true when the stage produced a map (`code == OK`)
  bool produced_map() const { return code == OK; }
};

/// \ingroup PkgCylindricalParameterizationChecks
/// Everything the cut-and-glue baseline did, stage by stage.
struct Cut_and_glue_stages
{
  Cut_and_glue_planar_method method = Cut_and_glue_planar_method::Mean_value_coordinates; ///< the planar stage's method
  double height = 0;       ///< the height `h` of the cylinder
  /// The cut: vertex indices from a vertex of the first boundary to one of the second.
  std::vector<int> cut;
  double cut_length = 0;   ///< its length on the surface
  double seconds_cut = 0;  ///< Dijkstra and the seam mesh
  /// The planar map per face corner `3*f + i`, in `(u, v)` units: the cut disk on the
  /// rectangle `[0, 1] × [0, height]`, the cut's two sides on `u = 0` and `u = 1`.
  std::vector<std::array<double, 2>> planar_corner_uv;
  /// Stage 1: the planar map glued, i.e. the same positions read on the cylinder (the
  /// turns cross the cut). May have flipped faces (ARAP): they are counted, not hidden.
  Cut_and_glue_stage planar;
  /// Stage 2: the glued map after the symmetric-stretch optimization on the cylinder.
  /// Fails (`ERROR_NO_1_TO_1_MAPPING`) when the planar stage folds: the optimizer keeps
  /// every face positive and cannot start from a folded map.
  Cut_and_glue_stage optimized;
  /// ARAP only: faces folded by ARAP itself before CGAL's post-processor, and whether
  /// CGAL ran that post-processor (`MVC_post_processor_3`, which CGAL runs on a folded
  /// ARAP map; with the rectangle as border it cannot change much: the remaining flips
  /// are in `planar.distortion`).
  std::size_t arap_flipped_before_post_processing = 0;
  bool arap_post_processed = false; ///< ARAP only: whether CGAL's post-processor ran
  int arap_iterations = 0;          ///< ARAP only: its iterations
  int global_iterations = 0;            ///< Newton steps of the global optimizer in stage 2
  int optimization_sweeps = 0;          ///< then sweeps of local optimization over all vertices
  double energy_planar = 0;             ///< symmetric stretch energy at the start of stage 2
  double energy_after_global = 0;       ///< after the global optimizer
  double energy_optimized = 0;          ///< at the end of stage 2

  /// the wall time of all stages
  double total_seconds() const { return seconds_cut + planar.seconds + optimized.seconds; }
};

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CUT_AND_GLUE_STAGES_H
