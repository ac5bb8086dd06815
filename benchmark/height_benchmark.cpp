// The stretch-optimal height against the automatic (conformal) one, side by side in one
// run of this program: the command-line tool on each tube with `--height auto`, then with
// `--height optimal`, both with the progressive method; the height, the symmetric
// stretch and the tool's wall seconds of each, and their ratio. The tubes are CGAL's
// closed scans punched into tubes (Punched_scans.h), its two tube scans, and a generated
// screwdriver. With --sweep, also fixed heights from 0.35x to 2.8x the automatic one.
//   cylindrical_height_benchmark [--sweep] [--repeat N] [MESH...]
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include "Punched_scans.h"
#include "Tool_run.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

struct Measured
{
  double height = 0, stretch = 0, seconds = 0;
  bool ok = false;
};

Measured run(const std::string& input, const std::string& height)
{
  const Tool_run r = run_tool(CYLINDRICAL_TOOL_PATH,
                              {input, "--method", "progressive", "--height", height, "-o", input + "_cyl.obj"},
                              input + "_run");
  std::remove((input + "_cyl.obj").c_str());
  Measured m;
  m.ok = r.ok;
  if(!r.ok)
  {
    std::printf("  %s --height %s FAILED: %s\n", input.c_str(), height.c_str(), r.error.c_str());
    return m;
  }
  m.height = r.number("height");
  m.stretch = r.number("symmetric_stretch");
  m.seconds = r.wall_seconds;
  return m;
}

} // namespace

int main(int argc, char** argv)
{
  bool sweep = false;
  int repeat = 1;
  std::vector<std::pair<std::string, std::string>> tubes; // name, file
  const std::string folder = "/tmp/cylindrical_height_benchmark";
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--sweep")
      sweep = true;
    else if(a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else
      tubes.emplace_back(a, a);
  }
  if(tubes.empty())
  {
    for(const char* scan : {"armadillo", "bunny00", "camel"})
    {
      const std::string path = punched_cgal_scan<Mesh>(scan, folder);
      if(path.empty())
        std::printf("%s: could not be extracted and punched (Debian package libcgal-demo)\n", scan);
      else
        tubes.emplace_back(std::string(scan) + " (punched)", path);
    }
    for(const char* scan : {"ChineseDragon-10kv", "blade"})
    {
      const std::string path = extract_cgal_mesh(scan, folder);
      if(!path.empty())
        tubes.emplace_back(scan, path);
    }
    Mesh screwdriver;
    SMP::make_tube(SMP::Tube_shape::Screwdriver, 42000, screwdriver);
    const std::string path = folder + "/screwdriver.off";
    CGAL::IO::write_polygon_mesh(path, screwdriver, CGAL::parameters::stream_precision(17));
    tubes.emplace_back("screwdriver analog", path);
  }

  std::printf("| tube | faces | auto h | auto stretch | auto s | optimal h | optimal stretch | optimal s | time ratio |\n"
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for(const auto& tube : tubes)
  {
    Mesh mesh;
    CGAL::IO::read_polygon_mesh(tube.second, mesh);
    // side by side: auto then optimal, `repeat` times; the fastest of each
    Measured best_auto, best_optimal;
    for(int k = 0; k < repeat; ++k)
    {
      const Measured a = run(tube.second, "auto"), o = run(tube.second, "optimal");
      if(!a.ok || !o.ok)
        break;
      if(k == 0 || a.seconds < best_auto.seconds) best_auto = a;
      if(k == 0 || o.seconds < best_optimal.seconds) best_optimal = o;
    }
    if(!best_auto.ok || !best_optimal.ok)
      continue;
    std::printf("| %s | %zu | %.3f | %.4f | %.2f | %.3f | %.4f | %.2f | %.2f |\n", tube.first.c_str(),
                num_faces(mesh), best_auto.height, best_auto.stretch, best_auto.seconds, best_optimal.height,
                best_optimal.stretch, best_optimal.seconds, best_optimal.seconds / best_auto.seconds);
    std::fflush(stdout);
    if(sweep)
    {
      std::printf("|   sweep |");
      for(double f : {0.35, 0.5, 0.7, 1.0, 1.4, 2.0, 2.8})
      {
        const Measured m = run(tube.second, std::to_string(f * best_auto.height));
        std::printf(" %.2fx: %.4f |", f, m.stretch);
        std::fflush(stdout);
      }
      std::printf("\n");
    }
  }
  std::printf("auto: --height auto (conformal modulus); optimal: --height optimal; s: wall seconds of the\n"
              "whole tool run (reading and writing included)%s.\n",
              repeat > 1 ? ", the fastest of the side-by-side repeats" : "");
  return 0;
}
