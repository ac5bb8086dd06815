// Tests of the per-vertex kernels of the progressive parameterizer: the kernel of a
// lifted 1-ring (Star_kernel.h), the symmetric stretch of a face with one free corner
// (Symmetric_stretch.h) and the local optimization of a vertex (Local_optimizer.h).
// Compiles standalone (from the project root):
//   g++ -std=c++17 -O2 -Iinclude -I/usr/include/eigen3 <this file>
//       -lgtest -lgtest_main -lgmp -lmpfr -pthread
#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Free_corner_batch.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Local_optimizer.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Star_kernel.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Symmetric_stretch.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <vector>

namespace {

namespace CYL = CGAL::Surface_mesh_parameterization::internal::Cylindrical;
using CYL::Lifted_ring;
using CYL::Vec2;
using CYL::Vec3;

const double pi = 3.14159265358979323846;

// A smooth, anisotropic, non-developable surface over the unrolled plane.
Vec3 surface_of(const Vec2& p, double sx, double sy, double bump)
{
  return Vec3{{sx * p[0], sy * p[1], bump * std::sin(3 * p[0]) * std::cos(2 * p[1])}};
}

void set_surface(Lifted_ring& ring, const Vec2& centre, double sx, double sy, double bump)
{
  ring.points_3.clear();
  for(const Vec2& p : ring.points) ring.points_3.push_back(surface_of(p, sx, sy, bump));
  ring.centre_3 = surface_of(centre, sx, sy, bump);
}

// 3D = the unrolled plane itself, rigidly moved: every face is an isometry at `centre`.
void set_isometric_surface(Lifted_ring& ring, const Vec2& centre, double angle, double scale)
{
  const double c = std::cos(angle), s = std::sin(angle);
  auto f = [&](const Vec2& p) {
    const double x = p[0] / scale, y = p[1] / scale;
    // rotation about the axis (1, 1, 1)/sqrt(3) by `angle`, then a translation
    const double k = (1 - c) / 3, r = s / std::sqrt(3.0);
    return Vec3{{(c + k) * x + (k - r) * y + 1.0, (k + r) * x + (c + k) * y - 2.0, (k - r) * x + (k + r) * y + 0.5}};
  };
  ring.points_3.clear();
  for(const Vec2& p : ring.points) ring.points_3.push_back(f(p));
  ring.centre_3 = f(centre);
  ring.scale = scale;
}

Lifted_ring regular_ring(int n, const Vec2& centre, double radius, double phase = 0.3)
{
  Lifted_ring ring;
  for(int i = 0; i < n; ++i) {
    const double a = phase + 2 * pi * i / n;
    ring.points.push_back(Vec2{{centre[0] + radius * std::cos(a), centre[1] + radius * std::sin(a)}});
  }
  return ring;
}

double polygon_area(const std::vector<Vec2>& poly)
{
  double a = 0;
  for(std::size_t i = 1; i + 1 < poly.size(); ++i) {
    const double x1 = poly[i][0] - poly[0][0], y1 = poly[i][1] - poly[0][1];
    const double x2 = poly[i + 1][0] - poly[0][0], y2 = poly[i + 1][1] - poly[0][1];
    a += x1 * y2 - x2 * y1;
  }
  return 0.5 * a;
}

// Inside the ccw convex polygon, up to `tol` (distance).
bool in_convex_polygon(const std::vector<Vec2>& poly, const Vec2& p, double tol)
{
  for(std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double len = std::hypot(ex, ey);
    if(len == 0) continue;
    if((ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / len < -tol) return false;
  }
  return true;
}

// Brute force: every sample of a grid over the ring's box that is (exactly) in the kernel
// must lie in `poly`; a grid over the (enlarged) box of `poly` measures the kernel's area.
void compare_with_grid(const Lifted_ring& ring, const std::vector<Vec2>& poly, double measure, int n_grid)
{
  auto sample = [&](const std::vector<Vec2>& pts, double enlarge, double& cell_area) {
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for(const Vec2& a : pts) {
      xmin = std::min(xmin, a[0]); xmax = std::max(xmax, a[0]);
      ymin = std::min(ymin, a[1]); ymax = std::max(ymax, a[1]);
    }
    const double ex = enlarge * (xmax - xmin), ey = enlarge * (ymax - ymin);
    xmin -= ex; xmax += ex; ymin -= ey; ymax += ey;
    const double hx = (xmax - xmin) / n_grid, hy = (ymax - ymin) / n_grid;
    const double size = std::hypot(xmax - xmin, ymax - ymin);
    int inside = 0, outside_polygon = 0;
    for(int i = 0; i < n_grid; ++i)
      for(int j = 0; j < n_grid; ++j) {
        const Vec2 p{{xmin + (i + 0.5) * hx, ymin + (j + 0.5) * hy}};
        if(CYL::is_strictly_inside_kernel(ring, p)) {
          ++inside;
          if(!in_convex_polygon(poly, p, 1e-12 * size)) ++outside_polygon;
        }
      }
    EXPECT_EQ(outside_polygon, 0);
    cell_area = hx * hy;
    return inside;
  };
  double cell = 0;
  sample(ring.points, 0.0, cell);
  const int inside = sample(poly, 0.1, cell);
  EXPECT_NEAR(inside * cell, measure, 0.01 * measure);
  EXPECT_NEAR(polygon_area(poly), measure, 1e-9 * measure);
}

// A random star-shaped closed ring around `centre`: angular gaps below π, some of them
// tiny (long thin triangles), radii over a 1:100 range.
Lifted_ring random_star_ring(std::mt19937_64& rng, int n, const Vec2& centre, double size, bool hostile)
{
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<double> gaps(n);
  for(;;) {
    double sum = 0;
    for(double& g : gaps) {
      g = (hostile && U(rng) < 0.3) ? 1e-3 + 1e-2 * U(rng) : 0.2 + U(rng);
      sum += g;
    }
    bool ok = true;
    for(double& g : gaps) { g *= 2 * pi / sum; ok = ok && g < 0.95 * pi; }
    if(ok) break;
  }
  Lifted_ring ring;
  double a = 2 * pi * U(rng);
  for(int i = 0; i < n; ++i) {
    const double r = size * (hostile ? std::pow(10.0, -2 * U(rng)) : 0.6 + 0.4 * U(rng));
    ring.points.push_back(Vec2{{centre[0] + r * std::cos(a), centre[1] + r * std::sin(a)}});
    a += gaps[i];
  }
  return ring;
}

// A random fan of a boundary vertex at `centre`: `bottom` (interior above, ccw from the
// right neighbour to the left one) or top (interior below, from the left to the right).
Lifted_ring random_fan(std::mt19937_64& rng, int n, const Vec2& centre, double size, bool bottom, bool hostile)
{
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<double> angles;
  for(int i = 0; i < n - 2; ++i) angles.push_back(pi * (0.02 + 0.96 * U(rng)));
  std::sort(angles.begin(), angles.end());
  auto radius = [&]() { return size * (hostile ? std::pow(10.0, -2 * U(rng)) : 0.6 + 0.4 * U(rng)); };
  const double base = bottom ? 0.0 : pi;
  Lifted_ring ring;
  ring.closed = false;
  ring.points.push_back(Vec2{{centre[0] + (bottom ? 1 : -1) * radius(), centre[1]}});
  for(double t : angles) {
    const double r = radius();
    ring.points.push_back(Vec2{{centre[0] + r * std::cos(base + t), centre[1] + r * std::sin(base + t)}});
  }
  ring.points.push_back(Vec2{{centre[0] + (bottom ? -1 : 1) * radius(), centre[1]}});
  return ring;
}

// The energy of a face through an explicit Jacobian J = E P^{-1} and the eigenvalues of
// J^T J: independent of the closed forms under test.
double reference_face_energy(const Vec2& p0, const Vec2& p1, const Vec2& p2,
                             const Vec3& q0, const Vec3& q1, const Vec3& q2, double s)
{
  const double a = p1[0] - p0[0], b = p2[0] - p0[0], c = p1[1] - p0[1], d = p2[1] - p0[1];
  const double det = a * d - b * c; // P = [[a, b], [c, d]]
  if(det <= 0) return std::numeric_limits<double>::infinity();
  const double i00 = d / det, i01 = -b / det, i10 = -c / det, i11 = a / det;
  double sx[3], sy[3];
  for(int k = 0; k < 3; ++k) {
    const double e1 = s * (q1[k] - q0[k]), e2 = s * (q2[k] - q0[k]);
    sx[k] = e1 * i00 + e2 * i10;
    sy[k] = e1 * i01 + e2 * i11;
  }
  const double m00 = sx[0] * sx[0] + sx[1] * sx[1] + sx[2] * sx[2];
  const double m01 = sx[0] * sy[0] + sx[1] * sy[1] + sx[2] * sy[2];
  const double m11 = sy[0] * sy[0] + sy[1] * sy[1] + sy[2] * sy[2];
  const double h = 0.5 * (m00 + m11), r = std::sqrt(0.25 * (m00 - m11) * (m00 - m11) + m01 * m01);
  const double big = h + r, small = h - r; // Γ², γ²
  double n[3];
  const double e1[3] = {q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2]};
  const double e2[3] = {q2[0] - q0[0], q2[1] - q0[1], q2[2] - q0[2]};
  n[0] = e1[1] * e2[2] - e1[2] * e2[1];
  n[1] = e1[2] * e2[0] - e1[0] * e2[2];
  n[2] = e1[0] * e2[1] - e1[1] * e2[0];
  const double area = 0.5 * s * s * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  return area * (big + small + 1 / big + 1 / small) / 4;
}

} // namespace

// ------------------------------------------------------------------------ Star_kernel

// The sign of a lifted face, corners at (u[i] + lift[i], v[i]), against a reference in
// rational arithmetic written here from the definition. The triangles are nearly or exactly
// degenerate, with corners several turns apart, where evaluating on the rounded unrolled
// points (2 pi (u + k), v) in doubles gets the sign wrong; the test counts those cases to
// show it exercises them.
TEST(CylinderDomainTraits, LiftedOrientationIsExactOnTheUsersCoordinates)
{
  using Traits = CGAL::Surface_mesh_parameterization::Cylinder_domain_traits;
  using Q = CGAL::Exact_rational;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> turns(-3, 3);
  int rounded_sign_wrong = 0, degenerate = 0;
  for(int trial = 0; trial < 20000; ++trial)
  {
    const std::array<int, 3> lift{{turns(rng), turns(rng), turns(rng)}};
    std::array<double, 3> u{{unit(rng), unit(rng), 0}}, v{{unit(rng), unit(rng), 0}};
    // the third corner on the line through the first two (in the lifted plane), then
    // rounded to a double and nudged by a few ulps, or a dyadic exactly collinear case
    const double x0 = u[0] + lift[0], x1 = u[1] + lift[1];
    const double t = std::ldexp(std::floor(unit(rng) * 64), -5) - 0.5;
    double x2 = x0 + t * (x1 - x0);
    v[2] = v[0] + t * (v[1] - v[0]);
    u[2] = x2 - lift[2];
    u[2] = u[2] - std::floor(u[2]);
    const int nudge = static_cast<int>(unit(rng) * 7) - 3;
    for(int k = 0; k < std::abs(nudge); ++k)
      u[2] = std::nextafter(u[2], nudge > 0 ? 2.0 : -1.0);
    const std::array<int, 3> lifted_turns{{lift[0], lift[1], static_cast<int>(std::floor(x2 - u[2] + 0.5))}};
    const Q ex1 = Q(u[1]) + lifted_turns[1] - Q(u[0]) - lifted_turns[0];
    const Q ex2 = Q(u[2]) + lifted_turns[2] - Q(u[0]) - lifted_turns[0];
    const CGAL::Sign reference = CGAL::sign(ex1 * (Q(v[2]) - Q(v[0])) - ex2 * (Q(v[1]) - Q(v[0])));
    EXPECT_EQ(Traits::lifted_orientation(u, lifted_turns, v), reference) << "trial " << trial;
    if(reference == CGAL::ZERO) ++degenerate;
    const double period = Traits::unrolled_period();
    const double r0 = period * (u[0] + lifted_turns[0]), r1 = period * (u[1] + lifted_turns[1]),
                 r2 = period * (u[2] + lifted_turns[2]);
    const double rounded = (r1 - r0) * (v[2] - v[0]) - (r2 - r0) * (v[1] - v[0]);
    if(CGAL::sign(rounded) != reference) ++rounded_sign_wrong;
  }
  std::printf("lifted orientation: %d exactly degenerate faces, %d of 20000 signs wrong when rounded\n",
              degenerate, rounded_sign_wrong);
  EXPECT_GT(rounded_sign_wrong, 100); // the cases are hard ones
  EXPECT_GT(degenerate, 10);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Traits::lifted_orientation({{0.1, nan, 0.3}}, {{0, 0, 0}}, {{0, 1, 0}}), CGAL::COLLINEAR);
}

TEST(StarKernel, RegularConvexRing)
{
  const Vec2 c{{3.7, 0.4}};
  Lifted_ring ring = regular_ring(6, c, 0.01);
  CYL::Star_kernel kernel;
  const CYL::Kernel_placement pl = kernel.place(ring);
  ASSERT_EQ(pl.status, CYL::KERNEL_PLACED_FLOATING_POINT);
  EXPECT_TRUE(CYL::is_strictly_inside_kernel(ring, c));
  EXPECT_NEAR(pl.point[0], c[0], 1e-14);
  EXPECT_NEAR(pl.point[1], c[1], 1e-14);
  // The kernel of a convex ring is the ring itself.
  const double hexagon = 1.5 * std::sqrt(3.0) * 0.01 * 0.01;
  EXPECT_NEAR(pl.measure, hexagon, 1e-12 * hexagon);
  EXPECT_NEAR(polygon_area(kernel.polygon()), hexagon, 1e-10 * hexagon);
  EXPECT_GE(kernel.polygon().size(), 6u); // near-duplicate vertices may remain
  for(const Vec2& v : kernel.polygon()) EXPECT_NEAR(std::hypot(v[0] - c[0], v[1] - c[1]), 0.01, 1e-14);
  // The free function agrees.
  const CYL::Kernel_placement pl2 = CYL::place_in_kernel(ring);
  EXPECT_EQ(pl2.point, pl.point);
}

TEST(StarKernel, NonConvexStarRings)
{
  CYL::Star_kernel kernel;
  // A five-pointed star: the kernel is the inner pentagon.
  {
    Lifted_ring ring;
    const Vec2 c{{1.3, 2.1}};
    for(int i = 0; i < 10; ++i) {
      const double a = 0.1 + pi * i / 5, r = (i % 2) ? 0.4 : 1.0;
      ring.points.push_back(Vec2{{c[0] + r * std::cos(a), c[1] + r * std::sin(a)}});
    }
    const CYL::Kernel_placement pl = kernel.place(ring);
    ASSERT_TRUE(pl.placed());
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(ring, pl.point));
    EXPECT_NEAR(pl.point[0], c[0], 1e-12);
    EXPECT_NEAR(pl.point[1], c[1], 1e-12);
    compare_with_grid(ring, kernel.polygon(), pl.measure, 500);
  }
  // An irregular ring with two reflex vertices: the kernel is a small off-centre polygon.
  {
    Lifted_ring ring;
    const std::vector<Vec2> pts = {{{0, 0}}, {{2, 0.2}}, {{1.2, 0.9}}, {{2.2, 2.0}}, {{0.3, 2.1}},
                                   {{0.6, 1.1}}, {{-0.6, 1.3}}};
    for(const Vec2& p : pts) ring.points.push_back(Vec2{{p[0] + 6.0, p[1] + 0.5}});
    const CYL::Kernel_placement pl = kernel.place(ring);
    ASSERT_TRUE(pl.placed());
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(ring, pl.point));
    EXPECT_GT(kernel.polygon().size(), 3u);
    compare_with_grid(ring, kernel.polygon(), pl.measure, 600);
  }
  // Random spiky rings.
  std::mt19937_64 rng(7);
  for(int k = 0; k < 20; ++k) {
    Lifted_ring ring = random_star_ring(rng, 5 + k % 9, Vec2{{0.5, 0.5}}, 1.0, true);
    const CYL::Kernel_placement pl = kernel.place(ring);
    ASSERT_TRUE(pl.placed());
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(ring, pl.point));
    if(pl.measure > 1e-3) compare_with_grid(ring, kernel.polygon(), pl.measure, 400);
  }
}

namespace {

// An hourglass whose waist, hence its kernel, is `width` wide (relative to a ring of
// size about 3), rotated by `angle` and lifted far from the origin.
Lifted_ring hourglass_ring(double width, double angle, const Vec2& at)
{
  const double e = 0.5 * width;
  const std::vector<Vec2> pts = {{{-1, -1}}, {{1, -1}}, {{e, 0}}, {{1, 1}}, {{-1, 1}}, {{-e, 0}}};
  const double c = std::cos(angle), s = std::sin(angle);
  Lifted_ring ring;
  for(const Vec2& p : pts) ring.points.push_back(Vec2{{at[0] + c * p[0] - s * p[1], at[1] + s * p[0] + c * p[1]}});
  return ring;
}

} // namespace

TEST(StarKernel, NearlyDegenerateRingUsesExactFallback)
{
  CYL::Star_kernel kernel;
  for(double angle : {0.0, 0.3, 1.1, 2.5}) {
    const Lifted_ring ring = hourglass_ring(3e-12, angle, Vec2{{5.0, 0.3}});
    const CYL::Kernel_placement pl = kernel.place(ring);
    EXPECT_EQ(pl.status, CYL::KERNEL_PLACED_EXACT) << angle;
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(ring, pl.point));
    EXPECT_NEAR(pl.point[0], ring.points[2][0] * 0.5 + ring.points[5][0] * 0.5, 1e-11);
    EXPECT_GT(pl.measure, 0);
    EXPECT_LT(pl.measure, 1e-22);
  }
  // Down to a few doubles across (the spacing of doubles near 5 is 8.9e-16).
  for(double width : {1e-13, 1e-14, 5e-15}) {
    const Lifted_ring ring = hourglass_ring(width, 0.7, Vec2{{5.0, 0.3}});
    const CYL::Kernel_placement pl = kernel.place(ring);
    EXPECT_TRUE(pl.placed()) << width;
    if(pl.placed()) { EXPECT_TRUE(CYL::is_strictly_inside_kernel(ring, pl.point)); }
  }
  // Two doubles across: the waist points are 5 -+ one spacing of doubles, and x = 5 is
  // the only double between them.
  {
    const double ulp = std::nextafter(5.0, 6.0) - 5.0;
    const Lifted_ring ring = hourglass_ring(2 * ulp, 0.0, Vec2{{5.0, 0.3}});
    const CYL::Kernel_placement pl = kernel.place(ring);
    EXPECT_EQ(pl.status, CYL::KERNEL_PLACED_EXACT);
    EXPECT_EQ(pl.point[0], 5.0);
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(ring, pl.point));
  }
  // Near the origin, where doubles are dense, tiny kernels are placed.
  for(double width : {1e-20, 1e-40}) {
    const Lifted_ring ring = hourglass_ring(width, 0.7, Vec2{{0, 0}});
    const CYL::Kernel_placement pl = kernel.place(ring);
    EXPECT_EQ(pl.status, CYL::KERNEL_PLACED_EXACT) << width;
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(ring, pl.point));
  }
  // A boundary fan with an interval 1e-12 wide.
  {
    Lifted_ring ring;
    ring.closed = false;
    // The first and last faces bound the interval by the boundary neighbours' x.
    const double y0 = 0.0, x0 = 2.0, w = 1e-12;
    ring.points = {{{x0 + 0.5 * w, y0}}, {{x0 + 1, y0 + 1}}, {{x0 - 1, y0 + 1}}, {{x0 - 0.5 * w, y0}}};
    const CYL::Kernel_placement pl = kernel.place(ring);
    EXPECT_EQ(pl.status, CYL::KERNEL_PLACED_EXACT);
    EXPECT_EQ(pl.point[1], y0);
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(ring, pl.point));
  }
}

namespace {

// A random ring pinched at `centre`: two reflex neighbours at -+ width/2 along a random
// direction, the others far, so that the kernel is about `width` across.
Lifted_ring random_pinched_ring(std::mt19937_64& rng, const Vec2& centre, double size, double width)
{
  std::uniform_real_distribution<double> U(0, 1);
  const double t0 = 2 * pi * U(rng);
  Lifted_ring ring;
  for(int side = 0; side < 2; ++side) {
    const double base = t0 + side * pi;
    ring.points.push_back(Vec2{{centre[0] + 0.5 * width * std::cos(base), centre[1] + 0.5 * width * std::sin(base)}});
    const int far = 1 + static_cast<int>(4 * U(rng));
    std::vector<double> angles;
    for(int i = 0; i < far; ++i) angles.push_back(pi * (0.05 + 0.9 * U(rng)));
    std::sort(angles.begin(), angles.end());
    for(double a : angles) {
      const double r = size * (0.3 + 0.7 * U(rng));
      ring.points.push_back(Vec2{{centre[0] + r * std::cos(base + a), centre[1] + r * std::sin(base + a)}});
    }
  }
  return ring;
}

} // namespace

TEST(StarKernel, PinchedRandomRings)
{
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> U(0, 1);
  CYL::Star_kernel kernel;
  CYL::Local_optimizer optimizer;
  std::map<int, int> status;
  const int cases = 5000;
  for(int k = 0; k < cases; ++k) {
    const Vec2 c{{6.283 * U(rng), 3 * U(rng)}};
    const double size = std::pow(10.0, -4 * U(rng));
    const double width = size * std::pow(10.0, -13 * U(rng));
    Lifted_ring ring = random_pinched_ring(rng, c, size, width);
    const CYL::Kernel_placement pl = kernel.place(ring);
    ++status[pl.status];
    if(pl.status == CYL::KERNEL_NO_DOUBLE_POINT) {
      // No double within 40 spacings of the kernel's vertices either.
      int found = 0;
      for(const Vec2& v : kernel.polygon()) {
        Vec2 p{{v[0], v[1]}};
        for(int i = 0; i < 40; ++i) p[0] = std::nextafter(p[0], -1e300);
        for(int i = 0; i < 80; ++i, p[0] = std::nextafter(p[0], 1e300)) {
          Vec2 q{{p[0], v[1]}};
          for(int j = 0; j < 40; ++j) q[1] = std::nextafter(q[1], -1e300);
          for(int j = 0; j < 80; ++j, q[1] = std::nextafter(q[1], 1e300)) found += CYL::is_strictly_inside_kernel(ring, q);
        }
      }
      EXPECT_EQ(found, 0) << k;
    }
    if(!CYL::is_strictly_inside_kernel(ring, c)) continue; // rounding closed the waist
    ASSERT_TRUE(pl.placed()) << k << " " << width / size;
    ASSERT_TRUE(CYL::is_strictly_inside_kernel(ring, pl.point));
    if(width < 1e-10 * size) { EXPECT_EQ(pl.status, CYL::KERNEL_PLACED_EXACT); }
    set_surface(ring, c, 1 / size, 2 / size, 0.3);
    const CYL::Local_optimization_result r = optimizer.optimize(ring, pl.point);
    ASSERT_TRUE(CYL::is_strictly_inside_kernel(ring, r.point));
  }
  std::printf("[ stats    ] %d pinched rings: placement floating %d, exact %d, empty %d, no double %d\n", cases,
              status[CYL::KERNEL_PLACED_FLOATING_POINT], status[CYL::KERNEL_PLACED_EXACT], status[CYL::KERNEL_EMPTY],
              status[CYL::KERNEL_NO_DOUBLE_POINT]);
}

TEST(StarKernel, EmptyKernels)
{
  CYL::Star_kernel kernel;
  // A C shape: the two inner edges see opposite half-planes.
  Lifted_ring c_shape;
  c_shape.points = {{{0, 0}}, {{3, 0}}, {{3, 1}}, {{1, 1}}, {{1, 2}}, {{3, 2}}, {{3, 3}}, {{0, 3}}};
  EXPECT_EQ(kernel.place(c_shape).status, CYL::KERNEL_EMPTY);
  EXPECT_TRUE(kernel.polygon().empty());
  // A clockwise ring.
  Lifted_ring cw = regular_ring(6, Vec2{{1, 1}}, 0.5);
  std::reverse(cw.points.begin(), cw.points.end());
  EXPECT_EQ(kernel.place(cw).status, CYL::KERNEL_EMPTY);
  // Two coincident neighbours: a flat face.
  Lifted_ring flat = regular_ring(6, Vec2{{1, 1}}, 0.5);
  flat.points.insert(flat.points.begin() + 2, flat.points[2]);
  EXPECT_EQ(kernel.place(flat).status, CYL::KERNEL_EMPTY);
  // An hourglass whose waist has closed: zero area.
  Lifted_ring pinched = hourglass_ring(0.0, 0.0, Vec2{{0, 0}});
  EXPECT_EQ(kernel.place(pinched).status, CYL::KERNEL_EMPTY);
  // Crossed waist: negative width.
  Lifted_ring crossed = hourglass_ring(-1e-3, 0.2, Vec2{{0, 0}});
  EXPECT_EQ(kernel.place(crossed).status, CYL::KERNEL_EMPTY);
  // A fan whose interior neighbours are on the wrong side of its line.
  Lifted_ring fan;
  fan.closed = false;
  fan.points = {{{1, 0}}, {{0.5, -0.5}}, {{-1, 0}}};
  EXPECT_EQ(kernel.place(fan).status, CYL::KERNEL_EMPTY);
  // Too few neighbours.
  Lifted_ring two;
  two.points = {{{1, 0}}, {{0, 1}}};
  EXPECT_EQ(kernel.place(two).status, CYL::KERNEL_EMPTY);
}

TEST(StarKernel, BoundaryFanStaysOnItsLine)
{
  CYL::Star_kernel kernel;
  // Face i is positive at (x, y0) iff (b - a) x ((x, y0) - a) > 0 for its ring edge a -> b:
  // with dy = b.y - a.y, x < root if dy > 0, x > root if dy < 0, root = a.x + (b.x - a.x)(y0 - a.y)/dy.
  // Bottom boundary y = 0, interior above, from the right neighbour to the left one.
  {
    Lifted_ring fan;
    fan.closed = false;
    fan.points = {{{1, 0}}, {{2, 0.1}}, {{0.5, 1}}, {{-0.2, 1}}, {{-0.5, 0}}};
    const CYL::Kernel_placement pl = kernel.place(fan);
    ASSERT_EQ(pl.status, CYL::KERNEL_PLACED_FLOATING_POINT);
    EXPECT_EQ(pl.point[1], 0.0);
    // x < 1 (first edge), x < 2.1666 (second), none (third, horizontal above the line),
    // x > -0.5 (last): the interval between the boundary neighbours.
    ASSERT_EQ(kernel.polygon().size(), 2u);
    EXPECT_NEAR(kernel.polygon()[0][0], -0.5, 1e-15);
    EXPECT_NEAR(kernel.polygon()[1][0], 1.0, 1e-15);
    EXPECT_NEAR(pl.point[0], 0.25, 1e-15);
    EXPECT_NEAR(pl.measure, 1.5, 1e-15);
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(fan, pl.point));
  }
  // A neighbour leaning over the centre shrinks the interval: x < 1, x < 0.4, x > -1.
  {
    Lifted_ring fan;
    fan.closed = false;
    fan.points = {{{1, 0}}, {{0.3, 0.1}}, {{-0.1, 0.5}}, {{-1, 0}}};
    const CYL::Kernel_placement pl = kernel.place(fan);
    ASSERT_TRUE(pl.placed());
    EXPECT_EQ(pl.point[1], 0.0);
    ASSERT_EQ(kernel.polygon().size(), 2u);
    EXPECT_NEAR(kernel.polygon()[0][0], -1.0, 1e-15);
    EXPECT_NEAR(kernel.polygon()[1][0], 0.4, 1e-15);
    EXPECT_NEAR(pl.point[0], -0.3, 1e-15);
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(fan, pl.point));
  }
  // Top boundary y = 2, interior below, from the left neighbour to the right one:
  // x > 3, x > 3.6 - 0.1/9 (leaning neighbour), none (horizontal edge below), x < 5.
  {
    Lifted_ring fan;
    fan.closed = false;
    fan.points = {{{3, 2}}, {{3.6, 1.9}}, {{3.7, 1.0}}, {{4.5, 1.0}}, {{5, 2}}};
    const CYL::Kernel_placement pl = kernel.place(fan);
    ASSERT_TRUE(pl.placed());
    EXPECT_EQ(pl.point[1], 2.0);
    ASSERT_EQ(kernel.polygon().size(), 2u);
    EXPECT_NEAR(kernel.polygon()[0][0], 3.6 - 0.1 / 9, 1e-14);
    EXPECT_NEAR(kernel.polygon()[1][0], 5.0, 1e-14);
    EXPECT_NEAR(pl.point[0], 0.5 * (3.6 - 0.1 / 9 + 5.0), 1e-14);
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(fan, pl.point));
  }
  // Random fans on both boundaries.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  for(int k = 0; k < 2000; ++k) {
    const bool bottom = (k % 2 == 0);
    const Vec2 c{{6.283 * U(rng), bottom ? 0.0 : 2.5}};
    const Lifted_ring fan = random_fan(rng, 3 + k % 8, c, std::pow(10.0, -4 * U(rng)), bottom, k % 3 == 0);
    const CYL::Kernel_placement pl = kernel.place(fan);
    ASSERT_TRUE(pl.placed());
    EXPECT_EQ(pl.point[1], c[1]);
    const double lo = std::min(fan.points.front()[0], fan.points.back()[0]);
    const double hi = std::max(fan.points.front()[0], fan.points.back()[0]);
    EXPECT_GT(pl.point[0], lo);
    EXPECT_LT(pl.point[0], hi);
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(fan, pl.point));
  }
}

// ------------------------------------------------------------------ Symmetric_stretch

TEST(SymmetricStretch, IsometryGivesAreaAndOthersMore)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for(int k = 0; k < 1000; ++k) {
    Vec2 c{{U(rng), U(rng)}}, a{{U(rng), U(rng)}}, b{{U(rng), U(rng)}};
    if((a[0] - c[0]) * (b[1] - c[1]) - (b[0] - c[0]) * (a[1] - c[1]) < 0) std::swap(a, b); // (c, a, b) ccw
    Lifted_ring ring;
    ring.points = {a, b};
    const double s = std::pow(10.0, 2 * U(rng));
    set_isometric_surface(ring, c, 3 * U(rng), s);
    const double area = 0.5 * std::abs((a[0] - c[0]) * (b[1] - c[1]) - (b[0] - c[0]) * (a[1] - c[1]));
    const double e = CYL::symmetric_stretch_energy(c, a, b, ring.centre_3, ring.points_3[0], ring.points_3[1], s);
    EXPECT_NEAR(e, area, 1e-11 * area);
    const CYL::Free_corner_stretch f(Vec2{{a[0] - c[0], a[1] - c[1]}}, Vec2{{b[0] - c[0], b[1] - c[1]}},
                                     ring.centre_3, ring.points_3[0], ring.points_3[1], s);
    EXPECT_NEAR(f.value(0, 0), area, 1e-11 * area);
    EXPECT_NEAR(f.surface_area(), area, 1e-11 * area);
    // Any other surface: at least the area.
    const Vec3 q0{{U(rng), U(rng), U(rng)}}, q1{{U(rng), U(rng), U(rng)}}, q2{{U(rng), U(rng), U(rng)}};
    const CYL::Free_corner_stretch g(Vec2{{a[0] - c[0], a[1] - c[1]}}, Vec2{{b[0] - c[0], b[1] - c[1]}}, q0, q1, q2, s);
    EXPECT_GE(g.value(0, 0), g.surface_area() * (1 - 1e-12));
    // The three formulas agree.
    const double ref = reference_face_energy(c, a, b, q0, q1, q2, s);
    EXPECT_NEAR(g.value(0, 0), ref, 1e-9 * ref);
    EXPECT_NEAR(CYL::symmetric_stretch_energy(c, a, b, q0, q1, q2, s), ref, 1e-9 * ref);
  }
  // Not positively oriented: infinite.
  const CYL::Free_corner_stretch f(Vec2{{1, 0}}, Vec2{{0, 1}}, Vec3{{0, 0, 0}}, Vec3{{1, 0, 0}}, Vec3{{0, 1, 0}}, 1.0);
  EXPECT_TRUE(std::isinf(f.value(1, 1)));
  EXPECT_TRUE(std::isinf(f.value(0.5, 0.5)));
  EXPECT_FALSE(std::isinf(f.value(0.2, 0.2)));
}

TEST(SymmetricStretch, GradientAndHessianMatchFiniteDifferences)
{
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  int tested = 0;
  while(tested < 500) {
    const Vec2 p1{{U(rng), U(rng)}}, p2{{U(rng), U(rng)}};
    const Vec3 q0{{U(rng), U(rng), U(rng)}}, q1{{U(rng), U(rng), U(rng)}}, q2{{U(rng), U(rng), U(rng)}};
    const double s = std::pow(10.0, U(rng));
    const CYL::Free_corner_stretch f(p1, p2, q0, q1, q2, s);
    const double x = U(rng), y = U(rng);
    if(f.two_area(x, y) < 0.05 * f.two_area_magnitude(x, y) + 0.02) continue; // stay away from the pole
    ++tested;
    double g[2] = {0, 0}, h[3] = {0, 0, 0};
    const double e = f.add_value_gradient_hessian(x, y, g, h);
    EXPECT_NEAR(e, f.value(x, y), 1e-14 * e);
    EXPECT_NEAR(e, reference_face_energy(Vec2{{x, y}}, p1, p2, q0, q1, q2, s), 1e-9 * e);
    const double d = 1e-5;
    const double gx = (f.value(x + d, y) - f.value(x - d, y)) / (2 * d);
    const double gy = (f.value(x, y + d) - f.value(x, y - d)) / (2 * d);
    const double gscale = std::abs(g[0]) + std::abs(g[1]) + e;
    EXPECT_NEAR(g[0], gx, 1e-6 * gscale);
    EXPECT_NEAR(g[1], gy, 1e-6 * gscale);
    double gpx[2] = {0, 0}, gmx[2] = {0, 0}, gpy[2] = {0, 0}, gmy[2] = {0, 0}, dummy[3] = {0, 0, 0};
    f.add_value_gradient_hessian(x + d, y, gpx, dummy);
    f.add_value_gradient_hessian(x - d, y, gmx, dummy);
    f.add_value_gradient_hessian(x, y + d, gpy, dummy);
    f.add_value_gradient_hessian(x, y - d, gmy, dummy);
    const double hscale = std::abs(h[0]) + std::abs(h[1]) + std::abs(h[2]) + gscale;
    EXPECT_NEAR(h[0], (gpx[0] - gmx[0]) / (2 * d), 1e-6 * hscale);
    EXPECT_NEAR(h[1], (gpy[0] - gmy[0]) / (2 * d), 1e-6 * hscale);
    EXPECT_NEAR(h[1], (gpx[1] - gmx[1]) / (2 * d), 1e-6 * hscale);
    EXPECT_NEAR(h[2], (gpy[1] - gmy[1]) / (2 * d), 1e-6 * hscale);
    // Second differences of the value itself.
    const double hxx = (f.value(x + d, y) - 2 * e + f.value(x - d, y)) / (d * d);
    EXPECT_NEAR(h[0], hxx, 1e-3 * hscale);
  }
}

// The batch evaluates two faces at a time; its results must be those of the loop over
// Free_corner_stretch faces to the bit, for closed rings and open fans of odd and even
// face counts, at points inside and outside the kernel.
TEST(FreeCornerBatch, EqualsTheFaceByFaceLoopToTheBit)
{
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> U(-1, 1);
  const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; };
  CYL::Free_corner_batch batch;
  int infinite = 0, finite = 0;
  for(int k = 0; k < 400; ++k) {
    const int degree = 3 + k % 18;
    Lifted_ring ring;
    ring.closed = (k % 3 != 0);
    ring.scale = std::pow(10.0, U(rng));
    ring.centre_3 = {{U(rng), U(rng), U(rng)}};
    for(int i = 0; i < degree; ++i) {
      const double angle = 2 * M_PI * (i + 0.3 * U(rng)) / degree, radius = 1 + 0.5 * U(rng);
      ring.points.push_back({{radius * std::cos(angle) + 5, radius * std::sin(angle) - 2}});
      ring.points_3.push_back({{std::cos(angle) + 0.2 * U(rng), std::sin(angle) + 0.2 * U(rng), 0.3 * U(rng)}});
    }
    const Vec2 origin{{5 + 0.1 * U(rng), -2 + 0.1 * U(rng)}};
    ASSERT_TRUE(batch.assign(ring, origin));
    std::vector<CYL::Free_corner_stretch> faces;
    for(std::size_t i = 0; i < ring.number_of_faces(); ++i) {
      const std::size_t j = ring.next(i);
      faces.emplace_back(Vec2{{ring.points[i][0] - origin[0], ring.points[i][1] - origin[1]}},
                         Vec2{{ring.points[j][0] - origin[0], ring.points[j][1] - origin[1]}},
                         ring.centre_3, ring.points_3[i], ring.points_3[j], ring.scale);
    }
    ASSERT_EQ(batch.size(), faces.size());
    for(int trial = 0; trial < 5; ++trial) {
      const double x = (trial == 4 ? 3.0 : 0.3) * U(rng), y = (trial == 4 ? 3.0 : 0.3) * U(rng);
      double g[2] = {0, 0}, h[3] = {0, 0, 0}, bg[2] = {0, 0}, bh[3] = {0, 0, 0};
      double e = 0;
      for(const CYL::Free_corner_stretch& f : faces) e += f.add_value_gradient_hessian(x, y, g, h);
      const double be = batch.value_gradient_hessian(x, y, bg, bh);
      ASSERT_TRUE(same(e, be)) << e << " " << be;
      (std::isinf(e) ? infinite : finite) += 1;
      if(!std::isinf(e))
        for(int i = 0; i < 3; ++i) ASSERT_TRUE((i < 2 ? same(g[i], bg[i]) : true) && same(h[i], bh[i]));
      // the trial value with margins, as the optimizer took it face by face
      const double relative = 16 * std::numeric_limits<double>::epsilon(), absolute = 1e-14 * (1 + trial);
      double margin_energy = 0;
      for(const CYL::Free_corner_stretch& f : faces) {
        const double margin = relative * f.two_area_magnitude(x, y) +
                              (std::abs(f.two_area_dx()) + std::abs(f.two_area_dy())) * absolute;
        if(!(f.two_area(x, y) > margin)) { margin_energy = std::numeric_limits<double>::infinity(); break; }
        margin_energy += f.value(x, y);
      }
      ASSERT_TRUE(same(margin_energy, batch.value_with_margin(x, y, relative, absolute)));
      const double dx = U(rng), dy = U(rng);
      double t_max = std::numeric_limits<double>::infinity();
      for(const CYL::Free_corner_stretch& f : faces) {
        const double dd = f.two_area_dx() * dx + f.two_area_dy() * dy;
        if(dd < 0) t_max = (std::min)(t_max, f.two_area(x, y) / -dd);
      }
      ASSERT_TRUE(same(t_max, batch.max_positive_step(x, y, dx, dy)));
    }
  }
  EXPECT_GT(infinite, 50); // points outside the kernel were tried too
  EXPECT_GT(finite, 1000);
  // a degenerate surface triangle is refused
  Lifted_ring flat;
  flat.points = {{{1, 0}}, {{0, 1}}, {{-1, -1}}};
  flat.points_3 = {{{1, 0, 0}}, {{1, 0, 0}}, {{-1, -1, 0}}};
  EXPECT_FALSE(batch.assign(flat, Vec2{{0, 0}}));
}

// -------------------------------------------------------------------- Local_optimizer

TEST(LocalOptimizer, IsometricRingReturnsToItsCentre)
{
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> U(0, 1);
  CYL::Local_optimizer optimizer;
  CYL::Star_kernel kernel;
  for(int k = 0; k < 300; ++k) {
    const Vec2 c{{6.283 * U(rng), 3 * U(rng)}};
    const double size = std::pow(10.0, -3 * U(rng));
    Lifted_ring ring = random_star_ring(rng, 3 + k % 10, c, size, false);
    set_isometric_surface(ring, c, 6 * U(rng), (k % 2) ? 1.0 : 0.01 + 10 * U(rng));
    double total_area = 0;
    for(std::size_t i = 0; i < ring.number_of_faces(); ++i) {
      const Vec2& a = ring.points[i];
      const Vec2& b = ring.points[ring.next(i)];
      total_area += 0.5 * ((a[0] - c[0]) * (b[1] - c[1]) - (b[0] - c[0]) * (a[1] - c[1]));
    }
    // Start at the kernel's centroid, or somewhere between it and a neighbour.
    const CYL::Kernel_placement pl = kernel.place(ring);
    ASSERT_TRUE(pl.placed());
    Vec2 start = pl.point;
    if(k % 3 == 1) {
      const Vec2& a = ring.points[k % ring.points.size()];
      const Vec2 s2{{c[0] + 0.6 * (a[0] - c[0]), c[1] + 0.6 * (a[1] - c[1])}};
      if(CYL::is_strictly_inside_kernel(ring, s2)) start = s2;
    }
    const CYL::Local_optimization_result r = optimizer.optimize(ring, start);
    EXPECT_NE(r.status, CYL::LOCAL_OPTIMIZATION_INVALID_START);
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(ring, r.point));
    EXPECT_LE(r.energy_after, r.energy_before * (1 + 1e-15));
    EXPECT_NEAR(r.energy_after, total_area, 1e-12 * total_area) << k;
    EXPECT_NEAR(r.point[0], c[0], 1e-9 * size) << k << " " << r.iterations;
    EXPECT_NEAR(r.point[1], c[1], 1e-9 * size) << k;
    EXPECT_NEAR(CYL::ring_energy(ring, r.point), r.energy_after, 1e-12 * total_area);
  }
  // The isometric boundary fan too.
  for(int k = 0; k < 300; ++k) {
    const bool bottom = k % 2 == 0;
    const Vec2 c{{6.283 * U(rng), bottom ? 0.0 : 1.5}};
    const double size = std::pow(10.0, -3 * U(rng));
    Lifted_ring fan = random_fan(rng, 3 + k % 8, c, size, bottom, false);
    set_isometric_surface(fan, c, 6 * U(rng), 1.0);
    const CYL::Kernel_placement pl = kernel.place(fan);
    ASSERT_TRUE(pl.placed());
    const CYL::Local_optimization_result r = optimizer.optimize(fan, pl.point);
    EXPECT_EQ(r.point[1], c[1]);
    EXPECT_TRUE(CYL::is_strictly_inside_kernel(fan, r.point));
    EXPECT_NEAR(r.point[0], c[0], 1e-9 * size) << k;
  }
}

TEST(LocalOptimizer, NeverLeavesTheKernelOnHostileRings)
{
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> U(0, 1);
  CYL::Local_optimizer optimizer;
  CYL::Star_kernel kernel;
  std::map<int, int> placement_status, optimizer_status;
  long iterations = 0, calls = 0, moved = 0;
  const int cases = 20000;
  for(int k = 0; k < cases; ++k) {
    const bool closed = (k % 4 != 3);
    const Vec2 c{{6.283 * U(rng) - (k % 7 == 0 ? 40.0 : 0.0), closed ? 5 * U(rng) : (k % 2 ? 0.0 : 2.0)}};
    const double size = std::pow(10.0, -6 * U(rng));
    const int n = (k % 50 == 0) ? 30 + k % 40 : 3 + k % 12;
    Lifted_ring ring = closed ? random_star_ring(rng, n, c, size, true)
                              : random_fan(rng, n, c, size, k % 2 != 0, true);
    const double sx = std::pow(10.0, 2 * U(rng) - 1), sy = std::pow(10.0, 2 * U(rng) - 1);
    set_surface(ring, c, sx / size, sy / size, (k % 5 == 0) ? 0.0 : 2 * U(rng));
    ring.scale = std::pow(10.0, 2 * U(rng) - 1);
    if(k % 3 == 0) { // 3D unrelated to the plane: the worst energy landscapes
      for(Vec3& q : ring.points_3) for(double& v : q) v += U(rng) - 0.5;
    }
    const CYL::Kernel_placement pl = kernel.place(ring);
    ++placement_status[pl.status];
    ASSERT_TRUE(pl.placed()) << k;
    ASSERT_TRUE(CYL::is_strictly_inside_kernel(ring, pl.point));
    const Vec2 start = (k % 2 && CYL::is_strictly_inside_kernel(ring, c)) ? c : pl.point;
    const CYL::Local_optimization_result r = optimizer.optimize(ring, start);
    ++optimizer_status[r.status];
    ++calls;
    iterations += r.iterations;
    if(r.point != start) ++moved;
    ASSERT_TRUE(CYL::is_strictly_inside_kernel(ring, r.point)) << k;
    ASSERT_NE(r.status, CYL::LOCAL_OPTIMIZATION_INVALID_START) << k;
    EXPECT_LE(r.energy_after, r.energy_before * (1 + 1e-15)) << k;
    if(!closed) { EXPECT_EQ(r.point[1], start[1]); }
    // A second run from the result hardly moves.
    const CYL::Local_optimization_result r2 = optimizer.optimize(ring, r.point);
    ASSERT_TRUE(CYL::is_strictly_inside_kernel(ring, r2.point));
    EXPECT_LE(r2.energy_after, r2.energy_before * (1 + 1e-15));
    // Another origin, another rounding of the relative coordinates (amplified by thin faces).
    EXPECT_NEAR(r2.energy_before, r.energy_after, 1e-6 * r.energy_after);
  }
  std::printf("[ stats    ] %d hostile rings: placement floating %d, exact %d; "
              "optimizer converged %d, max-iter %d, line-search-failed %d, exact-refused %d; "
              "mean iterations %.2f, moved %ld\n",
              cases, placement_status[CYL::KERNEL_PLACED_FLOATING_POINT], placement_status[CYL::KERNEL_PLACED_EXACT],
              optimizer_status[CYL::LOCAL_OPTIMIZATION_CONVERGED], optimizer_status[CYL::LOCAL_OPTIMIZATION_MAX_ITERATIONS],
              optimizer_status[CYL::LOCAL_OPTIMIZATION_LINE_SEARCH_FAILED],
              optimizer_status[CYL::LOCAL_OPTIMIZATION_EXACT_CHECK_REFUSED], double(iterations) / calls, moved);
}

TEST(LocalOptimizer, SqueezedStartsNearTheKernelBoundary)
{
  // Starts a hair away from a kernel edge, where the energy is huge and the gradient
  // points across the whole kernel.
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> U(0, 1);
  CYL::Local_optimizer optimizer;
  CYL::Star_kernel kernel;
  int tested = 0;
  for(int k = 0; k < 3000; ++k) {
    const Vec2 c{{6.283 * U(rng), 5 * U(rng)}};
    Lifted_ring ring = random_star_ring(rng, 4 + k % 8, c, 1e-3, k % 2 == 0);
    set_surface(ring, c, 1e3, 2e3, 1.0);
    const CYL::Kernel_placement pl = kernel.place(ring);
    ASSERT_TRUE(pl.placed());
    const std::vector<Vec2> poly = kernel.polygon();
    const Vec2& v = poly[k % poly.size()];
    for(double t : {1e-3, 1e-6, 1e-9, 1e-12}) {
      const Vec2 start{{v[0] + t * (pl.point[0] - v[0]), v[1] + t * (pl.point[1] - v[1])}};
      if(!CYL::is_strictly_inside_kernel(ring, start)) continue;
      ++tested;
      const CYL::Local_optimization_result r = optimizer.optimize(ring, start);
      ASSERT_TRUE(CYL::is_strictly_inside_kernel(ring, r.point));
      EXPECT_LE(r.energy_after, r.energy_before * (1 + 1e-15));
      EXPECT_NE(r.status, CYL::LOCAL_OPTIMIZATION_INVALID_START);
    }
  }
  EXPECT_GT(tested, 3000);
}

TEST(LocalOptimizer, InvalidStartIsReturnedUnchanged)
{
  Lifted_ring ring = regular_ring(6, Vec2{{0, 0}}, 1.0);
  set_surface(ring, Vec2{{0, 0}}, 1, 1, 0);
  CYL::Local_optimizer optimizer;
  const Vec2 outside{{2, 0}};
  const CYL::Local_optimization_result r = optimizer.optimize(ring, outside);
  EXPECT_EQ(r.status, CYL::LOCAL_OPTIMIZATION_INVALID_START);
  EXPECT_EQ(r.point, outside);
  EXPECT_EQ(r.iterations, 0);
  // Degenerate surface triangle.
  ring.points_3[2] = ring.points_3[3];
  const CYL::Local_optimization_result r2 = CYL::optimize_in_ring(ring, Vec2{{0.1, 0}});
  EXPECT_EQ(r2.status, CYL::LOCAL_OPTIMIZATION_INVALID_START);
}
