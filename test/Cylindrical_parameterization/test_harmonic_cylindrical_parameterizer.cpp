// Tests of the linear cylindrical map, the checker and the measures: bijective results
// on every generated tube, the analytic answer on the straight cylinder, the conformal
// modulus, errors that leave the user's maps untouched, and a checker that catches
// broken maps.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <gtest/gtest.h>

#include <cmath>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;
using Harmonic = SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map>;

namespace {

constexpr double pi = 3.14159265358979323846;

struct Mapped_tube
{
  Mesh mesh;
  UV_map uv;
  Turns_map turns;
  // call after the mesh is built: generators clear the mesh and its property maps
  void attach_maps()
  {
    uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv", Kernel::Point_2(-7, -7)).first;
    turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  }
};

// Largest circular distance, over all vertices, between u and the analytic angle/2pi up
// to one rotation, and largest |v - z/R|.
std::pair<double, double> analytic_error(const Mapped_tube& t, double radius)
{
  double offset = 0, worst_u = 0, worst_v = 0;
  bool first = true;
  for(auto v : vertices(t.mesh))
  {
    const auto& p = t.mesh.point(v);
    const double angle = std::atan2(p.y(), p.x()) / (2 * pi);
    const double d = t.uv[v].x() - angle;
    if(first)
      offset = d, first = false;
    const double e = d - offset;
    worst_u = std::max(worst_u, std::abs(e - std::round(e)));
    worst_v = std::max(worst_v, std::abs(t.uv[v].y() - p.z() / radius));
  }
  return {worst_u, worst_v};
}

} // namespace

TEST(HarmonicCylindricalParameterizer, EveryGeneratedTubeIsBijective)
{
  for(SMP::Tube_shape shape : SMP::all_tube_shapes)
    for(int faces : {1500, 6000})
    {
      Mapped_tube t;
      SMP::make_tube(shape, faces, t.mesh);
      t.attach_maps();
      Harmonic parameterizer(t.turns, SMP::parameters::cylinder_height(3.0));
      const auto bhd = SMP::first_boundary_halfedge(t.mesh);
      ASSERT_EQ(parameterizer.parameterize(t.mesh, bhd, t.uv), SMP::OK)
        << SMP::tube_shape_name(shape) << ": " << parameterizer.report().message;
      const auto check = SMP::check_cylindrical_parameterization(t.mesh, bhd, t.uv, t.turns, 3.0);
      EXPECT_TRUE(check.valid) << SMP::tube_shape_name(shape) << ": " << check.message;
      EXPECT_EQ(SMP::measure_cylindrical_distortion(t.mesh, t.uv, t.turns, 3.0).flipped_faces, 0u);
    }
}

TEST(HarmonicCylindricalParameterizer, StraightCylinderIsTheAnalyticMap)
{
  for(auto weights : {SMP::Cylindrical_weights::Mean_value, SMP::Cylindrical_weights::Cotangent})
  {
    const double radius = 2, length = 6;
    Mapped_tube t;
    SMP::make_straight_tube(t.mesh, radius, length, 64, 48);
    t.attach_maps();
    Harmonic parameterizer(t.turns, SMP::parameters::cylinder_height(length / radius).cylindrical_weights(weights));
    ASSERT_EQ(parameterizer.parameterize(t.mesh, SMP::first_boundary_halfedge(t.mesh), t.uv), SMP::OK);
    const auto d = SMP::measure_cylindrical_distortion(t.mesh, t.uv, t.turns, length / radius);
    EXPECT_NEAR(d.symmetric_stretch, 1.0, 0.01);
    // Exact by symmetry: every band between two rings is the same, so the harmonic v is
    // linear in the ring, v = z / R; each vertex's star is mirror-symmetric about its
    // meridian, so u = angle / 2 pi is discrete-harmonic (and the twist of least energy 0).
    // What is left is the rounding of the sparse solve, about cond(L) eps scale with
    // cond(L) ~ (2 n_along / pi)^2 ~ 1e3: 1e-13 (measured 4e-13 at most); 1e-11 allows 25x.
    const auto error = analytic_error(t, radius);
    EXPECT_LT(error.first, 1e-11);
    EXPECT_LT(error.second, 1e-11 * length / radius);
  }
}

TEST(HarmonicCylindricalParameterizer, AutomaticHeightIsLengthOverRadius)
{
  for(double length : {2.0, 5.0, 12.0})
  {
    const double radius = 1.5;
    Mapped_tube t;
    SMP::make_straight_tube(t.mesh, radius, length, 64, int(64 * length / (2 * pi * radius)) + 1);
    t.attach_maps();
    Harmonic parameterizer(t.turns, SMP::parameters::automatic_cylinder_height(true));
    ASSERT_EQ(parameterizer.parameterize(t.mesh, SMP::first_boundary_halfedge(t.mesh), t.uv), SMP::OK);
    EXPECT_NEAR(parameterizer.report().height, length / radius, 0.01 * length / radius);
  }
}

TEST(HarmonicCylindricalParameterizer, WorksThroughCgalParameterize)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Spring, 3000, mesh);
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  SMP::Harmonic_cylindrical_parameterizer_3<Mesh> parameterizer(SMP::parameters::cylinder_height(10.0));
  const auto bhd = SMP::first_boundary_halfedge(mesh);
  ASSERT_EQ(SMP::parameterize(mesh, parameterizer, bhd, uv), SMP::OK);
  // the copy made by parameterize() shares its turns and report with `parameterizer`
  EXPECT_EQ(parameterizer.report().code, SMP::OK);
  EXPECT_TRUE(SMP::check_cylindrical_parameterization(mesh, bhd, uv, parameterizer.turns_map(), 10.0).valid);
}

TEST(HarmonicCylindricalParameterizer, ErrorsLeaveTheMapsUntouched)
{
  Mapped_tube t;
  SMP::make_straight_tube(t.mesh, 1, 4, 16, 8);
    t.attach_maps();
  const auto bhd = SMP::first_boundary_halfedge(t.mesh);
  Harmonic bad_height(t.turns, SMP::parameters::cylinder_height(-1.0));
  EXPECT_EQ(bad_height.parameterize(t.mesh, bhd, t.uv), SMP::ERROR_WRONG_PARAMETER);
  Harmonic parameterizer(t.turns);
  EXPECT_EQ(parameterizer.parameterize(t.mesh, next(opposite(bhd, t.mesh), t.mesh), t.uv), SMP::ERROR_WRONG_PARAMETER);
  for(auto v : vertices(t.mesh))
    ASSERT_EQ(t.uv[v], Kernel::Point_2(-7, -7));

  Mapped_tube disk;
  CGAL::make_grid(4, 4, disk.mesh, true);
  disk.attach_maps();
  std::vector<Kernel::Point_3> moved; // make_grid is 2D; lift it
  for(auto v : vertices(disk.mesh))
    disk.mesh.point(v) = Kernel::Point_3(disk.mesh.point(v).x(), disk.mesh.point(v).y(), 0);
  Harmonic on_disk(disk.turns);
  EXPECT_EQ(on_disk.parameterize(disk.mesh, *halfedges(disk.mesh).begin(), disk.uv), SMP::ERROR_NOT_A_TUBE);
  EXPECT_NE(on_disk.report().message.find("boundary loops"), std::string::npos);
}

TEST(CylindricalChecker, CatchesBrokenMaps)
{
  Mapped_tube t;
  SMP::make_tube(SMP::Tube_shape::Bent, 2000, t.mesh);
      t.attach_maps();
  const auto bhd = SMP::first_boundary_halfedge(t.mesh);
  Harmonic parameterizer(t.turns, SMP::parameters::cylinder_height(2.0));
  ASSERT_EQ(parameterizer.parameterize(t.mesh, bhd, t.uv), SMP::OK);
  ASSERT_TRUE(SMP::check_cylindrical_parameterization(t.mesh, bhd, t.uv, t.turns, 2.0).valid);
  EXPECT_FALSE(SMP::check_cylindrical_parameterization(t.mesh, bhd, t.uv, t.turns, 2.5).valid)
    << "the faces cover h = 2, not 2.5";

  // one more turn on an interior halfedge and its twin: faces wind, the twins still cancel
  Mesh::Halfedge_index h = *halfedges(t.mesh).begin();
  while(is_border_edge(h, t.mesh))
    h = Mesh::Halfedge_index(std::size_t(h) + 1);
  t.turns[h] += 1;
  t.turns[opposite(h, t.mesh)] -= 1;
  const auto winding = SMP::check_cylindrical_parameterization(t.mesh, bhd, t.uv, t.turns, 2.0);
  EXPECT_FALSE(winding.valid);
  EXPECT_NE(winding.message.find("winds"), std::string::npos) << winding.message;
  t.turns[h] -= 1;
  t.turns[opposite(h, t.mesh)] += 1;

  // an interior vertex moved onto a neighbour's far side folds its faces
  Mesh::Vertex_index interior;
  for(auto v : vertices(t.mesh))
    if(!is_border(v, t.mesh)) { interior = v; break; }
  const Kernel::Point_2 saved = t.uv[interior];
  const auto neighbour = source(halfedge(interior, t.mesh), t.mesh);
  const Kernel::Point_2 n = t.uv[neighbour];
  t.uv[interior] = Kernel::Point_2(n.x() + 0.5 * (n.x() - saved.x()), n.y() + 2 * (n.y() - saved.y()));
  const auto fold = SMP::check_cylindrical_parameterization(t.mesh, bhd, t.uv, t.turns, 2.0);
  EXPECT_FALSE(fold.valid);
  EXPECT_GT(fold.non_positive_faces, 0u);
  t.uv[interior] = saved;

  // a boundary vertex off its row
  const auto b = target(bhd, t.mesh);
  t.uv[b] = Kernel::Point_2(t.uv[b].x(), 1e-9);
  EXPECT_FALSE(SMP::check_cylindrical_parameterization(t.mesh, bhd, t.uv, t.turns, 2.0).valid);
}

TEST(CylindricalDistortion, IsometryScoresOneAndScalingDoesNotMatter)
{
  for(double scale : {1e-3, 1.0, 1e3})
  {
    Mapped_tube t;
    SMP::make_straight_tube(t.mesh, scale, 3 * scale, 96, 40);
    t.attach_maps();
    Harmonic parameterizer(t.turns, SMP::parameters::cylinder_height(3.0));
    ASSERT_EQ(parameterizer.parameterize(t.mesh, SMP::first_boundary_halfedge(t.mesh), t.uv), SMP::OK);
    const auto d = SMP::measure_cylindrical_distortion(t.mesh, t.uv, t.turns, 3.0);
    EXPECT_NEAR(d.l2_stretch, 1.0, 0.01);
    EXPECT_NEAR(d.inverse_l2_stretch, 1.0, 0.01);
    EXPECT_NEAR(d.angle_distortion, 1.0, 0.02);
    EXPECT_LT(d.area_distortion, 1.05);
    EXPECT_GE(d.symmetric_stretch, 1.0);
  }
}

// The automatic height of the linear map comes from conjugate gradients preconditioned
// with the map's own factorization (mean value weights), within an iteration budget,
// else from a factorization of the cotangent system; a large tube's without that factor
// from the two-level conjugate gradients: every path must give the conformal modulus of a
// direct solve.
TEST(HarmonicCylindricalParameterizer, AutomaticHeightMatchesADirectSolve)
{
  namespace CI = SMP::internal::Cylindrical;
  for(SMP::Tube_shape shape : SMP::all_tube_shapes)
  {
    Mapped_tube t;
    SMP::make_tube(shape, 6000, t.mesh);
    t.attach_maps();
    const auto bhd = SMP::first_boundary_halfedge(t.mesh);
    CI::Tube_mesh_view<Mesh> view(t.mesh, get(CGAL::vertex_point, t.mesh));
    view.label_boundaries(bhd);
    const CI::Tube_mesh& tube = view.mesh();
    const double direct = CI::conformal_height(tube, nullptr, 0, CI::Modulus_solver::Factorization);
    ASSERT_GT(direct, 0) << SMP::tube_shape_name(shape);
    EXPECT_EQ(CI::conformal_height(tube), direct) << "a small tube factorizes";
    EXPECT_NEAR(CI::conformal_height(tube, nullptr, 0, CI::Modulus_solver::Two_level_cg), direct, 1e-12 * direct)
      << SMP::tube_shape_name(shape);

    std::vector<double> w = CI::edge_weights(tube, SMP::Cylindrical_weights::Mean_value);
    CI::clamp_positive_weights(w);
    const CI::Laplacian_system interior = CI::assemble_laplacian(tube, w, CI::interior_vertices(tube));
    CI::Sparse_cholesky factor(CI::Sparse_cholesky::method_for(interior.matrix.rows()));
    ASSERT_TRUE(factor.factorize(interior.matrix));
    { // conjugate gradients converge on their own, well within the budget
      const std::vector<double> wc = CI::edge_weights(tube, SMP::Cylindrical_weights::Cotangent);
      const CI::Laplacian_system cotangent = CI::assemble_laplacian(tube, wc, CI::interior_vertices(tube));
      std::vector<double> f(tube.number_of_vertices(), 0.0);
      for(int i = 0; i < tube.number_of_vertices(); ++i)
        f[i] = tube.boundary[i] == CI::SECOND_BOUNDARY ? 1.0 : 0.0;
      EXPECT_TRUE(CI::solve_free_preconditioned(tube, cotangent, factor, wc, f, 100)) << SMP::tube_shape_name(shape);
    }
    for(int budget : {1, 1000}) // too few iterations: the fallback; enough: conjugate gradients
      EXPECT_NEAR(CI::conformal_height(tube, &factor, budget), direct, 1e-10 * direct)
        << SMP::tube_shape_name(shape) << ", budget " << budget;

    Harmonic parameterizer(t.turns, SMP::parameters::automatic_cylinder_height(true));
    ASSERT_EQ(parameterizer.parameterize(t.mesh, bhd, t.uv), SMP::OK) << parameterizer.report().message;
    EXPECT_NEAR(parameterizer.report().height, direct, 1e-10 * direct) << SMP::tube_shape_name(shape);
    double highest_v = 0;
    for(auto v : vertices(t.mesh))
      highest_v = std::max(highest_v, t.uv[v].y());
    EXPECT_DOUBLE_EQ(highest_v, parameterizer.report().height);
  }
}
