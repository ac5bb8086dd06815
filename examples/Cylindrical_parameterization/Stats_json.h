// The `--stats-json` output of the command-line tool: measures, height, counts, times.
#ifndef CYLINDRICAL_PARAMETERIZATION_STATS_JSON_H
#define CYLINDRICAL_PARAMETERIZATION_STATS_JSON_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Parameterizer_driver.h>

#include <cmath>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

struct Run_summary
{
  std::string input, method, solver;
  double height = 0;
  bool automatic_height = false;
  int solver_threads = 1;
  std::size_t vertices = 0, faces = 0, repaired_edges = 0;
  CGAL::Surface_mesh_parameterization::Cylindrical_distortion distortion;
  std::vector<std::pair<std::string, double>> seconds;
};

inline std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for(char c : s)
  {
    if(c == '"' || c == '\\') { out += '\\'; out += c; }
    else if(static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out + "\"";
}

// JSON has no infinity: non-finite values are written as null.
inline std::string json_number(double x)
{
  if(!std::isfinite(x))
    return "null";
  std::ostringstream os;
  os.precision(std::numeric_limits<double>::max_digits10);
  os << x;
  return os.str();
}

inline void write_stats_json(std::ostream& os, const Run_summary& s)
{
  const auto& d = s.distortion;
  os << "{\n"
     << "  \"input\": " << json_string(s.input) << ",\n"
     << "  \"method\": " << json_string(s.method) << ",\n"
     << "  \"linear_solver\": " << json_string(s.solver) << ",\n"
     << "  \"solver_threads\": " << s.solver_threads << ",\n"
     << "  \"height\": " << json_number(s.height) << ",\n"
     << "  \"height_automatic\": " << (s.automatic_height ? "true" : "false") << ",\n"
     << "  \"vertices\": " << s.vertices << ",\n"
     << "  \"faces\": " << s.faces << ",\n"
     << "  \"repaired_edges\": " << s.repaired_edges << ",\n"
     << "  \"measures\": {\n"
     << "    \"flipped_faces\": " << d.flipped_faces << ",\n"
     << "    \"symmetric_stretch\": " << json_number(d.symmetric_stretch) << ",\n"
     << "    \"l2_stretch\": " << json_number(d.l2_stretch) << ",\n"
     << "    \"linf_stretch\": " << json_number(d.linf_stretch) << ",\n"
     << "    \"inverse_l2_stretch\": " << json_number(d.inverse_l2_stretch) << ",\n"
     << "    \"area_distortion\": " << json_number(d.area_distortion) << ",\n"
     << "    \"area_distortion_95\": " << json_number(d.area_distortion_95) << ",\n"
     << "    \"angle_distortion\": " << json_number(d.angle_distortion) << "\n"
     << "  },\n"
     << "  \"seconds\": {";
  for(std::size_t i = 0; i < s.seconds.size(); ++i)
    os << (i ? ",\n" : "\n") << "    " << json_string(s.seconds[i].first) << ": " << json_number(s.seconds[i].second);
  os << "\n  }\n}\n";
}

#endif // CYLINDRICAL_PARAMETERIZATION_STATS_JSON_H
