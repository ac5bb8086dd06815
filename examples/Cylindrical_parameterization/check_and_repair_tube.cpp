// Input checks: why a mesh is not a tube, and the paper's repair of the one defect that
// can be repaired (an interior edge joining two vertices of one boundary). The program
// fails (exit status 1) unless each verdict is the one it shows.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include <array>
#include <iostream>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main()
{
  // A disk is not a tube: the check says how many boundaries it found.
  Mesh disk;
  CGAL::make_grid(3, 3, disk, true);
  const SMP::Tube_check_result grid = SMP::check_tubular_mesh(disk);
  std::cout << "grid: " << grid.message << "\n";
  if(grid.defect != SMP::Tube_defect::Wrong_boundary_count || grid.code != SMP::ERROR_NOT_A_TUBE)
    return 1;

  // An ear: a triangle hung below the first boundary, all three of its vertices on that
  // boundary; its edge between vertices 0 and 1 now joins two vertices of one boundary.
  Mesh tube;
  SMP::make_straight_tube(tube, 1.0, 4.0, 16, 8);
  const Mesh::Vertex_index v0(0), v1(1);
  const Kernel::Point_3 below = CGAL::midpoint(tube.point(v0), tube.point(v1)) + Kernel::Vector_3(0, 0, -0.2);
  CGAL::Euler::add_face(std::array<Mesh::Vertex_index, 3>{v1, v0, tube.add_vertex(below)}, tube);
  const SMP::Tube_check_result before = SMP::check_tubular_mesh(tube);
  std::cout << "tube with an ear: " << before.message << "\n";
  if(!before.is_repairable() || before.code != SMP::ERROR_EDGE_JOINS_ONE_BOUNDARY)
    return 1;
  const std::size_t split = SMP::repair_tubular_mesh(tube);
  std::cout << "repaired by splitting " << split << " edges: " << SMP::check_tubular_mesh(tube).message << "\n";
  return split >= 1 && SMP::check_tubular_mesh(tube).is_valid() ? 0 : 1;
}
