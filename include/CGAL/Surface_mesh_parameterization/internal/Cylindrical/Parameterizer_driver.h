// What every cylindrical parameterizer does around its own computation: check the input,
// copy it to arrays, choose the height, check the result with the public checker, and
// only then write the user's maps. A failed run leaves the maps untouched.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PARAMETERIZER_DRIVER_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PARAMETERIZER_DRIVER_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_error_code.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_report.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_named_parameters.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Harmonic_cylindrical_solver.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {

namespace internal {
namespace Cylindrical {

/// Times phases into a report.
class Phase_timer
{
public:
  explicit Phase_timer(Cylindrical_parameterization_report& report)
    : m_report(report), m_start(std::chrono::steady_clock::now())
  {}
  void end_phase(const std::string& name)
  {
    const auto now = std::chrono::steady_clock::now();
    m_report.phase_seconds.emplace_back(name, std::chrono::duration<double>(now - m_start).count());
    m_start = now;
  }

private:
  Cylindrical_parameterization_report& m_report;
  std::chrono::steady_clock::time_point m_start;
};

/// The height requested by named parameters: a fixed value, the conformal modulus, or
/// the method's optimal height (which starts from the conformal modulus).
struct Height_choice
{
  double value = 1.0;
  bool automatic = false;
  bool optimal = false;
  /// the driver starts from the conformal modulus
  bool conformal_start() const { return automatic || optimal; }
  /// the method is to find the height (`optimal`, not overridden by `automatic`)
  bool method_finds_height() const { return optimal && !automatic; }
};

template <class NamedParameters>
Height_choice height_choice(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Height_choice c;
  c.value = choose_parameter(get_parameter(np, Surface_mesh_parameterization::internal_np::cylinder_height), 1.0);
  c.automatic = choose_parameter(get_parameter(np, Surface_mesh_parameterization::internal_np::automatic_cylinder_height), false);
  c.optimal = choose_parameter(get_parameter(np, Surface_mesh_parameterization::internal_np::optimal_cylinder_height), false);
  return c;
}

inline Error_code fail(Cylindrical_parameterization_report& report, Error_code code, std::string message)
{
  report.code = code;
  report.message = std::move(message);
  return code;
}

/// Runs `compute(mesh, opposite, map, report, timer)` (which fills `map` for the height
/// `map.height`, labels and points of `mesh` being set) between the common steps. With an
/// automatic or optimal height, the driver computes the conformal height first, unless
/// `compute_finds_height`: then `map.height` is 0 and `compute` sets it. An optimal
/// height is only a start: `compute` may change `map.height` (the progressive method).
template <class TriangleMesh, class VertexPointMap, class VertexUVMap, class HalfedgeTurnsMap, class Compute>
Error_code run_parameterizer(const TriangleMesh& tm,
                             typename boost::graph_traits<TriangleMesh>::halfedge_descriptor first_border,
                             VertexPointMap vpm, VertexUVMap uvmap, HalfedgeTurnsMap turns_map,
                             const Height_choice& height, Cylindrical_parameterization_report& report,
                             Compute compute, bool compute_finds_height = false)
{
  report = Cylindrical_parameterization_report();
  Phase_timer timer(report);
  try
  {
    const Tube_check_result input = check_tubular_mesh(tm, CGAL::parameters::vertex_point_map(vpm));
    if(!input.is_valid())
      return fail(report, input.code, "input: " + input.message);
    if(first_border == boost::graph_traits<TriangleMesh>::null_halfedge() || !is_border(first_border, tm))
      return fail(report, ERROR_WRONG_PARAMETER, "the given halfedge is not a border halfedge");
    if(!height.conformal_start() && !(height.value > 0 && std::isfinite(height.value)))
      return fail(report, ERROR_WRONG_PARAMETER, "the cylinder height must be a positive number");

    Tube_mesh_view<TriangleMesh> view(tm, vpm);
    view.label_boundaries(first_border);
    const Tube_mesh& mesh = view.mesh();
    report.number_of_vertices = mesh.points.size();
    report.number_of_faces = mesh.faces.size();
    const std::vector<int> opposite = corner_opposites(mesh);
    timer.end_phase("input");

    Cylindrical_map map;
    map.height = height.value;
    if(height.conformal_start() && compute_finds_height)
      map.height = 0;
    else if(height.conformal_start())
    {
      map.height = conformal_height(mesh);
      if(!(map.height > 0) || !std::isfinite(map.height))
        return fail(report, ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, "the conformal modulus could not be computed");
      timer.end_phase("height");
    }

    const Error_code code = compute(mesh, opposite, map, report, timer);
    if(code != OK)
      return fail(report, code, report.message.empty() ? cylindrical_error_message(code) : report.message);
    report.height = map.height;
    report.height_mode = height.method_finds_height() ? Cylinder_height_mode::Optimal
                         : height.automatic           ? Cylinder_height_mode::Conformal
                                                      : Cylinder_height_mode::Fixed;

    const Cylindrical_map_check check = check_map(mesh, map, opposite);
    timer.end_phase("check");
    if(!check.valid)
      return fail(report, ERROR_NO_1_TO_1_MAPPING, "result: " + check.message);
    report.distortion = measure_distortion(mesh, map);
    timer.end_phase("measures");
    write_cylindrical_map(view, map, uvmap, turns_map);
    timer.end_phase("output");
  }
  catch(const std::bad_alloc&)
  {
    // Say how far the run got: the faces, and the last phase that completed.
    const std::string after = report.phase_seconds.empty() ? std::string("before the first phase")
                                                           : "after phase '" + report.phase_seconds.back().first + "'";
    return fail(report, ERROR_OUT_OF_MEMORY,
                "the map of " + std::to_string(num_faces(tm)) + " faces ran out of memory " + after);
  }
  report.code = OK;
  report.message = "Success";
  return OK;
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PARAMETERIZER_DRIVER_H
