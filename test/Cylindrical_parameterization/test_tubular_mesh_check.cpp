// Tests of the input contract: every broken input gets its specific defect and code,
// valid tubes pass, and the paper's repair makes a repairable tube valid.
#include "broken_inputs.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <functional>
#include <string>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace TS = CGAL::Surface_mesh_parameterization::test_surfaces;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

// The verdict on a soup written to an OFF file and read back as a user's file would be.
SMP::Tube_check_result verdict_from_file(const TS::Polygon_soup& soup, const std::string& name)
{
  const std::string path = std::string("check_") + name + ".off";
  EXPECT_TRUE(TS::write_soup_off(path, soup));
  Mesh mesh;
  const auto reading = SMP::IO::read_tubular_mesh(path, mesh);
  std::remove(path.c_str());
  if(!reading.check.is_valid())
    EXPECT_EQ(num_vertices(mesh), 0u) << "a rejected file must leave the mesh empty";
  return reading.check;
}

// The verdict on a soup handed to the API: the soup check, then the mesh check.
SMP::Tube_check_result verdict_from_soup(const TS::Polygon_soup& soup)
{
  SMP::Tube_check_result r = SMP::check_tubular_polygon_soup(soup.points, soup.polygons);
  if(!r.is_valid())
    return r;
  Mesh mesh;
  std::vector<Kernel::Point_3> points;
  for(const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.polygons, mesh);
  return SMP::check_tubular_mesh(mesh);
}

struct Broken_case
{
  const char* name;
  std::function<TS::Polygon_soup()> make;
  SMP::Error_code code;
  SMP::Tube_defect defect;
};

} // namespace

TEST(TubularMeshCheck, EveryGeneratedTubeIsValid)
{
  for(SMP::Tube_shape shape : SMP::all_tube_shapes)
  {
    Mesh mesh;
    SMP::make_tube(shape, 2000, mesh);
    const SMP::Tube_check_result r = SMP::check_tubular_mesh(mesh);
    EXPECT_TRUE(r.is_valid()) << SMP::tube_shape_name(shape) << ": " << r.message;
    EXPECT_EQ(r.number_of_boundaries, 2u);
    EXPECT_EQ(r.number_of_components, 1u);
    EXPECT_EQ(r.euler_characteristic, 0);
  }
}

TEST(TubularMeshCheck, EveryBrokenInputGetsItsSpecificError)
{
  const Broken_case cases[] = {
    {"disk", TS::make_broken_disk, SMP::ERROR_NOT_A_TUBE, SMP::Tube_defect::Wrong_boundary_count},
    {"sphere", TS::make_broken_sphere, SMP::ERROR_NOT_A_TUBE, SMP::Tube_defect::Wrong_boundary_count},
    {"torus", TS::make_broken_torus, SMP::ERROR_NOT_A_TUBE, SMP::Tube_defect::Wrong_boundary_count},
    {"three_boundaries", TS::make_broken_three_boundaries, SMP::ERROR_NOT_A_TUBE, SMP::Tube_defect::Wrong_boundary_count},
    {"two_components", TS::make_broken_two_components, SMP::ERROR_NOT_A_TUBE, SMP::Tube_defect::Multiple_components},
    {"nonmanifold_vertex", TS::make_broken_nonmanifold_vertex, SMP::ERROR_NOT_A_TUBE, SMP::Tube_defect::Non_manifold_vertex},
    {"nonmanifold_edge", TS::make_broken_nonmanifold_edge, SMP::ERROR_NOT_A_TUBE, SMP::Tube_defect::Non_manifold_edge},
    {"quad_face", TS::make_broken_quad_face, SMP::ERROR_NON_TRIANGULAR_MESH, SMP::Tube_defect::Not_triangle_mesh},
    {"nan_point", TS::make_broken_nan_point, SMP::ERROR_DEGENERATE_INPUT, SMP::Tube_defect::Non_finite_point},
    {"degenerate_face", TS::make_broken_degenerate_face, SMP::ERROR_DEGENERATE_INPUT, SMP::Tube_defect::Degenerate_face},
    {"genus_one", TS::make_broken_genus_one, SMP::ERROR_NOT_A_TUBE, SMP::Tube_defect::Not_genus_zero},
  };
  for(const Broken_case& c : cases)
  {
    const SMP::Tube_check_result r = verdict_from_soup(c.make());
    EXPECT_EQ(r.code, c.code) << c.name << ": " << r.message;
    EXPECT_EQ(r.defect, c.defect) << c.name << ": " << r.message;
    EXPECT_FALSE(r.message.empty());
    // From a file the same verdict, except NaN, which CGAL's readers refuse to parse.
    const SMP::Tube_check_result from_file = verdict_from_file(c.make(), c.name);
    if(c.defect == SMP::Tube_defect::Non_finite_point)
      EXPECT_FALSE(from_file.is_valid());
    else
      EXPECT_EQ(from_file.defect, c.defect) << c.name << " from a file: " << from_file.message;
  }
}

TEST(TubularMeshCheck, MessagesSayHowManyBoundariesWereFound)
{
  const SMP::Tube_check_result r = verdict_from_file(TS::make_broken_three_boundaries(), "three");
  EXPECT_EQ(r.number_of_boundaries, 3u);
  EXPECT_NE(r.message.find("3 boundary loops"), std::string::npos) << r.message;
}

TEST(TubularMeshCheck, BoundaryOfTwoVerticesIsTooShort)
{
  Mesh mesh;
  TS::make_broken_two_vertex_boundary(mesh);
  const SMP::Tube_check_result r = SMP::check_tubular_mesh(mesh);
  EXPECT_EQ(r.code, SMP::ERROR_BORDER_TOO_SHORT) << r.message;
  EXPECT_EQ(r.defect, SMP::Tube_defect::Boundary_too_short);
}

TEST(TubularMeshCheck, EmptyAndUnreadableFiles)
{
  Mesh mesh;
  EXPECT_EQ(SMP::IO::read_tubular_mesh("no_such_file.off", mesh).check.code, SMP::ERROR_EMPTY_MESH);
  EXPECT_EQ(SMP::check_tubular_mesh(Mesh()).code, SMP::ERROR_EMPTY_MESH);
  {
    std::FILE* f = std::fopen("empty.off", "w");
    std::fclose(f);
  }
  EXPECT_FALSE(SMP::IO::read_tubular_mesh("empty.off", mesh).check.is_valid());
  std::remove("empty.off");
}

TEST(TubularMeshCheck, DuplicateFacesAreReported)
{
  TS::Polygon_soup soup = TS::make_broken_disk();
  soup.polygons.push_back(soup.polygons.front());
  const SMP::Tube_check_result r = SMP::check_tubular_polygon_soup(soup.points, soup.polygons);
  EXPECT_EQ(r.defect, SMP::Tube_defect::Duplicate_face);
}

TEST(TubularMeshCheck, RepairSplitsEdgesJoiningOneBoundary)
{
  const TS::Polygon_soup soup = TS::make_repairable_boundary_ear();
  ASSERT_TRUE(TS::write_soup_off("ear.off", soup));
  Mesh mesh;
  const auto unrepaired = SMP::IO::read_tubular_mesh("ear.off", mesh, /*repair*/ false);
  EXPECT_EQ(unrepaired.check.code, SMP::ERROR_EDGE_JOINS_ONE_BOUNDARY);
  EXPECT_TRUE(unrepaired.check.is_repairable());

  const auto repaired = SMP::IO::read_tubular_mesh("ear.off", mesh);
  std::remove("ear.off");
  EXPECT_TRUE(repaired.check.is_valid()) << repaired.check.message;
  EXPECT_GT(repaired.repaired_edges, 0u);
  EXPECT_EQ(num_vertices(mesh), soup.points.size() + repaired.repaired_edges);
  // the original vertices keep their indices and positions; new ones come after
  std::size_t i = 0;
  for(auto v : vertices(mesh))
  {
    if(i < soup.points.size())
      EXPECT_EQ(mesh.point(v).x(), soup.points[i][0]);
    ++i;
  }
}

// The OFF reader parses numbers with std::from_chars, and what that does not take whole
// (a leading '+', hexadecimal floats) with strtod: every spelling gives the same point.
TEST(TubularMeshCheck, OffNumbersInEverySpellingReadExactly)
{
  Mesh tube;
  SMP::make_tube(SMP::Tube_shape::Straight, 200, tube);
  const std::string path = "check_number_spellings.off";
  {
    std::ofstream out(path);
    out << "OFF\n" << num_vertices(tube) << ' ' << num_faces(tube) << " 0\n";
    int k = 0;
    for(auto v : vertices(tube))
    {
      const Kernel::Point_3& p = tube.point(v);
      char hex[64];
      std::snprintf(hex, sizeof hex, "%a", p.x());
      // rotate spellings: shortest round trip, '+' sign, hexadecimal, exponent form
      if(k % 3 == 0)
        out << hex;
      else
        out << (p.x() >= 0 ? "+" : "") << std::setprecision(17) << p.x();
      out << ' ' << std::setprecision(17) << std::scientific << p.y() << std::defaultfloat << ' '
          << std::setprecision(17) << p.z() << '\n';
      ++k;
    }
    for(auto f : faces(tube))
    {
      out << 3;
      for(auto v : CGAL::vertices_around_face(halfedge(f, tube), tube))
        out << ' ' << v.idx();
      out << '\n';
    }
  }
  Mesh mesh;
  const auto reading = SMP::IO::read_tubular_mesh(path, mesh);
  std::remove(path.c_str());
  ASSERT_TRUE(reading.check.is_valid()) << reading.check.message;
  ASSERT_EQ(num_vertices(mesh), num_vertices(tube));
  auto original = vertices(tube).begin();
  for(auto v : vertices(mesh))
    EXPECT_EQ(mesh.point(v), tube.point(*original++));
}

// The boundary mapped to v = 0 is the one holding the first border vertex, wherever it
// is in the vertex order: here the first vertex of the mesh is an interior one.
TEST(TubularMeshCheck, FirstBoundaryHalfedgeIsOnTheFirstBorderVertex)
{
  Mesh tube;
  SMP::make_tube(SMP::Tube_shape::Straight, 400, tube);
  std::vector<Kernel::Point_3> points;
  for(auto v : vertices(tube))
    points.push_back(tube.point(v));
  std::vector<std::vector<std::size_t>> polygons;
  for(auto f : faces(tube))
  {
    polygons.emplace_back();
    for(auto v : CGAL::vertices_around_face(halfedge(f, tube), tube))
      polygons.back().push_back(v.idx());
  }
  // move an interior vertex to the front, and a vertex of the far boundary right after it
  std::size_t interior = 0, far_border = 0;
  for(auto v : vertices(tube))
  {
    if(!interior && !CGAL::is_border(v, tube))
      interior = v.idx();
    if(CGAL::is_border(v, tube) && tube.point(v).z() > 0.5 * tube.point(*vertices(tube).begin()).z() + 1e-9)
      far_border = v.idx();
  }
  ASSERT_NE(interior, 0u);
  ASSERT_NE(far_border, 0u);
  std::vector<std::size_t> order(points.size()); // new index -> old index
  for(std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::swap(order[0], order[interior]);
  std::swap(order[1], order[far_border == 1 ? interior : far_border]);
  std::vector<std::size_t> new_index(order.size());
  std::vector<Kernel::Point_3> reordered(points.size());
  for(std::size_t i = 0; i < order.size(); ++i)
    new_index[order[i]] = i, reordered[i] = points[order[i]];
  for(auto& polygon : polygons)
    for(auto& index : polygon)
      index = new_index[index];
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(reordered, polygons, mesh);
  ASSERT_FALSE(CGAL::is_border(*vertices(mesh).begin(), mesh));

  const auto h = SMP::first_boundary_halfedge(mesh);
  ASSERT_NE(h, Mesh::null_halfedge());
  EXPECT_TRUE(CGAL::is_border(h, mesh));
  EXPECT_EQ(target(h, mesh).idx(), 1u) << "the first border vertex is the second vertex";
  EXPECT_EQ(SMP::first_boundary_halfedge(Mesh()), Mesh::null_halfedge());
}
