// Tests of Tubular_surface_generators.h and of the broken inputs of broken_inputs.h. Every
// generated tube must be a valid, connected, outward-oriented triangle mesh with exactly
// two boundaries, Euler characteristic 0, no degenerate face and no self-intersection, its
// start boundary where first_boundary_halfedge() says; every broken input must have
// exactly the defect it is named after, so that the checker's tests can rely on it.
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include "broken_inputs.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace {

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace TS = CGAL::Surface_mesh_parameterization::test_surfaces;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
typedef boost::graph_traits<Mesh>::face_descriptor face_descriptor;

const double pi = 3.14159265358979323846;

int euler_characteristic(const Mesh& m)
{
  return int(num_vertices(m)) - int(num_edges(m)) + int(num_faces(m));
}

std::vector<halfedge_descriptor> boundary_cycles(const Mesh& m)
{
  std::vector<halfedge_descriptor> cycles;
  PMP::extract_boundary_cycles(m, std::back_inserter(cycles));
  return cycles;
}

std::vector<vertex_descriptor> cycle_vertices(halfedge_descriptor h, const Mesh& m)
{
  std::vector<vertex_descriptor> vs;
  for(halfedge_descriptor g : CGAL::halfedges_around_face(h, m))
    vs.push_back(target(g, m));
  return vs;
}

std::size_t component_count(const Mesh& m)
{
  Mesh copy = m;
  Mesh::Property_map<face_descriptor, std::size_t> ids =
    copy.add_property_map<face_descriptor, std::size_t>("f:component", 0).first;
  return PMP::connected_components(copy, ids);
}

std::size_t degenerate_face_count(const Mesh& m)
{
  std::size_t n = 0;
  for(face_descriptor f : faces(m))
    if(PMP::is_degenerate_triangle_face(f, m))
      ++n;
  return n;
}

std::size_t non_manifold_vertex_count(const Mesh& m)
{
  std::vector<halfedge_descriptor> umbrellas;
  PMP::non_manifold_vertices(m, std::back_inserter(umbrellas));
  return umbrellas.size();
}

double det(const Point& a, const Point& b, const Point& c)
{
  return a.x() * (b.y() * c.z() - b.z() * c.y()) - a.y() * (b.x() * c.z() - b.z() * c.x())
         + a.z() * (b.x() * c.y() - b.y() * c.x());
}

/// The signed volume enclosed by the mesh closed by a fan on each boundary loop, from the
/// loop's centroid: positive if and only if the (consistently oriented) faces point out.
double capped_volume(const Mesh& m)
{
  double six_v = 0;
  for(face_descriptor f : faces(m))
  {
    const halfedge_descriptor h = halfedge(f, m);
    six_v += det(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m)));
  }
  for(halfedge_descriptor c : boundary_cycles(m))
  {
    double x = 0, y = 0, z = 0;
    std::size_t n = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(c, m))
    {
      const Point& p = m.point(target(h, m));
      x += p.x();
      y += p.y();
      z += p.z();
      ++n;
    }
    const Point center(x / n, y / n, z / n);
    // The missing face of a border halfedge a -> b is the cap triangle (a, b, center).
    for(halfedge_descriptor h : CGAL::halfedges_around_face(c, m))
      six_v += det(m.point(source(h, m)), m.point(target(h, m)), center);
  }
  return six_v / 6;
}

/// The mean and the largest ratio of longest to shortest edge over the faces.
std::pair<double, double> edge_ratios(const Mesh& m)
{
  double sum = 0, largest = 0;
  for(face_descriptor f : faces(m))
  {
    double lo = 1e300, hi = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m), m))
    {
      const double l =
        std::sqrt(CGAL::squared_distance(m.point(source(h, m)), m.point(target(h, m))));
      lo = (std::min)(lo, l);
      hi = (std::max)(hi, l);
    }
    sum += hi / lo;
    largest = (std::max)(largest, hi / lo);
  }
  return {sum / num_faces(m), largest};
}

/// Everything a generated tube with rings of `n_around` vertices must satisfy. The
/// geometric checks (orientation by the capped volume, self-intersections) need a
/// resolution that resolves the shape.
void expect_valid_tube(const Mesh& m, int n_around, bool check_geometry)
{
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  EXPECT_EQ(euler_characteristic(m), 0);
  EXPECT_EQ(component_count(m), 1u);
  EXPECT_EQ(non_manifold_vertex_count(m), 0u);
  EXPECT_EQ(degenerate_face_count(m), 0u);
  if(check_geometry)
  {
    EXPECT_GT(capped_volume(m), 0) << "faces must point out of the tube";
    EXPECT_FALSE(PMP::does_self_intersect(m));
  }

  const std::vector<halfedge_descriptor> cycles = boundary_cycles(m);
  ASSERT_EQ(cycles.size(), 2u);
  for(halfedge_descriptor c : cycles)
    EXPECT_EQ(cycle_vertices(c, m).size(), std::size_t(n_around));

  // The start boundary: ring 0, vertices 0 .. n_around - 1; the other one is the last ring.
  const halfedge_descriptor h = SMP::first_boundary_halfedge(m);
  ASSERT_NE(h, boost::graph_traits<Mesh>::null_halfedge());
  EXPECT_TRUE(is_border(h, m));
  EXPECT_EQ(std::size_t(target(h, m)), 0u);
  const std::vector<vertex_descriptor> start = cycle_vertices(h, m);
  EXPECT_EQ(start.size(), std::size_t(n_around));
  for(vertex_descriptor v : start)
    EXPECT_LT(std::size_t(v), std::size_t(n_around));
  for(halfedge_descriptor c : cycles)
  {
    if(std::size_t(target(c, m)) < std::size_t(n_around))
      continue;
    for(vertex_descriptor v : cycle_vertices(c, m))
      EXPECT_GE(std::size_t(v), num_vertices(m) - n_around);
  }
}

// ---------------------------------------------------------------------------------------
// Every shape at two resolutions.

struct Shape_and_target
{
  SMP::Tube_shape shape;
  int target_faces;
};

void PrintTo(const Shape_and_target& p, std::ostream* os)
{
  *os << SMP::tube_shape_name(p.shape) << " with " << p.target_faces << " faces";
}

class Tube_shapes : public ::testing::TestWithParam<Shape_and_target>
{
};

TEST_P(Tube_shapes, is_a_valid_outward_tube_near_the_target_size)
{
  const Shape_and_target p = GetParam();
  Mesh m;
  SMP::make_tube(p.shape, p.target_faces, m);
  const std::pair<int, int> resolution = SMP::tube_resolution(p.shape, p.target_faces);
  ASSERT_EQ(num_vertices(m), std::size_t(resolution.first) * (resolution.second + 1));
  ASSERT_EQ(num_faces(m), 2 * std::size_t(resolution.first) * resolution.second);
  EXPECT_NEAR(double(num_faces(m)), double(p.target_faces), 0.05 * p.target_faces);
  expect_valid_tube(m, resolution.first, true);

  // Close to equilateral: right isosceles halves of squares would give a mean ratio of 1.41.
  const std::pair<double, double> ratios = edge_ratios(m);
  EXPECT_LT(ratios.first, 1.25);
  EXPECT_LT(ratios.second, 1.6);
}

std::vector<Shape_and_target> all_shapes_and_targets()
{
  std::vector<Shape_and_target> cases;
  for(SMP::Tube_shape s : SMP::all_tube_shapes)
    for(int target : {2000, 20000})
      cases.push_back({s, target});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Tubular_surface_generators, Tube_shapes,
                         ::testing::ValuesIn(all_shapes_and_targets()),
                         [](const ::testing::TestParamInfo<Shape_and_target>& info) {
                           return std::string(SMP::tube_shape_name(info.param.shape)) + "_"
                                  + std::to_string(info.param.target_faces);
                         });

TEST(Tubular_surface_generators, face_counts_stay_within_five_percent_of_large_targets)
{
  for(SMP::Tube_shape s : SMP::all_tube_shapes)
    for(int target : {1000, 10000, 50000, 200000, 1000000})
    {
      const std::pair<int, int> r = SMP::tube_resolution(s, target);
      EXPECT_GE(r.first, 3);
      EXPECT_GE(r.second, 1);
      EXPECT_NEAR(2.0 * r.first * r.second, double(target), 0.05 * target)
        << SMP::tube_shape_name(s) << " " << r.first << " x " << r.second;
    }
}

TEST(Tubular_surface_generators, explicit_resolutions_down_to_the_smallest_tube)
{
  for(SMP::Tube_shape s : SMP::all_tube_shapes)
  {
    SCOPED_TRACE(SMP::tube_shape_name(s));
    Mesh m;
    SMP::make_tube(s, 5, 3, m);
    EXPECT_EQ(num_faces(m), 30u);
    expect_valid_tube(m, 5, false);
  }
  Mesh m;
  SMP::make_straight_tube(m, 1, 1, 3, 1);
  EXPECT_EQ(num_vertices(m), 6u);
  EXPECT_EQ(num_faces(m), 6u);
  expect_valid_tube(m, 3, true);
}

/// Calls the generator of `shape` with all its defaults; returns its default `n_around`.
int make_with_defaults(SMP::Tube_shape shape, Mesh& m)
{
  switch(shape)
  {
  case SMP::Tube_shape::Straight: SMP::make_straight_tube(m); return 32;
  case SMP::Tube_shape::Screwdriver: SMP::make_screwdriver_tube(m); return 32;
  case SMP::Tube_shape::Star_pipe: SMP::make_star_pipe(m); return 48;
  case SMP::Tube_shape::Bent: SMP::make_bent_tube(m); return 32;
  case SMP::Tube_shape::Spring: SMP::make_spring_tube(m); return 16;
  case SMP::Tube_shape::Knot: SMP::make_knot_tube(m); return 16;
  case SMP::Tube_shape::Head: SMP::make_head_surface(m); return 48;
  case SMP::Tube_shape::Bow: SMP::make_bow_tube(m); return 32;
  }
  return 0;
}

TEST(Tubular_surface_generators, shape_enum_uses_the_generators_defaults)
{
  std::set<std::string> names;
  for(SMP::Tube_shape s : SMP::all_tube_shapes)
  {
    SCOPED_TRACE(SMP::tube_shape_name(s));
    names.insert(SMP::tube_shape_name(s));
    Mesh by_function, by_enum;
    const int n_around = make_with_defaults(s, by_function);
    SMP::make_tube(s, n_around, 0, by_enum);
    ASSERT_EQ(num_vertices(by_function), num_vertices(by_enum));
    ASSERT_EQ(num_faces(by_function), num_faces(by_enum));
    for(vertex_descriptor v : vertices(by_enum))
      EXPECT_EQ(by_function.point(v), by_enum.point(v));
    expect_valid_tube(by_enum, n_around, true);
  }
  EXPECT_EQ(names.size(), std::size(SMP::all_tube_shapes));
}

TEST(Tubular_surface_generators, soup_and_mesh_agree)
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  SMP::make_tube_soup(SMP::Tube_shape::Knot, 3000, points, triangles);
  Mesh m;
  SMP::make_tube(SMP::Tube_shape::Knot, 3000, m);
  ASSERT_EQ(points.size(), num_vertices(m));
  ASSERT_EQ(triangles.size(), num_faces(m));
  for(vertex_descriptor v : vertices(m))
    EXPECT_EQ(m.point(v), Point(points[v][0], points[v][1], points[v][2]));
  std::size_t f = 0;
  for(face_descriptor fd : faces(m))
  {
    std::vector<std::size_t> corners;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(fd, m), m))
      corners.push_back(v);
    // Same triangle, same orientation, maybe another first corner.
    const std::array<std::size_t, 3>& t = triangles[f++];
    const auto first = std::find(corners.begin(), corners.end(), t[0]);
    ASSERT_NE(first, corners.end());
    std::rotate(corners.begin(), first, corners.end());
    EXPECT_EQ(corners, (std::vector<std::size_t>{t[0], t[1], t[2]}));
  }
}

TEST(Tubular_surface_generators, first_boundary_halfedge_of_an_empty_mesh_is_null)
{
  Mesh m;
  EXPECT_EQ(SMP::first_boundary_halfedge(m), boost::graph_traits<Mesh>::null_halfedge());
}

// ---------------------------------------------------------------------------------------
// Shape by shape.

TEST(Straight_tube, vertices_are_on_the_cylinder_at_their_grid_positions)
{
  const double R = 1.5, L = 5;
  const int n = 40, n_along = 30;
  Mesh m;
  SMP::make_straight_tube(m, R, L, n, n_along);
  expect_valid_tube(m, n, true);
  for(vertex_descriptor v : vertices(m))
  {
    const Point& p = m.point(v);
    const int i = int(std::size_t(v)) % n, j = int(std::size_t(v)) / n;
    EXPECT_NEAR(std::hypot(p.x(), p.y()), R, 1e-12);
    EXPECT_GE(p.z(), 0.0);
    EXPECT_LE(p.z(), L);
    EXPECT_NEAR(p.z(), L * j / n_along, 1e-12);
    // The analytic map: u = angle / 2π = (i + j/2) / n, modulo 1.
    const double u = std::atan2(p.y(), p.x()) / (2 * pi);
    const double expected = (i + 0.5 * j) / n;
    EXPECT_NEAR(std::remainder(u - expected, 1.0), 0.0, 1e-12);
  }
  // The capped polyhedron is close to the cylinder's volume.
  EXPECT_NEAR(capped_volume(m), pi * R * R * L, 0.01 * pi * R * R * L);
}

TEST(Straight_tube, automatic_n_along_gives_equilateral_triangles)
{
  Mesh m;
  SMP::make_straight_tube(m, 1, 4, 32);
  // n_along = round(aspect * n_around * 2 / sqrt 3) with aspect = 4 / 2π.
  EXPECT_EQ(num_vertices(m), 32u * 25u);
  double lo = 1e300, hi = 0;
  for(halfedge_descriptor h : halfedges(m))
  {
    const double l =
      std::sqrt(CGAL::squared_distance(m.point(source(h, m)), m.point(target(h, m))));
    lo = (std::min)(lo, l);
    hi = (std::max)(hi, l);
  }
  EXPECT_LT(hi / lo, 1.05);
}

TEST(Screwdriver_tube, has_a_thin_shaft_and_a_handle_three_times_as_thick)
{
  Mesh m;
  SMP::make_screwdriver_tube(m);
  double lo = 1e300, hi = 0;
  for(vertex_descriptor v : vertices(m))
  {
    const double r = std::hypot(m.point(v).x(), m.point(v).y());
    lo = (std::min)(lo, r);
    hi = (std::max)(hi, r);
  }
  EXPECT_NEAR(lo, 0.25, 1e-9);
  EXPECT_NEAR(hi, 0.75, 0.01);
  // The start boundary is the shaft's tip.
  for(vertex_descriptor v : cycle_vertices(SMP::first_boundary_halfedge(m), m))
    EXPECT_NEAR(std::hypot(m.point(v).x(), m.point(v).y()), 0.25, 1e-9);
}

TEST(Star_pipe, is_round_at_the_ends_and_a_star_in_the_middle)
{
  const int n = 60;
  Mesh m;
  SMP::make_star_pipe(m, 1, 4, 0.35, n, 0);
  const std::size_t rings = num_vertices(m) / n;
  auto radius = [&m](std::size_t i) {
    const Point& p = m.point(Mesh::Vertex_index(Mesh::size_type(i)));
    return std::hypot(p.x(), p.y());
  };
  for(std::size_t i = 0; i < std::size_t(n); ++i)
  {
    EXPECT_NEAR(radius(i), 1.0, 1e-12);
    EXPECT_NEAR(radius((rings - 1) * n + i), 1.0, 1e-12);
  }
  // The full star is on the middle rings; on even rings the points hit its tips and dips.
  double lo = 1e300, hi = 0;
  const std::size_t middle = (rings / 2) & ~std::size_t(1);
  for(std::size_t i = 0; i < std::size_t(n); ++i)
  {
    lo = (std::min)(lo, radius(middle * n + i));
    hi = (std::max)(hi, radius(middle * n + i));
  }
  EXPECT_NEAR(lo, 0.65, 1e-6);
  EXPECT_NEAR(hi, 1.35, 1e-6);
}

/// The smallest distance between a vertex of one boundary and a vertex of the other.
double distance_between_boundaries(const Mesh& m)
{
  const std::vector<halfedge_descriptor> cycles = boundary_cycles(m);
  double d = 1e300;
  for(vertex_descriptor a : cycle_vertices(cycles[0], m))
    for(vertex_descriptor b : cycle_vertices(cycles[1], m))
      d = (std::min)(d, std::sqrt(CGAL::squared_distance(m.point(a), m.point(b))));
  return d;
}

TEST(Curved_tubes, ends_stay_apart)
{
  Mesh m;
  SMP::make_bent_tube(m);
  EXPECT_GT(distance_between_boundaries(m), 1.0);
  SMP::make_knot_tube(m);
  EXPECT_GT(distance_between_boundaries(m), 0.5);
  SMP::make_spring_tube(m);
  EXPECT_GT(distance_between_boundaries(m), 5.0);
  SMP::make_bow_tube(m);
  EXPECT_GT(distance_between_boundaries(m), 4.0);
}

TEST(Spring_tube, turns_set_the_height)
{
  for(double turns : {1.0, 2.5, 4.0})
  {
    Mesh m;
    SMP::make_spring_tube(m, turns, 2, 0.5, 2, 12, 0);
    expect_valid_tube(m, 12, true);
    double top = -1e300;
    for(vertex_descriptor v : vertices(m))
      top = (std::max)(top, m.point(v).z());
    EXPECT_NEAR(top, 2 * turns + 0.5, 0.05);
  }
}

TEST(Head_surface, has_a_nose_so_it_is_not_a_surface_of_revolution)
{
  Mesh m;
  SMP::make_head_surface(m);
  double front = 0, back = 0;
  for(vertex_descriptor v : vertices(m))
  {
    front = (std::max)(front, m.point(v).x());
    back = (std::max)(back, -m.point(v).x());
  }
  EXPECT_GT(front, back + 0.15);
  // The neck (start) is wider than the crown hole.
  const std::vector<halfedge_descriptor> cycles = boundary_cycles(m);
  const halfedge_descriptor neck = SMP::first_boundary_halfedge(m);
  for(halfedge_descriptor c : cycles)
    if(std::size_t(target(c, m)) >= 48)
    {
      const Point& crown = m.point(target(c, m));
      const Point& base = m.point(target(neck, m));
      EXPECT_LT(std::hypot(crown.x(), crown.y()), 0.5 * std::hypot(base.x(), base.y()));
    }
}

// ---------------------------------------------------------------------------------------
// Broken inputs: each has its defect, and only that one where the others can be checked.

bool build(const TS::Polygon_soup& soup, Mesh& m)
{
  if(!PMP::is_polygon_soup_a_polygon_mesh(soup.polygons))
    return false;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, m);
  return CGAL::is_valid_polygon_mesh(m);
}

std::map<std::pair<std::size_t, std::size_t>, int> polygons_per_edge(const TS::Polygon_soup& soup)
{
  std::map<std::pair<std::size_t, std::size_t>, int> count;
  for(const std::vector<std::size_t>& f : soup.polygons)
    for(std::size_t i = 0; i < f.size(); ++i)
    {
      const std::size_t a = f[i], b = f[(i + 1) % f.size()];
      ++count[{(std::min)(a, b), (std::max)(a, b)}];
    }
  return count;
}

/// The number of fans of polygons around vertex `v`: groups of its polygons connected
/// through edges incident to `v`. A manifold vertex has one.
int fan_count(const TS::Polygon_soup& soup, std::size_t v)
{
  std::vector<std::size_t> around;
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
    if(std::find(soup.polygons[f].begin(), soup.polygons[f].end(), v) != soup.polygons[f].end())
      around.push_back(f);
  auto neighbours = [&soup, v](std::size_t f) {
    std::set<std::size_t> n;
    const std::vector<std::size_t>& p = soup.polygons[f];
    for(std::size_t i = 0; i < p.size(); ++i)
      if(p[i] == v)
      {
        n.insert(p[(i + 1) % p.size()]);
        n.insert(p[(i + p.size() - 1) % p.size()]);
      }
    return n;
  };
  std::vector<int> group(around.size(), -1);
  int groups = 0;
  for(std::size_t start = 0; start < around.size(); ++start)
  {
    if(group[start] >= 0)
      continue;
    std::vector<std::size_t> stack = {start};
    group[start] = groups;
    while(!stack.empty())
    {
      const std::size_t a = stack.back();
      stack.pop_back();
      const std::set<std::size_t> na = neighbours(around[a]);
      for(std::size_t b = 0; b < around.size(); ++b)
      {
        if(group[b] >= 0)
          continue;
        const std::set<std::size_t> nb = neighbours(around[b]);
        if(std::any_of(na.begin(), na.end(), [&nb](std::size_t x) { return nb.count(x) > 0; }))
        {
          group[b] = groups;
          stack.push_back(b);
        }
      }
    }
    ++groups;
  }
  return groups;
}

TEST(Broken_inputs, disk_has_one_boundary)
{
  Mesh m;
  ASSERT_TRUE(build(TS::make_broken_disk(), m));
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  EXPECT_EQ(boundary_cycles(m).size(), 1u);
  EXPECT_EQ(euler_characteristic(m), 1);
  EXPECT_EQ(degenerate_face_count(m), 0u);
}

TEST(Broken_inputs, sphere_is_closed)
{
  Mesh m;
  ASSERT_TRUE(build(TS::make_broken_sphere(), m));
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_EQ(boundary_cycles(m).size(), 0u);
  EXPECT_EQ(euler_characteristic(m), 2);
  EXPECT_GT(capped_volume(m), 0);
  EXPECT_FALSE(PMP::does_self_intersect(m));
}

TEST(Broken_inputs, torus_is_closed_of_genus_one)
{
  Mesh m;
  ASSERT_TRUE(build(TS::make_broken_torus(), m));
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_EQ(euler_characteristic(m), 0);
  EXPECT_EQ(component_count(m), 1u);
  EXPECT_GT(capped_volume(m), 0);
  EXPECT_FALSE(PMP::does_self_intersect(m));
}

TEST(Broken_inputs, tube_with_a_hole_has_three_boundaries)
{
  Mesh m;
  ASSERT_TRUE(build(TS::make_broken_three_boundaries(), m));
  EXPECT_EQ(boundary_cycles(m).size(), 3u);
  EXPECT_EQ(euler_characteristic(m), -1);
  EXPECT_EQ(component_count(m), 1u);
}

TEST(Broken_inputs, two_tubes_are_two_components)
{
  Mesh m;
  ASSERT_TRUE(build(TS::make_broken_two_components(), m));
  EXPECT_EQ(component_count(m), 2u);
  EXPECT_EQ(boundary_cycles(m).size(), 4u);
  EXPECT_EQ(euler_characteristic(m), 0);
  EXPECT_FALSE(PMP::does_self_intersect(m));
}

TEST(Broken_inputs, pinched_tube_has_a_boundary_of_two_vertices)
{
  Mesh m;
  TS::make_broken_two_vertex_boundary(m);
  // A valid halfedge structure, but not a valid CGAL polygon mesh: that requires every
  // cycle of halfedges, borders included, to have at least 3 of them.
  EXPECT_TRUE(m.is_valid(false));
  EXPECT_TRUE(CGAL::is_valid_halfedge_graph(m));
  EXPECT_TRUE(CGAL::is_valid_face_graph(m));
  EXPECT_FALSE(CGAL::is_valid_polygon_mesh(m));
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  EXPECT_EQ(euler_characteristic(m), 0);
  EXPECT_EQ(non_manifold_vertex_count(m), 0u);
  std::vector<std::size_t> sizes;
  for(halfedge_descriptor c : boundary_cycles(m))
    sizes.push_back(cycle_vertices(c, m).size());
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{2, 3}));
  // The start boundary is still the full ring.
  EXPECT_EQ(cycle_vertices(SMP::first_boundary_halfedge(m), m).size(), 3u);
}

TEST(Broken_inputs, hourglass_apex_is_a_non_manifold_vertex)
{
  const TS::Polygon_soup soup = TS::make_broken_nonmanifold_vertex();
  EXPECT_FALSE(PMP::is_polygon_soup_a_polygon_mesh(soup.polygons));
  int non_manifold = 0;
  for(std::size_t v = 0; v < soup.points.size(); ++v)
  {
    if(fan_count(soup, v) == 1)
      continue;
    ++non_manifold;
    EXPECT_EQ(fan_count(soup, v), 2);
    EXPECT_EQ(soup.points[v], (std::array<double, 3>{0, 0, 0}));
  }
  EXPECT_EQ(non_manifold, 1);
  for(const auto& e : polygons_per_edge(soup))
    EXPECT_LE(e.second, 2);
  // Split at the apex (as orient_polygon_soup does), it is two cones of one boundary each.
  std::vector<Point> points;
  for(const std::array<double, 3>& p : soup.points)
    points.push_back(Point(p[0], p[1], p[2]));
  std::vector<std::vector<std::size_t>> polygons = soup.polygons;
  PMP::orient_polygon_soup(points, polygons);
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
  EXPECT_EQ(component_count(m), 2u);
  EXPECT_EQ(boundary_cycles(m).size(), 2u);
}

TEST(Broken_inputs, fin_makes_an_edge_with_three_triangles)
{
  const TS::Polygon_soup soup = TS::make_broken_nonmanifold_edge();
  EXPECT_FALSE(PMP::is_polygon_soup_a_polygon_mesh(soup.polygons));
  int three = 0;
  for(const auto& e : polygons_per_edge(soup))
  {
    EXPECT_LE(e.second, 3);
    if(e.second == 3)
      ++three;
  }
  EXPECT_EQ(three, 1);
}

TEST(Broken_inputs, one_quad_among_triangles)
{
  const TS::Polygon_soup soup = TS::make_broken_quad_face();
  std::size_t quads = 0;
  for(const std::vector<std::size_t>& f : soup.polygons)
  {
    EXPECT_TRUE(f.size() == 3 || f.size() == 4);
    quads += (f.size() == 4);
  }
  EXPECT_EQ(quads, 1u);
  Mesh m;
  ASSERT_TRUE(build(soup, m));
  EXPECT_FALSE(CGAL::is_triangle_mesh(m));
  EXPECT_EQ(boundary_cycles(m).size(), 2u);
  EXPECT_EQ(euler_characteristic(m), 0);
}

TEST(Broken_inputs, one_point_is_nan)
{
  const TS::Polygon_soup soup = TS::make_broken_nan_point();
  std::size_t non_finite = 0;
  for(const std::array<double, 3>& p : soup.points)
    non_finite += !(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
  EXPECT_EQ(non_finite, 1u);
  EXPECT_TRUE(std::isnan(soup.points[TS::detail::tube_vertex(5, 6)][0]));
  // The connectivity is a good tube: only the coordinate is wrong.
  EXPECT_TRUE(PMP::is_polygon_soup_a_polygon_mesh(soup.polygons));
}

TEST(Broken_inputs, one_face_has_zero_area)
{
  Mesh m;
  ASSERT_TRUE(build(TS::make_broken_degenerate_face(), m));
  EXPECT_EQ(degenerate_face_count(m), 1u);
  EXPECT_EQ(boundary_cycles(m).size(), 2u);
  EXPECT_EQ(euler_characteristic(m), 0);
  EXPECT_EQ(non_manifold_vertex_count(m), 0u);
}

TEST(Broken_inputs, tube_with_a_handle_has_genus_one)
{
  Mesh m;
  ASSERT_TRUE(build(TS::make_broken_genus_one(), m));
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  EXPECT_EQ(boundary_cycles(m).size(), 2u);
  EXPECT_EQ(euler_characteristic(m), -2);
  EXPECT_EQ(component_count(m), 1u);
  EXPECT_EQ(non_manifold_vertex_count(m), 0u);
  EXPECT_EQ(degenerate_face_count(m), 0u);
  EXPECT_GT(capped_volume(m), 0);
  EXPECT_FALSE(PMP::does_self_intersect(m));
}

TEST(Broken_inputs, boundary_ear_has_all_corners_on_the_start_boundary)
{
  Mesh m;
  ASSERT_TRUE(build(TS::make_repairable_boundary_ear(), m));
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  EXPECT_EQ(euler_characteristic(m), 0);
  EXPECT_EQ(boundary_cycles(m).size(), 2u);
  EXPECT_EQ(degenerate_face_count(m), 0u);
  EXPECT_GT(capped_volume(m), 0);
  EXPECT_FALSE(PMP::does_self_intersect(m));
  const std::vector<vertex_descriptor> start = cycle_vertices(SMP::first_boundary_halfedge(m), m);
  const std::set<vertex_descriptor> on_start(start.begin(), start.end());
  std::size_t ears = 0;
  for(face_descriptor f : faces(m))
  {
    std::size_t n = 0;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, m), m))
      n += on_start.count(v);
    ears += (n == 3);
  }
  EXPECT_EQ(ears, 1u);
}

TEST(Broken_inputs, soups_round_trip_through_off_files)
{
  const std::string path = ::testing::TempDir() + "cylindrical_generators_quad.off";
  const TS::Polygon_soup soup = TS::make_broken_quad_face();
  ASSERT_TRUE(TS::write_soup_off(path, soup));
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  ASSERT_TRUE(CGAL::IO::read_OFF(path, points, polygons));
  ASSERT_EQ(points.size(), soup.points.size());
  EXPECT_EQ(polygons, soup.polygons);
  for(std::size_t i = 0; i < points.size(); ++i)
    EXPECT_EQ(points[i], Point(soup.points[i][0], soup.points[i][1], soup.points[i][2]));

  const std::string nan_path = ::testing::TempDir() + "cylindrical_generators_nan.off";
  ASSERT_TRUE(TS::write_soup_off(nan_path, TS::make_broken_nan_point()));
  std::ifstream in(nan_path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("nan"), std::string::npos);
}

} // namespace
