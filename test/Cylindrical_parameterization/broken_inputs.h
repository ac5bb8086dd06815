// Inputs that are not valid tubes, one defect each, for the tests of the input checker and
// of the command-line tool: a disk, a sphere, a torus, a tube with a third boundary, two
// tubes, a tube whose end boundary has two vertices, a non-manifold vertex, a non-manifold
// edge, a quad, a NaN, a zero-area face, a tube with a handle, and a tube needing the
// boundary-ear repair. They are polygon soups (or, where a soup cannot express the defect,
// a mesh built directly), kept out of the public headers: only tests need them.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_TEST_BROKEN_INPUTS_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_TEST_BROKEN_INPUTS_H

#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace test_surfaces {

/// Points and polygons (indices into `points`), as CGAL's polygon soup functions take them.
struct Polygon_soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> polygons;
};

namespace detail {

constexpr double pi = 3.14159265358979323846;

/// Resolution of the tubes the defects are made in.
constexpr int tube_around = 16;
constexpr int tube_along = 12;

/// The straight tube of radius 1 and length 4 from the public generator, as a soup: point
/// `i + j * tube_around` is point `i` of ring `j` (staggered by half a step per ring), and
/// the quad `(i, j)` is the two triangles `2 * (i + j * tube_around)` and the next one.
inline Polygon_soup straight_tube(int n_around = tube_around, int n_along = tube_along)
{
  namespace gen = internal::Cylindrical::generators;
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  gen::sweep_tube(gen::straight_tube(1, 4), n_around, n_along, points, triangles);
  Polygon_soup soup;
  soup.points = points;
  for(const std::array<std::size_t, 3>& t : triangles)
    soup.polygons.push_back({t[0], t[1], t[2]});
  return soup;
}

inline std::size_t tube_vertex(int i, int j) { return std::size_t(i + j * tube_around); }
inline std::size_t tube_quad(int i, int j) { return 2 * std::size_t(i + j * tube_around); }

inline std::size_t add_point(Polygon_soup& soup, double x, double y, double z)
{
  soup.points.push_back({x, y, z});
  return soup.points.size() - 1;
}

/// Joins two rings of the same size, `a` before `b` along the tube, both counterclockwise
/// seen from where the tube goes: faces oriented like the generators' (outward).
inline void add_strip(Polygon_soup& soup, const std::vector<std::size_t>& a,
                      const std::vector<std::size_t>& b)
{
  const std::size_t n = a.size();
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t i1 = (i + 1) % n;
    soup.polygons.push_back({a[i], a[i1], b[i]});
    soup.polygons.push_back({a[i1], b[i1], b[i]});
  }
}

/// A ring of `n` points of radius `r` about the z axis at height `z`, counterclockwise.
inline std::vector<std::size_t> add_ring(Polygon_soup& soup, int n, double r, double z)
{
  std::vector<std::size_t> ring;
  for(int i = 0; i < n; ++i)
    ring.push_back(add_point(soup, r * std::cos(2 * pi * i / n), r * std::sin(2 * pi * i / n), z));
  return ring;
}

} // namespace detail

/// A disk (a polar grid of 6 rings of 16 points about a center, in the plane z = 0):
/// one boundary, Euler characteristic 1.
inline Polygon_soup make_broken_disk()
{
  Polygon_soup soup;
  const std::size_t center = detail::add_point(soup, 0, 0, 0);
  std::vector<std::size_t> inner = detail::add_ring(soup, 16, 1.0 / 6, 0);
  for(std::size_t i = 0; i < inner.size(); ++i)
    soup.polygons.push_back({center, inner[i], inner[(i + 1) % inner.size()]});
  for(int k = 2; k <= 6; ++k)
  {
    std::vector<std::size_t> outer = detail::add_ring(soup, 16, k / 6.0, 0);
    // Rings go outward here: the strip between them must face +z.
    detail::add_strip(soup, outer, inner);
    inner = outer;
  }
  return soup;
}

/// A closed sphere of radius 1 (two poles and 7 rings of 16 points): no boundary, Euler
/// characteristic 2.
inline Polygon_soup make_broken_sphere()
{
  Polygon_soup soup;
  const int rings = 7, n = 16;
  const std::size_t south = detail::add_point(soup, 0, 0, -1);
  std::vector<std::vector<std::size_t>> ring;
  for(int k = 1; k <= rings; ++k)
  {
    const double polar = detail::pi * k / (rings + 1);
    ring.push_back(detail::add_ring(soup, n, std::sin(polar), -std::cos(polar)));
  }
  const std::size_t north = detail::add_point(soup, 0, 0, 1);
  for(int i = 0; i < n; ++i)
    soup.polygons.push_back({south, ring[0][(i + 1) % n], ring[0][i]});
  for(int k = 0; k + 1 < rings; ++k)
    detail::add_strip(soup, ring[k], ring[k + 1]);
  for(int i = 0; i < n; ++i)
    soup.polygons.push_back({ring.back()[i], ring.back()[(i + 1) % n], north});
  return soup;
}

/// A closed torus (major radius 3, minor radius 1, 24 by 12 quads split in two): no
/// boundary, genus 1, Euler characteristic 0.
inline Polygon_soup make_broken_torus()
{
  Polygon_soup soup;
  const int n_major = 24, n_minor = 12;
  for(int j = 0; j < n_major; ++j)
    for(int i = 0; i < n_minor; ++i)
    {
      const double theta = 2 * detail::pi * j / n_major, phi = 2 * detail::pi * i / n_minor;
      const double r = 3 + std::cos(phi);
      detail::add_point(soup, r * std::cos(theta), r * std::sin(theta), std::sin(phi));
    }
  // The minor circle (x radial, z) seen along the major direction (+theta) is clockwise
  // for increasing phi, so the strip from ring j to j+1 takes the rings reversed.
  for(int j = 0; j < n_major; ++j)
  {
    std::vector<std::size_t> a, b;
    for(int i = n_minor - 1; i >= 0; --i)
    {
      a.push_back(std::size_t(j * n_minor + i));
      b.push_back(std::size_t(((j + 1) % n_major) * n_minor + i));
    }
    detail::add_strip(soup, a, b);
  }
  return soup;
}

/// The straight tube (radius 1, length 4, 16 by 12) with one quad of its wall removed: a
/// third boundary of 4 vertices, Euler characteristic -1.
inline Polygon_soup make_broken_three_boundaries()
{
  Polygon_soup soup = detail::straight_tube();
  const std::size_t q = detail::tube_quad(5, 6);
  soup.polygons.erase(soup.polygons.begin() + q, soup.polygons.begin() + q + 2);
  return soup;
}

/// Two straight tubes side by side (the second moved by 3 along x): two components,
/// four boundaries, Euler characteristic 0.
inline Polygon_soup make_broken_two_components()
{
  Polygon_soup soup = detail::straight_tube();
  const Polygon_soup second = detail::straight_tube();
  const std::size_t offset = soup.points.size();
  for(const std::array<double, 3>& p : second.points)
    soup.points.push_back({p[0] + 3, p[1], p[2]});
  for(const std::vector<std::size_t>& f : second.polygons)
    soup.polygons.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  return soup;
}

/// \brief A tube whose end boundary has only 2 vertices: the end pinched to an edge.
///
/// A boundary loop of two vertices `x, z` is two distinct edges joining `x` and `z`. A
/// polygon soup cannot express it: an index soup names an edge by its two vertices, so
/// the two edges are glued into one and the end is closed (one boundary left). Hence this
/// builds the mesh directly: a tube of triangular section (3 by 4, radius 1, length 4)
/// whose end ring `x, y, z` gets the triangle `x y z` through `Euler::add_face_to_border`,
/// which adds a second edge `z x`. The border of that end is then `x -> z -> x`, two
/// halfedges of two edges lying on the same segment. The mesh is valid, manifold, with two
/// boundaries (3 and 2 vertices) and Euler characteristic 0.
/// \tparam Mesh a model of `MutableFaceGraph` (with a multi-edge allowed, e.g. `Surface_mesh`).
template <class Mesh>
void make_broken_two_vertex_boundary(Mesh& mesh)
{
  typedef boost::graph_traits<Mesh> GT;
  make_straight_tube(mesh, 1, 4, 3, 4);
  // A border halfedge of the end ring: on a border cycle other than the start one.
  const typename GT::halfedge_descriptor start = first_boundary_halfedge(mesh);
  typename GT::halfedge_descriptor h_c = GT::null_halfedge();
  for(typename GT::halfedge_descriptor h : halfedges(mesh))
    if(is_border(h, mesh) && h != start && h != next(start, mesh)
       && h != next(next(start, mesh), mesh))
    {
      h_c = h;
      break;
    }
  CGAL_assertion(h_c != GT::null_halfedge());
  // Border loop h_c -> h_a -> h_b: the new face is (h_a, h_b, new edge), the border keeps
  // h_c and the new edge's other halfedge.
  const typename GT::halfedge_descriptor h_b = next(next(h_c, mesh), mesh);
  CGAL::Euler::add_face_to_border(h_c, h_b, mesh);
}

/// An hourglass: two cones (4 rings of 16 points each, from z = -2 and z = 2) meeting at
/// their common apex, the origin. The apex is a non-manifold vertex (its triangles form two
/// fans); the soup is connected, has two boundaries and is not a polygon mesh.
inline Polygon_soup make_broken_nonmanifold_vertex()
{
  Polygon_soup soup;
  const int n = 16, rings = 4;
  std::vector<std::vector<std::size_t>> lower, upper;
  for(int k = 0; k < rings; ++k)
    lower.push_back(detail::add_ring(soup, n, 1.0 - double(k) / rings, -2.0 + 2.0 * k / rings));
  const std::size_t apex = detail::add_point(soup, 0, 0, 0);
  for(int k = rings - 1; k >= 0; --k)
    upper.push_back(detail::add_ring(soup, n, 1.0 - double(k) / rings, 2.0 - 2.0 * k / rings));
  for(int k = 0; k + 1 < rings; ++k)
    detail::add_strip(soup, lower[k], lower[k + 1]);
  for(int i = 0; i < n; ++i)
    soup.polygons.push_back({lower.back()[i], lower.back()[(i + 1) % n], apex});
  for(int i = 0; i < n; ++i)
    soup.polygons.push_back({apex, upper[0][(i + 1) % n], upper[0][i]});
  for(int k = 0; k + 1 < rings; ++k)
    detail::add_strip(soup, upper[k], upper[k + 1]);
  return soup;
}

/// The straight tube with a fin: a triangle standing out of the wall on the interior edge
/// between vertices (3, 6) and (4, 6), which then has three triangles.
inline Polygon_soup make_broken_nonmanifold_edge()
{
  Polygon_soup soup = detail::straight_tube();
  const std::size_t a = detail::tube_vertex(3, 6), b = detail::tube_vertex(4, 6);
  const std::array<double, 3>& p = soup.points[a];
  const std::array<double, 3>& q = soup.points[b];
  const std::size_t fin = detail::add_point(soup, (p[0] + q[0]), (p[1] + q[1]), (p[2] + q[2]) / 2);
  soup.polygons.push_back({a, b, fin});
  return soup;
}

/// The straight tube with the two triangles of quad (5, 6) merged into one quadrangle:
/// a valid polygon mesh that is not a triangle mesh.
inline Polygon_soup make_broken_quad_face()
{
  Polygon_soup soup = detail::straight_tube();
  const std::size_t q = detail::tube_quad(5, 6);
  // Triangles (a, b, c) and (b, e, c) share the diagonal b c: the quad is (a, b, e, c).
  const std::vector<std::size_t> t0 = soup.polygons[q], t1 = soup.polygons[q + 1];
  soup.polygons[q] = {t0[0], t0[1], t1[1], t0[2]};
  soup.polygons.erase(soup.polygons.begin() + q + 1);
  return soup;
}

/// The straight tube whose vertex (5, 6) has a NaN x coordinate.
inline Polygon_soup make_broken_nan_point()
{
  Polygon_soup soup = detail::straight_tube();
  soup.points[detail::tube_vertex(5, 6)][0] = std::numeric_limits<double>::quiet_NaN();
  return soup;
}

/// The straight tube with one zero-area face: vertex (5, 6) is moved to the midpoint of
/// its neighbours (6, 6) and (5, 7), so triangle ((5,6), (6,6), (5,7)) is flat. The
/// coordinates are rounded to multiples of 2^-20 first, so the midpoint is exact and the
/// three points are exactly collinear. The other faces keep a positive area.
inline Polygon_soup make_broken_degenerate_face()
{
  Polygon_soup soup = detail::straight_tube();
  for(std::array<double, 3>& p : soup.points)
    for(double& x : p)
      x = std::ldexp(std::round(std::ldexp(x, 20)), -20);
  const std::array<double, 3> b = soup.points[detail::tube_vertex(6, 6)];
  const std::array<double, 3> c = soup.points[detail::tube_vertex(5, 7)];
  soup.points[detail::tube_vertex(5, 6)] = {(b[0] + c[0]) / 2, (b[1] + c[1]) / 2,
                                            (b[2] + c[2]) / 2};
  return soup;
}

/// \brief A tube with a handle: two boundaries, genus 1, Euler characteristic -2.
///
/// The quads (5, 3) and (3, 7) of the straight tube (at the same angle, 4 rings apart) are
/// removed and their 4-vertex holes joined by a small arched tube of 4 intermediate rings
/// on a half circle outside the wall.
inline Polygon_soup make_broken_genus_one()
{
  Polygon_soup soup = detail::straight_tube();
  // Each removed quad (a, b, e, c) leaves the border loop a -> b -> e -> c.
  auto hole = [&soup](int i, int j) {
    const std::size_t q = detail::tube_quad(i, j);
    const std::vector<std::size_t> t0 = soup.polygons[q], t1 = soup.polygons[q + 1];
    return std::vector<std::size_t>{t0[0], t0[1], t1[1], t0[2]};
  };
  const std::vector<std::size_t> loop1 = hole(5, 3), loop2 = hole(3, 7);
  // Erase the later quad first so the earlier index stays right.
  for(std::size_t q : {detail::tube_quad(3, 7), detail::tube_quad(5, 3)})
    soup.polygons.erase(soup.polygons.begin() + q, soup.polygons.begin() + q + 2);

  // The handle starts along loop1 and ends along loop2 reversed (c, e, b, a): corner k of
  // the first hole matches, mirrored along the tube axis, corner k of the last ring.
  const std::vector<std::size_t> first = loop1;
  const std::vector<std::size_t> last = {loop2[3], loop2[2], loop2[1], loop2[0]};
  auto centroid = [&soup](const std::vector<std::size_t>& loop) {
    std::array<double, 3> c = {0, 0, 0};
    for(std::size_t v : loop)
      for(int k = 0; k < 3; ++k)
        c[k] += soup.points[v][k] / loop.size();
    return c;
  };
  const std::array<double, 3> c1 = centroid(first), c2 = centroid(last);
  const double half_span = (c2[2] - c1[2]) / 2;
  // The wall's outward normal at both holes (same angle) and the tube axis.
  const double rho = std::hypot(c1[0], c1[1]);
  const std::array<double, 3> n = {c1[0] / rho, c1[1] / rho, 0}, e = {0, 0, 1};
  std::vector<std::size_t> previous = first;
  const int intermediate = 4;
  for(int k = 1; k <= intermediate; ++k)
  {
    const double tau = double(k) / (intermediate + 1), angle = detail::pi * tau;
    std::vector<std::size_t> ring;
    for(std::size_t v : first)
    {
      // Offset from the hole center: its component along the axis turns with the arch.
      const std::array<double, 3>& p = soup.points[v];
      const double along = p[2] - c1[2];
      std::array<double, 3> q;
      for(int d = 0; d < 3; ++d)
      {
        const double center = (c1[d] + c2[d]) / 2 - std::cos(angle) * half_span * e[d]
                              + std::sin(angle) * half_span * n[d];
        const double rest = p[d] - c1[d] - along * e[d];
        q[d] = center + along * (std::cos(angle) * e[d] - std::sin(angle) * n[d]) + rest;
      }
      ring.push_back(detail::add_point(soup, q[0], q[1], q[2]));
    }
    detail::add_strip(soup, previous, ring);
    previous = ring;
  }
  detail::add_strip(soup, previous, last);
  return soup;
}

/// Not broken but in need of repair: the straight tube with an ear on its start boundary,
/// the triangle (vertex 1, vertex 0, m) with m a new point below the start ring. All three
/// of its vertices lie on the start boundary, and its edge between vertices 0 and 1 is an
/// interior edge joining two vertices of the same boundary.
inline Polygon_soup make_repairable_boundary_ear()
{
  Polygon_soup soup = detail::straight_tube();
  const double angle = 2 * detail::pi * 0.5 / detail::tube_around;
  const std::size_t m = detail::add_point(soup, std::cos(angle), std::sin(angle), -0.2);
  soup.polygons.push_back({1, 0, m});
  return soup;
}

/// Writes `soup` as an OFF file (17 significant digits; a NaN is written `nan`, which
/// stream-based readers reject). Returns `false` if the file cannot be written.
inline bool write_soup_off(const std::string& path, const Polygon_soup& soup)
{
  std::ofstream out(path);
  if(!out)
    return false;
  out.precision(17);
  out << "OFF\n" << soup.points.size() << ' ' << soup.polygons.size() << " 0\n";
  for(const std::array<double, 3>& p : soup.points)
    out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(const std::vector<std::size_t>& f : soup.polygons)
  {
    out << f.size();
    for(std::size_t v : f)
      out << ' ' << v;
    out << '\n';
  }
  return bool(out);
}

/// Writes the triangles of `soup` as a binary STL (coordinates as float, as the format
/// stores them; zero normals, which readers recompute); `header` fills the 80-byte header.
inline bool write_soup_binary_stl(const std::string& path, const Polygon_soup& soup, const std::string& header)
{
  std::ofstream out(path, std::ios::binary);
  char header_bytes[80] = {};
  header.copy(header_bytes, sizeof(header_bytes) - 1);
  out.write(header_bytes, sizeof(header_bytes));
  const std::uint32_t n = static_cast<std::uint32_t>(soup.polygons.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for(const std::vector<std::size_t>& f : soup.polygons)
  {
    float values[12] = {0, 0, 0};
    for(int i = 0; i < 3; ++i)
      for(int k = 0; k < 3; ++k)
        values[3 + 3 * i + k] = static_cast<float>(soup.points[f[i]][k]);
    out.write(reinterpret_cast<const char*>(values), sizeof(values));
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
  return bool(out);
}

} // namespace test_surfaces
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_TEST_BROKEN_INPUTS_H
