// The design choices of the stretch-optimal height, in-process (the progressive method
// alone, no file input or output): for each tube, the map at the conformal height, the
// chosen design (the height settled by secant rounds of the global optimizer on the
// first level above 1 000 vertices, exact updates before every pass and sweep), and the
// same with the rounds on the global optimizer's own level (8 000 vertices) instead;
// with --sweep, fixed heights from 0.35x to 2.8x the conformal one. The numbers of the
// manual's section on the optimal height.
//   cylindrical_height_design_benchmark [--sweep] [MESH...]
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_parameterization.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>

#include "Punched_scans.h"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace CI = SMP::internal::Cylindrical;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

struct Result
{
  double height = 0, stretch = 0, seconds = 0;
};

Result run(const CI::Tube_mesh& mesh, double start_height, const CI::Progressive_options& options)
{
  CI::Progressive_parameterization method(mesh, options);
  CI::Cylindrical_map map;
  map.height = start_height;
  std::string message;
  const auto start = std::chrono::steady_clock::now();
  const SMP::Error_code code = method.run(map, message, [](const char*) {});
  Result r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(code != SMP::OK)
  {
    std::printf("failed: %s\n", message.c_str());
    return r;
  }
  r.height = map.height;
  r.stretch = CI::measure_distortion(mesh, map).symmetric_stretch;
  return r;
}

} // namespace

int main(int argc, char** argv)
{
  bool sweep = false;
  std::vector<std::pair<std::string, std::string>> tubes;
  const std::string folder = "/tmp/cylindrical_height_design_benchmark";
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--sweep")
      sweep = true;
    else
      tubes.emplace_back(a, a);
  }
  if(tubes.empty())
  {
    tubes.emplace_back("ChineseDragon-10kv", extract_cgal_mesh("ChineseDragon-10kv", folder));
    tubes.emplace_back("camel (punched)", punched_cgal_scan<Mesh>("camel", folder));
    tubes.emplace_back("armadillo (punched)", punched_cgal_scan<Mesh>("armadillo", folder));
    tubes.emplace_back("blade", extract_cgal_mesh("blade", folder));
  }
  std::printf("| tube (faces) | conformal h: σ, s | rounds on the 8k level: h, σ, s | chosen design: h, σ, s |%s\n"
              "|---|---|---|---|%s\n",
              sweep ? " best of 7 fixed heights 0.35x-2.8x: σ |" : "", sweep ? "---|" : "");
  for(const auto& tube : tubes)
  {
    Mesh sm;
    const auto reading = SMP::IO::read_tubular_mesh(tube.second, sm);
    if(!reading.check.is_valid())
    {
      std::printf("%s: %s\n", tube.first.c_str(), reading.check.message.c_str());
      continue;
    }
    CI::Tube_mesh_view<Mesh> view(sm, get(CGAL::vertex_point, sm));
    view.label_boundaries(SMP::first_boundary_halfedge(sm));
    const CI::Tube_mesh& mesh = view.mesh();
    const double conformal = CI::conformal_height(mesh);
    CI::Progressive_options fixed, chosen, fine;
    chosen.optimize_height = fine.optimize_height = true;
    fine.height_settle_vertices = fine.global_vertex_limit; // the rounds where the global optimizer runs
    const Result c = run(mesh, conformal, fixed), f = run(mesh, conformal, fine), o = run(mesh, conformal, chosen);
    std::printf("| %s (%zu) | %.3f, %.4f, %.2f s | %.2f, %.4f, %.2f s | %.2f, %.4f, %.2f s |", tube.first.c_str(),
                mesh.faces.size(), conformal, c.stretch, c.seconds, f.height, f.stretch, f.seconds, o.height,
                o.stretch, o.seconds);
    if(sweep)
    {
      double best = c.stretch, best_factor = 1.0;
      for(double factor : {0.35, 0.5, 0.7, 1.4, 2.0, 2.8})
      {
        const Result r = run(mesh, factor * conformal, fixed);
        if(r.stretch < best)
          best = r.stretch, best_factor = factor;
      }
      std::printf(" %.4f (%.2gx) |", best, best_factor);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  std::printf("σ: symmetric stretch; s: seconds of the progressive method alone (no input or output).\n");
  return 0;
}
