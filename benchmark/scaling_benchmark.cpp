// Scaling of the whole command-line tool with mesh size, for the linear (harmonic) map
// and the progressive method on the same tube in the same run, one after the other:
// faces, seconds per phase, total seconds, peak memory, symmetric and L2 stretch.
//   cylindrical_scaling_benchmark [--shape NAME] [--height H|auto] [--sizes 10000,50000,...]
//                                 [--scan NAME [--subdivide K]] [--threads N] [--repeat R]
//                                 [--baseline-tool PATH] [--keep-input]
// --scan: instead of generated tubes, CGAL's closed scan NAME (data/meshes/NAME.off of
// Debian's libcgal-demo) punched into a tube, then Loop-subdivided K times (CGAL's
// Subdivision_method_3): armadillo with K = 2 is the 829k-face input of benchmark/README.md.
// --threads goes to the tool; pin the whole run with taskset for a one-core row.
// --baseline-tool: another build of the tool (say, of an older commit) run on the same
// file next to each of this build's runs (after it on even repeats, before it on odd
// ones), its rows marked "(base)", for a side-by-side comparison on one machine in one
// run. --keep-input keeps the generated file in /tmp.
#include "Punched_scans.h"
#include "Tool_run.h"

#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;

int main(int argc, char** argv)
{
  std::string shape_name = "spring", height = "auto", scan, threads, baseline_tool;
  int subdivisions = 0, repeat = 1;
  bool keep_input = false;
  std::vector<int> sizes = {10000, 50000, 200000, 1000000};
  for(int i = 1; i < argc; i += 2)
  {
    const std::string a = argv[i];
    if(a == "--keep-input")
    {
      keep_input = true;
      --i;
      continue;
    }
    if(i + 1 == argc)
      break;
    if(a == "--shape") shape_name = argv[i + 1];
    else if(a == "--height") height = argv[i + 1];
    else if(a == "--scan") scan = argv[i + 1];
    else if(a == "--subdivide") subdivisions = std::stoi(argv[i + 1]);
    else if(a == "--threads") threads = argv[i + 1];
    else if(a == "--baseline-tool") baseline_tool = argv[i + 1];
    else if(a == "--repeat") repeat = std::max(1, std::stoi(argv[i + 1]));
    else if(a == "--sizes")
    {
      sizes.clear();
      std::stringstream list(argv[i + 1]);
      for(std::string item; std::getline(list, item, ',');)
        sizes.push_back(std::stoi(item));
    }
  }
  SMP::Tube_shape shape = SMP::Tube_shape::Spring;
  for(SMP::Tube_shape s : SMP::all_tube_shapes)
    if(shape_name == SMP::tube_shape_name(s))
      shape = s;

  if(!scan.empty())
    sizes = {0}; // one input: the scan
  std::printf("%s %s, height %s, threads %s, tool %s\n", scan.empty() ? "shape" : "scan",
              scan.empty() ? SMP::tube_shape_name(shape) : (scan + ", Loop-subdivided " + std::to_string(subdivisions) +
                                                            " times").c_str(),
              height.c_str(), threads.empty() ? "the tool's default" : threads.c_str(), CYLINDRICAL_TOOL_PATH);
  if(!baseline_tool.empty())
    std::printf("baseline tool (rows marked base) %s\n", baseline_tool.c_str());
  std::printf("%-18s %8s %8s %8s %8s %8s %8s %8s %8s %8s %9s %8s %8s\n", "method", "faces", "read", "height", "pm",
              "splits", "final", "solve", "write", "total", "peak_MB", "sym", "L2");
  for(int target : sizes)
  {
    Mesh mesh;
    if(scan.empty())
      SMP::make_tube(shape, target, mesh);
    else
    {
      const std::string punched = punched_cgal_scan<Mesh>(scan, "/tmp/cylindrical_scaling_scan");
      if(punched.empty() || !CGAL::IO::read_polygon_mesh(punched, mesh))
      {
        std::printf("cannot make the punched scan '%s' (is libcgal-demo installed?)\n", scan.c_str());
        return 1;
      }
      CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(subdivisions));
    }
    const std::string input = "/tmp/cylindrical_scaling_" + std::to_string(num_faces(mesh)) + ".off";
    CGAL::IO::write_polygon_mesh(input, mesh, CGAL::parameters::stream_precision(17));
    for(int r = 0; r < repeat; ++r)
      for(const char* method : {"harmonic", "progressive"})
      {
        // The first of two runs in a row is the slower one (at 832k faces the linear map's
        // solve by 0.4 s of 2 s), so the odd repeats run the baseline first.
        std::vector<std::string> tools = {CYLINDRICAL_TOOL_PATH, baseline_tool};
        if(r % 2 == 1)
          std::swap(tools[0], tools[1]);
        for(const std::string& tool : tools)
        {
          if(tool.empty())
            continue;
          const std::string row = std::string(method) + (tool == baseline_tool ? " (base)" : "");
          std::vector<std::string> args = {input, "--method", method, "--height", height, "-o", input + "_cyl.obj"};
          if(!threads.empty())
            args.insert(args.end(), {"--threads", threads});
          const Tool_run run = run_tool(tool, args, input + method);
          if(!run.ok)
          {
            std::printf("%-18s %8zu FAILED: %s\n", row.c_str(), num_faces(mesh), run.error.c_str());
            continue;
          }
          const double solve = run.phase("assemble") + run.phase("factorize") + run.phase("solve");
          std::printf("%-18s %8zu %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %9.1f %8.5f %8.5f\n", row.c_str(),
                      num_faces(mesh), run.phase("read_and_check"), run.phase("height"), run.phase("progressive_mesh"),
                      run.phase("splits"), run.phase("final_passes"), solve, run.phase("write"),
                      run.wall_seconds, run.peak_megabytes, run.number("symmetric_stretch"), run.number("l2_stretch"));
          std::fflush(stdout);
        }
      }
    if(!keep_input)
      std::remove(input.c_str());
    std::remove((input + "_cyl.obj").c_str());
  }
  std::printf("columns: seconds per phase of the tool (height: the automatic height's own solve; pm: progressive\n"
              "mesh; solve: the linear map's solves),\n"
              "total: wall seconds of the whole tool run, peak_MB: its peak resident memory.\n");
  return 0;
}
