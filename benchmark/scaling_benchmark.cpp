// Scaling of the whole command-line tool with mesh size, for the linear (harmonic) map
// and the progressive method on the same generated tube in the same run: faces, seconds
// per phase, total seconds, peak memory, symmetric and L2 stretch.
//   cylindrical_scaling_benchmark [--shape NAME] [--height H|auto] [--sizes 10000,50000,...]
#include "Tool_run.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;

int main(int argc, char** argv)
{
  std::string shape_name = "spring", height = "auto";
  std::vector<int> sizes = {10000, 50000, 200000, 1000000};
  for(int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    if(a == "--shape") shape_name = argv[i + 1];
    else if(a == "--height") height = argv[i + 1];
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

  std::printf("shape %s, height %s, tool %s\n", SMP::tube_shape_name(shape), height.c_str(), CYLINDRICAL_TOOL_PATH);
  std::printf("%-11s %8s %8s %8s %8s %8s %8s %8s %8s %9s %8s %8s\n", "method", "faces", "read", "pm",
              "splits", "final", "solve", "write", "total", "peak_MB", "sym", "L2");
  for(int target : sizes)
  {
    Mesh mesh;
    SMP::make_tube(shape, target, mesh);
    const std::string input = "/tmp/cylindrical_scaling_" + std::to_string(target) + ".off";
    CGAL::IO::write_polygon_mesh(input, mesh, CGAL::parameters::stream_precision(17));
    for(const char* method : {"harmonic", "progressive"})
    {
      const Tool_run run = run_tool(CYLINDRICAL_TOOL_PATH,
                                    {input, "--method", method, "--height", height, "-o", input + "_cyl.obj"},
                                    input + method);
      if(!run.ok)
      {
        std::printf("%-11s %8zu FAILED: %s\n", method, num_faces(mesh), run.error.c_str());
        continue;
      }
      const double solve = run.number("assemble") + run.number("factorize") + run.number("solve");
      std::printf("%-11s %8zu %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %9.1f %8.5f %8.5f\n", method,
                  num_faces(mesh), run.number("read_and_check"), run.number("progressive_mesh"),
                  run.number("splits"), run.number("final_passes"), solve, run.number("write"),
                  run.wall_seconds, run.peak_megabytes, run.number("symmetric_stretch"), run.number("l2_stretch"));
      std::fflush(stdout);
    }
    std::remove(input.c_str());
    std::remove((input + "_cyl.obj").c_str());
  }
  std::printf("columns: seconds per phase of the tool (pm: progressive mesh; solve: linear solves),\n"
              "total: wall seconds of the whole tool run, peak_MB: its peak resident memory.\n");
  return 0;
}
