// The `--stats-json` output of the command-line tool: measures, height, counts, times,
// written with nlohmann-json (non-finite numbers, which JSON lacks, come out as null).
#ifndef CYLINDRICAL_PARAMETERIZATION_STATS_JSON_H
#define CYLINDRICAL_PARAMETERIZATION_STATS_JSON_H

#include "Distortion_fields.h"

#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_report.h>

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <utility>
#include <vector>

struct Run_summary
{
  std::string input, method, solver;
  double height = 0;
  bool automatic_height = false;
  CGAL::Surface_mesh_parameterization::Cylinder_height_mode height_mode =
    CGAL::Surface_mesh_parameterization::Cylinder_height_mode::Fixed;
  int solver_threads = 1;
  std::size_t vertices = 0, faces = 0, repaired_edges = 0;
  CGAL::Surface_mesh_parameterization::Cylindrical_distortion distortion;
  std::vector<std::pair<std::string, double>> seconds;
};

// "fixed", "conformal" or "optimal": how the height was chosen.
inline const char* height_mode_name(CGAL::Surface_mesh_parameterization::Cylinder_height_mode mode)
{
  using Mode = CGAL::Surface_mesh_parameterization::Cylinder_height_mode;
  return mode == Mode::Optimal ? "optimal" : (mode == Mode::Conformal ? "conformal" : "fixed");
}

// The summary line's words for it: the optimal height is found only by the progressive method.
inline std::string height_mode_description(CGAL::Surface_mesh_parameterization::Cylinder_height_mode mode,
                                           const std::string& method)
{
  using Mode = CGAL::Surface_mesh_parameterization::Cylinder_height_mode;
  if(mode == Mode::Optimal)
    return method == "harmonic" ? "optimal: the conformal modulus" : "optimal: found, least stretch";
  return mode == Mode::Conformal ? "the conformal modulus" : "fixed";
}

inline nlohmann::ordered_json stats_json(const Run_summary& s)
{
  nlohmann::ordered_json j;
  j["input"] = s.input;
  j["method"] = s.method;
  j["linear_solver"] = s.solver;
  j["solver_threads"] = s.solver_threads;
  j["height"] = s.height;
  j["height_automatic"] = s.automatic_height;
  j["height_mode"] = height_mode_name(s.height_mode);
  j["vertices"] = s.vertices;
  j["faces"] = s.faces;
  j["repaired_edges"] = s.repaired_edges;
  nlohmann::ordered_json measures = nlohmann::ordered_json::object();
  for_each_distortion_field(s.distortion, [&measures](const char* name, auto value) { measures[name] = value; });
  j["measures"] = measures;
  nlohmann::ordered_json seconds = nlohmann::ordered_json::object();
  for(const auto& phase : s.seconds)
    seconds[phase.first] = phase.second;
  j["seconds"] = seconds;
  return j;
}

inline void write_stats_json(std::ostream& os, const Run_summary& s) { os << stats_json(s).dump(2) << "\n"; }

#endif // CYLINDRICAL_PARAMETERIZATION_STATS_JSON_H
