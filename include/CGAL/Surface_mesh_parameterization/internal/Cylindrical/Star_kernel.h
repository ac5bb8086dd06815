// The kernel of the lifted 1-ring of a vertex, and a point in it (doc/design.md, "The progressive
// method", step 3). The ring is a star-shaped polygon of the unrolled plane
// x = 2πu, y = v; its kernel, the set of positions of the centre for which every ring
// triangle is positively oriented, is the intersection of the open half-planes to the
// left of the ring edges. It is clipped in floating point first; the chosen point is
// always verified with exact predicates, and when that fails (tiny or nearly degenerate
// kernels) the kernel is clipped again with exact constructions.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_STAR_KERNEL_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_STAR_KERNEL_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

using Vec2 = std::array<double, 2>;

/// The lifted 1-ring of a vertex, in the unrolled plane.
///
/// `points[i]` are the neighbours in ccw order, lifted by the caller next to the centre
/// (or next to one reference neighbour when the centre has no position yet), and
/// `points_3[i]` their surface points. Face `i` is `(centre, points[i], points[i+1])`.
/// A closed ring (interior vertex) has as many faces as neighbours, indices modulo the
/// size; an open fan (boundary vertex) has one face less, and its first and last
/// neighbours lie on the centre's boundary line `y = points.front()[1]`. This is the
/// order of `Progressive_mesh_replay::ordered_star`. The vectors are meant to be reused
/// from call to call (`clear()` keeps their capacity).
struct Lifted_ring
{
  std::vector<Vec2> points;
  std::vector<Vec3> points_3;
  Vec3 centre_3{{0, 0, 0}}; ///< surface point of the centre (energy only)
  bool closed = true;
  double scale = 1.0;       ///< the surface is multiplied by `scale` (energy only)

  std::size_t degree() const { return points.size(); }
  std::size_t number_of_faces() const
  {
    const std::size_t n = points.size();
    return closed ? (n >= 3 ? n : 0) : (n >= 2 ? n - 1 : 0);
  }
  std::size_t next(std::size_t i) const { return (i + 1 == points.size()) ? 0 : i + 1; }
  void clear() { points.clear(); points_3.clear(); }
};

/// \brief whether every face `(p, points[i], points[i+1])` of `ring` is strictly
/// positively oriented, decided exactly (filtered predicates of
/// `Exact_predicates_inexact_constructions_kernel`). False for a ring without faces.
inline bool is_strictly_inside_kernel(const Lifted_ring& ring, const Vec2& p)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  const std::size_t faces = ring.number_of_faces();
  if(faces == 0) return false;
  const K::Orientation_2 orientation = K().orientation_2_object();
  const K::Point_2 c(p[0], p[1]);
  for(std::size_t i = 0; i < faces; ++i) {
    const Vec2& a = ring.points[i];
    const Vec2& b = ring.points[ring.next(i)];
    if(orientation(c, K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1])) != CGAL::POSITIVE)
      return false;
  }
  return true;
}

/// \brief a test a placement must pass besides the ring's own exact test: a non-owning
/// reference to a callable `bool(const Vec2&)`; the default accepts every point.
///
/// The ring is lifted in relative unrolled coordinates, so a point inside its kernel can
/// still give a face of the wrong sign once it is stored, rounded, in the user's `(u, v)`;
/// the caller passes the test of the stored coordinates here.
class Placement_test
{
public:
  Placement_test() = default;
  template <class F, class = std::enable_if_t<!std::is_same<std::decay_t<F>, Placement_test>::value>>
  Placement_test(const F& f)
    : m_object(&f), m_call([](const void* o, const Vec2& p) { return (*static_cast<const F*>(o))(p); })
  {}
  bool operator()(const Vec2& p) const { return m_call == nullptr || m_call(m_object, p); }

private:
  const void* m_object = nullptr;
  bool (*m_call)(const void*, const Vec2&) = nullptr;
};

/// Which way `Star_kernel::place` found its point.
enum Kernel_placement_status
{
  KERNEL_PLACED_FLOATING_POINT, ///< floating-point kernel, its centroid passed the exact test
  KERNEL_PLACED_EXACT,          ///< exact kernel, its centroid (or a nearby double) passed
  KERNEL_EMPTY,                 ///< the exact kernel is empty (or has zero area / length)
  KERNEL_NO_DOUBLE_POINT        ///< the exact kernel is not empty but no tried double is in it
};

/// The result of `Star_kernel::place`.
struct Kernel_placement
{
  Vec2 point{{0, 0}};   ///< in the kernel when `placed()`; on the boundary line for a fan
  Kernel_placement_status status = KERNEL_EMPTY;
  double measure = 0;   ///< area of the kernel (closed ring) or length of its interval (fan)

  bool placed() const
  {
    return status == KERNEL_PLACED_FLOATING_POINT || status == KERNEL_PLACED_EXACT;
  }
};

/// \brief computes the kernel of a lifted 1-ring and places its centre in it.
///
/// Closed ring: the kernel is clipped out of the bounding box of the ring, one half-plane
/// per ring edge, and the point is its area centroid. Open fan: the centre must stay on
/// its boundary line, so the kernel is an interval of that line, clipped out of the
/// segment between the two boundary neighbours, and the point is its midpoint.
///
/// The floating-point kernel is trusted only when its width (area over diameter; length
/// for a fan) exceeds `relative_width_threshold()` times the ring's size (below that its
/// centroid has few correct digits) and its centroid passes the exact orientation test
/// (`is_strictly_inside_kernel`); otherwise the kernel is clipped again in exact rational
/// arithmetic (`CGAL::Exact_rational`, the exact number type behind
/// `Exact_predicates_exact_constructions_kernel`, used directly: in this path nearly
/// every predicate is degenerate, so a lazy filter only adds overhead, 3 to 6 times the
/// time measured). Every kernel vertex is kept as the intersection of two input lines, so
/// the numbers do not grow with the degree. The exact centroid, rounded, is tested in
/// turn, then a few doubles around it, then points between it and the kernel vertices.
///
/// An object holds scratch buffers: reuse it to avoid allocations; not thread safe.
class Star_kernel
{
public:
  /// \brief the placement of the centre of `ring`, a point inside its kernel that also
  /// passes `also_accept`.
  /// \pre for an open fan, `points.back()[1] == points.front()[1]`.
  Kernel_placement place(const Lifted_ring& ring, Placement_test also_accept = Placement_test())
  {
    m_also_accept = also_accept;
    m_polygon.clear();
    if(ring.number_of_faces() == 0) return Kernel_placement();
    for(const Vec2& a : ring.points)
      if(!std::isfinite(a[0]) || !std::isfinite(a[1])) return Kernel_placement();
    return ring.closed ? place_closed(ring) : place_open(ring);
  }

  /// The kernel found by the last `place`, in ccw order: a convex polygon for a closed
  /// ring, the two ends of the interval for a fan; rounded to doubles when computed
  /// exactly; empty when the kernel is.
  const std::vector<Vec2>& polygon() const { return m_polygon; }

  /// Relative width below which the floating-point kernel is not trusted.
  static constexpr double relative_width_threshold() { return 1e-9; }

private:
  typedef CGAL::Exact_rational FT;
  struct Exact_line { FT a, b, c; };                 // left side: a x + b y + c > 0
  struct Exact_vertex { FT x, y; std::size_t line; }; // `line` carries the outgoing edge

  // ---------------------------------------------------------------- closed ring
  Kernel_placement place_closed(const Lifted_ring& ring)
  {
    const std::size_t n = ring.points.size();
    double xmin = ring.points[0][0], xmax = xmin, ymin = ring.points[0][1], ymax = ymin;
    for(const Vec2& a : ring.points) {
      xmin = (std::min)(xmin, a[0]); xmax = (std::max)(xmax, a[0]);
      ymin = (std::min)(ymin, a[1]); ymax = (std::max)(ymax, a[1]);
    }
    // The kernel lies in the convex hull of the ring (a point outside it sees the ring
    // within an angle below π and cannot wind around it), hence in its bounding box.
    if(!(xmin < xmax) || !(ymin < ymax)) return Kernel_placement();
    for(std::size_t i = 0; i < n; ++i)
      if(ring.points[i] == ring.points[ring.next(i)]) return Kernel_placement(); // flat face
    const double size = std::hypot(xmax - xmin, ymax - ymin);

    // Floating point, relative to the centre of the box.
    const Vec2 o{{0.5 * (xmin + xmax), 0.5 * (ymin + ymax)}};
    m_a.clear();
    m_a.push_back(Vec2{{xmin - o[0], ymin - o[1]}});
    m_a.push_back(Vec2{{xmax - o[0], ymin - o[1]}});
    m_a.push_back(Vec2{{xmax - o[0], ymax - o[1]}});
    m_a.push_back(Vec2{{xmin - o[0], ymax - o[1]}});
    for(std::size_t i = 0; i < n && m_a.size() >= 3; ++i) {
      const Vec2& p = ring.points[i];
      const Vec2& q = ring.points[ring.next(i)];
      clip(Vec2{{p[0] - o[0], p[1] - o[1]}}, Vec2{{q[0] - o[0], q[1] - o[1]}});
    }
    if(m_a.size() >= 3) {
      // Area and centroid, relative to the first vertex.
      const Vec2 r = m_a[0];
      double a2 = 0, cx = 0, cy = 0;
      double lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;
      for(std::size_t j = 1; j + 1 < m_a.size(); ++j) {
        const double x1 = m_a[j][0] - r[0], y1 = m_a[j][1] - r[1];
        const double x2 = m_a[j + 1][0] - r[0], y2 = m_a[j + 1][1] - r[1];
        const double cr = x1 * y2 - x2 * y1;
        a2 += cr;
        cx += cr * (x1 + x2);
        cy += cr * (y1 + y2);
      }
      for(const Vec2& v : m_a) {
        lo_x = (std::min)(lo_x, v[0] - r[0]); hi_x = (std::max)(hi_x, v[0] - r[0]);
        lo_y = (std::min)(lo_y, v[1] - r[1]); hi_y = (std::max)(hi_y, v[1] - r[1]);
      }
      const double diameter = std::hypot(hi_x - lo_x, hi_y - lo_y);
      const double area = 0.5 * a2;
      // area / diameter estimates the width of the kernel.
      if(area > relative_width_threshold() * size * diameter) {
        const Vec2 c{{o[0] + r[0] + cx / (3.0 * a2), o[1] + r[1] + cy / (3.0 * a2)}};
        if(accepts(ring, c)) {
          for(const Vec2& v : m_a) m_polygon.push_back(Vec2{{o[0] + v[0], o[1] + v[1]}});
          Kernel_placement result;
          result.point = c;
          result.status = KERNEL_PLACED_FLOATING_POINT;
          result.measure = area;
          return result;
        }
      }
    }
    return place_closed_exact(ring, xmin, xmax, ymin, ymax);
  }

  // Sutherland-Hodgman step of the convex polygon m_a against the left side of p -> q.
  void clip(const Vec2& p, const Vec2& q)
  {
    const double ex = q[0] - p[0], ey = q[1] - p[1];
    m_b.clear();
    const std::size_t m = m_a.size();
    double dv = ex * (m_a[0][1] - p[1]) - ey * (m_a[0][0] - p[0]);
    const double d0 = dv;
    for(std::size_t j = 0; j < m; ++j) {
      const Vec2& v = m_a[j];
      const Vec2& w = m_a[j + 1 == m ? 0 : j + 1];
      const double dw = (j + 1 == m) ? d0 : ex * (w[1] - p[1]) - ey * (w[0] - p[0]);
      if(dv >= 0) m_b.push_back(v);
      if((dv > 0 && dw < 0) || (dv < 0 && dw > 0)) {
        const double t = dv / (dv - dw);
        m_b.push_back(Vec2{{v[0] + t * (w[0] - v[0]), v[1] + t * (w[1] - v[1])}});
      }
      dv = dw;
    }
    m_a.swap(m_b);
  }

  static Exact_line exact_line(const Vec2& p, const Vec2& q)
  {
    // (q - p) x (X - p) = a X.x + b X.y + c
    Exact_line l;
    l.a = FT(p[1]) - FT(q[1]);
    l.b = FT(q[0]) - FT(p[0]);
    l.c = -(l.a * FT(p[0]) + l.b * FT(p[1]));
    return l;
  }

  Exact_vertex intersect(std::size_t i, std::size_t j) const
  {
    const Exact_line& l1 = m_lines[i];
    const Exact_line& l2 = m_lines[j];
    const FT det = l1.a * l2.b - l2.a * l1.b;
    Exact_vertex v;
    v.x = (l1.b * l2.c - l2.b * l1.c) / det;
    v.y = (l2.a * l1.c - l1.a * l2.c) / det;
    v.line = j;
    return v;
  }

  CGAL::Sign side(std::size_t line, const Exact_vertex& v) const
  {
    const Exact_line& l = m_lines[line];
    return CGAL::sign(l.a * v.x + l.b * v.y + l.c);
  }

  Kernel_placement place_closed_exact(const Lifted_ring& ring,
                                      double xmin, double xmax, double ymin, double ymax)
  {
    const std::size_t n = ring.points.size();
    m_lines.clear();
    const Vec2 box[4] = {{{xmin, ymin}}, {{xmax, ymin}}, {{xmax, ymax}}, {{xmin, ymax}}};
    m_ea.clear();
    for(std::size_t k = 0; k < 4; ++k) {
      m_lines.push_back(exact_line(box[k], box[(k + 1) % 4]));
      m_ea.push_back(Exact_vertex{FT(box[k][0]), FT(box[k][1]), k});
    }
    for(std::size_t i = 0; i < n; ++i)
      m_lines.push_back(exact_line(ring.points[i], ring.points[ring.next(i)]));

    for(std::size_t l = 4; l < m_lines.size() && m_ea.size() >= 3; ++l) {
      m_signs.clear();
      for(const Exact_vertex& v : m_ea) m_signs.push_back(side(l, v));
      m_eb.clear();
      const std::size_t m = m_ea.size();
      for(std::size_t j = 0; j < m; ++j) {
        const std::size_t k = (j + 1 == m) ? 0 : j + 1;
        const CGAL::Sign s = m_signs[j], t = m_signs[k];
        if(s != CGAL::NEGATIVE) {
          if(t == CGAL::NEGATIVE) {
            if(s == CGAL::POSITIVE) {
              m_eb.push_back(m_ea[j]);
              m_eb.push_back(intersect(m_ea[j].line, l));
            } else {
              m_eb.push_back(m_ea[j]);
              m_eb.back().line = l; // on the clipping line: leave along it
            }
          } else {
            m_eb.push_back(m_ea[j]);
          }
        } else if(t == CGAL::POSITIVE) {
          Exact_vertex v = intersect(m_ea[j].line, l);
          v.line = m_ea[j].line;
          m_eb.push_back(v);
        }
      }
      m_ea.swap(m_eb);
    }
    if(m_ea.size() < 3) return Kernel_placement();

    // Exact area and centroid (relative to the first vertex); closed half-planes were
    // kept, so a positive area means the open kernel is not empty.
    const FT rx = m_ea[0].x, ry = m_ea[0].y;
    FT a2(0), cx(0), cy(0);
    for(std::size_t j = 1; j + 1 < m_ea.size(); ++j) {
      const FT x1 = m_ea[j].x - rx, y1 = m_ea[j].y - ry;
      const FT x2 = m_ea[j + 1].x - rx, y2 = m_ea[j + 1].y - ry;
      const FT cr = x1 * y2 - x2 * y1;
      a2 += cr;
      cx += cr * (x1 + x2);
      cy += cr * (y1 + y2);
    }
    if(CGAL::sign(a2) != CGAL::POSITIVE) return Kernel_placement();
    const FT three_a2 = 3 * a2;
    const FT gx = rx + cx / three_a2, gy = ry + cy / three_a2;

    for(const Exact_vertex& v : m_ea) m_polygon.push_back(Vec2{{to_double(v.x), to_double(v.y)}});
    Kernel_placement result;
    result.measure = 0.5 * to_double(a2);
    result.status = KERNEL_NO_DOUBLE_POINT;

    const Vec2 c{{to_double(gx), to_double(gy)}};
    if(try_around(ring, c, 2, result)) return result;
    // Points between the centroid and each kernel vertex, then the midpoints of the
    // kernel's edges' neighbourhoods: the kernel may be thinner than a double's spacing
    // at its centroid and wider elsewhere.
    static const double fractions[] = {0.5, 0.25, 0.75, 0.125, 0.875};
    for(double t : fractions)
      for(const Exact_vertex& v : m_ea) {
        const FT ft(t);
        const Vec2 p{{to_double(gx + ft * (v.x - gx)), to_double(gy + ft * (v.y - gy))}};
        if(try_around(ring, p, 1, result)) return result;
      }
    return result;
  }

  // Tries p and the doubles within `ulps` steps of it in each coordinate.
  bool try_around(const Lifted_ring& ring, const Vec2& p, int ulps, Kernel_placement& result)
  {
    if(accepts(ring, p)) {
      result.point = p;
      result.status = KERNEL_PLACED_EXACT;
      return true;
    }
    for(int i = -ulps; i <= ulps; ++i)
      for(int j = -ulps; j <= ulps; ++j) {
        if((i == 0 && j == 0) || (!ring.closed && j != 0)) continue; // a fan stays on its line
        const Vec2 q{{step(p[0], i), step(p[1], j)}};
        if(accepts(ring, q)) {
          result.point = q;
          result.status = KERNEL_PLACED_EXACT;
          return true;
        }
      }
    return false;
  }

  bool accepts(const Lifted_ring& ring, const Vec2& p) const
  {
    return is_strictly_inside_kernel(ring, p) && m_also_accept(p);
  }

  static double step(double x, int k)
  {
    const double dir = k > 0 ? std::numeric_limits<double>::infinity()
                             : -std::numeric_limits<double>::infinity();
    for(int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, dir);
    return x;
  }

  static double to_double(const FT& x) { return CGAL::to_double(x); }

  // ---------------------------------------------------------------- open fan
  Kernel_placement place_open(const Lifted_ring& ring)
  {
    const std::size_t faces = ring.number_of_faces();
    const double y0 = ring.points.front()[1];
    CGAL_precondition(ring.points.back()[1] == y0);
    double lo = (std::min)(ring.points.front()[0], ring.points.back()[0]);
    double hi = (std::max)(ring.points.front()[0], ring.points.back()[0]);
    double xmin = lo, xmax = hi, ymin = y0, ymax = y0;
    for(const Vec2& a : ring.points) {
      xmin = (std::min)(xmin, a[0]); xmax = (std::max)(xmax, a[0]);
      ymin = (std::min)(ymin, a[1]); ymax = (std::max)(ymax, a[1]);
    }
    const double size = std::hypot(xmax - xmin, ymax - ymin);
    bool ok = lo < hi;
    // Face i is positive at (x, y0) iff f(x) = (b - a) x ((x, y0) - a) > 0, with
    // f(x) = (bx - ax)(y0 - ay) - dy (x - ax), dy = by - ay.
    for(std::size_t i = 0; i < faces && ok; ++i) {
      const Vec2& a = ring.points[i];
      const Vec2& b = ring.points[i + 1];
      const double dy = b[1] - a[1];
      if(dy == 0) {
        // the sign of the product of two exact-sign differences is exact
        if(!((b[0] - a[0]) * (y0 - a[1]) > 0)) ok = false;
        continue;
      }
      const double root = a[0] + (b[0] - a[0]) * (y0 - a[1]) / dy;
      if(dy > 0) hi = (std::min)(hi, root);
      else       lo = (std::max)(lo, root);
      ok = lo < hi;
    }
    if(ok && hi - lo > relative_width_threshold() * size) {
      const Vec2 c{{0.5 * (lo + hi), y0}};
      if(accepts(ring, c)) {
        m_polygon.push_back(Vec2{{lo, y0}});
        m_polygon.push_back(Vec2{{hi, y0}});
        Kernel_placement result;
        result.point = c;
        result.status = KERNEL_PLACED_FLOATING_POINT;
        result.measure = hi - lo;
        return result;
      }
    }
    return place_open_exact(ring);
  }

  Kernel_placement place_open_exact(const Lifted_ring& ring)
  {
    const std::size_t faces = ring.number_of_faces();
    const double y0d = ring.points.front()[1];
    const FT y0(y0d);
    FT lo((std::min)(ring.points.front()[0], ring.points.back()[0]));
    FT hi((std::max)(ring.points.front()[0], ring.points.back()[0]));
    for(std::size_t i = 0; i < faces; ++i) {
      const Vec2& a = ring.points[i];
      const Vec2& b = ring.points[i + 1];
      const FT ax(a[0]), ay(a[1]), bx(b[0]), by(b[1]);
      const FT dy = by - ay;
      const CGAL::Sign s = CGAL::sign(dy);
      if(s == CGAL::ZERO) {
        if(CGAL::sign((bx - ax) * (y0 - ay)) != CGAL::POSITIVE) return Kernel_placement();
        continue;
      }
      const FT root = ax + (bx - ax) * (y0 - ay) / dy;
      if(s == CGAL::POSITIVE) { if(root < hi) hi = root; }
      else                    { if(root > lo) lo = root; }
      if(!(lo < hi)) return Kernel_placement();
    }
    m_polygon.push_back(Vec2{{to_double(lo), y0d}});
    m_polygon.push_back(Vec2{{to_double(hi), y0d}});
    Kernel_placement result;
    result.measure = to_double(hi - lo);
    result.status = KERNEL_NO_DOUBLE_POINT;
    const FT mid = (lo + hi) / 2;
    if(try_around(ring, Vec2{{to_double(mid), y0d}}, 4, result)) return result;
    static const double fractions[] = {0.25, 0.75, 0.125, 0.875, 0.0625, 0.9375};
    for(double t : fractions) {
      const Vec2 p{{to_double(lo + FT(t) * (hi - lo)), y0d}};
      if(try_around(ring, p, 1, result)) return result;
    }
    return result;
  }

  std::vector<Vec2> m_a, m_b, m_polygon;
  std::vector<Exact_line> m_lines;
  std::vector<Exact_vertex> m_ea, m_eb;
  std::vector<CGAL::Sign> m_signs;
  Placement_test m_also_accept;
};

/// \brief `Star_kernel::place` with a per-thread `Star_kernel`.
inline Kernel_placement place_in_kernel(const Lifted_ring& ring)
{
  static thread_local Star_kernel kernel;
  return kernel.place(ring);
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_STAR_KERNEL_H
