// What a run of a cylindrical parameterizer reports: its code and message, the height it
// used, the size of the mesh, the measures of the map written and the time of each phase.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZATION_REPORT_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZATION_REPORT_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_error_code.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationChecks
/// How the height of a map was chosen.
enum class Cylinder_height_mode
{
  Fixed,     ///< given by `cylinder_height` (default 1)
  Conformal, ///< the conformal modulus of the tube (`automatic_cylinder_height`)
  /// the method's best (`optimal_cylinder_height`): for the progressive method the height
  /// it found by minimizing the stretch; for the others the conformal modulus
  Optimal
};

/// \ingroup PkgCylindricalParameterizationChecks
/// What the last run of a cylindrical parameterizer did: its code and message, the
/// height it used, and the wall time of each phase. A parameterizer that has not run
/// yet reports `ERROR_EMPTY_MESH` with the message "not run yet".
struct Cylindrical_parameterization_report
{
  Error_code code = ERROR_EMPTY_MESH;     ///< `OK`, or why the run failed
  std::string message = "not run yet";    ///< "Success", or the reason of the failure in words
  double height = 0;                      ///< the height `h` of the map written (on success): the height found with `optimal_cylinder_height`
  Cylinder_height_mode height_mode = Cylinder_height_mode::Fixed; ///< how `height` was chosen
  std::size_t number_of_vertices = 0;     ///< of the input (once read)
  std::size_t number_of_faces = 0;        ///< of the input (once read)
  Cylindrical_distortion distortion;      ///< of the map written (on success)
  /// the wall time of each phase, in the order they ran ("input", "height", ..., "output")
  std::vector<std::pair<std::string, double>> phase_seconds;

  /// true when the run wrote a map
  bool is_valid() const { return code == OK; }
  /// the seconds of the phase called `phase`, 0 if it did not run
  double seconds(const std::string& phase) const
  {
    for(const auto& p : phase_seconds)
      if(p.first == phase)
        return p.second;
    return 0;
  }
};

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_PARAMETERIZATION_REPORT_H
