// Options of the command-line tool `cylindrical_parameterization`, parsed with
// Boost.Program_options, and the checks of their values (in words, before any work).
#ifndef CYLINDRICAL_PARAMETERIZATION_COMMAND_LINE_OPTIONS_H
#define CYLINDRICAL_PARAMETERIZATION_COMMAND_LINE_OPTIONS_H

#include <boost/program_options.hpp>

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

struct Command_line_options
{
  std::string input;
  std::vector<std::string> inputs; // all of them; more than one (or --output-dir) is a batch
  std::string output;            // default: <input stem>_cyl.obj beside the input
  std::string method = "progressive";
  std::string weights = "mean-value";
  double height = 1.0;
  bool automatic_height = false;
  bool optimal_height = true;    // the default: each method's best height
  double refresh_factor = 1.5;
  std::string stats_json;
  std::string geometry_image;    // "NUxNV"
  std::string geometry_image_output;
  std::string remesh;
  bool texture = false;
  int threads = 0;               // of the solver's dense kernels and the progressive passes; 0: the idle cores
  bool quiet = false;
  bool help = false;
  std::vector<std::string> attributes; // --attribute NAME: P_NAME.pfm each
  bool has_start_boundary = false, has_angle_origin = false;
  std::array<double, 3> start_boundary{{0, 0, 0}}, angle_origin{{0, 0, 0}};
  std::string output_dir;        // a batch: DIR/<stem>_cyl.<output_format> per input
  std::string output_format = "obj";
  int jobs = 1;
  std::string summary;           // a batch: one JSON line per input

  bool batch() const { return inputs.size() > 1 || !output_dir.empty(); }
};

namespace command_line_internal {

namespace po = boost::program_options;

// The options with their help lines; `o` receives the values as they are parsed.
struct Unparsed_values
{
  std::string height, threads, start_boundary, angle_origin, jobs;
};

inline po::options_description visible_options(Command_line_options& o, Unparsed_values& u)
{
  po::options_description main("Options");
  main.add_options()
    ("output,o", po::value(&o.output)->value_name("FILE"),
     "the map: .obj (v x y z, vt u v per corner), .vtp (VTK: point data u, v and the input's\n"
     "arrays, cell data turns, corner_u, symmetric_stretch) or .ply (u, v, the arrays, per-corner\n"
     "texcoord, symmetric_stretch); default INPUT_cyl.obj")
    ("method", po::value(&o.method)->value_name("progressive|harmonic"),
     "the stretch-minimizing method (default) or the linear map")
    ("weights", po::value(&o.weights)->value_name("mean-value|cotangent"),
     "weights of the harmonic method (default mean-value)")
    ("height", po::value(&u.height)->value_name("H|auto|optimal"),
     "cylinder height for radius 1, the conformal modulus, or the method's best: the height of "
     "least stretch (progressive), the conformal modulus (harmonic) (default optimal)")
    ("refresh-factor", po::value(&o.refresh_factor)->value_name("F"),
     "progressive: a global pass when the vertex count grows by F (default 1.5)")
    ("stats-json", po::value(&o.stats_json)->value_name("FILE"),
     "distortion measures, height, counts and phase times as JSON")
    ("threads", po::value(&u.threads)->value_name("N"),
     "threads of the linear solver's dense kernels and of the progressive method's passes and splits, whose map "
     "is the same for any number (default: the idle cores)")
    ("quiet", po::bool_switch(&o.quiet), "no progress or summary on standard error")
    ("help,h", po::bool_switch(&o.help), "this text");
  po::options_description orientation("Orientation (maps of different tubes line up)");
  orientation.add_options()
    ("start-boundary", po::value(&u.start_boundary)->value_name("X,Y,Z"),
     "the boundary nearest to the point maps to v = 0 (default: the first in the file)")
    ("angle-origin", po::value(&u.angle_origin)->value_name("X,Y,Z"),
     "u = 0 at the vertex of the v = 0 boundary nearest to the point");
  po::options_description batch("Several inputs: INPUT... --output-dir DIR");
  batch.add_options()
    ("output-dir", po::value(&o.output_dir)->value_name("DIR"),
     "write DIR/<stem>_cyl.<format> per input that maps (and DIR/<stem>.pfm, ... with\n"
     "--geometry-image); exit 1 if any input failed")
    ("output-format", po::value(&o.output_format)->value_name("obj|vtp|ply"), "with --output-dir (default obj)")
    ("jobs", po::value(&u.jobs)->value_name("N"), "map N inputs at a time, each in its own process (default 1)")
    ("summary", po::value(&o.summary)->value_name("FILE.jsonl"),
     "one JSON line per input: input, status, message, height, symmetric_stretch, seconds");
  po::options_description sampling("Sampling outputs");
  sampling.add_options()
    ("geometry-image", po::value(&o.geometry_image)->value_name("NUxNV"),
     "sample the map on an NU x NV grid (u = i/(NU-1), v = h j/(NV-1))")
    ("geometry-image-output", po::value(&o.geometry_image_output)->value_name("P"),
     "write P.pfm (float x y z, first row v = 0), P_normals.png, P_positions.png")
    ("remesh", po::value(&o.remesh)->value_name("FILE"),
     "the tube remeshed from the geometry image, .off|.obj|.ply|.stl (default 257x257)")
    ("texture", po::bool_switch(&o.texture),
     "an iso-line texture: OUTPUT_textured.obj, OUTPUT.mtl, OUTPUT_isolines.png")
    ("attribute", po::value(&o.attributes)->composing()->value_name("NAME"),
     "with --geometry-image-output P: the input's per-vertex array NAME sampled on the grid,\n"
     "P_NAME.pfm (1 channel for a scalar, 3 for a 3-vector); repeatable");
  main.add(orientation);
  main.add(sampling);
  main.add(batch);
  return main;
}

inline bool whole_number(const std::string& s, double low, double high, int& out)
{
  std::istringstream is(s);
  double x = 0;
  if(!(is >> x) || !is.eof() || !(x >= low && x <= high) || x != std::floor(x))
    return false;
  out = static_cast<int>(x);
  return true;
}

inline bool positive_number(const std::string& s, double& out)
{
  std::istringstream is(s);
  return (is >> out) && is.eof() && out > 0 && std::isfinite(out);
}

/// Parses "X,Y,Z" into three finite numbers.
inline bool parse_point(const std::string& s, std::array<double, 3>& p)
{
  std::istringstream is(s);
  char comma1 = 0, comma2 = 0;
  if(!(is >> p[0] >> comma1 >> p[1] >> comma2 >> p[2]) || comma1 != ',' || comma2 != ',')
    return false;
  is >> std::ws;
  return is.eof() && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

inline std::string default_output(const std::string& input)
{
  const std::size_t slash = input.find_last_of('/');
  const std::size_t dot = input.find_last_of('.');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_extension ? input.substr(0, dot) : input) + "_cyl.obj";
}

} // namespace command_line_internal

/// The usage text: the command line and every option with its help.
inline std::string usage()
{
  Command_line_options o;
  command_line_internal::Unparsed_values u;
  std::ostringstream os;
  os << "usage: cylindrical_parameterization INPUT [options]\n"
        "       cylindrical_parameterization INPUT... --output-dir DIR [--jobs N] [--summary FILE.jsonl]\n"
        "Maps a tube (a triangle mesh shaped like a sphere with two holes) onto the cylinder.\n"
        "INPUT: OFF, OBJ, PLY (extra vertex properties are arrays), STL, or VTK PolyData .vtp / .vtk\n"
        "with its point-data arrays"
#if defined(CGAL_CYLINDRICAL_HAVE_VTK) || defined(CYLINDRICAL_TOOL_VTK_MODULE)
        ".\n"
#else
        " (not in this build: it has no VTK).\n"
#endif
     << command_line_internal::visible_options(o, u)
     << "Exit status: 0 on success, 1 on bad input or failure (nothing is written; a batch: any input\n"
        "failed, the others are written), 2 on bad options,\n"
        "128 + N when interrupted by signal N (nothing is written).\n";
  return os.str();
}

/// Parses argv; returns an empty string on success, else what is wrong.
inline std::string parse_command_line(int argc, char** argv, Command_line_options& o)
{
  namespace po = command_line_internal::po;
  command_line_internal::Unparsed_values u;
  std::string& height = u.height;
  std::string& threads = u.threads;
  std::vector<std::string>& inputs = o.inputs;
  po::options_description all = command_line_internal::visible_options(o, u);
  all.add_options()("input", po::value(&inputs));
  po::positional_options_description positional;
  positional.add("input", -1);
  try
  {
    po::variables_map values;
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), values);
    po::notify(values);
  }
  catch(const po::error& e)
  {
    return e.what();
  }
  if(o.help)
    return "";
  if(inputs.empty())
    return "no input file";
  if(inputs.size() > 1 && o.output_dir.empty())
    return "several input files ('" + inputs[0] + "', '" + inputs[1] + "', ...) need --output-dir DIR";
  o.input = inputs[0];
  if(!u.start_boundary.empty() && !(o.has_start_boundary = command_line_internal::parse_point(u.start_boundary, o.start_boundary)))
    return "--start-boundary takes a point X,Y,Z (three numbers and two commas), not '" + u.start_boundary + "'";
  if(!u.angle_origin.empty() && !(o.has_angle_origin = command_line_internal::parse_point(u.angle_origin, o.angle_origin)))
    return "--angle-origin takes a point X,Y,Z (three numbers and two commas), not '" + u.angle_origin + "'";
  if(!u.jobs.empty() && !command_line_internal::whole_number(u.jobs, 1, 1024, o.jobs))
    return "--jobs takes a whole number from 1 to 1024, not '" + u.jobs + "'";
  if(o.output_format != "obj" && o.output_format != "vtp" && o.output_format != "ply")
    return "unknown --output-format '" + o.output_format + "' (obj, vtp or ply)";
  if(o.batch())
  {
    if(!o.output.empty())
      return "-o names one output; with --output-dir each input gets DIR/<stem>_cyl.<format> (--output-format)";
    const std::pair<const char*, bool> single_input_options[] = {{"--stats-json", !o.stats_json.empty()},
                                                                 {"--remesh", !o.remesh.empty()},
                                                                 {"--texture", o.texture},
                                                                 {"--geometry-image-output", !o.geometry_image_output.empty()}};
    for(const auto& option : single_input_options)
      if(option.second)
        return std::string(option.first) + " is for one input; with --output-dir the summary has the measures and "
               "--geometry-image writes DIR/<stem>.pfm";
  }
  else if(!u.jobs.empty() || !o.summary.empty() || o.output_format != "obj")
    return "--jobs, --summary and --output-format need --output-dir DIR";
  if(!o.attributes.empty() && o.geometry_image.empty())
    return "--attribute needs --geometry-image NUxNV (and --geometry-image-output P: it writes P_NAME.pfm)";
  if(o.method != "progressive" && o.method != "harmonic")
    return "unknown method '" + o.method + "' (progressive or harmonic)";
  if(o.weights != "mean-value" && o.weights != "cotangent")
    return "unknown weights '" + o.weights + "' (mean-value or cotangent)";
  if(height == "auto")
    o.automatic_height = true, o.optimal_height = false;
  else if(height == "optimal" || height.empty())
    o.optimal_height = true;
  else if(!command_line_internal::positive_number(height, o.height) || o.height > 1e12)
    return "--height takes a positive number, 'auto' or 'optimal', not '" + height + "'";
  else
    o.optimal_height = false;
  if(!(o.refresh_factor > 1) || o.refresh_factor > 1e6)
    return "--refresh-factor takes a number greater than 1";
  if(!threads.empty() && !command_line_internal::whole_number(threads, 1, 1024, o.threads))
    return "--threads takes a whole number from 1 to 1024, not '" + threads + "'";
  if(o.output.empty() && !o.batch())
    o.output = command_line_internal::default_output(o.input);
  return "";
}

#endif // CYLINDRICAL_PARAMETERIZATION_COMMAND_LINE_OPTIONS_H
