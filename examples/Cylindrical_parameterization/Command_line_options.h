// Options of the command-line tool `cylindrical_parameterization`, and their parsing.
#ifndef CYLINDRICAL_PARAMETERIZATION_COMMAND_LINE_OPTIONS_H
#define CYLINDRICAL_PARAMETERIZATION_COMMAND_LINE_OPTIONS_H

#include <cmath>
#include <cstdlib>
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

inline const char* usage()
{
  return "usage: cylindrical_parameterization INPUT [options]\n"
         "Maps a tube (a triangle mesh shaped like a sphere with two holes) onto the cylinder.\n"
         "INPUT: any mesh file CGAL reads (OFF, OBJ, PLY, STL).\n"
         "  -o, --output FILE.obj      the map as OBJ (v x y z, vt u v per corner); default INPUT_cyl.obj\n"
         "  --method progressive|harmonic  the stretch-minimizing method (default) or the linear map\n"
         "  --weights mean-value|cotangent weights of the harmonic method (default mean-value)\n"
         "  --height H|auto            cylinder height for radius 1, or the conformal modulus (default 1)\n"
         "  --refresh-factor F         progressive: global pass when the vertex count grows by F (1.5)\n"
         "  --stats-json FILE          distortion measures, height, counts and phase times as JSON\n"
         "  --threads N                threads of the linear solver's dense kernels (default: the idle cores)\n"
         "  --quiet                    no progress or summary on standard error\n"
         "  -h, --help                 this text\n"
         "Exit status: 0 on success, 1 on bad input or failure (nothing is written), 2 on bad options,\n"
         "128 + N when interrupted by signal N (nothing is written).\n";
}

/// Parses argv; returns an empty string on success, else what is wrong.
inline std::string parse_command_line(int argc, char** argv, Command_line_options& o)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  auto value = [&](std::size_t& i, std::string& out) {
    if(i + 1 >= args.size())
      return false;
    out = args[++i];
    return true;
  };
  auto number = [](const std::string& s, double& out) {
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return !s.empty() && end && *end == '\0';
  };
  for(std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    std::string v;
    if(a == "-h" || a == "--help")
      o.help = true;
    else if(a == "--quiet")
      o.quiet = true;
    else if(a == "--texture")
      o.texture = true;
    else if(a == "-o" || a == "--output")
    {
      if(!value(i, o.output)) return "missing value after " + a;
    }
    else if(a == "--method")
    {
      if(!value(i, o.method)) return "missing value after --method";
      if(o.method != "progressive" && o.method != "harmonic")
        return "unknown method '" + o.method + "' (progressive or harmonic)";
    }
    else if(a == "--weights")
    {
      if(!value(i, o.weights)) return "missing value after --weights";
      if(o.weights != "mean-value" && o.weights != "cotangent")
        return "unknown weights '" + o.weights + "' (mean-value or cotangent)";
    }
    else if(a == "--height")
    {
      if(!value(i, v)) return "missing value after --height";
      if(v == "auto")
        o.automatic_height = true;
      else if(!number(v, o.height) || !(o.height > 0) || o.height > 1e12)
        return "--height takes a positive number or 'auto', not '" + v + "'";
    }
    else if(a == "--refresh-factor")
    {
      if(!value(i, v)) return "missing value after --refresh-factor";
      if(!number(v, o.refresh_factor) || !(o.refresh_factor > 1) || o.refresh_factor > 1e6)
        return "--refresh-factor takes a number greater than 1, not '" + v + "'";
    }
    else if(a == "--threads")
    {
      double n = 0;
      if(!value(i, v)) return "missing value after --threads";
      if(!number(v, n) || !(n >= 1) || n > 1024 || n != std::floor(n))
        return "--threads takes a whole number from 1 to 1024, not '" + v + "'";
      o.threads = static_cast<int>(n);
    }
    else if(a == "--stats-json")
    {
      if(!value(i, o.stats_json)) return "missing value after --stats-json";
    }
    else if(a == "--geometry-image")
    {
      if(!value(i, o.geometry_image)) return "missing value after --geometry-image";
    }
    else if(a == "--geometry-image-output")
    {
      if(!value(i, o.geometry_image_output)) return "missing value after --geometry-image-output";
    }
    else if(a == "--remesh")
    {
      if(!value(i, o.remesh)) return "missing value after --remesh";
    }
    else if(!a.empty() && a[0] == '-')
      return "unknown option '" + a + "'";
    else if(o.input.empty())
      o.input = a;
    else
      return "more than one input file ('" + o.input + "' and '" + a + "')";
  }
  if(o.help)
    return "";
  if(o.input.empty())
    return "no input file";
  if(o.output.empty())
  {
    const std::size_t slash = o.input.find_last_of('/');
    const std::size_t dot = o.input.find_last_of('.');
    const std::string stem = (dot != std::string::npos && (slash == std::string::npos || dot > slash))
                               ? o.input.substr(0, dot) : o.input;
    o.output = stem + "_cyl.obj";
  }
  return "";
}

#endif // CYLINDRICAL_PARAMETERIZATION_COMMAND_LINE_OPTIONS_H
