// Writes one of the package's analytic test tubes to a mesh file:
//   generate_tube SHAPE FACES OUTPUT   (SHAPE: straight, screwdriver, star_pipe, bent,
//   spring, knot, head, bow; OUTPUT: any format CGAL writes, by its extension)
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;

int main(int argc, char** argv)
{
  if(argc != 4)
  {
    std::cerr << "usage: generate_tube SHAPE FACES OUTPUT\nshapes:";
    for(SMP::Tube_shape s : SMP::all_tube_shapes)
      std::cerr << ' ' << SMP::tube_shape_name(s);
    std::cerr << "\n";
    return 2;
  }
  const std::string name = argv[1];
  const long faces = std::strtol(argv[2], nullptr, 10);
  for(SMP::Tube_shape s : SMP::all_tube_shapes)
  {
    if(name != SMP::tube_shape_name(s))
      continue;
    if(faces < 12 || faces > 50000000)
    {
      std::cerr << "generate_tube: FACES must be between 12 and 50000000\n";
      return 2;
    }
    Mesh mesh;
    SMP::make_tube(s, static_cast<int>(faces), mesh);
    if(!CGAL::IO::write_polygon_mesh(argv[3], mesh, CGAL::parameters::stream_precision(17)))
    {
      std::cerr << "generate_tube: cannot write '" << argv[3] << "'\n";
      return 1;
    }
    std::cout << "wrote " << argv[3] << ": " << num_faces(mesh) << " faces (" << name << ")\n";
    return 0;
  }
  std::cerr << "generate_tube: unknown shape '" << name << "'\n";
  return 2;
}
