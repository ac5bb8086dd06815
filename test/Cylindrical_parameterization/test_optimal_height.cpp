// Tests of the stretch-optimal height: the closed form of the stretch as a function of h
// against the measured stretch of the rescaled map; the progressive method with the
// height free, from a poor start, on the straight cylinder (height L/R and the analytic
// map); the named parameter and the report; and on generated tubes and CGAL's real scans,
// the stretch at the height found against the automatic height and a sweep of fixed ones.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Corner_opposites.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Harmonic_cylindrical_solver.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Optimal_height.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_parameterization.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace CI = SMP::internal::Cylindrical;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;
using Progressive = SMP::Cylindrical_parameterizer_3<Mesh, Turns_map>;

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

// The linear map of a bent tube at its conformal height, a map that is not optimal at any h.
struct Linear_map_of_bow
{
  Mesh sm;
  std::unique_ptr<CI::Tube_mesh_view<Mesh>> view;
  CI::Cylindrical_map map;
  SMP::Error_code code = SMP::OK;
  const CI::Tube_mesh& mesh() const { return view->mesh(); }
};

std::unique_ptr<Linear_map_of_bow> linear_map_of_bow()
{
  auto bow = std::make_unique<Linear_map_of_bow>();
  SMP::make_tube(SMP::Tube_shape::Bow, 2000, bow->sm);
  bow->view = std::make_unique<CI::Tube_mesh_view<Mesh>>(bow->sm, get(CGAL::vertex_point, bow->sm));
  bow->view->label_boundaries(SMP::first_boundary_halfedge(bow->sm));
  bow->code = CI::harmonic_cylindrical_map(bow->mesh(), CI::corner_opposites(bow->mesh()),
                                           SMP::Cylindrical_weights::Mean_value, 0.0, bow->map, [](const char*) {});
  return bow;
}

} // namespace

TEST(OptimalHeight, ClosedFormIsTheMeasuredStretchOfTheRescaledMap)
{
  const std::unique_ptr<Linear_map_of_bow> bow = linear_map_of_bow();
  ASSERT_EQ(bow->code, SMP::OK);
  const CI::Tube_mesh& mesh = bow->mesh();
  const CI::Cylindrical_map& map = bow->map;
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

// The progressive method sums the faces a block at a time, then the blocks: the sum of
// the models of two halves of the faces is the model of them all, and a half with a
// flipped face makes the sum invalid.
TEST(OptimalHeight, ModelsOfPartsAddUpToTheModelOfTheWhole)
{
  const std::unique_ptr<Linear_map_of_bow> bow = linear_map_of_bow();
  ASSERT_EQ(bow->code, SMP::OK);
  const CI::Tube_mesh& mesh = bow->mesh();
  const CI::Cylindrical_map& map = bow->map;
  const CI::Height_stretch_model whole = height_model(mesh, map);
  const double area = CI::surface_area(mesh);
  CI::Height_stretch_model even(map.height, area), odd(map.height, area);
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    const auto p = CI::unrolled_face(mesh, map, f);
    const CI::Triangle& t = mesh.faces[f];
    (f % 2 == 0 ? even : odd).add_face(p[0], p[1], p[2], mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
  }
  CI::Height_stretch_model sum(map.height, area);
  sum.add(even);
  sum.add(odd);
  ASSERT_TRUE(sum.valid());
  EXPECT_NEAR(sum.p(), whole.p(), 1e-12 * whole.p());
  EXPECT_NEAR(sum.q(), whole.q(), 1e-12 * whole.q());
  EXPECT_NEAR(sum.best_height(), whole.best_height(), 1e-12 * whole.best_height());

  CI::Height_stretch_model flipped(map.height, area);
  const CI::Vec3 q0{{0, 0, 0}}, q1{{1, 0, 0}}, q2{{0, 1, 0}};
  EXPECT_FALSE(flipped.add_face({{0, 0}}, {{0, 1}}, {{1, 0}}, q0, q1, q2));
  sum.add(flipped);
  EXPECT_FALSE(sum.valid());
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
  EXPECT_TRUE(check.valid) << check.message;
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

namespace {

struct Mapped
{
  double height = 0, stretch = 0;
  SMP::Cylinder_height_mode mode = SMP::Cylinder_height_mode::Fixed;
};

// Maps `mesh` with `Parameterizer` and the named parameters `np`; every map must pass the
// checker without a flipped face.
template <class Parameterizer = Progressive, class NamedParameters>
Mapped map_checked(Mesh& mesh, const NamedParameters& np, const std::string& what, UV_map* uv_out = nullptr)
{
  const UV_map uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv_height").first;
  const Turns_map turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns_height", 0).first;
  const auto bhd = SMP::first_boundary_halfedge(mesh);
  Parameterizer parameterizer(turns, np);
  Mapped m;
  EXPECT_EQ(parameterizer.parameterize(mesh, bhd, uv), SMP::OK) << what << ": " << parameterizer.report().message;
  m.height = parameterizer.report().height;
  m.mode = parameterizer.report().height_mode;
  const auto check = SMP::check_cylindrical_parameterization(mesh, bhd, uv, turns, m.height);
  EXPECT_TRUE(check.valid) << what << ": " << check.message;
  const auto d = SMP::measure_cylindrical_distortion(mesh, uv, turns, m.height);
  EXPECT_EQ(d.flipped_faces, 0u) << what;
  EXPECT_NEAR(d.symmetric_stretch, parameterizer.report().distortion.symmetric_stretch, 1e-12 * d.symmetric_stretch);
  m.stretch = d.symmetric_stretch;
  if(uv_out)
    *uv_out = uv;
  return m;
}

// The bar: the stretch at the height found is no higher than at the automatic
// height, and within 1 % of the best of fixed heights from 0.35x to 2.8x the automatic one.
void expect_optimal_beats_the_sweep(Mesh& mesh, const std::string& what)
{
  const Mapped automatic = map_checked(mesh, SMP::parameters::automatic_cylinder_height(true), what + " auto");
  const Mapped optimal = map_checked(mesh, SMP::parameters::optimal_cylinder_height(true), what + " optimal");
  EXPECT_EQ(optimal.mode, SMP::Cylinder_height_mode::Optimal);
  EXPECT_LE(optimal.stretch, automatic.stretch) << what;
  double best = automatic.stretch, best_factor = 1.0; // the sweep's 1x is the automatic run
  for(double factor : {0.35, 0.5, 0.7, 1.4, 2.0, 2.8})
  {
    const Mapped fixed = map_checked(mesh, SMP::parameters::cylinder_height(factor * automatic.height),
                                     what + " " + std::to_string(factor) + "x");
    EXPECT_EQ(fixed.mode, SMP::Cylinder_height_mode::Fixed);
    if(fixed.stretch < best)
      best = fixed.stretch, best_factor = factor;
  }
  EXPECT_LE(optimal.stretch, 1.01 * best)
    << what << ": optimal h = " << optimal.height << " (" << optimal.height / automatic.height
    << "x auto), best fixed at " << best_factor << "x auto";
}

const char* const cgal_data = "/usr/share/doc/libcgal-demo/data.tar.gz";

// One of the tube scans of CGAL's data set that the suite uses (test_cgal_scans.cpp).
void expect_optimal_on_cgal_scan(const std::string& scan)
{
  ASSERT_TRUE(std::filesystem::exists(cgal_data))
    << cgal_data << " is missing: run cmake/install_dependencies.sh (Debian package libcgal-demo)";
  const std::string folder = "optimal_height_" + scan;
  std::filesystem::create_directories(folder);
  ASSERT_EQ(std::system(("tar -xzf " + std::string(cgal_data) + " -C " + folder + " data/meshes/" + scan + ".off").c_str()), 0);
  Mesh mesh;
  const auto reading = SMP::IO::read_tubular_mesh(folder + "/data/meshes/" + scan + ".off", mesh);
  ASSERT_TRUE(reading.check.is_valid()) << scan << ": " << reading.check.message;
  expect_optimal_beats_the_sweep(mesh, scan);
  std::filesystem::remove_all(folder);
}

} // namespace

TEST(OptimalHeight, NamedParameterReportsTheHeightFound)
{
  // the public parameterizer on the straight cylinder: L / R and the analytic map
  const double radius = 1.5, length = 6;
  Mesh mesh;
  SMP::make_straight_tube(mesh, radius, length, 48, 30);
  UV_map uv;
  const Mapped m = map_checked(mesh, SMP::parameters::optimal_cylinder_height(true), "straight", &uv);
  EXPECT_EQ(m.mode, SMP::Cylinder_height_mode::Optimal);
  EXPECT_NEAR(m.height, length / radius, 0.01 * length / radius);
  EXPECT_NEAR(m.stretch, 1.0, 0.005);
  double worst_v = 0;
  for(auto v : vertices(mesh))
    worst_v = std::max(worst_v, std::abs(uv[v].y() - mesh.point(v).z() / radius));
  EXPECT_LT(worst_v, 0.01 * length / radius);

  // automatic_cylinder_height(true) overrides it: the conformal run, bit for bit
  const Mapped automatic = map_checked(mesh, SMP::parameters::automatic_cylinder_height(true), "auto");
  const Mapped both = map_checked(mesh, SMP::parameters::optimal_cylinder_height(true).automatic_cylinder_height(true), "both");
  EXPECT_EQ(automatic.mode, SMP::Cylinder_height_mode::Conformal);
  EXPECT_EQ(both.mode, SMP::Cylinder_height_mode::Conformal);
  EXPECT_EQ(both.height, automatic.height);
  EXPECT_EQ(both.stretch, automatic.stretch);
  // and it overrides a fixed height
  const Mapped over_fixed = map_checked(mesh, SMP::parameters::cylinder_height(1.0).optimal_cylinder_height(true), "over");
  EXPECT_EQ(over_fixed.height, m.height);
}

// The optimal height starts from the conformal modulus of a coarse level: the run has no
// solve of its own on the input (no "height" phase, which the conformal height has on one
// thread; on two it is solved while the progressive mesh is built), and lands on the
// height a start from the input's conformal modulus finds.
TEST(OptimalHeight, StartFromACoarseLevelNeedsNoSolveOnTheInputAndFindsTheSameHeight)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Bow, 20000, mesh);
  auto has_height_phase = [](const SMP::Cylindrical_parameterization_report& r) {
    return std::any_of(r.phase_seconds.begin(), r.phase_seconds.end(),
                       [](const auto& phase) { return phase.first == "height"; });
  };
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  auto turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  Progressive optimal(turns, SMP::parameters::optimal_cylinder_height(true));
  ASSERT_EQ(optimal.parameterize(mesh, SMP::first_boundary_halfedge(mesh), uv), SMP::OK) << optimal.report().message;
  EXPECT_FALSE(has_height_phase(optimal.report()));
  Progressive automatic(turns, SMP::parameters::automatic_cylinder_height(true).number_of_threads(1));
  ASSERT_EQ(automatic.parameterize(mesh, SMP::first_boundary_halfedge(mesh), uv), SMP::OK);
  EXPECT_TRUE(has_height_phase(automatic.report()));

  CI::Tube_mesh_view<Mesh> view(mesh, get(CGAL::vertex_point, mesh));
  view.label_boundaries(SMP::first_boundary_halfedge(mesh));
  CI::Progressive_options options;
  options.optimize_height = true;
  CI::Progressive_parameterization from_input(view.mesh(), options);
  CI::Cylindrical_map map;
  map.height = CI::conformal_height(view.mesh());
  std::string message;
  ASSERT_EQ(from_input.run(map, message, [](const char*) {}), SMP::OK) << message;
  EXPECT_NEAR(optimal.report().height, map.height, 5e-3 * map.height); // the rounds stop within 1e-3 of the fixed point

  // the public run is the method from a height of 0: its start is the coarse level's, not the input's
  CI::Progressive_parameterization from_coarse(view.mesh(), options);
  CI::Cylindrical_map coarse_map;
  coarse_map.height = 0;
  ASSERT_EQ(from_coarse.run(coarse_map, message, [](const char*) {}), SMP::OK) << message;
  EXPECT_NE(from_coarse.statistics().heights.front(), from_input.statistics().heights.front());
  EXPECT_EQ(coarse_map.height, optimal.report().height);
}

TEST(OptimalHeight, LinearMapKeepsItsConformalHeight)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Bow, 2000, mesh);
  using Linear = SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map>;
  const Mapped automatic = map_checked<Linear>(mesh, SMP::parameters::automatic_cylinder_height(true), "linear auto");
  const Mapped optimal = map_checked<Linear>(mesh, SMP::parameters::optimal_cylinder_height(true), "linear optimal");
  EXPECT_EQ(optimal.mode, SMP::Cylinder_height_mode::Optimal);
  // The conformal height is solved by conjugate gradients with an iteration budget and a
  // direct fallback: the two agree to the solver's tolerance, not bit for bit.
  EXPECT_NEAR(optimal.height, automatic.height, 1e-10 * automatic.height);
  EXPECT_NEAR(optimal.stretch, automatic.stretch, 1e-9 * automatic.stretch);
}

TEST(OptimalHeight, GeneratedTubesBeatTheAutomaticHeightAndTheSweep)
{
  for(SMP::Tube_shape shape : {SMP::Tube_shape::Screwdriver, SMP::Tube_shape::Bow, SMP::Tube_shape::Knot})
  {
    Mesh mesh;
    SMP::make_tube(shape, 2500, mesh);
    expect_optimal_beats_the_sweep(mesh, SMP::tube_shape_name(shape));
  }
}

TEST(OptimalHeight, CgalScanChineseDragon) { expect_optimal_on_cgal_scan("ChineseDragon-10kv"); }
TEST(OptimalHeight, CgalScanBlade) { expect_optimal_on_cgal_scan("blade"); }
TEST(OptimalHeight, CgalScanTriangularHole) { expect_optimal_on_cgal_scan("triangular_hole"); }
