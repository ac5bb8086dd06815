// Tests of the stretch-optimal height: the closed form of the stretch as a function of h
// against the measured stretch of the rescaled map, and the progressive method with the
// height free, from a poor start, on the straight cylinder (height L/R and the analytic
// map).
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Corner_opposites.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Harmonic_cylindrical_solver.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Optimal_height.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_parameterization.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace CI = SMP::internal::Cylindrical;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

constexpr double pi = 3.14159265358979323846;

// The closed form of a map, from its faces.
CI::Height_stretch_model height_model(const CI::Tube_mesh& mesh, const CI::Cylindrical_map& map)
{
  CI::Height_stretch_model model(map.height, CI::surface_area(mesh));
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    const auto p = CI::unrolled_face(mesh, map, f);
    const CI::Triangle& t = mesh.faces[f];
    EXPECT_TRUE(model.add_face(p[0], p[1], p[2], mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]));
  }
  return model;
}

CI::Cylindrical_map rescaled(const CI::Cylindrical_map& map, double height)
{
  CI::Cylindrical_map r = map;
  for(double& v : r.v)
    v *= height / map.height;
  r.height = height;
  return r;
}

} // namespace

TEST(OptimalHeight, ClosedFormIsTheMeasuredStretchOfTheRescaledMap)
{
  // the linear map of a bent tube at its conformal height, a map that is not optimal at any h
  Mesh sm;
  SMP::make_tube(SMP::Tube_shape::Bow, 2000, sm);
  CI::Tube_mesh_view<Mesh> view(sm, get(CGAL::vertex_point, sm));
  view.label_boundaries(SMP::first_boundary_halfedge(sm));
  const CI::Tube_mesh& mesh = view.mesh();
  CI::Cylindrical_map map;
  ASSERT_EQ(CI::harmonic_cylindrical_map(mesh, CI::corner_opposites(mesh), SMP::Cylindrical_weights::Mean_value, 0.0,
                                         map, [](const char*) {}),
            SMP::OK);
  const CI::Height_stretch_model model = height_model(mesh, map);
  ASSERT_TRUE(model.valid());
  for(double factor : {0.3, 0.7, 1.0, 1.9, 4.0})
  {
    const double h = factor * map.height;
    const double measured = CI::measure_distortion(mesh, rescaled(map, h)).symmetric_stretch;
    EXPECT_NEAR(model.stretch(h), measured, 1e-10 * measured) << "h = " << factor << " x conformal";
  }
  // the minimizer: the measured stretch rises on both sides of it
  const double best = model.best_height();
  const double at_best = CI::measure_distortion(mesh, rescaled(map, best)).symmetric_stretch;
  EXPECT_LT(at_best, CI::measure_distortion(mesh, rescaled(map, 0.99 * best)).symmetric_stretch);
  EXPECT_LT(at_best, CI::measure_distortion(mesh, rescaled(map, 1.01 * best)).symmetric_stretch);
  EXPECT_NEAR(model.stretch(best), std::sqrt(model.p() * model.q()) / pi, 1e-12 * at_best);
}

TEST(OptimalHeight, FlippedFaceMakesTheModelInvalid)
{
  CI::Height_stretch_model model(1.0, 1.0);
  const CI::Vec3 q0{{0, 0, 0}}, q1{{1, 0, 0}}, q2{{0, 1, 0}};
  EXPECT_TRUE(model.add_face({{0, 0}}, {{1, 0}}, {{0, 1}}, q0, q1, q2));
  EXPECT_FALSE(model.add_face({{0, 0}}, {{0, 1}}, {{1, 0}}, q0, q1, q2));
  EXPECT_FALSE(model.valid());
  EXPECT_EQ(model.best_height(), 1.0);
}

TEST(OptimalHeight, ProgressiveMethodFindsLOverROnTheStraightCylinder)
{
  // From h = 1, far from L / R = 5: the height found and the analytic map u = angle / 2π,
  // v = z / R.
  const double radius = 0.8, length = 4;
  Mesh sm;
  SMP::make_straight_tube(sm, radius, length, 48, 40);
  CI::Tube_mesh_view<Mesh> view(sm, get(CGAL::vertex_point, sm));
  view.label_boundaries(SMP::first_boundary_halfedge(sm));
  const CI::Tube_mesh& mesh = view.mesh();
  CI::Progressive_options options;
  options.optimize_height = true;
  CI::Progressive_parameterization method(mesh, options);
  CI::Cylindrical_map map;
  map.height = 1.0;
  std::string message;
  ASSERT_EQ(method.run(map, message, [](const char*) {}), SMP::OK) << message;
  EXPECT_NEAR(map.height, length / radius, 0.01 * length / radius);
  EXPECT_GT(method.statistics().heights.size(), 2u);
  const auto check = CI::check_map(mesh, map, CI::corner_opposites(mesh));
  EXPECT_TRUE(check.valid) << check.first_failure;
  const auto d = CI::measure_distortion(mesh, map);
  EXPECT_EQ(d.flipped_faces, 0u);
  EXPECT_NEAR(d.symmetric_stretch, 1.0, 0.005);
  double offset = 0, worst_u = 0, worst_v = 0;
  for(int i = 0; i < mesh.number_of_vertices(); ++i)
  {
    const CI::Vec3& p = mesh.points[i];
    const double e = map.u[i] - std::atan2(p[1], p[0]) / (2 * pi);
    if(i == 0)
      offset = e;
    const double du = e - offset;
    worst_u = std::max(worst_u, std::abs(du - std::round(du)));
    worst_v = std::max(worst_v, std::abs(map.v[i] - p[2] / radius));
  }
  EXPECT_LT(worst_u, 0.01) << "u differs from the analytic angle by more than 1% of a turn";
  EXPECT_LT(worst_v, 0.01 * length / radius);
}
