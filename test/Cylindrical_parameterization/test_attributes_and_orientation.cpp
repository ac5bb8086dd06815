// Tests of the maps that carry data: attribute images (a coordinate as attribute gives
// the position channel bit for bit, scalar and vector value types, a linear function is
// reproduced), and the orientation (the boundary nearest a point maps to v = 0 for each
// end, the rotation puts the chosen vertex at u = 0, keeps the map valid, the unrolled
// edges and the stretch).
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_attribute_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_orientation.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Point_2 = Kernel::Point_2;
using Point_3 = Kernel::Point_3;
using Vector_3 = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using Vertex = Mesh::Vertex_index;
using Halfedge = Mesh::Halfedge_index;
using UV_map = Mesh::Property_map<Vertex, Point_2>;
using Turns_map = Mesh::Property_map<Halfedge, int>;

namespace {

struct Mapped
{
  Mesh mesh;
  UV_map uv;
  Turns_map turns;
  Halfedge bhd;
  double height = 0;
};

// `shape` mapped by the linear (harmonic) method, or by the progressive one, with the
// boundary of `bhd` (by default the first) at v = 0.
void map_tube(Mapped& t, bool progressive, Halfedge bhd = Halfedge())
{
  t.uv = t.mesh.add_property_map<Vertex, Point_2>("v:uv").first;
  t.turns = t.mesh.add_property_map<Halfedge, int>("h:turns", 0).first;
  t.bhd = bhd == Halfedge() ? SMP::first_boundary_halfedge(t.mesh) : bhd;
  SMP::Error_code code;
  if(progressive)
  {
    SMP::Cylindrical_parameterizer_3<Mesh, Turns_map> p(t.turns, SMP::parameters::cylinder_height(2.0));
    code = p.parameterize(t.mesh, t.bhd, t.uv);
    t.height = p.report().height;
  }
  else
  {
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> p(t.turns, SMP::parameters::cylinder_height(2.0));
    code = p.parameterize(t.mesh, t.bhd, t.uv);
    t.height = p.report().height;
  }
  ASSERT_EQ(code, SMP::OK);
  ASSERT_TRUE(SMP::check_cylindrical_parameterization(t.mesh, t.bhd, t.uv, t.turns, t.height).valid);
}

} // namespace

TEST(AttributeImage, CoordinateAttributesGiveThePositionChannelsBitForBit)
{
  Mapped t;
  SMP::make_tube(SMP::Tube_shape::Knot, 3000, t.mesh);
  map_tube(t, false);
  const SMP::Cylindrical_point_location<Mesh> locator(t.mesh, t.uv, t.turns, t.height);
  const auto geometry = SMP::make_cylindrical_geometry_image(locator, 65, 33);

  // a scalar: x; a std::array: (z, x, y); a CGAL vector: the point from the origin
  auto x = t.mesh.add_property_map<Vertex, double>("v:x").first;
  auto zxy = t.mesh.add_property_map<Vertex, std::array<double, 3>>("v:zxy").first;
  auto vector = t.mesh.add_property_map<Vertex, Vector_3>("v:vector").first;
  for(Vertex v : vertices(t.mesh))
  {
    const Point_3& p = t.mesh.point(v);
    x[v] = p.x();
    zxy[v] = {p.z(), p.x(), p.y()};
    vector[v] = p - CGAL::ORIGIN;
  }
  const auto xs = SMP::make_cylindrical_attribute_image(t.mesh, locator, x, 65, 33);
  const auto permuted = SMP::make_cylindrical_attribute_image(t.mesh, locator, zxy, 65, 33);
  const auto vectors = SMP::make_cylindrical_attribute_image(t.mesh, locator, vector, 65, 33);
  ASSERT_EQ(xs.channels, 1u);
  ASSERT_EQ(permuted.channels, 3u);
  ASSERT_EQ(vectors.channels, 3u);
  EXPECT_EQ(xs.nu, 65);
  EXPECT_EQ(xs.nv, 33);
  EXPECT_EQ(xs.height, geometry.height);
  std::size_t differing = 0;
  for(int j = 0; j < 33; ++j)
    for(int i = 0; i < 65; ++i)
    {
      const auto p = geometry.position(i, j);
      differing += xs.value(i, j) != p[0];
      differing += permuted.value(i, j, 0) != p[2] || permuted.value(i, j, 1) != p[0] || permuted.value(i, j, 2) != p[1];
      differing += vectors.value(i, j, 0) != p[0] || vectors.value(i, j, 1) != p[1] || vectors.value(i, j, 2) != p[2];
    }
  EXPECT_EQ(differing, 0u);
}

TEST(AttributeImage, LinearFunctionIsReproducedAndVerticesGiveTheirValues)
{
  // Barycentric interpolation is exact for a linear function of the position: a float
  // attribute gives the function at the sample to float precision.
  Mapped t;
  SMP::make_straight_tube(t.mesh, 1.0, 4.0, 16, 8);
  map_tube(t, true);
  const SMP::Cylindrical_point_location<Mesh> locator(t.mesh, t.uv, t.turns, t.height);
  auto f = t.mesh.add_property_map<Vertex, float>("v:f").first;
  auto linear = [](double x, double y, double z) { return 2 * x - y + 0.5 * z + 1; };
  for(Vertex v : vertices(t.mesh))
    f[v] = static_cast<float>(linear(t.mesh.point(v).x(), t.mesh.point(v).y(), t.mesh.point(v).z()));
  const auto geometry = SMP::make_cylindrical_geometry_image(locator, 40, 20);
  const auto image = SMP::make_cylindrical_attribute_image(t.mesh, locator, f, 40, 20);
  double worst = 0;
  for(int j = 0; j < 20; ++j)
    for(int i = 0; i < 40; ++i)
    {
      const auto p = geometry.position(i, j);
      worst = std::max(worst, std::abs(image.value(i, j) - linear(p[0], p[1], p[2])));
    }
  EXPECT_LT(worst, 1e-5);
  // the periodic column repeats the first one
  for(int j = 0; j < 20; ++j)
    EXPECT_NEAR(image.value(39, j), image.value(0, j), 1e-5);
}

TEST(Orientation, EachEndAsStartBoundaryMapsToVZero)
{
  // the straight tube runs from z = 0 to z = 4: a point beyond either end picks that end
  for(const double z : {-1.0, 5.0})
  {
    Mapped t;
    SMP::make_straight_tube(t.mesh, 1.0, 4.0, 12, 6);
    const Halfedge bhd = SMP::nearest_border_halfedge(t.mesh, Point_3(0.3, 0.2, z));
    ASSERT_TRUE(is_border(bhd, t.mesh));
    map_tube(t, false, bhd);
    const double end = z < 0 ? 0.0 : 4.0;
    std::size_t at_zero = 0, wrong = 0;
    for(Vertex v : vertices(t.mesh))
    {
      if(!t.mesh.is_border(v))
        continue;
      const bool on_start = std::abs(t.mesh.point(v).z() - end) < 1e-12;
      at_zero += on_start;
      wrong += on_start ? t.uv[v].y() != 0.0 : t.uv[v].y() != t.height;
    }
    EXPECT_EQ(at_zero, 12u);
    EXPECT_EQ(wrong, 0u);
  }
}

TEST(Orientation, RotationPutsTheOriginAtUZeroAndKeepsTheStretch)
{
  Mapped t;
  SMP::make_tube(SMP::Tube_shape::Bent, 1500, t.mesh);
  map_tube(t, true);
  const auto before = SMP::measure_cylindrical_distortion(t.mesh, t.uv, t.turns, t.height);
  std::vector<double> lengths;
  for(Halfedge h : halfedges(t.mesh))
    lengths.push_back(SMP::Cylinder_domain_traits::delta_u(t.uv[source(h, t.mesh)].x(), t.uv[target(h, t.mesh)].x(),
                                                           t.turns[h]));

  // a landmark off the v = 0 boundary: its nearest boundary vertex goes to u = 0
  const Point_3 landmark(10, -3, 2);
  const Vertex origin = SMP::nearest_boundary_vertex(t.mesh, t.bhd, landmark);
  ASSERT_TRUE(t.mesh.is_border(origin));
  double best = std::numeric_limits<double>::infinity();
  for(Halfedge h : CGAL::halfedges_around_face(t.bhd, t.mesh))
    best = std::min(best, CGAL::squared_distance(t.mesh.point(target(h, t.mesh)), landmark));
  EXPECT_EQ(CGAL::squared_distance(t.mesh.point(origin), landmark), best);
  ASSERT_NE(t.uv[origin].x(), 0.0); // else the test shows nothing

  SMP::rotate_cylindrical_map(t.mesh, t.uv, t.turns, origin);
  EXPECT_EQ(t.uv[origin].x(), 0.0);
  EXPECT_EQ(t.uv[origin].y(), 0.0);
  EXPECT_TRUE(SMP::check_cylindrical_parameterization(t.mesh, t.bhd, t.uv, t.turns, t.height).valid);
  std::size_t i = 0;
  double worst = 0, smallest_u = 1, largest_u = 0;
  for(Halfedge h : halfedges(t.mesh))
    worst = std::max(worst, std::abs(lengths[i++] - SMP::Cylinder_domain_traits::delta_u(
                                                     t.uv[source(h, t.mesh)].x(), t.uv[target(h, t.mesh)].x(), t.turns[h])));
  for(Vertex v : vertices(t.mesh))
  {
    smallest_u = std::min(smallest_u, t.uv[v].x());
    largest_u = std::max(largest_u, t.uv[v].x());
  }
  EXPECT_LT(worst, 1e-14);
  EXPECT_GE(smallest_u, 0.0);
  EXPECT_LT(largest_u, 1.0);
  const auto after = SMP::measure_cylindrical_distortion(t.mesh, t.uv, t.turns, t.height);
  EXPECT_NEAR(after.symmetric_stretch, before.symmetric_stretch, 1e-12 * before.symmetric_stretch);
  EXPECT_NEAR(after.l2_stretch, before.l2_stretch, 1e-12 * before.l2_stretch);
  EXPECT_EQ(after.flipped_faces, 0u);
}

TEST(Orientation, RotationOfAVertexNearTheSeamWrapsCorrectly)
{
  // origins just below u = 1 and just above u = 0 move almost everything across the seam
  for(const bool below : {true, false})
  {
    Mapped t;
    SMP::make_straight_tube(t.mesh, 1.0, 4.0, 10, 5);
    map_tube(t, false);
    Vertex origin;
    double key = below ? -1 : 2;
    for(Vertex v : vertices(t.mesh))
      if(below ? t.uv[v].x() > key : t.uv[v].x() < key && t.uv[v].x() > 0)
      {
        key = t.uv[v].x();
        origin = v;
      }
    const double before = SMP::measure_cylindrical_distortion(t.mesh, t.uv, t.turns, t.height).symmetric_stretch;
    SMP::rotate_cylindrical_map(t.mesh, t.uv, t.turns, origin);
    EXPECT_EQ(t.uv[origin].x(), 0.0);
    EXPECT_TRUE(SMP::check_cylindrical_parameterization(t.mesh, t.bhd, t.uv, t.turns, t.height).valid);
    EXPECT_NEAR(SMP::measure_cylindrical_distortion(t.mesh, t.uv, t.turns, t.height).symmetric_stretch, before,
                1e-12 * before);
  }
}
