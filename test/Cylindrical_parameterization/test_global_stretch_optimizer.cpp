// Tests of the global optimizer of the symmetric stretch (Global_stretch_optimizer.h):
// exact derivatives of the face energy, the first fold along a direction, every iterate
// a valid map with a lower energy and bit-exact boundary rows, the isometry of the
// straight cylinder, the coarse-level calls inside the progressive method (its cascade of
// levels), the final sweeps that revisit only where they gained, the conformal height
// solved beside the progressive mesh, the batches of splits settled at once (independent,
// checked on a replay of their own, and the map of one split at a time), and the
// progressive result below the linear map's stretch on every generated tube.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Global_stretch_optimizer.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_parameterization.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Split_batcher.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Symmetric_stretch.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <map>
#include <random>
#include <string>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace cyl = CGAL::Surface_mesh_parameterization::internal::Cylindrical;
namespace impl = cyl::global_stretch_impl;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;

namespace {

constexpr double pi = 3.14159265358979323846;

/// A generated tube as arrays, ring 0 the first boundary (the generators' vertex order).
cyl::Tube_mesh tube_arrays(SMP::Tube_shape shape, int n_around, int n_along)
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  SMP::make_tube_soup(shape, n_around, n_along, points, triangles);
  cyl::Tube_mesh mesh;
  mesh.points = points;
  for(const auto& t : triangles)
    mesh.faces.push_back({int(t[0]), int(t[1]), int(t[2])});
  mesh.boundary.assign(points.size(), cyl::INTERIOR);
  for(int i = 0; i < n_around; ++i)
  {
    mesh.boundary[i] = cyl::FIRST_BOUNDARY;
    mesh.boundary[i + n_around * n_along] = cyl::SECOND_BOUNDARY;
  }
  return mesh;
}

/// A generated tube of about `faces` faces, at the generators' resolution for that count.
cyl::Tube_mesh tube_of_about(SMP::Tube_shape shape, int faces)
{
  const auto resolution = SMP::tube_resolution(shape, faces);
  return tube_arrays(shape, resolution.first, resolution.second);
}

/// A map as the optimizer holds it: wrapped u, v, and offsets per face corner.
struct State
{
  std::vector<double> u, v;
  std::vector<int> offsets;
};

State state_of(const cyl::Tube_mesh& mesh, const cyl::Cylindrical_map& map)
{
  State s{map.u, map.v, std::vector<int>(3 * mesh.faces.size(), 0)};
  for(std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    s.offsets[3 * f + 1] = map.turns[3 * f];
    s.offsets[3 * f + 2] = map.turns[3 * f] + map.turns[3 * f + 1];
  }
  return s;
}

cyl::Cylindrical_map map_of(const cyl::Tube_mesh& mesh, const State& s, double height)
{
  cyl::Cylindrical_map map;
  map.height = height;
  map.u = s.u;
  map.v = s.v;
  map.turns.resize(s.offsets.size());
  for(std::size_t f = 0; f < mesh.faces.size(); ++f)
    for(int i = 0; i < 3; ++i)
      map.turns[3 * f + i] = s.offsets[3 * f + (i + 1) % 3] - s.offsets[3 * f + i];
  return map;
}

/// Lifts each face from its first corner along the shortest helices of its edges.
State state_of_lifted(const cyl::Tube_mesh& mesh, const std::vector<double>& lifted_u, const std::vector<double>& v)
{
  State s{lifted_u, v, std::vector<int>(3 * mesh.faces.size(), 0)};
  for(double& u : s.u)
    u = SMP::Cylinder_domain_traits::wrap(u);
  for(std::size_t f = 0; f < mesh.faces.size(); ++f)
    for(int i = 1; i < 3; ++i)
    {
      const cyl::Triangle& t = mesh.faces[f];
      s.offsets[3 * f + i] =
        s.offsets[3 * f + i - 1] + SMP::Cylinder_domain_traits::shortest_turns(s.u[t[i - 1]], s.u[t[i]]);
    }
  return s;
}

std::vector<int> all_faces(const cyl::Tube_mesh& mesh)
{
  std::vector<int> ids(mesh.faces.size());
  for(std::size_t f = 0; f < ids.size(); ++f)
    ids[f] = int(f);
  return ids;
}

void expect_valid(const cyl::Tube_mesh& mesh, const State& s, double height, const std::string& what)
{
  const auto check = cyl::check_map(mesh, map_of(mesh, s, height), cyl::corner_opposites(mesh));
  EXPECT_TRUE(check.valid) << what << ": " << check.message;
  EXPECT_EQ(check.non_positive_faces, 0u) << what;
}

void expect_same_boundary_rows(const cyl::Tube_mesh& mesh, const State& before, const State& after)
{
  for(int i = 0; i < mesh.number_of_vertices(); ++i)
    if(mesh.boundary[i] != cyl::INTERIOR)
      ASSERT_EQ(after.v[i], before.v[i]) << "boundary vertex " << i << " left its row";
}

void expect_non_increasing(const cyl::Global_optimizer_result& r, const std::string& what)
{
  ASSERT_FALSE(r.energies.empty()) << what;
  EXPECT_EQ(r.energies.front(), r.energy_before) << what;
  EXPECT_EQ(r.energies.back(), r.energy_after) << what;
  EXPECT_EQ(r.energies.size(), std::size_t(r.iterations) + 1) << what;
  for(std::size_t k = 1; k < r.energies.size(); ++k)
    EXPECT_LT(r.energies[k], r.energies[k - 1]) << what << ", step " << k;
}

double mean_stretch(const cyl::Tube_mesh& mesh, const State& s, double height)
{
  return cyl::measure_distortion(mesh, map_of(mesh, s, height)).symmetric_stretch;
}

/// The linear map of the arrays, as a state.
State harmonic_state(const cyl::Tube_mesh& mesh, double height)
{
  cyl::Cylindrical_map map;
  EXPECT_EQ(cyl::harmonic_cylindrical_map(mesh, cyl::corner_opposites(mesh), SMP::Cylindrical_weights::Mean_value,
                                          height, map, [](const char*) {}),
            SMP::OK);
  return state_of(mesh, map);
}

double scale_of(const cyl::Tube_mesh& mesh, double height)
{
  return cyl::surface_scale(cyl::surface_area(mesh), height);
}

} // namespace

TEST(GlobalStretchOptimizer, FaceDerivativesAreExact)
{
  const cyl::Vec3 q0{0.1, 0.2, 0.3}, q1{1.3, 0.1, 0.5}, q2{0.4, 1.1, -0.2};
  const double scale = 1.3;
  impl::Face_frame frame;
  ASSERT_TRUE(impl::face_frame(q0, q1, q2, scale, frame));
  // edges of a distorted face (its twist eigenvalue negative: the Hessian is indefinite)
  // and of a rotated, uniformly scaled isometric one (all eigenvalues positive)
  const double r00 = 1 / frame.m00, r01 = -frame.m01 / (frame.m00 * frame.m11), r11 = 1 / frame.m11;
  const double c = std::cos(0.7), s = std::sin(0.7), k = 1.2;
  const double faces[2][4] = {{0.9, 0.3, 0.2, 1.4}, {k * c * r00, k * s * r00, k * (c * r01 - s * r11), k * (s * r01 + c * r11)}};
  for(int which = 0; which < 2; ++which)
  {
    const double* e = faces[which];
    const cyl::Vec2 p0{0.5, -0.25}, p1{0.5 + e[0], -0.25 + e[1]}, p2{0.5 + e[2], -0.25 + e[3]};
    EXPECT_NEAR(impl::face_energy(frame, e[0], e[1], e[2], e[3]),
                cyl::symmetric_stretch_energy(p0, p1, p2, q0, q1, q2, scale), 1e-13);
    double g[4], h[16];
    const double energy =
      impl::face_energy_gradient_matrix(frame, e[0], e[1], e[2], e[3], cyl::Global_step_matrix::Projected_newton, g, h);
    EXPECT_NEAR(energy, impl::face_energy(frame, e[0], e[1], e[2], e[3]), 1e-14);
    Eigen::Matrix4d hessian_fd, projected;
    const double eps = 1e-6;
    for(int j = 0; j < 4; ++j)
    {
      double ep[4] = {e[0], e[1], e[2], e[3]}, em[4] = {e[0], e[1], e[2], e[3]};
      ep[j] += eps;
      em[j] -= eps;
      const double fd = (impl::face_energy(frame, ep[0], ep[1], ep[2], ep[3]) -
                         impl::face_energy(frame, em[0], em[1], em[2], em[3])) / (2 * eps);
      EXPECT_NEAR(g[j], fd, 1e-7 * (1 + std::abs(fd))) << "gradient " << j;
      double gp[4], gm[4], unused[16];
      impl::face_energy_gradient_matrix(frame, ep[0], ep[1], ep[2], ep[3], cyl::Global_step_matrix::Projected_newton, gp, unused);
      impl::face_energy_gradient_matrix(frame, em[0], em[1], em[2], em[3], cyl::Global_step_matrix::Projected_newton, gm, unused);
      for(int i = 0; i < 4; ++i)
      {
        hessian_fd(i, j) = (gp[i] - gm[i]) / (2 * eps);
        projected(i, j) = h[4 * i + j];
      }
    }
    EXPECT_LT((projected - projected.transpose()).norm(), 1e-12 * projected.norm());
    const Eigen::Vector4d exact = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(hessian_fd).eigenvalues();
    const Eigen::Vector4d clamped = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(projected).eigenvalues();
    if(which == 0)
    {
      ASSERT_LT(exact[0], -0.1) << "the test face should have an indefinite Hessian";
      EXPECT_NEAR(clamped[0], 0.0, 1e-10 * clamped[3]) << "the negative eigenvalue is clamped to 0";
      EXPECT_GT(clamped[1], 0.0);
    }
    else
    {
      EXPECT_GT(exact[0], 0.0);
      EXPECT_LT((projected - hessian_fd).norm(), 1e-6 * projected.norm()) << "no clamping: the exact Hessian";
    }
    double gs[4], hs[16];
    impl::face_energy_gradient_matrix(frame, e[0], e[1], e[2], e[3], cyl::Global_step_matrix::Slim, gs, hs);
    for(int i = 0; i < 4; ++i)
      EXPECT_EQ(gs[i], g[i]) << "SLIM's proxy has the energy's gradient";
    Eigen::Matrix4d slim;
    for(int i = 0; i < 16; ++i)
      slim(i / 4, i % 4) = hs[i];
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(slim).eigenvalues()[0], 0.0);
  }
  // the energy is infinite on a flipped or degenerate face
  EXPECT_TRUE(std::isinf(impl::face_energy(frame, 1, 0, 2, 0)));
  EXPECT_TRUE(std::isinf(impl::face_energy(frame, 0, 1, 1, 0)));
}

TEST(GlobalStretchOptimizer, FirstFoldAlongTheDirection)
{
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(impl::first_positive_root(1, 1, 0), inf);         // grows
  EXPECT_DOUBLE_EQ(impl::first_positive_root(1, -2, 0), 0.5);  // linear
  EXPECT_DOUBLE_EQ(impl::first_positive_root(2, -3, 1), 1.0);  // roots 1 and 2
  EXPECT_DOUBLE_EQ(impl::first_positive_root(1, -2, 1), 1.0);  // double root
  EXPECT_EQ(impl::first_positive_root(1, 0, 1), inf);          // no real root
  EXPECT_DOUBLE_EQ(impl::first_positive_root(1, 0, -4), 0.5);  // roots -1/2 and 1/2
  EXPECT_DOUBLE_EQ(impl::first_positive_root(1, -1, 1e-300), 1.0); // all but linear
  EXPECT_EQ(impl::first_positive_root(1, 3, 2), inf);          // both roots negative
}

TEST(GlobalStretchOptimizer, StraightCylinderBecomesAnIsometry)
{
  // radius 1, length 4: the analytic map onto the cylinder of height h = L/R = 4 is an
  // isometry; start from it perturbed, boundary vertices along their rows.
  const int around = 24, along = 20;
  const cyl::Tube_mesh mesh = tube_arrays(SMP::Tube_shape::Straight, around, along);
  const double height = 4;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(-1, 1);
  std::vector<double> lifted(mesh.points.size()), v(mesh.points.size());
  for(int i = 0; i < mesh.number_of_vertices(); ++i)
  {
    const cyl::Vec3& p = mesh.points[i];
    lifted[i] = std::atan2(p[1], p[0]) / (2 * pi) + 0.25 * noise(random) / around;
    v[i] = p[2];
    if(mesh.boundary[i] == cyl::INTERIOR)
      v[i] += 0.25 * noise(random) * height / along;
  }
  const State start = state_of_lifted(mesh, lifted, v);
  expect_valid(mesh, start, height, "perturbed start");
  ASSERT_GT(mean_stretch(mesh, start, height), 1.05) << "the perturbation should be visible";

  State s = start;
  const cyl::Global_optimizer_result r = cyl::minimize_symmetric_stretch(
    mesh, mesh.faces, all_faces(mesh), scale_of(mesh, height), s.u, s.v, s.offsets);
  EXPECT_FALSE(r.invalid_start);
  EXPECT_FALSE(r.restored);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.iterations, 15);
  expect_non_increasing(r, "straight");
  expect_valid(mesh, s, height, "straight");
  expect_same_boundary_rows(mesh, start, s);
  EXPECT_NEAR(mean_stretch(mesh, s, height), 1.0, 1e-3);
  // the energy is the area-weighted sum: its mean is the measure
  EXPECT_NEAR(r.energy_after / (2 * pi * height), mean_stretch(mesh, s, height), 1e-12);
}

TEST(GlobalStretchOptimizer, EveryIterateIsValidAndLower)
{
  // One step per call, checked with the public checker after each, from the linear map
  // of a knot (on a cylinder too short for it: a strongly distorted start) and a spring.
  for(const auto& c : {std::make_pair(SMP::Tube_shape::Knot, 3.0), std::make_pair(SMP::Tube_shape::Spring, 0.0)})
    for(cyl::Global_step_matrix matrix :
        {cyl::Global_step_matrix::Projected_newton, cyl::Global_step_matrix::Slim, cyl::Global_step_matrix::Adaptive})
    {
      const cyl::Tube_mesh mesh = tube_of_about(c.first, 2000);
      const double height = c.second > 0 ? c.second : cyl::conformal_height(mesh);
      const std::string what = std::string(SMP::tube_shape_name(c.first)) + ", matrix " + std::to_string(int(matrix));
      const State start = harmonic_state(mesh, height);
      State s = start;
      cyl::Global_optimizer_options options;
      options.matrix = matrix;
      options.max_iterations = 1;
      double energy = std::numeric_limits<double>::infinity();
      int steps = 0;
      for(int call = 0; call < 12; ++call)
      {
        const cyl::Global_optimizer_result r = cyl::minimize_symmetric_stretch(
          mesh, mesh.faces, all_faces(mesh), scale_of(mesh, height), s.u, s.v, s.offsets, options);
        ASSERT_FALSE(r.invalid_start) << what;
        EXPECT_LE(r.energy_after, r.energy_before) << what;
        if(call > 0)
          EXPECT_NEAR(r.energy_before, energy, 1e-12 * energy) << what << ": the state is kept as it was left";
        energy = r.energy_after;
        steps += r.iterations;
        expect_valid(mesh, s, height, what + ", call " + std::to_string(call));
        expect_same_boundary_rows(mesh, start, s);
        if(r.converged)
          break;
      }
      EXPECT_GT(steps, 0) << what;
      EXPECT_LT(mean_stretch(mesh, s, height), mean_stretch(mesh, start, height)) << what;
    }
}

// Steps that solve with an older factor: fewer factorizations than steps, energies
// strictly decreasing, a valid map, and the energy no higher than that of as many
// factorizations with a new factor each step.
TEST(GlobalStretchOptimizer, StepsWithAnOlderFactorDescendOnFewerFactorizations)
{
  const cyl::Tube_mesh mesh = tube_of_about(SMP::Tube_shape::Knot, 3000);
  const double height = 3.0; // too short for the knot: a strongly distorted start
  const State start = harmonic_state(mesh, height);
  auto run = [&](int steps_per_factorization, int iterations, State& s) {
    cyl::Global_optimizer_options options;
    options.max_iterations = iterations;
    options.relative_tolerance = 0; // every step allowed
    options.steps_per_factorization = steps_per_factorization;
    s = start;
    return cyl::minimize_symmetric_stretch(mesh, mesh.faces, all_faces(mesh), scale_of(mesh, height), s.u, s.v,
                                           s.offsets, options);
  };
  State fresh, reused;
  const cyl::Global_optimizer_result every_step = run(1, 6, fresh);
  const cyl::Global_optimizer_result every_fourth = run(4, 24, reused);
  ASSERT_FALSE(every_fourth.invalid_start);
  EXPECT_GT(every_fourth.iterations, every_step.iterations);
  EXPECT_LT(every_fourth.factorizations, every_fourth.iterations);
  for(std::size_t i = 1; i < every_fourth.energies.size(); ++i)
    EXPECT_LT(every_fourth.energies[i], every_fourth.energies[i - 1]) << "step " << i;
  expect_valid(mesh, reused, height, "steps per factorization 4");
  expect_same_boundary_rows(mesh, start, reused);
  EXPECT_LE(every_fourth.factorizations, every_step.factorizations + 1);
  EXPECT_LT(every_fourth.energy_after, every_step.energy_after);
}

TEST(GlobalStretchOptimizer, InvalidStartMovesNothing)
{
  const cyl::Tube_mesh mesh = tube_arrays(SMP::Tube_shape::Bent, 12, 10);
  const double height = 3;
  State s = harmonic_state(mesh, height);
  // fold the faces around an interior vertex by moving it across a neighbour
  const int vertex = 12 * 5 + 3, neighbour = 12 * 6 + 3;
  s.v[vertex] = s.v[neighbour] + 0.5 * (height - s.v[neighbour]);
  const State folded = s;
  const cyl::Global_optimizer_result r = cyl::minimize_symmetric_stretch(
    mesh, mesh.faces, all_faces(mesh), scale_of(mesh, height), s.u, s.v, s.offsets);
  EXPECT_TRUE(r.invalid_start);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(s.u, folded.u);
  EXPECT_EQ(s.v, folded.v);
  EXPECT_EQ(s.offsets, folded.offsets);
}

namespace {

struct Progressive_run
{
  SMP::Error_code code = SMP::OK;
  std::string message;
  cyl::Cylindrical_map map;
  cyl::Progressive_statistics statistics;
  std::vector<std::string> phases; // in the order they ended
};

/// The progressive method on `mesh` at `height` (0: its own choice, by `options`).
Progressive_run run_progressive(const cyl::Tube_mesh& mesh, const cyl::Progressive_options& options, double height)
{
  Progressive_run run;
  cyl::Progressive_parameterization method(mesh, options);
  run.map.height = height;
  run.code = method.run(run.map, run.message, [&run](const char* phase) { run.phases.push_back(phase); });
  run.statistics = method.statistics();
  return run;
}

/// The progressive method at the input's conformal modulus, which it solves itself, on
/// one thread and on two (in that order), `options` otherwise as given.
std::vector<Progressive_run> runs_at_conformal_height(const cyl::Tube_mesh& mesh, cyl::Progressive_options options)
{
  std::vector<Progressive_run> runs;
  options.conformal_height = true;
  for(int threads : {1, 2})
  {
    options.threads = threads;
    runs.push_back(run_progressive(mesh, options, 0));
  }
  return runs;
}

::testing::AssertionResult same_maps(const cyl::Cylindrical_map& a, const cyl::Cylindrical_map& b)
{
  if(a.height != b.height || a.u != b.u || a.v != b.v || a.turns != b.turns)
    return ::testing::AssertionFailure() << "the maps differ";
  return ::testing::AssertionSuccess();
}

} // namespace

TEST(GlobalStretchOptimizer, RunsOnACoarseLevelOfTheSplits)
{
  // With a low vertex limit the optimizer runs on the active faces of an intermediate
  // level of the progressive mesh, then the splits and sweeps go on.
  const cyl::Tube_mesh mesh = tube_of_about(SMP::Tube_shape::Knot, 3000);
  const double height = cyl::conformal_height(mesh);
  cyl::Progressive_options options;
  options.global_vertex_limit = 300;
  const Progressive_run run = run_progressive(mesh, options, height);
  ASSERT_EQ(run.code, SMP::OK) << run.message;
  const cyl::Progressive_statistics& stats = run.statistics;
  const cyl::Cylindrical_map& map = run.map;
  EXPECT_EQ(stats.global_vertices, 301);
  EXPECT_GT(stats.global_iterations, 0);
  EXPECT_LT(stats.global_energy_after, stats.global_energy_before);
  EXPECT_GE(stats.final_sweeps, 1);
  const auto check = cyl::check_map(mesh, map, cyl::corner_opposites(mesh));
  EXPECT_TRUE(check.valid) << check.message;
  const double linear = mean_stretch(mesh, harmonic_state(mesh, height), height);
  EXPECT_LT(cyl::measure_distortion(mesh, map).symmetric_stretch, linear);
}

TEST(GlobalStretchOptimizer, CascadeRunsFromCoarseToFineAndSkipsToTheFinestOnceSettled)
{
  // With a limit of 300 vertices the cascade's levels start past 75, 150 and 300
  // vertices (too coarse to end the cascade early); a level that converged before its
  // last step hands over to the finest.
  const cyl::Tube_mesh mesh = tube_of_about(SMP::Tube_shape::Knot, 3000);
  const double height = cyl::conformal_height(mesh);
  for(const std::vector<int>& steps : {std::vector<int>{48, 16, 8}, std::vector<int>{2, 2, 2}, std::vector<int>{48}})
  {
    cyl::Progressive_options options;
    options.global_vertex_limit = 300;
    options.global_level_steps = steps;
    const Progressive_run run = run_progressive(mesh, options, height);
    ASSERT_EQ(run.code, SMP::OK) << run.message;
    const cyl::Progressive_statistics& stats = run.statistics;
    const std::vector<int> thresholds = steps.size() == 1 ? std::vector<int>{300} : std::vector<int>{75, 150, 300};
    ASSERT_FALSE(stats.cascade_vertices.empty());
    ASSERT_EQ(stats.cascade_vertices.size(), stats.cascade_converged.size());
    ASSERT_EQ(stats.cascade_vertices.size(), stats.cascade_iterations.size());
    EXPECT_EQ(stats.cascade_vertices.front(), thresholds.front() + 1) << steps.size() << " levels";
    for(std::size_t k = 0; k < stats.cascade_vertices.size(); ++k)
    {
      const std::size_t level = std::find(thresholds.begin(), thresholds.end(), stats.cascade_vertices[k] - 1) -
                                thresholds.begin();
      ASSERT_LT(level, thresholds.size()) << "run " << k;
      const int budget = steps[level];
      EXPECT_LE(stats.cascade_iterations[k], budget);
      EXPECT_LT(stats.cascade_vertices[k], cyl::Progressive_options().cascade_end_vertices);
      if(level + 1 == thresholds.size())
        EXPECT_EQ(k + 1, stats.cascade_vertices.size()) << "run " << k << " ends the cascade";
      else if(k + 1 < stats.cascade_vertices.size())
      {
        const int next = stats.cascade_converged[k] ? thresholds.back() : thresholds[level + 1];
        EXPECT_EQ(stats.cascade_vertices[k + 1], next + 1) << "after run " << k;
      }
      else
        ADD_FAILURE() << "the cascade stopped after run " << k << " before its finest level";
    }
    if(steps == std::vector<int>{2, 2, 2}) // two steps cannot settle the first level: all three run
      EXPECT_EQ(stats.cascade_vertices.size(), 3u);
    const auto check = cyl::check_map(mesh, run.map, cyl::corner_opposites(mesh));
    EXPECT_TRUE(check.valid) << check.message;
  }
}

TEST(GlobalStretchOptimizer, CascadeEndsOnALevelThatConvergedEarlyForAlmostNoStretch)
{
  // A smooth tube converges in a few of the first level's steps; the finer levels would
  // gain next to nothing there (0.0001 to 0.013 % on the generated tubes at 20k faces).
  // A limit of 4000 vertices puts the levels past 1000, 2000 and 4000 vertices, and the
  // 3000-vertex knot is smaller than the last: without the early end, the optimizer runs
  // on the final mesh.
  const cyl::Tube_mesh mesh = tube_of_about(SMP::Tube_shape::Knot, 6000);
  const double height = cyl::conformal_height(mesh);
  cyl::Progressive_options options;
  options.global_vertex_limit = 4000;
  const Progressive_run ended = run_progressive(mesh, options, height);
  options.cascade_end_fraction = 0; // every level runs
  const Progressive_run full = run_progressive(mesh, options, height);
  ASSERT_EQ(ended.code, SMP::OK) << ended.message;
  ASSERT_EQ(full.code, SMP::OK) << full.message;
  ASSERT_EQ(ended.statistics.cascade_vertices, std::vector<int>{1001});
  EXPECT_TRUE(ended.statistics.cascade_converged.front());
  EXPECT_LE(ended.statistics.cascade_iterations.front(), 48 / 4);
  EXPECT_EQ(full.statistics.cascade_vertices.size(), 2u); // 1000 and the final mesh
  EXPECT_EQ(full.statistics.cascade_vertices.back(), mesh.number_of_vertices());
  for(const Progressive_run* run : {&ended, &full})
  {
    const auto check = cyl::check_map(mesh, run->map, cyl::corner_opposites(mesh));
    EXPECT_TRUE(check.valid) << check.message;
  }
  const double stretch_ended = cyl::measure_distortion(mesh, ended.map).symmetric_stretch;
  const double stretch_full = cyl::measure_distortion(mesh, full.map).symmetric_stretch;
  EXPECT_LT(stretch_ended, stretch_full * (1 + 2e-4));
}

TEST(GlobalStretchOptimizer, FinalSweepsRevisitOnlyWhereTheLastOneGained)
{
  // 10k vertices: past the cascade's last level, so the final sweeps run (four of them,
  // with no tolerance); the first visits every vertex, the later ones a part, and the
  // map stays valid.
  const cyl::Tube_mesh mesh = tube_of_about(SMP::Tube_shape::Bent, 20000);
  cyl::Progressive_options options;
  options.final_tolerance = 0;
  options.max_final_sweeps = 4;
  const Progressive_run run = run_progressive(mesh, options, cyl::conformal_height(mesh));
  ASSERT_EQ(run.code, SMP::OK) << run.message;
  const cyl::Progressive_statistics& stats = run.statistics;
  ASSERT_EQ(stats.final_sweeps, 4);
  ASSERT_EQ(stats.final_sweep_visits.size(), static_cast<std::size_t>(stats.final_sweeps));
  EXPECT_EQ(stats.final_sweep_visits.front(), static_cast<std::size_t>(mesh.number_of_vertices()));
  for(std::size_t k = 1; k < stats.final_sweep_visits.size(); ++k)
    EXPECT_LT(stats.final_sweep_visits[k], stats.final_sweep_visits.front()) << "sweep " << k;
  const auto check = cyl::check_map(mesh, run.map, cyl::corner_opposites(mesh));
  EXPECT_TRUE(check.valid) << check.message;
}

TEST(GlobalStretchOptimizer, ConformalHeightSolvedBesideTheProgressiveMeshIsTheInputsModulus)
{
  // The input's conformal modulus, solved while the progressive mesh is built (on a
  // second thread when there is one), is the same number as solved alone, and so is
  // the map; on one thread it is a phase of its own.
  const cyl::Tube_mesh mesh = tube_of_about(SMP::Tube_shape::Spring, 3000);
  const double modulus = cyl::conformal_height(mesh);
  const std::vector<Progressive_run> runs = runs_at_conformal_height(mesh, cyl::Progressive_options());
  for(int threads : {1, 2})
  {
    const Progressive_run& run = runs[threads - 1];
    ASSERT_EQ(run.code, SMP::OK) << run.message;
    EXPECT_EQ(run.statistics.heights.front(), modulus) << threads << " threads";
    EXPECT_EQ(run.map.height, modulus) << threads << " threads";
    ASSERT_GE(run.phases.size(), 2u);
    if(threads == 1)
      EXPECT_EQ(run.phases[0] + " " + run.phases[1], "height progressive_mesh");
#ifdef CGAL_LINKED_WITH_TBB
    else
      EXPECT_EQ(run.phases[0] + " " + run.phases[1], "progressive_mesh splits");
#endif
  }
  EXPECT_TRUE(same_maps(runs[0].map, runs[1].map));
}

namespace {

/// Whether the next `size` splits of `replay` (which applies them) could be settled in
/// any order: replayed one at a time, the stars and incident faces of a split's new
/// vertex and of its neighbours just after it are those at the end of the batch (the
/// later splits did not change them), and at the end no split's new vertex or neighbour
/// is in the closed 1-ring of another split's (what settling one writes, the other does
/// not read).
::testing::AssertionResult batch_is_independent(cyl::Progressive_mesh_replay& replay, std::size_t size)
{
  const std::size_t first = replay.next_split_index();
  std::vector<std::vector<int>> written(size); // per split: its new vertex and neighbours
  std::vector<std::vector<cyl::Vertex_star>> stars(size);
  std::vector<std::vector<std::vector<int>>> incident(size);
  for(std::size_t k = 0; k < size; ++k)
  {
    const cyl::Vertex_split& s = replay.apply_next_split();
    written[k] = replay.ordered_star(s.removed).neighbors;
    written[k].push_back(s.removed);
    for(int w : written[k])
    {
      stars[k].push_back(replay.ordered_star(w));
      incident[k].push_back(replay.incident_faces(w));
    }
  }
  std::map<int, std::size_t> owner; // moved vertex -> split
  for(std::size_t k = 0; k < size; ++k)
    for(std::size_t i = 0; i < written[k].size(); ++i)
    {
      const int w = written[k][i];
      const cyl::Vertex_star now = replay.ordered_star(w);
      if(now.neighbors != stars[k][i].neighbors || now.faces != stars[k][i].faces ||
         replay.incident_faces(w) != incident[k][i])
        return ::testing::AssertionFailure() << "split " << first + k << ": the star of vertex " << w
                                             << " changed later in its batch";
      if(!owner.emplace(w, k).second)
        return ::testing::AssertionFailure() << "splits " << first + owner[w] << " and " << first + k
                                             << " both move vertex " << w;
    }
  for(std::size_t k = 0; k < size; ++k)
    for(int w : written[k])
      for(int x : replay.ordered_star(w).neighbors)
      {
        const auto o = owner.find(x);
        if(o != owner.end() && o->second != k)
          return ::testing::AssertionFailure() << "split " << first + k << " reads vertex " << x << ", which split "
                                               << first + o->second << " of its batch moves";
      }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult batches_are_independent(const cyl::Progressive_mesh& pm, const std::vector<int>& sizes)
{
  cyl::Progressive_mesh_replay replay(pm);
  for(int size : sizes)
  {
    const ::testing::AssertionResult independent = batch_is_independent(replay, static_cast<std::size_t>(size));
    if(!independent)
      return independent;
  }
  if(replay.next_split_index() != pm.splits.size())
    return ::testing::AssertionFailure() << "the batches hold " << replay.next_split_index() << " of "
                                         << pm.splits.size() << " splits";
  return ::testing::AssertionSuccess();
}

} // namespace

TEST(ProgressiveSplits, BatchesOfDisjointRegionsGiveTheMapOfOneSplitAtATime)
{
  // Consecutive splits with disjoint regions are applied together and settled in
  // parallel, each as soon as it is applied while the main thread applies the later
  // ones (or in order, on one thread, after the later ones' topology changed): the
  // batches must be independent, checked on a replay of their own, the map must be that
  // of one split at a time, bit for bit, and the batches must be real.
  const cyl::Tube_mesh mesh = tube_of_about(SMP::Tube_shape::Knot, 40000);
  const double height = cyl::conformal_height(mesh);
  const auto run_with = [&](int batch_limit, int threads) {
    cyl::Progressive_options options;
    options.split_batch_limit = batch_limit;
    options.threads = threads;
    return run_progressive(mesh, options, height);
  };
  const Progressive_run one_at_a_time = run_with(1, 1);
  ASSERT_EQ(one_at_a_time.code, SMP::OK) << one_at_a_time.message;
  const std::size_t splits = one_at_a_time.statistics.split_batch_sizes.size();
  ASSERT_GT(splits, 10000u);
  const cyl::Progressive_mesh pm = cyl::build_progressive_mesh(mesh); // the method's own
  ASSERT_EQ(pm.splits.size(), splits);
  for(int threads : {1, 2})
  {
    const Progressive_run batched = run_with(64, threads);
    ASSERT_EQ(batched.code, SMP::OK) << threads << " threads: " << batched.message;
    EXPECT_LT(batched.statistics.split_batch_sizes.size(), splits / 4) << threads << " threads";
    EXPECT_TRUE(batches_are_independent(pm, batched.statistics.split_batch_sizes)) << threads << " threads";
    EXPECT_EQ(batched.statistics.exact_placements, one_at_a_time.statistics.exact_placements);
    EXPECT_TRUE(same_maps(batched.map, one_at_a_time.map)) << threads << " threads";
  }
}

namespace {

/// Claims a batch from every `stride`-th split of the progressive mesh of `mesh`, and
/// from every split that a split of the vertex it re-inserts follows within 8 splits
/// (that vertex is not in the topology yet when the batch is claimed), and checks each
/// batch on a replay of its own. Returns how many of those splits were followed at once.
std::size_t check_batches_from(const cyl::Tube_mesh& mesh, std::size_t stride, std::size_t& longest)
{
  const cyl::Progressive_mesh pm = cyl::build_progressive_mesh(mesh);
  std::vector<std::size_t> inserted_by(pm.number_of_vertices, pm.splits.size());
  std::vector<char> start(pm.splits.size(), 0);
  std::size_t followed_at_once = 0;
  for(std::size_t i = 0; i < pm.splits.size(); ++i)
  {
    const std::size_t previous = inserted_by[pm.splits[i].kept];
    if(previous < i && i - previous <= 8)
      start[previous] = 1;
    followed_at_once += (previous + 1 == i) ? 1 : 0;
    inserted_by[pm.splits[i].removed] = i;
    start[i] = start[i] || i % stride == 0;
  }
  cyl::Progressive_mesh_replay replay(pm);
  cyl::Split_batcher batcher;
  for(std::size_t i = 0; i < pm.splits.size(); ++i, replay.apply_next_split())
  {
    if(!start[i])
      continue;
    const std::vector<std::size_t>& batch = batcher.claim(replay, i, 64);
    EXPECT_FALSE(batch.empty()) << "from split " << i;
    for(std::size_t k = 0; k < batch.size(); ++k)
      EXPECT_EQ(batch[k], i + k);
    cyl::Progressive_mesh_replay probe = replay;
    EXPECT_TRUE(batch_is_independent(probe, batch.size())) << "batch from split " << i;
    longest = std::max(longest, batch.size());
  }
  EXPECT_EQ(batcher.claim(replay, pm.splits.size(), 64).size(), 0u);
  return followed_at_once;
}

} // namespace

TEST(ProgressiveSplits, ClaimedBatchesAreIndependentWhereverTheyStart)
{
  // From every split of small tubes whose progressive meshes split a vertex right after
  // re-inserting it, and from many splits of a large one.
  std::size_t followed_at_once = 0, longest = 0;
  for(const auto& tube : {std::make_pair(SMP::Tube_shape::Knot, 600), std::make_pair(SMP::Tube_shape::Spring, 800),
                          std::make_pair(SMP::Tube_shape::Bent, 3200)})
  {
    followed_at_once += check_batches_from(tube_of_about(tube.first, tube.second), 1, longest);
  }
  EXPECT_GT(followed_at_once, 0u);
  check_batches_from(tube_of_about(SMP::Tube_shape::Knot, 40000), 61, longest);
  EXPECT_GE(longest, 16u);
}

namespace {

struct Compared
{
  double progressive = 0, linear = 0;
  std::size_t flipped = 0;
};

template <class NamedParameters>
Compared compare_with_linear(SMP::Tube_shape shape, int faces, const NamedParameters& np)
{
  Compared c;
  Mesh mesh;
  SMP::make_tube(shape, faces, mesh);
  const auto bhd = SMP::first_boundary_halfedge(mesh);
  const UV_map uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  const Turns_map turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  SMP::Cylindrical_parameterizer_3<Mesh, Turns_map> progressive(turns, np);
  EXPECT_EQ(progressive.parameterize(mesh, bhd, uv), SMP::OK) << progressive.report().message;
  const double height = progressive.report().height;
  EXPECT_TRUE(SMP::check_cylindrical_parameterization(mesh, bhd, uv, turns, height).valid);
  const SMP::Cylindrical_distortion p = SMP::measure_cylindrical_distortion(mesh, uv, turns, height);
  c.progressive = p.symmetric_stretch;
  c.flipped = p.flipped_faces;

  const UV_map uv_linear = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv_linear").first;
  const Turns_map turns_linear = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns_linear", 0).first;
  SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> linear(turns_linear, np);
  EXPECT_EQ(linear.parameterize(mesh, bhd, uv_linear), SMP::OK) << linear.report().message;
  // the same conformal modulus: the linear map solves it by preconditioned conjugate
  // gradients, the progressive method by a factorization
  EXPECT_NEAR(linear.report().height, height, 1e-10 * height);
  c.linear = SMP::measure_cylindrical_distortion(mesh, uv_linear, turns_linear, height).symmetric_stretch;
  return c;
}

} // namespace

TEST(GlobalStretchOptimizer, ProgressiveBeatsTheLinearMapOnLongTubes)
{
  // The tubes on which vertex sweeps alone stalled far above the linear map.
  for(SMP::Tube_shape shape : {SMP::Tube_shape::Knot, SMP::Tube_shape::Spring})
  {
    const Compared c = compare_with_linear(shape, 5000, SMP::parameters::automatic_cylinder_height(true));
    EXPECT_EQ(c.flipped, 0u);
    EXPECT_LT(c.progressive, c.linear) << SMP::tube_shape_name(shape);
  }
}

TEST(GlobalStretchOptimizer, ProgressiveBeatsTheLinearMapOnEveryTube)
{
  for(SMP::Tube_shape shape : SMP::all_tube_shapes)
  {
    const std::string name = SMP::tube_shape_name(shape);
    // On the straight cylinder the linear map is the minimum itself (by symmetry, for any
    // height): the progressive one can only match it, to the optimizer's tolerance.
    const double slack = (shape == SMP::Tube_shape::Straight) ? 1e-9 : 0.0;
    const Compared automatic = compare_with_linear(shape, 3000, SMP::parameters::automatic_cylinder_height(true));
    EXPECT_EQ(automatic.flipped, 0u) << name;
    EXPECT_LT(automatic.progressive, automatic.linear * (1 + slack))
      << name << ", automatic height: " << std::setprecision(12) << automatic.progressive << " vs " << automatic.linear;
    const Compared fixed = compare_with_linear(shape, 3000, SMP::parameters::cylinder_height(3.0));
    EXPECT_EQ(fixed.flipped, 0u) << name;
    EXPECT_LT(fixed.progressive, fixed.linear * (1 + slack))
      << name << ", h = 3: " << std::setprecision(12) << fixed.progressive << " vs " << fixed.linear;
  }
}
