// The smallest complete use: read a tube (or make one), map it onto the cylinder with the
// progressive method and an automatic height, check the map, print its distortion.
//   simple_cylindrical_parameterization [mesh.off]
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <iostream>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(argc > 1)
  {
    const SMP::IO::Tubular_mesh_reading reading = SMP::IO::read_tubular_mesh(argv[1], mesh);
    if(!reading.check.is_valid())
    {
      std::cerr << "not a tube: " << reading.check.message << "\n";
      return 1;
    }
  }
  else
    SMP::make_tube(SMP::Tube_shape::Knot, 5000, mesh);

  // The boundary of this border halfedge goes to v = 0, the other one to v = h.
  Mesh::Halfedge_index border;
  for(Mesh::Halfedge_index h : halfedges(mesh))
    if(is_border(h, mesh)) { border = h; break; }

  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  SMP::Cylindrical_parameterizer_3<Mesh> parameterizer(SMP::parameters::automatic_cylinder_height(true));
  const SMP::Error_code code = SMP::parameterize(mesh, parameterizer, border, uv);
  if(code != SMP::OK)
  {
    std::cerr << SMP::cylindrical_error_message(code) << ": " << parameterizer.report().message << "\n";
    return 1;
  }
  const double h = parameterizer.report().height;
  const auto check = SMP::check_cylindrical_parameterization(mesh, border, uv, parameterizer.turns_map(), h);
  const auto d = SMP::measure_cylindrical_distortion(mesh, uv, parameterizer.turns_map(), h);
  std::cout << num_faces(mesh) << " faces on the cylinder of height " << h << ": "
            << (check.valid ? "valid" : check.message) << ", symmetric stretch " << d.symmetric_stretch
            << ", flipped faces " << d.flipped_faces << "\n";
  return check.valid ? 0 : 1;
}
