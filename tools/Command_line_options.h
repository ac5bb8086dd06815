// Options of the command-line tool `cylindrical_parameterization`, parsed with
// Boost.Program_options, and the checks of their values (in words, before any work).
#ifndef CYLINDRICAL_PARAMETERIZATION_COMMAND_LINE_OPTIONS_H
#define CYLINDRICAL_PARAMETERIZATION_COMMAND_LINE_OPTIONS_H

#include <boost/program_options.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

struct Command_line_options
{
  std::string input;
  std::string output;            // default: <input stem>_cyl.obj beside the input
  std::string method = "progressive";
  std::string weights = "mean-value";
  double height = 1.0;
  bool automatic_height = false;
  double refresh_factor = 1.5;
  std::string stats_json;
  std::string geometry_image;    // "NUxNV"
  std::string geometry_image_output;
  std::string remesh;
  bool texture = false;
  int threads = 0;               // of the solver's dense kernels; 0: the idle cores
  bool quiet = false;
  bool help = false;
};

namespace command_line_internal {

namespace po = boost::program_options;

// The options with their help lines; `o` receives the values as they are parsed.
inline po::options_description visible_options(Command_line_options& o, std::string& height, std::string& threads)
{
  po::options_description main("Options");
  main.add_options()
    ("output,o", po::value(&o.output)->value_name("FILE.obj"),
     "the map as OBJ (v x y z, vt u v per corner); default INPUT_cyl.obj")
    ("method", po::value(&o.method)->value_name("progressive|harmonic"),
     "the stretch-minimizing method (default) or the linear map")
    ("weights", po::value(&o.weights)->value_name("mean-value|cotangent"),
     "weights of the harmonic method (default mean-value)")
    ("height", po::value(&height)->value_name("H|auto"),
     "cylinder height for radius 1, or the conformal modulus (default 1)")
    ("refresh-factor", po::value(&o.refresh_factor)->value_name("F"),
     "progressive: a global pass when the vertex count grows by F (default 1.5)")
    ("stats-json", po::value(&o.stats_json)->value_name("FILE"),
     "distortion measures, height, counts and phase times as JSON")
    ("threads", po::value(&threads)->value_name("N"),
     "threads of the linear solver's dense kernels (default: the idle cores)")
    ("quiet", po::bool_switch(&o.quiet), "no progress or summary on standard error")
    ("help,h", po::bool_switch(&o.help), "this text");
  po::options_description sampling("Sampling outputs");
  sampling.add_options()
    ("geometry-image", po::value(&o.geometry_image)->value_name("NUxNV"),
     "sample the map on an NU x NV grid (u = i/(NU-1), v = h j/(NV-1))")
    ("geometry-image-output", po::value(&o.geometry_image_output)->value_name("P"),
     "write P.pfm (float x y z, first row v = 0), P_normals.png, P_positions.png")
    ("remesh", po::value(&o.remesh)->value_name("FILE"),
     "the tube remeshed from the geometry image, .off|.obj|.ply|.stl (default 257x257)")
    ("texture", po::bool_switch(&o.texture),
     "an iso-line texture: OUTPUT_textured.obj, OUTPUT.mtl, OUTPUT_isolines.png");
  main.add(sampling);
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
  std::string height, threads;
  std::ostringstream os;
  os << "usage: cylindrical_parameterization INPUT [options]\n"
        "Maps a tube (a triangle mesh shaped like a sphere with two holes) onto the cylinder.\n"
        "INPUT: any mesh file CGAL reads (OFF, OBJ, PLY, STL).\n"
     << command_line_internal::visible_options(o, height, threads)
     << "Exit status: 0 on success, 1 on bad input or failure (nothing is written), 2 on bad options,\n"
        "128 + N when interrupted by signal N (nothing is written).\n";
  return os.str();
}

/// Parses argv; returns an empty string on success, else what is wrong.
inline std::string parse_command_line(int argc, char** argv, Command_line_options& o)
{
  namespace po = command_line_internal::po;
  std::string height, threads;
  std::vector<std::string> inputs;
  po::options_description all = command_line_internal::visible_options(o, height, threads);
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
  if(inputs.size() > 1)
    return "more than one input file ('" + inputs[0] + "' and '" + inputs[1] + "')";
  o.input = inputs[0];
  if(o.method != "progressive" && o.method != "harmonic")
    return "unknown method '" + o.method + "' (progressive or harmonic)";
  if(o.weights != "mean-value" && o.weights != "cotangent")
    return "unknown weights '" + o.weights + "' (mean-value or cotangent)";
  if(height == "auto")
    o.automatic_height = true;
  else if(!height.empty() && (!command_line_internal::positive_number(height, o.height) || o.height > 1e12))
    return "--height takes a positive number or 'auto', not '" + height + "'";
  if(!(o.refresh_factor > 1) || o.refresh_factor > 1e6)
    return "--refresh-factor takes a number greater than 1";
  if(!threads.empty() && !command_line_internal::whole_number(threads, 1, 1024, o.threads))
    return "--threads takes a whole number from 1 to 1024, not '" + threads + "'";
  if(o.output.empty())
    o.output = command_line_internal::default_output(o.input);
  return "";
}

#endif // CYLINDRICAL_PARAMETERIZATION_COMMAND_LINE_OPTIONS_H
