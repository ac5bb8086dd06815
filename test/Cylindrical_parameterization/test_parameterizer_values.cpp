// Tests of what every parameterizer promises as a value: one object maps meshes of any
// sizes in any order, each run writes a turns map of its own, copies share what was
// published, the report and the turns are defined before any run, and the vertex point
// map of the named parameters is what every method reads. Also: the package's error
// codes stay out of CGAL's list.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cut_and_glue_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

Mesh tube(SMP::Tube_shape shape, int faces)
{
  Mesh mesh;
  SMP::make_tube(shape, faces, mesh);
  return mesh;
}

// Maps through CGAL's entry point (which copies the parameterizer) and checks the map
// with the turns and height that the original object reports.
template <class Parameterizer, class NamedParameters = SMP::parameters::Default_named_parameters>
void expect_maps(Mesh& mesh, Parameterizer& parameterizer, const std::string& what,
                 const NamedParameters& np = SMP::parameters::default_values())
{
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv_values").first;
  const auto border = SMP::first_boundary_halfedge(mesh);
  ASSERT_EQ(SMP::parameterize(mesh, parameterizer, border, uv), SMP::OK) << what << ": " << parameterizer.report().message;
  const SMP::Cylindrical_parameterization_report report = parameterizer.report();
  EXPECT_TRUE(report.is_valid()) << what;
  EXPECT_EQ(report.number_of_faces, num_faces(mesh)) << what;
  const auto check = SMP::check_cylindrical_parameterization(mesh, border, uv, parameterizer.turns_map(), report.height, np);
  EXPECT_TRUE(check.is_valid()) << what << ": " << check.message;
  mesh.remove_property_map(uv);
}

TEST(ParameterizerValues, ReportAndTurnsAreDefinedBeforeAnyRun)
{
  const SMP::Cylindrical_parameterizer_3<Mesh> progressive;
  EXPECT_EQ(progressive.report().code, SMP::ERROR_EMPTY_MESH);
  EXPECT_EQ(progressive.report().message, "not run yet");
  EXPECT_TRUE(progressive.turns_map().is_empty());
  const Mesh mesh = tube(SMP::Tube_shape::Straight, 200);
  for(auto h : halfedges(mesh))
    EXPECT_EQ(get(progressive.turns_map(), h), 0);
}

TEST(ParameterizerValues, OneObjectMapsMeshesOfAnySizeInAnyOrder)
{
  Mesh small = tube(SMP::Tube_shape::Spring, 600), large = tube(SMP::Tube_shape::Spring, 19000);
  SMP::Cylindrical_parameterizer_3<Mesh> progressive;
  SMP::Harmonic_cylindrical_parameterizer_3<Mesh> harmonic;
  for(Mesh* mesh : {&small, &large, &small})
  {
    expect_maps(*mesh, progressive, "progressive, " + std::to_string(num_faces(*mesh)) + " faces");
    expect_maps(*mesh, harmonic, "harmonic, " + std::to_string(num_faces(*mesh)) + " faces");
  }
}

TEST(ParameterizerValues, AnEarlierTurnsMapOutlivesLaterRunsAndItsMesh)
{
  auto small = std::make_unique<Mesh>(tube(SMP::Tube_shape::Bent, 800));
  SMP::Harmonic_cylindrical_parameterizer_3<Mesh> harmonic;
  auto uv = small->add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  const auto border = SMP::first_boundary_halfedge(*small);
  ASSERT_EQ(SMP::parameterize(*small, harmonic, border, uv), SMP::OK);
  const auto first_turns = harmonic.turns_map();
  std::vector<int> values;
  for(auto h : halfedges(*small))
    values.push_back(get(first_turns, h));
  std::vector<Mesh::Halfedge_index> handles(halfedges(*small).begin(), halfedges(*small).end());
  small.reset(); // the map does not depend on its mesh
  Mesh large = tube(SMP::Tube_shape::Bent, 12000);
  expect_maps(large, harmonic, "after the first mesh is gone");
  for(std::size_t i = 0; i < handles.size(); ++i)
    ASSERT_EQ(get(first_turns, handles[i]), values[i]) << "halfedge " << i;
}

TEST(ParameterizerValues, AFailedRunReportsButKeepsTheLastMap)
{
  Mesh good = tube(SMP::Tube_shape::Straight, 400);
  SMP::Cylindrical_parameterizer_3<Mesh> progressive(SMP::parameters::cylinder_height(4.0));
  expect_maps(good, progressive, "first run");
  const auto turns = progressive.turns_map();
  Mesh disk;
  CGAL::make_grid(4, 4, disk, true);
  auto uv = disk.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  const auto border = *halfedges(disk).first;
  EXPECT_EQ(SMP::parameterize(disk, progressive, is_border(border, disk) ? border : opposite(border, disk), uv),
            SMP::ERROR_NOT_A_TUBE);
  EXPECT_EQ(progressive.report().code, SMP::ERROR_NOT_A_TUBE);
  for(auto h : halfedges(good))
    EXPECT_EQ(get(progressive.turns_map(), h), get(turns, h));
}

// The mesh's own points are all at the origin: a method that ignored the vertex point
// map would find 18811 zero-area faces.
TEST(ParameterizerValues, EveryMethodReadsTheVertexPointMapInEitherChainOrder)
{
  Mesh mesh = tube(SMP::Tube_shape::Knot, 3000);
  auto scaled = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:scaled").first;
  for(auto v : vertices(mesh))
  {
    const Kernel::Point_3& p = mesh.point(v);
    put(scaled, v, Kernel::Point_3(2 * p.x(), 2 * p.y(), 2 * p.z()));
    mesh.point(v) = CGAL::ORIGIN;
  }
  const auto checker_np = CGAL::parameters::vertex_point_map(scaled);
  const auto first = SMP::parameters::vertex_point_map(scaled).cylinder_height(5.0);
  const auto last = SMP::parameters::cylinder_height(5.0).vertex_point_map(scaled);
  SMP::Cylindrical_parameterizer_3<Mesh> progressive_first(first), progressive_last(last);
  SMP::Harmonic_cylindrical_parameterizer_3<Mesh> harmonic_first(first), harmonic_last(last);
  SMP::Cut_and_glue_cylindrical_parameterizer_3<Mesh> glue_first(SMP::Cut_and_glue_planar_method::Mean_value_coordinates, first);
  expect_maps(mesh, progressive_first, "progressive, vertex_point_map first", checker_np);
  expect_maps(mesh, progressive_last, "progressive, vertex_point_map last", checker_np);
  expect_maps(mesh, harmonic_first, "harmonic, vertex_point_map first", checker_np);
  expect_maps(mesh, harmonic_last, "harmonic, vertex_point_map last", checker_np);
  expect_maps(mesh, glue_first, "cut and glue, vertex_point_map first", checker_np);
  EXPECT_EQ(progressive_first.report().height, 5.0);
  EXPECT_EQ(harmonic_last.report().height, 5.0);

  // Without the map the same mesh is refused as degenerate: the map is what was read.
  SMP::Harmonic_cylindrical_parameterizer_3<Mesh> plain(SMP::parameters::cylinder_height(5.0));
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  EXPECT_EQ(SMP::parameterize(mesh, plain, SMP::first_boundary_halfedge(mesh), uv), SMP::ERROR_DEGENERATE_INPUT);
}

TEST(ParameterizerValues, ChainedPackReadsBackEveryValue)
{
  const auto np = SMP::parameters::vertex_point_map(7).cylinder_height(5.0).refresh_factor(2.0).max_final_sweeps(3);
  using CGAL::parameters::get_parameter;
  EXPECT_EQ(get_parameter(np, CGAL::internal_np::vertex_point), 7);
  EXPECT_EQ(get_parameter(np, SMP::internal_np::cylinder_height), 5.0);
  EXPECT_EQ(get_parameter(np, SMP::internal_np::refresh_factor), 2.0);
  EXPECT_EQ(get_parameter(np, SMP::internal_np::max_final_sweeps), 3);
}

TEST(ParameterizerValues, PackageErrorCodesAreUnknownToCGAL)
{
  for(SMP::Error_code code : {SMP::ERROR_NOT_A_TUBE, SMP::ERROR_DEGENERATE_INPUT, SMP::ERROR_CANCELLED,
                              SMP::ERROR_EDGE_JOINS_ONE_BOUNDARY, SMP::ERROR_OUT_OF_MEMORY})
  {
    EXPECT_GT(code, SMP::ERROR_WRONG_PARAMETER);
    EXPECT_STREQ(SMP::get_error_message(code), "Unknown error") << "CGAL's list now reaches code " << code;
    EXPECT_STRNE(SMP::cylindrical_error_message(code), "Unknown error") << code;
  }
}

} // namespace
