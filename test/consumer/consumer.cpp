// What a user of the installed package does first: map tubes of several sizes with one
// parameterizer object, in both orders, pass the points through a property map, use a
// Polyhedron_3, and map from two threads. Each map must be accepted by the checker with
// the turns that the object itself returns. Exit status 0 when all of it works.
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;

namespace {

int failures = 0;

void expect(bool condition, const std::string& what)
{
  if(!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

Mesh spring(int faces)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Spring, faces, mesh);
  return mesh;
}

// Maps `mesh` with `parameterizer` and checks the result with the turns the object
// returns (and the given vertex points, if any).
template <class TriangleMesh, class Parameterizer, class NamedParameters = SMP::parameters::Default_named_parameters>
bool map_and_check(TriangleMesh& mesh, Parameterizer& parameterizer, const std::string& what,
                   const NamedParameters& np = SMP::parameters::default_values())
{
  using GT = boost::graph_traits<TriangleMesh>;
  auto uv = get(CGAL::dynamic_vertex_property_t<Kernel::Point_2>(), mesh);
  const typename GT::halfedge_descriptor border = SMP::first_boundary_halfedge(mesh);
  const SMP::Error_code code = SMP::parameterize(mesh, parameterizer, border, uv);
  expect(code == SMP::OK, what + ": " + parameterizer.report().message);
  if(code != SMP::OK)
    return false;
  const SMP::Cylindrical_map_check check = SMP::check_cylindrical_parameterization(
    mesh, border, uv, parameterizer.turns_map(), parameterizer.report().height, np);
  expect(check.is_valid(), what + ": checker: " + check.message);
  expect(parameterizer.report().number_of_faces == num_faces(mesh), what + ": the report is of this mesh");
  return check.is_valid();
}

void one_object_many_meshes()
{
  Mesh small = spring(600), large = spring(19000);
  SMP::Cylindrical_parameterizer_3<Mesh> parameterizer;
  expect(parameterizer.report().code == SMP::ERROR_EMPTY_MESH, "report before any run");
  expect(get(parameterizer.turns_map(), *halfedges(small).first) == 0, "turns before any run");
  map_and_check(small, parameterizer, "small then large: small");
  const auto small_turns = parameterizer.turns_map();
  map_and_check(large, parameterizer, "small then large: large");
  map_and_check(small, parameterizer, "large then small: small");
  // The first run's map is its own: the later runs did not write into it.
  auto uv = get(CGAL::dynamic_vertex_property_t<Kernel::Point_2>(), small);
  SMP::Cylindrical_parameterizer_3<Mesh> again;
  SMP::parameterize(small, again, SMP::first_boundary_halfedge(small), uv);
  bool same = true;
  for(auto h : halfedges(small))
    same = same && get(small_turns, h) == get(again.turns_map(), h);
  expect(same, "a turns map returned earlier keeps its values");
}

void vertex_point_maps()
{
  // The mesh's own points are all at the origin; the real points are in a property map.
  Mesh mesh = spring(2000);
  auto scaled = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:scaled").first;
  for(auto v : vertices(mesh))
  {
    const Kernel::Point_3& p = mesh.point(v);
    put(scaled, v, Kernel::Point_3(3 * p.x(), 3 * p.y(), 3 * p.z()));
    mesh.point(v) = CGAL::ORIGIN;
  }
  SMP::Cylindrical_parameterizer_3<Mesh> first(SMP::parameters::vertex_point_map(scaled).cylinder_height(5.0));
  map_and_check(mesh, first, "vertex_point_map first in the chain", CGAL::parameters::vertex_point_map(scaled));
  SMP::Harmonic_cylindrical_parameterizer_3<Mesh> last(SMP::parameters::cylinder_height(5.0).vertex_point_map(scaled));
  map_and_check(mesh, last, "vertex_point_map last in the chain", CGAL::parameters::vertex_point_map(scaled));
  expect(first.report().height == 5.0 && last.report().height == 5.0, "the height of the chain");
}

void polyhedron()
{
  Polyhedron mesh;
  SMP::make_tube(SMP::Tube_shape::Bent, 3000, mesh);
  SMP::Cylindrical_parameterizer_3<Polyhedron> progressive(SMP::parameters::automatic_cylinder_height(true));
  map_and_check(mesh, progressive, "Polyhedron_3, progressive");
  SMP::Harmonic_cylindrical_parameterizer_3<Polyhedron> harmonic;
  map_and_check(mesh, harmonic, "Polyhedron_3, harmonic");
}

void two_threads()
{
  Mesh a = spring(8000), b = spring(12000);
  bool ok_a = false, ok_b = false;
  std::thread ta([&] {
    SMP::Cylindrical_parameterizer_3<Mesh> p;
    ok_a = map_and_check(a, p, "thread a");
  });
  std::thread tb([&] {
    SMP::Cylindrical_parameterizer_3<Mesh> p(SMP::parameters::automatic_cylinder_height(true));
    ok_b = map_and_check(b, p, "thread b");
  });
  ta.join();
  tb.join();
  expect(ok_a && ok_b, "two parameterizers in two threads");
}

} // namespace

int main()
{
  one_object_many_meshes();
  vertex_point_maps();
  polyhedron();
  two_threads();
  if(failures == 0)
    std::cout << "consumer: every map valid\n";
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
