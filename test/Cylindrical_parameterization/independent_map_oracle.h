// An oracle of maps onto the cylinder that shares no code with the package's checker, its
// domain traits or its array copy of the mesh, so that a bug there cannot hide itself: it
// reads (u, v) and the turns from the user's property maps through boost::graph_traits,
// lifts every face itself, decides orientations and point containment with
// CGAL::orientation on the exact-constructions kernel, sums the lifted areas exactly, and
// tests injectivity and covering by brute force: each sample point of the domain (seeded
// random points and the grid of a geometry image) must lie in exactly one lifted face.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_TEST_INDEPENDENT_MAP_ORACLE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_TEST_INDEPENDENT_MAP_ORACLE_H

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace independent_oracle {

using Exact_kernel = CGAL::Exact_predicates_exact_constructions_kernel;

/// What the oracle found; `message` names the first violated property, as the checker's does.
struct Oracle_verdict
{
  bool valid = true;
  std::string message = "valid map";
  std::size_t non_positive_faces = 0;
  std::size_t points_tested = 0;
  std::size_t uncovered_points = 0;       ///< in no lifted face: a gap
  std::size_t multiply_covered_points = 0; ///< inside one face and touching or inside another
  bool area_is_h = false;                 ///< the exact sum of lifted areas equals h exactly
  explicit operator bool() const { return valid; }
};

/// The sample points: `random_points` from a fixed seed, then the `grid_nu x grid_nv`
/// grid of a geometry image (u = i/(nu-1), v = h j/(nv-1); column nu-1 is column 0).
struct Sampling
{
  int random_points = 3000;
  std::uint64_t seed = 14;
  int grid_nu = 65;
  int grid_nv = 33;
};

/// Where a point of the domain lies among the lifted faces.
struct Location
{
  int inside = 0;    ///< face copies whose open interior contains the point
  int on_border = 0; ///< face copies whose edges or corners contain it (and not the interior)
  int face = -1;     ///< the face (index in faces(tm) order) of the last interior hit
};

/// The oracle of one map: `uv` gives (u, v) per vertex, `turns` the turns of every
/// halfedge of a face (the unrolled u-length of halfedge s->t is u(t) - u(s) + turns).
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap>
class Independent_map_oracle
{
  using GT = boost::graph_traits<TriangleMesh>;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using Point = Exact_kernel::Point_2;
  using FT = Exact_kernel::FT;

  struct Lifted_face
  {
    std::vector<halfedge_descriptor> halfedges; // h_i from corner i to corner i+1
    std::array<double, 3> u, v;                 // as read
    std::array<int, 3> shift;                    // lifted u_i = u_i + shift_i, shift_0 = 0
    int closing_shift = 0;                       // shift_0 seen after walking all halfedges
    std::array<Point, 3> p;                      // exact lifted corners
    double u_min = 0, u_max = 0, v_min = 0, v_max = 0;
  };

public:
  Independent_map_oracle(const TriangleMesh& tm, halfedge_descriptor first_border, VertexUVMap uv,
                         HalfedgeTurnsMap turns, double height)
    : m_tm(tm), m_first_border(first_border), m_uv(uv), m_turns(turns), m_h(height)
  {
    for(auto f : faces(tm))
    {
      Lifted_face lf;
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
        lf.halfedges.push_back(h);
      if(lf.halfedges.size() == 3)
      {
        int shift = 0;
        for(int i = 0; i < 3; ++i)
        {
          const auto& q = get(uv, source(lf.halfedges[i], tm));
          lf.u[i] = q.x();
          lf.v[i] = q.y();
          lf.shift[i] = shift;
          shift += get(turns, lf.halfedges[i]);
        }
        lf.closing_shift = shift;
        for(int i = 0; i < 3; ++i)
          lf.p[i] = Point(FT(lf.u[i]) + FT(lf.shift[i]), FT(lf.v[i]));
        // bounding box in doubles, widened past the rounding of u + shift
        lf.u_min = lf.u_max = lf.u[0];
        lf.v_min = lf.v_max = lf.v[0];
        for(int i = 1; i < 3; ++i)
        {
          lf.u_min = std::min(lf.u_min, lf.u[i] + lf.shift[i]);
          lf.u_max = std::max(lf.u_max, lf.u[i] + lf.shift[i]);
          lf.v_min = std::min(lf.v_min, lf.v[i]);
          lf.v_max = std::max(lf.v_max, lf.v[i]);
        }
        // (v is read, not computed: it needs no margin)
        const double pad = 1e-9 * (1 + std::abs(lf.u_min) + std::abs(lf.u_max));
        lf.u_min -= pad;
        lf.u_max += pad;
      }
      m_faces.push_back(lf);
    }
    build_buckets();
  }

  /// Every property, in this order: triangles, (u, v) in the domain, turns of twins
  /// cancelling, each face closing, each face strictly positive, two boundaries on their
  /// rows winding once in opposite directions, exact area h, and every sample point
  /// covered exactly once.
  Oracle_verdict verdict(const Sampling& sampling = Sampling()) const
  {
    Oracle_verdict r;
    auto fail = [&r](const std::string& why) {
      if(r.valid)
        r.message = why;
      r.valid = false;
    };
    for(std::size_t f = 0; f < m_faces.size(); ++f)
      if(m_faces[f].halfedges.size() != 3)
        fail("oracle: face " + std::to_string(f) + " is not a triangle");
    if(!r.valid)
      return r;
    if(!(m_h > 0) || !std::isfinite(m_h))
      fail("oracle: the height is not a positive number");
    for(auto vd : vertices(m_tm))
    {
      const auto& q = get(m_uv, vd);
      if(!(q.x() >= 0 && q.x() < 1))
        fail("oracle: a vertex has u = " + std::to_string(q.x()) + ", not in [0, 1)");
      if(!(q.y() >= 0 && q.y() <= m_h))
        fail("oracle: a vertex has v = " + std::to_string(q.y()) + ", not in [0, h]");
    }
    for(auto h : halfedges(m_tm))
      if(!is_border(h, m_tm) && !is_border(opposite(h, m_tm), m_tm) &&
         get(m_turns, h) + get(m_turns, opposite(h, m_tm)) != 0)
        fail("oracle: the turns of an edge's two halfedges do not cancel");
    for(std::size_t f = 0; f < m_faces.size(); ++f)
      if(m_faces[f].closing_shift != 0)
        fail("oracle: the turns of face " + std::to_string(f) + " sum to " +
             std::to_string(m_faces[f].closing_shift) + ", not 0");
    for(std::size_t f = 0; f < m_faces.size(); ++f)
      if(CGAL::orientation(m_faces[f].p[0], m_faces[f].p[1], m_faces[f].p[2]) != CGAL::POSITIVE)
        ++r.non_positive_faces;
    if(r.non_positive_faces != 0)
      fail("oracle: " + std::to_string(r.non_positive_faces) + " lifted faces are not strictly positive");
    check_boundaries(fail);
    r.area_is_h = exact_area_is_h();
    if(!r.area_is_h)
      fail("oracle: the exact sum of the lifted areas is not h");
    check_covering(sampling, r, fail);
    return r;
  }

  /// Where the point (u, v), u in [0, 1), lies: counted over every face and its copies
  /// shifted by whole turns. The rule for points on edges: a point is covered once when it
  /// is inside the open interior of exactly one face copy and on no other face copy, or
  /// inside no interior and on the border of at least one copy (a point on an edge or a
  /// vertex: the adjacent faces meet there). Random points lie on an edge with
  /// probability zero; the grid's boundary rows always do.
  Location locate(double u, double v) const
  {
    Location l;
    const int col = cell(u, m_columns);
    const int row = cell(v / m_h, m_rows);
    const FT fv(v);
    for(const auto& entry : m_buckets[static_cast<std::size_t>(row) * m_columns + col])
    {
      const Lifted_face& lf = m_faces[entry.first];
      const Point q(FT(u) + FT(entry.second), fv);
      const CGAL::Orientation o[3] = {CGAL::orientation(lf.p[0], lf.p[1], q), CGAL::orientation(lf.p[1], lf.p[2], q),
                                      CGAL::orientation(lf.p[2], lf.p[0], q)};
      const bool any_negative = o[0] == CGAL::NEGATIVE || o[1] == CGAL::NEGATIVE || o[2] == CGAL::NEGATIVE;
      const bool any_positive = o[0] == CGAL::POSITIVE || o[1] == CGAL::POSITIVE || o[2] == CGAL::POSITIVE;
      const bool any_zero = o[0] == CGAL::COLLINEAR || o[1] == CGAL::COLLINEAR || o[2] == CGAL::COLLINEAR;
      if(!any_zero && (!any_negative || !any_positive)) // strictly inside, either orientation
      {
        ++l.inside;
        l.face = entry.first;
      }
      else if(any_zero && !(any_negative && any_positive) && (any_negative || any_positive))
        ++l.on_border;
    }
    return l;
  }

  /// the face whose interior alone contains (u, v), or -1
  int face_containing(double u, double v) const
  {
    const Location l = locate(u, v);
    return (l.inside == 1 && l.on_border == 0) ? l.face : -1;
  }

private:
  template <class Fail>
  void check_boundaries(Fail& fail) const
  {
    std::set<halfedge_descriptor> seen;
    std::vector<std::vector<halfedge_descriptor>> loops;
    for(auto h : halfedges(m_tm))
      if(is_border(h, m_tm) && !seen.count(h))
      {
        loops.emplace_back();
        for(auto b : CGAL::halfedges_around_face(h, m_tm))
        {
          seen.insert(b);
          loops.back().push_back(b);
        }
      }
    if(loops.size() != 2)
    {
      fail("oracle: " + std::to_string(loops.size()) + " boundary loops, not 2");
      return;
    }
    if(!is_border(m_first_border, m_tm) || !seen.count(m_first_border))
    {
      fail("oracle: the first border halfedge is not a border halfedge");
      return;
    }
    const bool first_is_0 = std::find(loops[0].begin(), loops[0].end(), m_first_border) != loops[0].end();
    int winding[2] = {0, 0};
    for(int l = 0; l < 2; ++l)
    {
      const bool at_zero = (l == 0) == first_is_0;
      for(auto b : loops[l])
      {
        if(get(m_uv, target(b, m_tm)).y() != (at_zero ? 0.0 : m_h))
          fail(std::string("oracle: a vertex of the boundary mapped to ") + (at_zero ? "v = 0" : "v = h") +
               " is off its row");
        winding[at_zero ? 0 : 1] += get(m_turns, opposite(b, m_tm)); // the face's side of the border
      }
    }
    if(std::abs(winding[0]) != 1 || winding[1] != -winding[0])
      fail("oracle: the boundaries wind " + std::to_string(winding[0]) + " and " + std::to_string(winding[1]) +
           " times, not once each in opposite directions");
  }

  // The lifted triangles tile a fundamental domain of area 1 x h exactly when the map is a
  // bijection: their exact signed areas sum to h with no rounding at all.
  bool exact_area_is_h() const
  {
    CGAL::Exact_rational twice_area(0);
    for(const Lifted_face& lf : m_faces)
    {
      CGAL::Exact_rational u[3], v[3];
      for(int i = 0; i < 3; ++i)
      {
        u[i] = CGAL::Exact_rational(lf.u[i]) + CGAL::Exact_rational(lf.shift[i]);
        v[i] = CGAL::Exact_rational(lf.v[i]);
      }
      twice_area += (u[1] - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (v[1] - v[0]);
    }
    return twice_area == CGAL::Exact_rational(2) * CGAL::Exact_rational(m_h);
  }

  template <class Fail>
  void check_covering(const Sampling& s, Oracle_verdict& r, Fail& fail) const
  {
    auto test = [&](double u, double v) {
      const Location l = locate(u, v);
      ++r.points_tested;
      if(l.inside + l.on_border == 0)
        ++r.uncovered_points;
      else if(l.inside > 1 || (l.inside == 1 && l.on_border > 0))
        ++r.multiply_covered_points;
    };
    // splitmix64: the same points on every platform, unlike std::uniform_real_distribution
    std::uint64_t state = s.seed;
    auto unit = [&state]() {
      std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53; // in [0, 1)
    };
    for(int k = 0; k < s.random_points; ++k)
    {
      const double u = unit();
      test(u, unit() * m_h);
    }
    for(int j = 0; j < s.grid_nv; ++j)
      for(int i = 0; i + 1 < s.grid_nu; ++i)
        test(static_cast<double>(i) / (s.grid_nu - 1),
             j == s.grid_nv - 1 ? m_h : m_h * static_cast<double>(j) / (s.grid_nv - 1));
    if(r.uncovered_points != 0)
      fail("oracle: " + std::to_string(r.uncovered_points) + " of " + std::to_string(r.points_tested) +
           " sample points are in no face");
    if(r.multiply_covered_points != 0)
      fail("oracle: " + std::to_string(r.multiply_covered_points) + " of " + std::to_string(r.points_tested) +
           " sample points are covered more than once");
  }

  // The cell of x in [0, 1) among n, clamped before the conversion (x may be huge).
  static int cell(double x, int n)
  {
    return static_cast<int>(std::clamp(std::floor(x * n), 0.0, static_cast<double>(n - 1)));
  }

  // A bucket grid over [0, 1) x [0, h]: each face copy (face, whole turns to add to a
  // query's u) goes into every cell its bounding box meets.
  void build_buckets()
  {
    const double n = std::sqrt(static_cast<double>(std::max<std::size_t>(m_faces.size(), 1)));
    m_columns = std::max(1, static_cast<int>(n));
    m_rows = std::max(1, static_cast<int>(n));
    m_buckets.assign(static_cast<std::size_t>(m_columns) * m_rows, {});
    if(!(m_h > 0) || !std::isfinite(m_h))
      return;
    for(std::size_t f = 0; f < m_faces.size(); ++f)
    {
      const Lifted_face& lf = m_faces[f];
      // a face that is not a triangle or lies far off the domain covers no sample point
      if(lf.halfedges.size() != 3 || !std::isfinite(lf.u_min + lf.u_max + lf.v_min + lf.v_max) ||
         std::abs(lf.u_min) > 1e6 || std::abs(lf.u_max) > 1e6)
        continue;
      // at most three turns wide: a wider face is broken anyway, its copies beyond are not needed
      const double lo = std::max(lf.u_min, lf.u_max - 3.0);
      const long c0 = static_cast<long>(std::floor(lo * m_columns));
      const long c1 = static_cast<long>(std::floor(lf.u_max * m_columns));
      const int r0 = cell(lf.v_min / m_h, m_rows), r1 = cell(lf.v_max / m_h, m_rows);
      for(long c = c0; c <= c1; ++c)
      {
        const long wrapped = ((c % m_columns) + m_columns) % m_columns;
        const int turns = static_cast<int>((c - wrapped) / m_columns); // copy at u + turns
        for(int row = r0; row <= r1; ++row)
          m_buckets[static_cast<std::size_t>(row) * m_columns + wrapped].emplace_back(static_cast<int>(f), turns);
      }
    }
  }

  const TriangleMesh& m_tm;
  halfedge_descriptor m_first_border;
  VertexUVMap m_uv;
  HalfedgeTurnsMap m_turns;
  double m_h;
  std::vector<Lifted_face> m_faces;
  int m_columns = 1, m_rows = 1;
  std::vector<std::vector<std::pair<int, int>>> m_buckets;
};

/// The oracle's verdict on the map `(uv, turns)` of `tm` onto the cylinder of height `h`.
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap>
Oracle_verdict check_map_independently(const TriangleMesh& tm,
                                       typename boost::graph_traits<TriangleMesh>::halfedge_descriptor first_border,
                                       VertexUVMap uv, HalfedgeTurnsMap turns, double h,
                                       const Sampling& sampling = Sampling())
{
  return Independent_map_oracle<TriangleMesh, VertexUVMap, HalfedgeTurnsMap>(tm, first_border, uv, turns, h)
    .verdict(sampling);
}

} // namespace independent_oracle

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_TEST_INDEPENDENT_MAP_ORACLE_H
