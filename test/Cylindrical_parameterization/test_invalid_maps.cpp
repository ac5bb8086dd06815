// A table of known-invalid maps, each a small mutation of a valid map of a bent tube,
// that the package's checker must reject with the expected first failure and that the
// independent oracle must reject too; and two controls (the map itself, a vertex moved
// just inside its kernel) that both must accept. Rules that cannot be the first failure
// of any map say so: the two boundaries' turns sum to minus the sum of the faces' turns
// when twins cancel, so "both boundaries the same way" always shows first as a face
// whose turns do not sum to 0, and a winding of 0 always shows first as a folded face.
#include "independent_map_oracle.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;
using Vertex = Mesh::Vertex_index;
using Halfedge = Mesh::Halfedge_index;

namespace {

/// A map as plain arrays indexed by the mesh's vertex and halfedge indices.
struct Map_arrays
{
  std::vector<double> u, v;
  std::vector<int> turns;
  double h = 0;
};

struct Tube_and_map
{
  Mesh mesh;
  Map_arrays map;
};

/// The valid map every case mutates: the linear map of a bent tube.
Tube_and_map& base()
{
  static Tube_and_map t = [] {
    Tube_and_map r;
    SMP::make_tube(SMP::Tube_shape::Bent, 1500, r.mesh);
    UV_map uv = r.mesh.add_property_map<Vertex, Kernel::Point_2>("v:uv").first;
    Turns_map turns = r.mesh.add_property_map<Halfedge, int>("h:turns", 0).first;
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> linear(turns, SMP::parameters::cylinder_height(3.0));
    if(linear.parameterize(r.mesh, SMP::first_boundary_halfedge(r.mesh), uv) != SMP::OK)
      return r; // the test then fails on an empty map
    r.map.h = 3.0;
    for(Vertex v : vertices(r.mesh))
    {
      r.map.u.push_back(uv[v].x());
      r.map.v.push_back(uv[v].y());
    }
    for(Halfedge h : halfedges(r.mesh))
      r.map.turns.push_back(turns[h]);
    return r;
  }();
  return t;
}

int idx(Vertex v) { return static_cast<int>(v.idx()); }
int idx(Halfedge h) { return static_cast<int>(h.idx()); }

/// the lifted vector of halfedge `h`: (u(target) - u(source) + turns, v(target) - v(source))
std::array<double, 2> lifted(const Mesh& m, const Map_arrays& a, Halfedge h)
{
  const int s = idx(source(h, m)), t = idx(target(h, m));
  return {a.u[t] - a.u[s] + a.turns[idx(h)], a.v[t] - a.v[s]};
}

/// moves vertex `p` by the lifted vector `d`, wrapping u into [0, 1) with the turns of its
/// halfedges changed so that every other vertex stays where it is in the lifted plane.
void move_vertex(const Mesh& m, Map_arrays& a, Vertex p, std::array<double, 2> d)
{
  const double u = a.u[idx(p)] + d[0];
  const int w = static_cast<int>(std::floor(u));
  a.u[idx(p)] = u - w;
  a.v[idx(p)] += d[1];
  for(Halfedge in : CGAL::halfedges_around_target(p, m))
  {
    a.turns[idx(in)] += w;
    a.turns[idx(opposite(in, m))] -= w;
  }
}

bool on_border(const Mesh& m, Vertex v) { return static_cast<bool>(is_border(v, m)); }

/// The interior vertices away from the seam (0.2 < u < 0.8), in index order.
std::vector<Vertex> interior_vertices(const Mesh& m, const Map_arrays& a)
{
  std::vector<Vertex> r;
  for(Vertex v : vertices(m))
    if(!on_border(m, v) && a.u[idx(v)] > 0.2 && a.u[idx(v)] < 0.8)
      r.push_back(v);
  return r;
}

struct Verdicts
{
  SMP::Cylindrical_map_check checker;
  independent_oracle::Oracle_verdict oracle;
};

/// The verdicts of the package's checker and of the oracle on `a`, written to the mesh's maps.
Verdicts judge(Mesh& mesh, const Map_arrays& a)
{
  const Mesh& m = mesh;
  UV_map uv = mesh.add_property_map<Vertex, Kernel::Point_2>("v:mutant").first;
  Turns_map turns = mesh.add_property_map<Halfedge, int>("h:mutant", 0).first;
  for(Vertex v : vertices(m))
    uv[v] = Kernel::Point_2(a.u[idx(v)], a.v[idx(v)]);
  for(Halfedge h : halfedges(m))
    turns[h] = a.turns[idx(h)];
  const auto bhd = SMP::first_boundary_halfedge(m);
  Verdicts r{SMP::check_cylindrical_parameterization(m, bhd, uv, turns, a.h),
             independent_oracle::check_map_independently(m, bhd, uv, turns, a.h)};
  mesh.remove_property_map(uv);
  mesh.remove_property_map(turns);
  return r;
}

/// The faces around `p` that are not strictly positive, lifted as the oracle lifts them.
std::size_t star_non_positive(const Mesh& mesh, const Map_arrays& a, Vertex p)
{
  using FT = independent_oracle::Exact_kernel::FT;
  using Point = independent_oracle::Exact_kernel::Point_2;
  std::size_t count = 0;
  for(Halfedge in : CGAL::halfedges_around_target(p, mesh))
  {
    if(is_border(in, mesh))
      continue;
    std::array<Point, 3> q;
    int shift = 0;
    Halfedge h = in;
    for(int i = 0; i < 3; ++i, h = next(h, mesh))
    {
      const int s = idx(source(h, mesh));
      q[i] = Point(FT(a.u[s]) + FT(shift), FT(a.v[s]));
      shift += a.turns[idx(h)];
    }
    if(CGAL::orientation(q[0], q[1], q[2]) != CGAL::POSITIVE)
      ++count;
  }
  return count;
}

/// Moves an interior vertex across (outside > 0) or short of (outside < 0) the nearest line
/// of its 1-ring's kernel, by `outside` times its distance to it: the first vertex whose
/// move leaves exactly `non_positive` faces of its star not strictly positive.
Map_arrays vertex_moved_past_its_kernel(double outside, std::size_t non_positive)
{
  Tube_and_map& t = base();
  for(Vertex p : interior_vertices(t.mesh, t.map))
  {
    double best = 1e300;
    std::array<double, 2> closest{0, 0};
    for(Halfedge in : CGAL::halfedges_around_target(p, t.mesh))
    {
      const Halfedge pa = next(in, t.mesh), ab = next(pa, t.mesh);
      const std::array<double, 2> a = lifted(t.mesh, t.map, pa);
      const std::array<double, 2> e = lifted(t.mesh, t.map, ab);
      // closest point to p (the origin) on the line a + s e
      const double s = -(a[0] * e[0] + a[1] * e[1]) / (e[0] * e[0] + e[1] * e[1]);
      const std::array<double, 2> c{a[0] + s * e[0], a[1] + s * e[1]};
      const double d = std::hypot(c[0], c[1]);
      if(d < best)
        best = d, closest = c;
    }
    Map_arrays m = t.map;
    move_vertex(t.mesh, m, p, {(1 + outside) * closest[0], (1 + outside) * closest[1]});
    if(star_non_positive(t.mesh, m, p) == non_positive)
      return m;
  }
  return Map_arrays(); // no such vertex: the case fails
}

/// An interior vertex whose face has an edge on the first boundary, moved onto that edge:
/// that face has zero area, every other face stays positive.
Map_arrays zero_area_face()
{
  Tube_and_map& t = base();
  for(Halfedge b : halfedges(t.mesh))
  {
    if(!is_border(b, t.mesh) || t.map.v[idx(target(b, t.mesh))] != 0)
      continue;
    const Halfedge ab = opposite(b, t.mesh), bp = next(ab, t.mesh);
    const Vertex p = target(bp, t.mesh);
    if(on_border(t.mesh, p))
      continue;
    const std::array<double, 2> to_a = lifted(t.mesh, t.map, next(bp, t.mesh)); // p -> a
    const std::array<double, 2> ab_vec = lifted(t.mesh, t.map, ab);
    Map_arrays m = t.map;
    move_vertex(t.mesh, m, p, {to_a[0] + 0.5 * ab_vec[0], 0});
    m.v[idx(p)] = 0.0; // exactly on the row of a and b
    if(star_non_positive(t.mesh, m, p) == 1)
      return m;
  }
  return Map_arrays();
}

/// Whether face `(a -> b -> c)` of the star of `p` is positive when decided as the
/// checker once did: lifted in doubles, unrolled to (2 pi u, v), then an exact predicate
/// on those rounded points.
bool positive_once_rounded(const Mesh& mesh, const Map_arrays& a, Halfedge in)
{
  using Rounded = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::array<Rounded::Point_2, 3> q;
  double lifted_u = 0;
  Halfedge h = in;
  for(int i = 0; i < 3; ++i, h = next(h, mesh))
  {
    const int s = idx(source(h, mesh));
    lifted_u = (i == 0) ? a.u[s] : lifted_u + ((a.u[s] - a.u[idx(source(prev(h, mesh), mesh))]) + a.turns[idx(prev(h, mesh))]);
    q[i] = Rounded::Point_2(6.283185307179586 * lifted_u, a.v[s]);
  }
  return CGAL::orientation(q[0], q[1], q[2]) == CGAL::POSITIVE;
}

/// An interior vertex moved onto the line of the far edge of one of its faces, then
/// nudged by ulps until that face is degenerate or negative in the user's (u + k, v)
/// while the rounded (2 pi u, v) still says positive: a map only an exact decision on the
/// user's coordinates refuses.
Map_arrays face_positive_only_once_rounded()
{
  Tube_and_map& t = base();
  for(Vertex p : interior_vertices(t.mesh, t.map))
    for(Halfedge in : CGAL::halfedges_around_target(p, t.mesh))
    {
      const Halfedge pa = next(in, t.mesh), ab = next(pa, t.mesh);
      const std::array<double, 2> to_a = lifted(t.mesh, t.map, pa), e = lifted(t.mesh, t.map, ab);
      Map_arrays m = t.map;
      move_vertex(t.mesh, m, p, {to_a[0] + 0.5 * e[0], to_a[1] + 0.5 * e[1]});
      const double u0 = m.u[idx(p)];
      for(int k = -64; k <= 64; ++k)
      {
        double u = u0;
        for(int j = 0; j < std::abs(k); ++j)
          u = std::nextafter(u, k > 0 ? 1.0 : 0.0);
        m.u[idx(p)] = u;
        if(star_non_positive(t.mesh, m, p) == 1 && positive_once_rounded(t.mesh, m, pa))
          return m;
      }
    }
  return Map_arrays();
}

/// The map with u replaced by `f(lifted u)`: each halfedge's turns recomputed from its
/// lifted length mapped by the linear `f`, u wrapped into [0, 1).
Map_arrays remap_u(double (*f)(double))
{
  const Tube_and_map& t = base();
  Map_arrays m = t.map;
  for(std::size_t i = 0; i < m.u.size(); ++i)
  {
    const double w = f(t.map.u[i]);
    m.u[i] = w - std::floor(w);
    if(m.u[i] >= 1)
      m.u[i] = 0;
  }
  for(Halfedge h : halfedges(t.mesh))
  {
    const int s = idx(source(h, t.mesh)), e = idx(target(h, t.mesh));
    const double length = f(lifted(t.mesh, t.map, h)[0]) - f(0);
    m.turns[idx(h)] = static_cast<int>(std::lround(length - (m.u[e] - m.u[s])));
  }
  return m;
}

Halfedge some_interior_halfedge(const Mesh& mesh)
{
  for(Halfedge h : halfedges(mesh))
    if(!is_border(h, mesh) && !is_border(opposite(h, mesh), mesh) && !is_border(edge(h, mesh), mesh))
      return h;
  return Halfedge();
}

/// A vertex of the first (at_first) or second boundary, index order.
Vertex boundary_vertex(bool at_first)
{
  const Tube_and_map& t = base();
  for(Vertex v : vertices(t.mesh))
    if(on_border(t.mesh, v) && (t.map.v[idx(v)] == 0) == at_first)
      return v;
  return Vertex();
}

struct Invalid_case
{
  const char* name;
  std::function<Map_arrays()> mutate;
  const char* checker_says;  ///< a substring of the checker's message; nullptr: valid
  const char* oracle_says;   ///< a substring of the oracle's message
  long non_positive = -1;    ///< faces not strictly positive, if pinned (both must count it)
};

const std::vector<Invalid_case>& cases()
{
  static const std::vector<Invalid_case> table = {
    {"the valid map itself (control)", [] { return base().map; }, nullptr, nullptr, 0},
    {"a vertex moved just inside its kernel (control)", [] { return vertex_moved_past_its_kernel(-1e-6, 0); },
     nullptr, nullptr, 0},
    {"u outside [0, 1), the same lifted map",
     [] {
       const Tube_and_map& t = base();
       Map_arrays m = t.map;
       const Vertex p = interior_vertices(t.mesh, m).front();
       m.u[idx(p)] += 1; // the turns of its halfedges compensate: the lifted faces do not move
       for(Halfedge in : CGAL::halfedges_around_target(p, t.mesh))
       {
         m.turns[idx(in)] -= 1;
         m.turns[idx(opposite(in, t.mesh))] += 1;
       }
       return m;
     },
     "outside [0, 1)", "not in [0, 1)", 0},
    {"twin turns that do not cancel, the face still closing",
     [] {
       const Tube_and_map& t = base();
       Map_arrays m = t.map;
       const Halfedge h = some_interior_halfedge(t.mesh);
       m.turns[idx(h)] += 1;
       m.turns[idx(next(h, t.mesh))] -= 1;
       return m;
     },
     "twin have turns that do not cancel", "do not cancel", -1},
    {"a face whose turns sum to 1, twins cancelling",
     [] {
       const Tube_and_map& t = base();
       Map_arrays m = t.map;
       const Halfedge h = some_interior_halfedge(t.mesh);
       m.turns[idx(h)] += 1;
       m.turns[idx(opposite(h, t.mesh))] -= 1;
       return m;
     },
     "times around the cylinder", "sum to", -1},
    {"each boundary winding twice: a double cover",
     [] { return remap_u([](double u) { return 2 * u; }); }, "a boundary winds 2 and the other -2 times",
     "wind 2 and -2 times", 0},
    {"the boundaries winding 0 times (all turns 0): folds first",
     [] {
       Map_arrays m = base().map;
       std::fill(m.turns.begin(), m.turns.end(), 0);
       return m;
     },
     "is not positively oriented", "not strictly positive", -1},
    {"both boundaries winding the same way: a face's turns first",
     [] {
       const Tube_and_map& t = base();
       Map_arrays m = t.map;
       const Vertex b = boundary_vertex(false);
       for(Halfedge in : CGAL::halfedges_around_target(b, t.mesh))
         if(is_border(in, t.mesh)) // its opposite is the face's side of the second boundary
         {
           m.turns[idx(opposite(in, t.mesh))] += 2;
           break;
         }
       return m;
     },
     "winds 2 times around the cylinder", "sum to 2", -1},
    {"reversed orientation (u -> -u)", [] { return remap_u([](double u) { return -u; }); },
     "is not positively oriented", "not strictly positive", static_cast<long>(num_faces(base().mesh))},
    {"one face flipped (a vertex moved past its nearest kernel line by half its distance)",
     [] { return vertex_moved_past_its_kernel(0.5, 1); }, "is not positively oriented", "1 lifted faces are not",
     1},
    {"a vertex moved just outside its kernel", [] { return vertex_moved_past_its_kernel(1e-6, 1); },
     "is not positively oriented", "1 lifted faces are not", 1},
    {"a vertex of the first boundary off its row",
     [] {
       Map_arrays m = base().map;
       m.v[idx(boundary_vertex(true))] = 1e-9;
       return m;
     },
     "of the first boundary has v", "boundary mapped to v = 0 is off its row", 0},
    {"a vertex of the second boundary off its row by one ulp",
     [] {
       Map_arrays m = base().map;
       m.v[idx(boundary_vertex(false))] = std::nextafter(m.h, 0.0);
       return m;
     },
     "of the second boundary has v = 2.9999999999999996, not h = 3", "boundary mapped to v = h is off its row", 0},
    {"a zero-area face", zero_area_face, "is not positively oriented", "1 lifted faces are not", 1},
    {"a face not positive in (u + k, v) that rounding to (2 pi u, v) makes positive",
     face_positive_only_once_rounded, "is not positively oriented", "1 lifted faces are not", 1},
  };
  return table;
}

} // namespace

TEST(InvalidMaps, TheCheckerAndTheOracleRejectEachMutationForItsReason)
{
  ASSERT_FALSE(base().map.u.empty()) << "the linear map of the base tube failed";
  for(const Invalid_case& c : cases())
  {
    const Map_arrays m = c.mutate();
    ASSERT_FALSE(m.u.empty()) << c.name << ": the mutation found no vertex to apply to";
    if(c.checker_says != nullptr)
      EXPECT_FALSE(m.u == base().map.u && m.v == base().map.v && m.turns == base().map.turns)
        << c.name << ": the mutation changed nothing";
    const Verdicts v = judge(base().mesh, m);
    if(c.checker_says == nullptr)
    {
      EXPECT_TRUE(v.checker.valid) << c.name << ": " << v.checker.message;
      EXPECT_TRUE(v.oracle.valid) << c.name << ": " << v.oracle.message;
    }
    else
    {
      EXPECT_FALSE(v.checker.valid) << c.name;
      EXPECT_NE(v.checker.message.find(c.checker_says), std::string::npos)
        << c.name << ": the checker says '" << v.checker.message << "', expected '" << c.checker_says << "'";
      EXPECT_FALSE(v.oracle.valid) << c.name;
      EXPECT_NE(v.oracle.message.find(c.oracle_says), std::string::npos)
        << c.name << ": the oracle says '" << v.oracle.message << "', expected '" << c.oracle_says << "'";
    }
    if(c.non_positive >= 0)
    {
      EXPECT_EQ(v.oracle.non_positive_faces, static_cast<std::size_t>(c.non_positive)) << c.name;
      EXPECT_EQ(v.checker.non_positive_faces, static_cast<std::size_t>(c.non_positive)) << c.name;
    }
  }
}

TEST(InvalidMaps, TheDoubleCoverCoversEveryPointTwice)
{
  // the oracle's brute force on its own: every sample point in two faces, area 2h
  const Map_arrays m = remap_u([](double u) { return 2 * u; });
  const Verdicts v = judge(base().mesh, m);
  EXPECT_EQ(v.oracle.non_positive_faces, 0u);
  EXPECT_FALSE(v.oracle.area_is_h);
  EXPECT_EQ(v.oracle.uncovered_points, 0u);
  // every random point (the grid's points on edges are counted as touching, not inside)
  EXPECT_GE(v.oracle.multiply_covered_points, std::size_t(independent_oracle::Sampling().random_points));
  EXPECT_NEAR(v.checker.total_area, 2 * m.h, 1e-9 * m.h);
}
