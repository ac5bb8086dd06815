// parameterize(): the options as the command-line tool takes them (same defaults, same
// checks), the run without the GIL, and the result object. The run is the tool's
// map_one() step for step, so module and tool write the same map for the same options.
#ifndef CYLINDRICAL_PYTHON_MAPPING_H
#define CYLINDRICAL_PYTHON_MAPPING_H

#include "arrays.h"
#include "mesh_maps.h"

#include "Distortion_fields.h" // the tool's: the names of --stats-json
#include "Solver_threads.h" // the tool's: threads of the solver's dense kernels

#include <CGAL/Surface_mesh_parameterization/Cylindrical_orientation.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_from_polygon_soup.h>

#include <cmath>
#include <exception>
#include <functional>
#include <optional>

namespace cylindrical_python {

struct Map_options
{
  std::string method = "progressive", weights = "mean-value";
  double height = 1.0;
  bool automatic_height = false, optimal_height = true; // the tool's default: optimal
  double refresh_factor = 1.5;
  std::optional<Kernel::Point_3> start_boundary, angle_origin;
  int threads = 0; // 0: the idle cores, as the tool
  bool repair = true;
};

/// The result of parameterize(), as Python sees it.
struct Python_map
{
  py::object uv, corner_uv, turns, vertices, faces;
  double height = 0;
  py::dict report;
};

inline std::optional<Kernel::Point_3> read_point(const py::object& o, const char* what)
{
  if(o.is_none())
    return std::nullopt;
  std::vector<double> p;
  try
  {
    p = o.cast<std::vector<double>>();
  }
  catch(const py::cast_error&)
  {
  }
  if(p.size() != 3 || !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    raise_value_error(std::string(what) + " takes a point: a sequence of three finite numbers");
  return Kernel::Point_3(p[0], p[1], p[2]);
}

inline Map_options read_options(const std::string& method, const py::object& height, double refresh_factor,
                                const py::object& start_boundary, const py::object& angle_origin,
                                const py::object& threads, const std::string& weights, bool repair)
{
  Map_options o;
  if(method != "progressive" && method != "harmonic")
    raise_value_error("unknown method '" + method + "' (progressive or harmonic)");
  o.method = method;
  if(weights != "mean-value" && weights != "cotangent")
    raise_value_error("unknown weights '" + weights + "' (mean-value or cotangent)");
  o.weights = weights;
  if(py::isinstance<py::str>(height))
  {
    const std::string h = height.cast<std::string>();
    if(h == "auto")
      o.automatic_height = true, o.optimal_height = false;
    else if(h != "optimal")
      raise_value_error("height takes a positive number, 'auto' or 'optimal', not '" + h + "'");
  }
  else
  {
    const bool number = !py::isinstance<py::bool_>(height) && PyNumber_Check(height.ptr());
    o.height = number ? PyFloat_AsDouble(height.ptr()) : 0.0;
    if(number && PyErr_Occurred())
      throw py::error_already_set();
    if(!(o.height > 0) || !std::isfinite(o.height) || o.height > 1e12)
      raise_value_error("height takes a positive number, 'auto' or 'optimal', not " + std::string(py::repr(height)));
    o.optimal_height = false;
  }
  if(!(refresh_factor > 1) || refresh_factor > 1e6)
    raise_value_error("refresh_factor takes a number greater than 1");
  o.refresh_factor = refresh_factor;
  o.start_boundary = read_point(start_boundary, "start_boundary");
  o.angle_origin = read_point(angle_origin, "angle_origin");
  if(!threads.is_none())
  {
    if(!py::isinstance<py::int_>(threads) || py::isinstance<py::bool_>(threads) ||
       !(threads.cast<long long>() >= 1 && threads.cast<long long>() <= 1024))
      raise_value_error("threads takes a whole number from 1 to 1024, or None (the idle cores)");
    o.threads = threads.cast<int>();
  }
  o.repair = repair;
  return o;
}

/// The progress callback of a run without the GIL: takes the GIL to call Python. A
/// callback that raises cancels the run; its exception is raised once the run is over.
struct Python_progress
{
  py::handle callback; // None for no callback; borrowed from the caller's frame
  std::exception_ptr error;

  bool operator()(double fraction)
  {
    if(callback.is_none() || error)
      return !error;
    py::gil_scoped_acquire gil;
    try
    {
      const py::object answer = callback(fraction);
      const int truth = answer.is_none() ? 1 : PyObject_IsTrue(answer.ptr());
      if(truth < 0)
        throw py::error_already_set();
      return truth == 1;
    }
    catch(...)
    {
      error = std::current_exception();
      return false;
    }
  }
};

/// What a run gives back, computed without the GIL.
struct Map_outcome
{
  SMP::Tube_check_result check;
  SMP::Error_code code = SMP::OK;
  SMP::Cylindrical_parameterization_report report;
  std::size_t repaired_edges = 0;
  int solver_threads = 0;
  Map_arrays arrays;
};

inline Map_outcome compute_map(const Soup& soup, const Map_options& options, const std::function<bool(double)>& progress)
{
  Map_outcome out;
  out.solver_threads = set_solver_threads(options.threads > 0 ? options.threads : idle_cores());
  Mesh mesh;
  const SMP::Tubular_mesh_from_soup built = SMP::tubular_mesh_from_polygon_soup(soup.points, soup.triangles, mesh, options.repair);
  out.check = built.check;
  out.repaired_edges = built.repaired_edges;
  if(!out.check.is_valid())
    return out;
  UV_map uvmap = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  Turns_map turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  const Mesh::Halfedge_index bhd = options.start_boundary ? SMP::nearest_border_halfedge(mesh, *options.start_boundary)
                                                          : SMP::first_boundary_halfedge(mesh);
  if(options.method == "harmonic")
  {
    const auto weights = options.weights == "cotangent" ? SMP::Cylindrical_weights::Cotangent
                                                        : SMP::Cylindrical_weights::Mean_value;
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> parameterizer(
      turns, SMP::parameters::cylinder_height(options.height)
               .automatic_cylinder_height(options.automatic_height)
               .optimal_cylinder_height(options.optimal_height)
               .cylindrical_weights(weights));
    out.code = parameterizer.parameterize(mesh, bhd, uvmap);
    out.report = parameterizer.report();
  }
  else
  {
    SMP::Cylindrical_parameterizer_3<Mesh, Turns_map> parameterizer(
      turns, SMP::parameters::cylinder_height(options.height)
               .automatic_cylinder_height(options.automatic_height)
               .optimal_cylinder_height(options.optimal_height)
               .refresh_factor(options.refresh_factor)
               .number_of_threads(out.solver_threads)
               .progress_callback(progress));
    out.code = parameterizer.parameterize(mesh, bhd, uvmap);
    out.report = parameterizer.report();
  }
  if(out.code != SMP::OK)
    return out;
  if(options.angle_origin) // a rotation about the axis: the measures do not change
    SMP::rotate_cylindrical_map(mesh, uvmap, turns, SMP::nearest_boundary_vertex(mesh, bhd, *options.angle_origin));
  out.arrays = map_arrays(mesh, uvmap, turns, out.report.height, built.repaired_edges > 0 ? nullptr : &soup);
  return out;
}

inline const char* height_mode_name(SMP::Cylinder_height_mode mode)
{
  return mode == SMP::Cylinder_height_mode::Optimal ? "optimal"
         : mode == SMP::Cylinder_height_mode::Conformal ? "conformal" : "fixed";
}

/// The report as a dict, with the names of the tool's --stats-json.
inline py::dict report_dict(const Map_outcome& out, const Map_options& options)
{
  const SMP::Cylindrical_parameterization_report& r = out.report;
  py::dict report;
  report["method"] = options.method;
  report["message"] = r.message;
  report["height"] = r.height;
  report["height_mode"] = height_mode_name(r.height_mode);
  report["vertices"] = r.number_of_vertices;
  report["faces"] = r.number_of_faces;
  report["repaired_edges"] = out.repaired_edges;
  report["linear_solver"] = SMP::internal::Cylindrical::Sparse_cholesky::name();
  report["solver_threads"] = out.solver_threads;
  for_each_distortion_field(r.distortion, [&report](const char* name, auto value) { report[name] = value; });
  py::dict seconds;
  for(const auto& phase : r.phase_seconds)
    seconds[py::str(phase.first)] = phase.second;
  report["seconds"] = seconds;
  return report;
}

inline Python_map parameterize(const py::object& vertices, const py::object& faces, const std::string& method,
                               const py::object& height, double refresh_factor, const py::object& start_boundary,
                               const py::object& angle_origin, const py::object& threads, const py::object& progress,
                               const std::string& weights, bool repair)
{
  const Map_options options =
    read_options(method, height, refresh_factor, start_boundary, angle_origin, threads, weights, repair);
  if(!progress.is_none() && !PyCallable_Check(progress.ptr()))
    raise_value_error("progress must be a callable (fraction -> bool) or None");
  const Soup soup = read_soup(vertices, faces);
  Python_progress python_progress{progress, nullptr};
  Map_outcome out;
  {
    py::gil_scoped_release release;
    out = compute_map(soup, options, std::function<bool(double)>(std::ref(python_progress)));
  }
  if(python_progress.error)
    std::rethrow_exception(python_progress.error);
  if(!out.check.is_valid())
    raise_defect(out.check);
  const std::string failure = std::string(SMP::cylindrical_error_message(out.code)) + ": " + out.report.message;
  if(out.code == SMP::ERROR_CANCELLED)
    raise(exception_classes().cancelled, failure);
  if(out.code == SMP::ERROR_OUT_OF_MEMORY)
    raise(PyExc_MemoryError, failure);
  if(out.code != SMP::OK)
    raise(exception_classes().parameterization, failure);

  Python_map result;
  const py::ssize_t n = static_cast<py::ssize_t>(out.arrays.uv.size() / 2);
  const py::ssize_t m = static_cast<py::ssize_t>(out.arrays.turns.size() / 3);
  result.height = out.report.height;
  result.report = report_dict(out, options);
  result.uv = to_numpy(std::move(out.arrays.uv), {n, 2});
  result.corner_uv = to_numpy(std::move(out.arrays.corner_uv), {m, 3, 2});
  result.turns = to_numpy(std::move(out.arrays.turns), {m, 3});
  // the arrays mapped: the caller's own, or the repaired mesh's
  result.vertices = out.repaired_edges ? py::object(to_numpy(std::move(out.arrays.points), {n, 3})) : vertices;
  result.faces = out.repaired_edges ? py::object(to_numpy(std::move(out.arrays.faces), {m, 3})) : faces;
  return result;
}

} // namespace cylindrical_python

#endif // CYLINDRICAL_PYTHON_MAPPING_H
