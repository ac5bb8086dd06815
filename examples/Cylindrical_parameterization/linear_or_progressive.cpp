// When to pick which method: the linear map is one sparse solve and always bijective;
// the progressive method costs more and lowers the stretch. Both on the same tube; the
// program fails (exit status 1) if the progressive stretch is not below the linear one.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include <chrono>
#include <iostream>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Turns = Mesh::Property_map<Mesh::Halfedge_index, int>;

// The symmetric stretch of the map, or -1 if the method failed.
template <class Parameterizer>
double run(const char* name, Mesh& mesh, Parameterizer parameterizer, Turns turns)
{
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>(std::string("v:uv_") + name).first;
  const auto start = std::chrono::steady_clock::now();
  if(parameterizer.parameterize(mesh, SMP::first_boundary_halfedge(mesh), uv) != SMP::OK)
  {
    std::cerr << name << ": " << parameterizer.report().message << "\n";
    return -1;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto d = SMP::measure_cylindrical_distortion(mesh, uv, turns, parameterizer.report().height);
  std::cout << name << ": height " << parameterizer.report().height << ", symmetric stretch "
            << d.symmetric_stretch << ", L2 stretch " << d.l2_stretch << ", " << seconds << " s\n";
  return d.symmetric_stretch;
}

int main()
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Star_pipe, 8000, mesh);
  Turns turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  const auto np = SMP::parameters::automatic_cylinder_height(true);
  const double linear = run("linear", mesh, SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns>(turns, np), turns);
  const double progressive = run("progressive", mesh, SMP::Cylindrical_parameterizer_3<Mesh, Turns>(turns, np), turns);
  if(linear < 0 || progressive < 0)
    return 1;
  if(!(progressive < linear))
  {
    std::cerr << "the progressive method did not lower the linear map's stretch\n";
    return 1;
  }
  return 0;
}
