// Tests of the cut-and-glue baseline: the cut joins the two boundaries through the
// interior; the planar stage is the rectangle, the cut's two sides on u = 0 and u = 1 at
// bit-identical heights and the boundaries exactly on v = 0 and v = h; the glued map
// has no flip, ARAP's too on these tubes, and passes the checker; the optimized map has no flips and no more
// energy than the glued one; the parameterizer class returns that map, which the
// independent oracle accepts.
#include "independent_map_oracle.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cut_and_glue_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace CI = CGAL::Surface_mesh_parameterization::internal::Cylindrical;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;
using Glue = SMP::Cut_and_glue_cylindrical_parameterizer_3<Mesh, Turns_map>;
using Method = SMP::Cut_and_glue_planar_method;

namespace {

const Method both_methods[] = {Method::Mean_value_coordinates, Method::ARAP};

std::string name(SMP::Tube_shape shape, Method method)
{
  return std::string(SMP::tube_shape_name(shape)) + "/" + SMP::cut_and_glue_planar_method_name(method);
}

// Boundary label of every vertex, as the stages see it (first boundary of the generators).
std::vector<int> labels(const Mesh& mesh)
{
  CI::Tube_mesh_view<Mesh> view(mesh, get(CGAL::vertex_point, mesh));
  view.label_boundaries(SMP::first_boundary_halfedge(mesh));
  return std::vector<int>(view.mesh().boundary.begin(), view.mesh().boundary.end());
}

} // namespace

TEST(CutAndGlue, TheCutJoinsTheBoundariesThroughTheInterior)
{
  for(SMP::Tube_shape shape : {SMP::Tube_shape::Straight, SMP::Tube_shape::Knot, SMP::Tube_shape::Head})
  {
    Mesh mesh;
    SMP::make_tube(shape, 1500, mesh);
    const std::vector<int> label = labels(mesh);
    const SMP::Cut_and_glue_stages s = SMP::cut_and_glue_cylindrical_stages(
      mesh, SMP::first_boundary_halfedge(mesh), Method::Mean_value_coordinates, SMP::parameters::cylinder_height(2.0));
    ASSERT_GE(s.cut.size(), 2u) << SMP::tube_shape_name(shape);
    EXPECT_EQ(label[s.cut.front()], CI::FIRST_BOUNDARY);
    EXPECT_EQ(label[s.cut.back()], CI::SECOND_BOUNDARY);
    for(std::size_t k = 1; k + 1 < s.cut.size(); ++k)
      EXPECT_EQ(label[s.cut[k]], CI::INTERIOR) << SMP::tube_shape_name(shape) << ": cut vertex " << k;
    std::set<int> distinct(s.cut.begin(), s.cut.end());
    EXPECT_EQ(distinct.size(), s.cut.size()) << "the cut is a simple path";
    for(std::size_t k = 1; k < s.cut.size(); ++k)
      EXPECT_TRUE(CGAL::edge(Mesh::Vertex_index(s.cut[k - 1]), Mesh::Vertex_index(s.cut[k]), mesh).second);
  }
  // The straight tube's shortest cut runs along it: its length 4, or up to 1/cos 30°
  // times that as it zigzags along the staggered rings of the generator.
  Mesh straight;
  SMP::make_tube(SMP::Tube_shape::Straight, 1500, straight);
  const SMP::Cut_and_glue_stages s = SMP::cut_and_glue_cylindrical_stages(
    straight, SMP::first_boundary_halfedge(straight), Method::Mean_value_coordinates);
  EXPECT_GT(s.cut_length, 4.0 - 1e-9);
  EXPECT_LT(s.cut_length, 4.0 / std::cos(3.14159265358979323846 / 6) * 1.01);
}

TEST(CutAndGlue, PlanarStageIsTheRectangleWithMatchingSides)
{
  const double h = 2.5;
  for(SMP::Tube_shape shape : {SMP::Tube_shape::Straight, SMP::Tube_shape::Bent, SMP::Tube_shape::Knot})
    for(Method method : both_methods)
    {
      Mesh mesh;
      SMP::make_tube(shape, 1500, mesh);
      const std::vector<int> label = labels(mesh);
      const SMP::Cut_and_glue_stages s = SMP::cut_and_glue_cylindrical_stages(
        mesh, SMP::first_boundary_halfedge(mesh), method, SMP::parameters::cylinder_height(h));
      ASSERT_TRUE(s.planar.produced_map()) << name(shape, method) << ": " << s.planar.message;
      // valid with both methods on these tubes (measured for ARAP, Floater's theorem for MVC)
      EXPECT_TRUE(s.planar.check.valid) << name(shape, method) << ": " << s.planar.check.message;
      ASSERT_EQ(s.planar_corner_uv.size(), 3 * num_faces(mesh));
      std::set<int> on_cut(s.cut.begin(), s.cut.end());
      std::map<int, std::set<double>> cut_heights, cut_sides;
      const CI::Tube_mesh_view<Mesh> view(mesh, get(CGAL::vertex_point, mesh));
      const CI::Tube_mesh& tube = view.mesh();
      for(int f = 0; f < tube.number_of_faces(); ++f)
        for(int i = 0; i < 3; ++i)
        {
          const int vertex = tube.faces[f][i];
          const std::array<double, 2>& uv = s.planar_corner_uv[3 * f + i];
          // a valid planar map stays in the rectangle
          EXPECT_TRUE(uv[0] >= 0.0 && uv[0] <= 1.0 && uv[1] >= 0.0 && uv[1] <= h)
            << name(shape, method) << ": corner outside the rectangle";
          if(label[vertex] == CI::FIRST_BOUNDARY)
            EXPECT_EQ(uv[1], 0.0) << name(shape, method) << ": first boundary vertex " << vertex;
          if(label[vertex] == CI::SECOND_BOUNDARY)
            EXPECT_EQ(uv[1], h) << name(shape, method) << ": second boundary vertex " << vertex;
          if(on_cut.count(vertex))
          {
            EXPECT_TRUE(uv[0] == 0.0 || uv[0] == 1.0) << name(shape, method) << ": cut vertex at u = " << uv[0];
            cut_heights[vertex].insert(uv[1]);
            cut_sides[vertex].insert(uv[0]);
          }
          else
          {
            EXPECT_GT(uv[0], 0.0) << name(shape, method) << ": vertex " << vertex << " off the cut on u = 0";
            EXPECT_LT(uv[0], 1.0) << name(shape, method) << ": vertex " << vertex << " off the cut on u = 1";
          }
        }
      ASSERT_EQ(cut_heights.size(), s.cut.size());
      for(const auto& c : cut_heights)
      {
        EXPECT_EQ(c.second.size(), 1u) << name(shape, method) << ": cut vertex " << c.first
                                       << " has different heights on the two sides";
        EXPECT_EQ(cut_sides[c.first].size(), 2u) << name(shape, method) << ": cut vertex " << c.first
                                                 << " is not on both sides";
      }
      // heights grow along the cut, from 0 to h
      double previous = -1;
      for(int vertex : s.cut)
      {
        const double v = *cut_heights[vertex].begin();
        EXPECT_GT(v, previous);
        previous = v;
      }
      EXPECT_EQ(*cut_heights[s.cut.front()].begin(), 0.0);
      EXPECT_EQ(*cut_heights[s.cut.back()].begin(), h);
    }
}

TEST(CutAndGlue, GluedMapPassesTheCheckerWhenFlipFreeAndOptimizationImprovesIt)
{
  const double h = 3.0;
  for(SMP::Tube_shape shape : SMP::all_tube_shapes)
    for(Method method : both_methods)
    {
      Mesh mesh;
      SMP::make_tube(shape, 1500, mesh);
      const SMP::Cut_and_glue_stages s = SMP::cut_and_glue_cylindrical_stages(
        mesh, SMP::first_boundary_halfedge(mesh), method, SMP::parameters::cylinder_height(h));
      const std::string what = name(shape, method);
      ASSERT_TRUE(s.planar.produced_map()) << what << ": " << s.planar.message;
      // Mean value coordinates by Floater's theorem; ARAP as measured on every generated
      // tube at 1500 faces (where ARAP folds, on the dragon scan, test_cgal_scans.cpp pins
      // the error)
      EXPECT_EQ(s.planar.distortion.flipped_faces, 0u) << what;
      EXPECT_TRUE(s.planar.check.valid) << what << ": " << s.planar.check.message;
      ASSERT_TRUE(s.optimized.produced_map()) << what << ": " << s.optimized.message;
      EXPECT_TRUE(s.optimized.check.valid) << what << ": " << s.optimized.check.message;
      EXPECT_EQ(s.optimized.distortion.flipped_faces, 0u) << what;
      EXPECT_LE(s.optimized.distortion.symmetric_stretch, s.planar.distortion.symmetric_stretch) << what;
      EXPECT_LE(s.energy_after_global, s.energy_planar) << what;
      EXPECT_LE(s.energy_optimized, s.energy_after_global) << what;
      EXPECT_GE(s.optimization_sweeps, 1) << what;
    }
}

TEST(CutAndGlue, StraightTubeIsNearlyIsometricAtItsConformalHeight)
{
  // a cylinder of radius 1 and length 4 cut along a generator is a rectangle: h = 4
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Straight, 2000, mesh);
  const SMP::Cut_and_glue_stages s = SMP::cut_and_glue_cylindrical_stages(
    mesh, SMP::first_boundary_halfedge(mesh), Method::Mean_value_coordinates,
    SMP::parameters::automatic_cylinder_height(true));
  EXPECT_NEAR(s.height, 4.0, 0.05);
  ASSERT_TRUE(s.optimized.produced_map()) << s.optimized.message;
  EXPECT_LT(s.planar.distortion.symmetric_stretch, 1.01);
  EXPECT_LT(s.optimized.distortion.symmetric_stretch, 1.01);
}

TEST(CutAndGlue, ParameterizerReturnsTheOptimizedStage)
{
  for(Method method : both_methods)
  {
    Mesh mesh;
    SMP::make_tube(SMP::Tube_shape::Bent, 1500, mesh);
    UV_map uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv", Kernel::Point_2(-7, -7)).first;
    Turns_map turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
    const auto bhd = SMP::first_boundary_halfedge(mesh);
    Glue parameterizer(turns, method, SMP::parameters::cylinder_height(2.0));
    const SMP::Error_code code = SMP::parameterize(mesh, parameterizer, bhd, uv);
    const SMP::Cut_and_glue_stages s =
      SMP::cut_and_glue_cylindrical_stages(mesh, bhd, method, SMP::parameters::cylinder_height(2.0));
    // both methods map the bent tube (a failed run's untouched maps: RejectsWhatIsNotATube)
    ASSERT_EQ(code, SMP::OK) << parameterizer.report().message;
    ASSERT_TRUE(s.optimized.produced_map()) << s.optimized.message;
    EXPECT_TRUE(SMP::check_cylindrical_parameterization(mesh, bhd, uv, turns, 2.0).valid);
    const auto oracle = independent_oracle::check_map_independently(mesh, bhd, uv, turns, 2.0);
    EXPECT_TRUE(oracle.valid) << oracle.message;
    // the same computation: the class returns the optimized stage
    int index = 0;
    for(Mesh::Vertex_index v : vertices(mesh))
    {
      EXPECT_EQ(uv[v].x(), s.optimized.map.u[index]);
      EXPECT_EQ(uv[v].y(), s.optimized.map.v[index]);
      ++index;
    }
    EXPECT_LT(SMP::measure_cylindrical_distortion(mesh, uv, turns, 2.0).symmetric_stretch,
              s.planar.distortion.symmetric_stretch)
      << "the optimization lowers the planar map's stretch";
  }
}

TEST(CutAndGlue, RejectsWhatIsNotATube)
{
  Mesh disk;
  SMP::make_tube(SMP::Tube_shape::Straight, 600, disk);
  // close one boundary with a fan: a disk, one boundary only
  const auto bhd = SMP::first_boundary_halfedge(disk);
  std::vector<Mesh::Vertex_index> ring;
  for(auto h : CGAL::halfedges_around_face(bhd, disk))
    ring.push_back(target(h, disk));
  const Mesh::Vertex_index centre = disk.add_vertex(Kernel::Point_3(0, 0, -0.5));
  for(std::size_t k = 0; k < ring.size(); ++k)
    ASSERT_NE(disk.add_face(ring[k], ring[(k + 1) % ring.size()], centre), Mesh::null_face());
  Mesh::Halfedge_index border;
  for(auto h : halfedges(disk))
    if(is_border(h, disk))
      border = h;
  const SMP::Cut_and_glue_stages s =
    SMP::cut_and_glue_cylindrical_stages(disk, border, Method::Mean_value_coordinates);
  EXPECT_EQ(s.planar.code, SMP::ERROR_NOT_A_TUBE) << s.planar.message;
  EXPECT_FALSE(s.optimized.produced_map());

  Mesh tube;
  SMP::make_tube(SMP::Tube_shape::Straight, 600, tube);
  UV_map uv = tube.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv", Kernel::Point_2(-7, -7)).first;
  Turns_map turns = tube.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  Glue negative_height(turns, Method::Mean_value_coordinates, SMP::parameters::cylinder_height(-1.0));
  EXPECT_EQ(negative_height.parameterize(tube, SMP::first_boundary_halfedge(tube), uv), SMP::ERROR_WRONG_PARAMETER);
  EXPECT_EQ(uv[*vertices(tube).begin()], Kernel::Point_2(-7, -7));
}
