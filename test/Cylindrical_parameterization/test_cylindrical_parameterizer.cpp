// Tests of the progressive method: a valid map after every vertex split and at the end
// on every generated tube, the analytic answer on the straight cylinder, exact boundary
// rows, determinism, hostile geometry, cancellation, and other mesh types.
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace gen = CGAL::Surface_mesh_parameterization::internal::Cylindrical::generators;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;
using Progressive = SMP::Cylindrical_parameterizer_3<Mesh, Turns_map>;

namespace {

constexpr double pi = 3.14159265358979323846;

struct Mapped
{
  SMP::Error_code code = SMP::OK;
  std::string message;
  double height = 0;
  UV_map uv;
  Turns_map turns;
};

// Maps `mesh` with the progressive method; maps are attached to the mesh.
template <class NamedParameters>
Mapped map_tube(Mesh& mesh, const NamedParameters& np)
{
  Mapped m;
  m.uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv", Kernel::Point_2(-7, -7)).first;
  m.turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  Progressive parameterizer(m.turns, np);
  m.code = parameterizer.parameterize(mesh, SMP::first_boundary_halfedge(mesh), m.uv);
  m.message = parameterizer.report().message;
  m.height = parameterizer.report().height;
  return m;
}

void expect_valid(const Mesh& mesh, const Mapped& m, const std::string& what)
{
  ASSERT_EQ(m.code, SMP::OK) << what << ": " << m.message;
  const auto check =
    SMP::check_cylindrical_parameterization(mesh, SMP::first_boundary_halfedge(mesh), m.uv, m.turns, m.height);
  EXPECT_TRUE(check.valid) << what << ": " << check.message;
  EXPECT_EQ(SMP::measure_cylindrical_distortion(mesh, m.uv, m.turns, m.height).flipped_faces, 0u) << what;
}

} // namespace

TEST(CylindricalParameterizer, ValidAfterEverySplitOnEveryTube)
{
  for(SMP::Tube_shape shape : SMP::all_tube_shapes)
    for(int faces : {400, 1600})
    {
      Mesh mesh;
      SMP::make_tube(shape, faces, mesh);
      const Mapped m = map_tube(mesh, SMP::parameters::automatic_cylinder_height(true).verify_each_split(true));
      expect_valid(mesh, m, std::string(SMP::tube_shape_name(shape)) + " " + std::to_string(faces));
    }
}

TEST(CylindricalParameterizer, StraightCylinderIsTheAnalyticMap)
{
  const double radius = 1.5, length = 6;
  Mesh mesh;
  SMP::make_straight_tube(mesh, radius, length, 48, 30);
  const Mapped m = map_tube(mesh, SMP::parameters::cylinder_height(length / radius));
  expect_valid(mesh, m, "straight");
  const auto d = SMP::measure_cylindrical_distortion(mesh, m.uv, m.turns, m.height);
  EXPECT_NEAR(d.symmetric_stretch, 1.0, 0.005);
  double offset = 0, worst_u = 0, worst_v = 0;
  bool first = true;
  for(auto v : vertices(mesh))
  {
    const auto& p = mesh.point(v);
    const double e = m.uv[v].x() - std::atan2(p.y(), p.x()) / (2 * pi);
    if(first)
      offset = e, first = false;
    const double du = e - offset;
    worst_u = std::max(worst_u, std::abs(du - std::round(du)));
    worst_v = std::max(worst_v, std::abs(m.uv[v].y() - p.z() / radius));
  }
  // The analytic map is the exact minimum of the discrete energy: the mesh's rotations
  // and its mirror through each vertex's meridian fix u = angle / 2 pi, and every band
  // between two rings being the same, Jensen's inequality spaces the rings evenly, v = z / R.
  // What is left is the optimizer's stop: the global Newton method stops once its decrement
  // falls below 1e-10 of the energy, a relative distance of sqrt(1e-10) = 1e-5 to the
  // minimum (quadratic convergence leaves it near 5e-9, measured).
  EXPECT_LT(worst_u, 1e-5) << "u differs from the analytic angle by more than 1e-5 of a turn";
  EXPECT_LT(worst_v, 1e-5 * length / radius);
}

TEST(CylindricalParameterizer, BoundaryRowsAreExact)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Screwdriver, 3000, mesh);
  const Mapped m = map_tube(mesh, SMP::parameters::cylinder_height(3.0));
  ASSERT_EQ(m.code, SMP::OK) << m.message;
  std::size_t on_first = 0, on_second = 0;
  const auto first = SMP::first_boundary_halfedge(mesh);
  std::set<Mesh::Vertex_index> first_loop;
  for(auto h : CGAL::halfedges_around_face(first, mesh))
    first_loop.insert(target(h, mesh));
  for(auto h : halfedges(mesh))
  {
    if(!is_border(h, mesh))
      continue;
    const auto v = target(h, mesh);
    if(first_loop.count(v))
    {
      EXPECT_EQ(m.uv[v].y(), 0.0);
      ++on_first;
    }
    else
    {
      EXPECT_EQ(m.uv[v].y(), 3.0);
      ++on_second;
    }
  }
  EXPECT_GT(on_first, 2u);
  EXPECT_GT(on_second, 2u);
}

TEST(CylindricalParameterizer, SameInputSameOutput)
{
  Mesh a, b;
  SMP::make_tube(SMP::Tube_shape::Knot, 2000, a);
  SMP::make_tube(SMP::Tube_shape::Knot, 2000, b);
  const Mapped ma = map_tube(a, SMP::parameters::cylinder_height(7.0));
  const Mapped mb = map_tube(b, SMP::parameters::cylinder_height(7.0));
  ASSERT_EQ(ma.code, SMP::OK);
  ASSERT_EQ(mb.code, SMP::OK);
  for(auto v : vertices(a))
    ASSERT_EQ(ma.uv[v], mb.uv[v]);
  for(auto h : halfedges(a))
    ASSERT_EQ(ma.turns[h], mb.turns[h]);
}

// The passes over all vertices run the vertices of one colour in parallel: the map must
// not depend on the number of threads, bit for bit (a tube large enough for the colour
// classes to be split between threads).
TEST(CylindricalParameterizer, SameMapForAnyNumberOfThreads)
{
  // at the optimal height, and at the conformal one, which is solved on a second thread
  // while the progressive mesh is built when there is one
  for(bool optimal : {true, false})
  {
    const auto np = [optimal](int threads) {
      return SMP::parameters::number_of_threads(threads).optimal_cylinder_height(optimal).automatic_cylinder_height(!optimal);
    };
    const std::string height = optimal ? "optimal height, " : "conformal height, ";
    Mesh one;
    SMP::make_tube(SMP::Tube_shape::Bent, 20000, one);
    const Mapped reference = map_tube(one, np(1));
    expect_valid(one, reference, height + "one thread");
    for(int threads : {2, 3, 0})
    {
      Mesh mesh;
      SMP::make_tube(SMP::Tube_shape::Bent, 20000, mesh);
      const Mapped m = map_tube(mesh, np(threads));
      ASSERT_EQ(m.code, SMP::OK) << height << threads << " threads: " << m.message;
      EXPECT_EQ(m.height, reference.height) << height << threads << " threads";
      for(auto v : vertices(mesh))
        ASSERT_EQ(m.uv[v], reference.uv[v]) << height << threads << " threads, vertex " << v;
      for(auto h : halfedges(mesh))
        ASSERT_EQ(m.turns[h], reference.turns[h]) << height << threads << " threads, halfedge " << h;
    }
  }
}

TEST(CylindricalParameterizer, HostileGeometry)
{
  {
    Mesh thin; // long thin triangles: 6 around, 300 along a short tube
    SMP::make_straight_tube(thin, 1, 2, 6, 300);
    expect_valid(thin, map_tube(thin, SMP::parameters::cylinder_height(2.0).verify_each_split(true)), "thin triangles");
  }
  {
    Mesh needle; // radius 1 : length 100, h = 100
    SMP::make_straight_tube(needle, 0.01, 1.0, 12, 0);
    expect_valid(needle, map_tube(needle, SMP::parameters::cylinder_height(100.0)), "1:100 tube");
  }
  {
    Mesh bulb; // both boundaries tiny compared with the middle
    gen::Tube_description d{gen::revolution_surface(
                              [](double, double t) { return 0.005 + std::sin(pi * t); },
                              [](double t) { return -std::cos(pi * t); }),
                            true, false};
    gen::make_tube_mesh(d, 24, 0, bulb);
    expect_valid(bulb, map_tube(bulb, SMP::parameters::automatic_cylinder_height(true)), "tiny boundaries");
    expect_valid(bulb, map_tube(bulb, SMP::parameters::cylinder_height(1.0)), "tiny boundaries, h = 1");
  }
  {
    Mesh three; // boundaries of exactly 3 vertices
    SMP::make_straight_tube(three, 1, 4, 3, 12);
    expect_valid(three, map_tube(three, SMP::parameters::cylinder_height(4.0).verify_each_split(true)), "3 around");
  }
}

TEST(CylindricalParameterizer, CancelStopsCleanly)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Spring, 3000, mesh);
  int calls = 0;
  const std::function<bool(double)> cancel_at_third_call = [&calls](double) { return ++calls < 3; };
  const Mapped m = map_tube(mesh, SMP::parameters::progress_callback(cancel_at_third_call));
  EXPECT_EQ(m.code, SMP::ERROR_CANCELLED);
  EXPECT_EQ(calls, 3);
  for(auto v : vertices(mesh))
    ASSERT_EQ(m.uv[v], Kernel::Point_2(-7, -7)) << "a cancelled run must not write the map";

  std::vector<double> fractions;
  const std::function<bool(double)> record = [&fractions](double f) { fractions.push_back(f); return true; };
  Mesh again;
  SMP::make_tube(SMP::Tube_shape::Spring, 3000, again);
  ASSERT_EQ(map_tube(again, SMP::parameters::progress_callback(record)).code, SMP::OK);
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_GE(fractions.front(), 0.0);
  EXPECT_LE(fractions.back(), 1.0);
}

TEST(CylindricalParameterizer, BadParametersAreRejected)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Straight, 500, mesh);
  EXPECT_EQ(map_tube(mesh, SMP::parameters::refresh_factor(1.0)).code, SMP::ERROR_WRONG_PARAMETER);
  Mesh other;
  SMP::make_tube(SMP::Tube_shape::Straight, 500, other);
  EXPECT_EQ(map_tube(other, SMP::parameters::cylinder_height(0.0)).code, SMP::ERROR_WRONG_PARAMETER);
  Mesh third;
  SMP::make_tube(SMP::Tube_shape::Straight, 500, third);
  const Mapped negative_threads = map_tube(third, SMP::parameters::number_of_threads(-1));
  EXPECT_EQ(negative_threads.code, SMP::ERROR_WRONG_PARAMETER);
  EXPECT_NE(negative_threads.message.find("threads"), std::string::npos) << negative_threads.message;
}

TEST(CylindricalParameterizer, WorksOnPolyhedronThroughCgalParameterize)
{
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  Polyhedron tube;
  SMP::make_tube(SMP::Tube_shape::Bent, 1500, tube);
  using Vertex = boost::graph_traits<Polyhedron>::vertex_descriptor;
  std::map<Vertex, Kernel::Point_2> uv_storage;
  boost::associative_property_map<std::map<Vertex, Kernel::Point_2>> uv(uv_storage);
  SMP::Cylindrical_parameterizer_3<Polyhedron> parameterizer(SMP::parameters::cylinder_height(4.0));
  const auto bhd = SMP::first_boundary_halfedge(tube);
  ASSERT_EQ(SMP::parameterize(tube, parameterizer, bhd, uv), SMP::OK) << parameterizer.report().message;
  EXPECT_TRUE(SMP::check_cylindrical_parameterization(tube, bhd, uv, parameterizer.turns_map(), 4.0).valid);
}
