// Tests of the progressive mesh (internal/Cylindrical/Progressive_mesh.h): on straight,
// twisted and randomly flipped tubes, every state from the base to the input is a valid
// tube (manifold stars, Euler characteristic 0, each boundary one loop of >= 3 vertices,
// no interior edge joining two vertices of one boundary), the base is the 6-vertex prism,
// the replay restores the input exactly, and the construction is deterministic, with
// bands or without, on any number of threads; and the renumbering the progressive method
// runs on (internal/Cylindrical/Breadth_first_order.h).
#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Breadth_first_order.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_mesh.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Star_table.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

namespace Cyl = CGAL::Surface_mesh_parameterization::internal::Cylindrical;
using Cyl::Triangle;
using Cyl::Tube_mesh;

// A tube of `n_rings` rings of `n_around` vertices around the z axis; ring 0 is the first
// boundary, the last ring the second. `twist` rotates ring j by j * twist radians,
// `jitter` moves every vertex randomly by up to that much, `random_diagonals` picks the
// diagonal of every quad at random. Faces are oriented outwards.
Tube_mesh make_tube(int n_around, int n_rings, double twist = 0, double jitter = 0,
                    bool random_diagonals = false, unsigned seed = 1)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Tube_mesh m;
  const double pi = 3.14159265358979323846;
  for(int j = 0; j < n_rings; ++j)
    for(int i = 0; i < n_around; ++i) {
      const double a = 2 * pi * i / n_around + j * twist;
      const double r = 1.0 + 0.3 * std::sin(0.7 * j);
      m.points.push_back({r * std::cos(a) + jitter * uni(rng), r * std::sin(a) + jitter * uni(rng),
                          0.1 * j + jitter * uni(rng)});
      m.boundary.push_back(j == 0 ? Cyl::FIRST_BOUNDARY
                                  : (j == n_rings - 1 ? Cyl::SECOND_BOUNDARY : Cyl::INTERIOR));
    }
  auto id = [n_around](int j, int i) { return j * n_around + (i % n_around); };
  for(int j = 0; j + 1 < n_rings; ++j)
    for(int i = 0; i < n_around; ++i) {
      const int a = id(j, i), b = id(j, i + 1), c = id(j + 1, i + 1), d = id(j + 1, i);
      if(random_diagonals && (rng() & 1)) {
        m.faces.push_back({a, b, d});
        m.faces.push_back({b, c, d});
      } else {
        m.faces.push_back({a, b, c});
        m.faces.push_back({a, c, d});
      }
    }
  return m;
}

// Random edge flips that keep the input contract: makes irregular valences.
void random_flips(Tube_mesh& m, int n_flips, unsigned seed)
{
  std::mt19937 rng(seed);
  std::map<std::pair<int, int>, int> he; // directed halfedge -> face
  std::vector<int> nfaces(m.points.size(), 0);
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      he[{m.faces[f][i], m.faces[f][(i + 1) % 3]}] = f;
      ++nfaces[m.faces[f][i]];
    }
  auto has_edge = [&](int a, int b) { return he.count({a, b}) || he.count({b, a}); };
  for(int attempt = 0, done = 0; done < n_flips && attempt < 50 * n_flips; ++attempt) {
    const int f1 = static_cast<int>(rng() % m.faces.size());
    const int i = static_cast<int>(rng() % 3);
    const int a = m.faces[f1][i], b = m.faces[f1][(i + 1) % 3], c = m.faces[f1][(i + 2) % 3];
    auto it = he.find({b, a});
    if(it == he.end()) continue;
    const int f2 = it->second;
    const Triangle& t2 = m.faces[f2];
    int d = -1;
    for(int x : t2)
      if(x != a && x != b) d = x;
    if(c == d || has_edge(c, d)) continue;
    if(m.boundary[c] != Cyl::INTERIOR && m.boundary[c] == m.boundary[d]) continue;
    auto min_faces = [&](int v) { return m.boundary[v] == Cyl::INTERIOR ? 4 : 3; };
    if(nfaces[a] < min_faces(a) || nfaces[b] < min_faces(b)) continue;
    for(int k = 0; k < 3; ++k) {
      he.erase({m.faces[f1][k], m.faces[f1][(k + 1) % 3]});
      he.erase({m.faces[f2][k], m.faces[f2][(k + 1) % 3]});
    }
    m.faces[f1] = {c, a, d};
    m.faces[f2] = {d, b, c};
    --nfaces[a]; --nfaces[b]; ++nfaces[c]; ++nfaces[d];
    for(int f : {f1, f2})
      for(int k = 0; k < 3; ++k) he[{m.faces[f][k], m.faces[f][(k + 1) % 3]}] = f;
    ++done;
  }
}

// Full check of a state: returns "" if the active faces form a valid tube.
std::string check_tube(const std::vector<Triangle>& faces, const std::vector<char>& active,
                       const std::vector<std::int8_t>& label)
{
  std::ostringstream err;
  const int n = static_cast<int>(label.size());
  std::vector<std::uint64_t> hes;
  std::vector<std::vector<int>> vf(n);
  int nf = 0;
  for(int f = 0; f < static_cast<int>(faces.size()); ++f) {
    if(!active[f]) continue;
    ++nf;
    const Triangle& t = faces[f];
    if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return "degenerate face";
    for(int i = 0; i < 3; ++i) {
      hes.push_back((std::uint64_t(t[i]) << 32) | std::uint32_t(t[(i + 1) % 3]));
      vf[t[i]].push_back(f);
    }
  }
  std::sort(hes.begin(), hes.end());
  if(std::adjacent_find(hes.begin(), hes.end()) != hes.end()) return "halfedge used twice";
  auto has = [&](int a, int b) {
    return std::binary_search(hes.begin(), hes.end(), (std::uint64_t(a) << 32) | std::uint32_t(b));
  };
  int ne = 0;
  std::vector<int> boundary_next(n, -1);
  for(std::uint64_t h : hes) {
    const int a = int(h >> 32), b = int(h & 0xffffffffu);
    const bool twin = has(b, a);
    if(twin && a > b) continue;
    ++ne;
    if(!twin) { // boundary edge, the face's side is a -> b
      if(label[a] == Cyl::INTERIOR || label[a] != label[b]) return "boundary edge not on one boundary";
      boundary_next[b] = a;
    } else if(label[a] != Cyl::INTERIOR && label[a] == label[b]) {
      err << "interior edge " << a << "-" << b << " joins two vertices of boundary " << int(label[a]);
      return err.str();
    }
  }
  int nv = 0, count[2] = {0, 0};
  for(int v = 0; v < n; ++v) {
    if(vf[v].empty()) continue;
    ++nv;
    if(label[v] != Cyl::INTERIOR) ++count[label[v]];
    // The star of v: a single cycle (interior) or a single fan (boundary).
    std::map<int, int> next; // a -> b for face (v, a, b)
    std::map<int, int> indeg;
    for(int f : vf[v]) {
      const Triangle& t = faces[f];
      const int i = int(std::find(t.begin(), t.end(), v) - t.begin());
      next[t[(i + 1) % 3]] = t[(i + 2) % 3];
      ++indeg[t[(i + 2) % 3]];
    }
    int start = next.begin()->first;
    for(const auto& e : next)
      if(!indeg.count(e.first)) start = e.first;
    int steps = 0;
    int x = start;
    while(next.count(x) && steps <= int(vf[v].size())) {
      x = next[x];
      ++steps;
      if(x == start) break;
    }
    const bool closed = (x == start);
    if(steps != int(vf[v].size())) { err << "star of " << v << " is not one fan"; return err.str(); }
    if(closed != (label[v] == Cyl::INTERIOR)) { err << "star of " << v << " does not match its label"; return err.str(); }
  }
  if(nv - ne + nf != 0) { err << "Euler characteristic " << nv - ne + nf; return err.str(); }
  for(int b = 0; b < 2; ++b) {
    if(count[b] < 3) { err << "boundary " << b << " has " << count[b] << " vertices"; return err.str(); }
    int start = -1;
    for(int v = 0; v < n; ++v)
      if(!vf[v].empty() && label[v] == b) { start = v; break; }
    int len = 0, x = start;
    do { x = boundary_next[x]; ++len; } while(x >= 0 && x != start && len <= count[b]);
    if(x != start || len != count[b]) { err << "boundary " << b << " is not one loop"; return err.str(); }
  }
  // Connected.
  std::vector<int> comp(n, -1), stack;
  int components = 0;
  for(int v = 0; v < n; ++v) {
    if(vf[v].empty() || comp[v] >= 0) continue;
    ++components;
    comp[v] = v;
    stack.push_back(v);
    while(!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      for(int f : vf[x])
        for(int w : faces[f])
          if(comp[w] < 0) { comp[w] = v; stack.push_back(w); }
    }
  }
  if(components != 1) return "not connected";
  return "";
}

std::vector<char> active_flags(const Cyl::Progressive_mesh_replay& replay)
{
  std::vector<char> a(replay.faces().size());
  for(std::size_t f = 0; f < a.size(); ++f) a[f] = replay.is_active_face(int(f));
  return a;
}

// Local check around a split: stars of the two vertices and their neighbours, edges of the
// two vertices, and the ordered star against the faces.
void check_local(const Cyl::Progressive_mesh_replay& replay, const Tube_mesh& m, const Cyl::Vertex_split& s)
{
  Cyl::Vertex_star star;
  std::vector<int> to_check = {s.removed, s.kept};
  replay.ordered_star(s.removed, star);
  to_check.insert(to_check.end(), star.neighbors.begin(), star.neighbors.end());
  for(int v : to_check) {
    replay.ordered_star(v, star);
    const bool interior = (m.boundary[v] == Cyl::INTERIOR);
    ASSERT_EQ(star.closed, interior) << "vertex " << v;
    ASSERT_EQ(star.faces.size(), replay.incident_faces(v).size()) << "star of " << v << " is not one fan";
    ASSERT_EQ(star.neighbors.size(), star.faces.size() + (interior ? 0 : 1));
    for(std::size_t i = 0; i < star.faces.size(); ++i) {
      const Triangle& t = replay.face(star.faces[i]);
      const int a = star.neighbors[i], b = star.neighbors[(i + 1) % star.neighbors.size()];
      const bool ok = (t == Triangle{v, a, b}) || (t == Triangle{a, b, v}) || (t == Triangle{b, v, a});
      ASSERT_TRUE(ok) << "ordered star of " << v;
    }
    if(v != s.removed && v != s.kept) continue;
    // Edges of v: a neighbour appears once; the edge is a boundary edge iff at an end of the fan.
    std::vector<int> sorted = star.neighbors;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << "vertex " << v;
    for(std::size_t i = 0; i < star.neighbors.size(); ++i) {
      const int w = star.neighbors[i];
      const bool boundary_edge = !star.closed && (i == 0 || i + 1 == star.neighbors.size());
      if(boundary_edge) {
        ASSERT_NE(m.boundary[v], Cyl::INTERIOR);
        ASSERT_EQ(m.boundary[v], m.boundary[w]);
      } else if(m.boundary[v] != Cyl::INTERIOR) {
        ASSERT_NE(m.boundary[v], m.boundary[w]) << "interior edge " << v << "-" << w << " on one boundary";
      }
    }
  }
}

// Builds the progressive mesh, checks the base, replays every split with checks (full
// checks every `full_every` splits, local checks at every split) and checks the result.
void build_and_check(const Tube_mesh& m, int full_every = 1,
                     const Cyl::Progressive_mesh_options& options = Cyl::Progressive_mesh_options(),
                     bool expect_prism = true)
{
  const Cyl::Progressive_mesh pm = Cyl::build_progressive_mesh(m, options);
  ASSERT_EQ(pm.faces.size(), m.faces.size());
  ASSERT_EQ(pm.number_of_vertices, m.number_of_vertices());
  if(expect_prism) {
    ASSERT_TRUE(pm.reached_prism);
  }
  if(pm.reached_prism) {
    ASSERT_EQ(pm.base_vertices.size(), 6u);
    ASSERT_EQ(pm.base_faces.size(), 6u);
    int count[2] = {0, 0};
    for(int v : pm.base_vertices) {
      ASSERT_NE(m.boundary[v], Cyl::INTERIOR);
      ++count[m.boundary[v]];
    }
    ASSERT_EQ(count[0], 3);
    ASSERT_EQ(count[1], 3);
  }
  ASSERT_EQ(pm.splits.size() + pm.base_vertices.size(), std::size_t(m.number_of_vertices()));

  Cyl::Progressive_mesh_replay replay(pm);
  ASSERT_EQ(check_tube(replay.faces(), active_flags(replay), m.boundary), "") << "base";
  ASSERT_EQ(replay.number_of_active_faces(), int(pm.base_faces.size()));
  std::vector<char> seen(m.number_of_vertices(), 0);
  for(int v : pm.base_vertices) seen[v] = 1;
  int step = 0;
  while(!replay.done()) {
    const Cyl::Vertex_split& s = replay.apply_next_split();
    ++step;
    ASSERT_FALSE(seen[s.removed]) << "vertex re-inserted twice";
    ASSERT_TRUE(seen[s.kept]) << "split of an absent vertex";
    seen[s.removed] = 1;
    // The paper's rule: a boundary vertex comes only from its own boundary, along a
    // boundary edge; an interior vertex from anything, across an interior edge.
    if(m.boundary[s.removed] != Cyl::INTERIOR) {
      ASSERT_EQ(m.boundary[s.kept], m.boundary[s.removed]);
      ASSERT_EQ(s.right_face, -1);
    } else {
      ASSERT_NE(s.right_face, -1);
    }
    const Triangle& lf = replay.face(s.left_face);
    const int i = int(std::find(lf.begin(), lf.end(), s.removed) - lf.begin());
    ASSERT_LT(i, 3);
    if(s.right_face >= 0)
      ASSERT_EQ(lf[(i + 1) % 3], s.kept) << "left face has removed -> kept";
    else
      ASSERT_TRUE(lf[(i + 1) % 3] == s.kept || lf[(i + 2) % 3] == s.kept);
    if(s.right_face >= 0) {
      const Triangle& rf = replay.face(s.right_face);
      const int j = int(std::find(rf.begin(), rf.end(), s.kept) - rf.begin());
      ASSERT_LT(j, 3);
      ASSERT_EQ(rf[(j + 1) % 3], s.removed) << "right face has kept -> removed";
    }
    ASSERT_NO_FATAL_FAILURE(check_local(replay, m, s));
    if(step % full_every == 0 || replay.done()) {
      ASSERT_EQ(check_tube(replay.faces(), active_flags(replay), m.boundary), "") << "after split " << step;
    }
    ASSERT_EQ(replay.number_of_active_vertices(), int(pm.base_vertices.size()) + step);
  }
  // The input, exactly: same ids, same triples, same orientation.
  for(int f = 0; f < m.number_of_faces(); ++f) {
    ASSERT_TRUE(replay.is_active_face(f));
    ASSERT_EQ(replay.face(f), m.faces[f]) << "face " << f;
  }
  ASSERT_EQ(replay.number_of_active_faces(), m.number_of_faces());
}

TEST(ProgressiveMesh, GeneratorsMakeValidTubes)
{
  for(const Tube_mesh& m : {make_tube(3, 2), make_tube(3, 7), make_tube(10, 10, 0.3, 0.02, true, 5)}) {
    std::vector<char> all(m.faces.size(), 1);
    EXPECT_EQ(check_tube(m.faces, all, m.boundary), "");
  }
  Tube_mesh m = make_tube(12, 12, 0.2, 0.01, true, 3);
  random_flips(m, 200, 4);
  std::vector<char> all(m.faces.size(), 1);
  EXPECT_EQ(check_tube(m.faces, all, m.boundary), "");
}

TEST(ProgressiveMesh, PrismIsItsOwnBase)
{
  const Tube_mesh m = make_tube(3, 2);
  const Cyl::Progressive_mesh pm = Cyl::build_progressive_mesh(m);
  EXPECT_TRUE(pm.reached_prism);
  EXPECT_TRUE(pm.splits.empty());
  EXPECT_EQ(pm.base_faces.size(), 6u);
  build_and_check(m);
}

TEST(ProgressiveMesh, ThreeAround)
{
  for(int rings : {3, 4, 5, 10, 40}) {
    SCOPED_TRACE(rings);
    build_and_check(make_tube(3, rings));
    build_and_check(make_tube(3, rings, 0.5, 0.01, true, rings));
  }
}

TEST(ProgressiveMesh, SmallGrids)
{
  for(int around : {4, 5, 8, 13})
    for(int rings : {2, 3, 6, 17}) {
      SCOPED_TRACE(std::to_string(around) + "x" + std::to_string(rings));
      build_and_check(make_tube(around, rings));
    }
}

TEST(ProgressiveMesh, TwistedIrregular)
{
  for(unsigned seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE(seed);
    const int around = 3 + int(seed % 7), rings = 2 + int(seed * 5 % 13);
    Tube_mesh m = make_tube(around, rings, 0.1 * seed, 0.03, true, seed);
    random_flips(m, 3 * m.number_of_faces(), seed + 100);
    build_and_check(m);
  }
}

TEST(ProgressiveMesh, LargeGrid)
{
  build_and_check(make_tube(64, 200), 997);
  Tube_mesh m = make_tube(40, 60, 0.05, 0.01, true, 9);
  random_flips(m, 2000, 10);
  build_and_check(m, 101);
}

// With a geometric check that nothing passes, the first phase stalls at once and every
// collapse goes through the fallback; the prism is still reached.
TEST(ProgressiveMesh, FallbackWithoutGeometricCheck)
{
  Cyl::Progressive_mesh_options strict;
  strict.max_normal_angle = 0.0; // cos = 1: only a perfectly preserved normal passes
  Tube_mesh m = make_tube(9, 11, 0.4, 0.05, true, 77);
  random_flips(m, 100, 78);
  const Cyl::Progressive_mesh pm = Cyl::build_progressive_mesh(m, strict);
  EXPECT_TRUE(pm.reached_prism);
  EXPECT_GT(pm.forced_collapses, 0);
  build_and_check(m, 1, strict);
  // No geometric check at all.
  Cyl::Progressive_mesh_options none;
  none.max_normal_angle = -1;
  const Cyl::Progressive_mesh pm2 = Cyl::build_progressive_mesh(m, none);
  EXPECT_TRUE(pm2.reached_prism);
  EXPECT_EQ(pm2.forced_collapses, 0);
  build_and_check(m, 1, none);
}

// Can a valid tube get stuck above the prism? Depth-first search over every sequence of
// collapses that are legal by definition (the paper's boundary rules, and the result is a
// valid tube by `check_tube`), from small tubes: every state reached has a legal collapse
// or is the prism, and the builder reaches the prism from each of them. (A larger version
// of this search, up to 16 vertices and about 270000 states, also found no dead end and
// found the builder's legality test equal to this definition in every state.)
struct Dead_end_search
{
  std::vector<std::int8_t> label;
  int n = 0;
  std::set<std::vector<Triangle>> seen;
  int dead_ends = 0;

  static std::vector<Triangle> canonical(std::vector<Triangle> f)
  {
    for(Triangle& t : f) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    std::sort(f.begin(), f.end());
    return f;
  }
  void run(const std::vector<Triangle>& faces)
  {
    if(!seen.insert(canonical(faces)).second) return;
    std::vector<char> alive(n, 0);
    for(const Triangle& t : faces)
      for(int v : t) alive[v] = 1;
    const int n_alive = int(std::count(alive.begin(), alive.end(), 1));
    int legal = 0;
    for(const Triangle& t : faces)
      for(int i = 0; i < 3; ++i)
        for(int dir = 0; dir < 2; ++dir) {
          const int r = dir ? t[i] : t[(i + 1) % 3], k = dir ? t[(i + 1) % 3] : t[i];
          int edge_faces = 0;
          std::vector<Triangle> g;
          for(Triangle u : faces) {
            const bool hr = std::count(u.begin(), u.end(), r) > 0, hk = std::count(u.begin(), u.end(), k) > 0;
            if(hr && hk) { ++edge_faces; continue; }
            for(int& v : u) if(v == r) v = k;
            g.push_back(u);
          }
          if(label[r] != Cyl::INTERIOR && (label[k] != label[r] || edge_faces != 1)) continue;
          if(!check_tube(g, std::vector<char>(g.size(), 1), label).empty()) continue;
          ++legal;
          run(g);
        }
    if(n_alive > 6 && legal == 0) ++dead_ends;
  }
};

TEST(ProgressiveMesh, NoDeadEndOnSmallTubes)
{
  std::vector<Tube_mesh> tubes = {make_tube(3, 3), make_tube(3, 4), make_tube(5, 2)};
  Tube_mesh flipped = make_tube(4, 3, 0, 0, true, 4);
  random_flips(flipped, 50, 5);
  tubes.push_back(flipped);
  for(const Tube_mesh& m : tubes) {
    Dead_end_search search;
    search.label = m.boundary;
    search.n = m.number_of_vertices();
    search.run(m.faces);
    EXPECT_EQ(search.dead_ends, 0);
    EXPECT_GT(search.seen.size(), 1u);
    // The builder, from each state (as an input mesh), reaches the prism.
    for(const std::vector<Triangle>& state : search.seen) {
      Tube_mesh s = m;
      s.faces = state;
      ASSERT_TRUE(Cyl::build_progressive_mesh(s).reached_prism);
    }
  }
}

::testing::AssertionResult same_progressive_mesh(const Cyl::Progressive_mesh& a, const Cyl::Progressive_mesh& b)
{
  if(a.faces != b.faces || a.base_faces != b.base_faces || a.base_vertices != b.base_vertices ||
     a.changed_faces != b.changed_faces || a.forced_collapses != b.forced_collapses)
    return ::testing::AssertionFailure() << "different bases, faces or changed faces";
  if(a.splits.size() != b.splits.size())
    return ::testing::AssertionFailure() << a.splits.size() << " against " << b.splits.size() << " splits";
  for(std::size_t i = 0; i < a.splits.size(); ++i) {
    const Cyl::Vertex_split &x = a.splits[i], &y = b.splits[i];
    if(!(x.removed == y.removed && x.kept == y.kept && x.left_face == y.left_face && x.right_face == y.right_face &&
         x.changed_begin == y.changed_begin && x.changed_end == y.changed_end))
      return ::testing::AssertionFailure() << "split " << i << " differs";
  }
  return ::testing::AssertionSuccess();
}

TEST(ProgressiveMesh, Deterministic)
{
  Tube_mesh m = make_tube(20, 30, 0.2, 0.02, true, 21);
  random_flips(m, 300, 22);
  EXPECT_TRUE(same_progressive_mesh(Cyl::build_progressive_mesh(m), Cyl::build_progressive_mesh(m)));
}

// The heap keys the builder keeps are lower bounds, made exact at the top of the heap
// and kept, not recomputed, for the neighbours of a collapse: the sequence must be that of
// a heap of exact keys, with and without the geometric checks (and their forced phase).
TEST(ProgressiveMesh, LowerBoundKeysGiveTheSequenceOfExactKeys)
{
  Tube_mesh irregular = make_tube(20, 30, 0.2, 0.02, true, 21);
  random_flips(irregular, 300, 22);
  Tube_mesh twisted = make_tube(9, 11, 0.4, 0.05, true, 77);
  random_flips(twisted, 100, 78);
  Cyl::Progressive_mesh_options strict, none;
  strict.max_normal_angle = 0.0;
  none.max_normal_angle = -1;
  const std::vector<std::pair<Tube_mesh, Cyl::Progressive_mesh_options>> cases = {
    {irregular, {}}, {make_tube(40, 60, 0.1, 0.03, true, 5), {}}, {twisted, strict}, {twisted, none}};
  for(std::size_t c = 0; c < cases.size(); ++c) {
    Cyl::Progressive_mesh_options exact = cases[c].second;
    exact.exact_keys = true;
    const Cyl::Progressive_mesh bounded = Cyl::build_progressive_mesh(cases[c].first, cases[c].second);
    EXPECT_TRUE(bounded.reached_prism) << "case " << c;
    EXPECT_TRUE(same_progressive_mesh(bounded, Cyl::build_progressive_mesh(cases[c].first, exact))) << "case " << c;
  }
}

// The table of stars the parallel passes read: each active vertex's star as the replay
// gives it, each active vertex in exactly one colour class, classes in vertex order, and
// no two vertices of a class neighbours (checked on the stars of the replay itself); the
// same whether the stars are found on one thread or, a block of 4096 vertices at a time,
// on two (the mesh has three blocks).
TEST(StarTable, ColourClassesHoldNoNeighboursAndEveryStarIsTheReplays)
{
  Tube_mesh m = make_tube(60, 150, 0.2, 0.02, true, 31);
  random_flips(m, 4000, 32);
  const Cyl::Progressive_mesh pm = Cyl::build_progressive_mesh(m);
  Cyl::Progressive_mesh_replay replay(pm);
  const int n = m.number_of_vertices();
  ASSERT_GT(n, 2 * 4096);
  for(std::size_t level : {pm.splits.size() / 3, pm.splits.size()})
  {
    while(replay.next_split_index() < level) replay.apply_next_split();
    for(int threads : {1, 2})
    {
      Cyl::Star_table table;
      table.build(replay, n, Cyl::Parallel_loop(threads));
      std::vector<int> class_of(n, -1);
      for(std::size_t c = 0; c < table.colour_classes().size(); ++c) {
        const std::vector<int>& members = table.colour_classes()[c];
        EXPECT_FALSE(members.empty()) << "class " << c;
        EXPECT_TRUE(std::is_sorted(members.begin(), members.end())) << "class " << c;
        for(int v : members) {
          ASSERT_EQ(class_of[v], -1) << "vertex " << v << " in two classes";
          class_of[v] = static_cast<int>(c);
        }
      }
      for(int v = 0; v < n; ++v) {
        const Cyl::Vertex_star expected = replay.ordered_star(v);
        const Cyl::Star_view s = table.star(v);
        ASSERT_EQ(std::vector<int>(s.neighbors.begin(), s.neighbors.end()), expected.neighbors)
          << "vertex " << v << ", " << threads << " threads";
        ASSERT_EQ(std::vector<int>(s.faces.begin(), s.faces.end()), expected.faces) << "vertex " << v;
        if(!expected.faces.empty()) EXPECT_EQ(s.closed, expected.closed) << "vertex " << v;
        EXPECT_EQ(class_of[v] >= 0, replay.is_active_vertex(v)) << "vertex " << v;
        for(int w : expected.neighbors)
          EXPECT_NE(class_of[v], class_of[w]) << "neighbours " << v << " and " << w << " share a colour";
      }
    }
  }
}

TEST(ProgressiveMesh, OrderedStarOfInput)
{
  const Tube_mesh m = make_tube(6, 4);
  const Cyl::Progressive_mesh pm = Cyl::build_progressive_mesh(m);
  Cyl::Progressive_mesh_replay replay(pm);
  while(!replay.done()) replay.apply_next_split();
  // Vertex 7 = ring 1, index 1: neighbours ccw (seen from outside).
  const Cyl::Vertex_star s = replay.ordered_star(7);
  EXPECT_TRUE(s.closed);
  EXPECT_EQ(s.neighbors.size(), 6u);
  // Vertex 1 on the first boundary: the faces hold 0 -> 1 and 1 -> 2, so the boundary
  // halfedges are 2 -> 1 and 1 -> 0 and the fan runs from 2 to 0 (2, 8, 7, 0).
  const Cyl::Vertex_star b = replay.ordered_star(1);
  EXPECT_FALSE(b.closed);
  ASSERT_GE(b.neighbors.size(), 2u);
  EXPECT_EQ(b.neighbors, (std::vector<int>{2, 8, 7, 0}));
  EXPECT_EQ(b.faces.size() + 1, b.neighbors.size());
}

// A mesh large enough for bands (here of 500 vertices, 8 of them, then 9 shifted by half a
// band, a half band at each end): every
// state is still a valid tube down to the prism, the bands did collapse (the sequence is
// not the one without them), so did the second round's (not the one of the first round
// alone), and bands run on threads of their own give the same progressive mesh.
TEST(ProgressiveMesh, BandsCollapsedAtTheSameTimeKeepEveryStateATubeAndDoNotDependOnThreads)
{
  Tube_mesh m = make_tube(40, 100, 0.1, 0.02, true, 31);
  random_flips(m, 400, 32);
  Cyl::Progressive_mesh_options banded, whole, one_round;
  banded.band_vertices = one_round.band_vertices = 500;
  banded.band_min_vertices = one_round.band_min_vertices = 0;
  ASSERT_EQ(banded.band_rounds, 2);
  one_round.band_rounds = 1;
  whole.band_vertices = 0;
  build_and_check(m, 97, banded);
  const Cyl::Progressive_mesh serial = Cyl::build_progressive_mesh(m, banded);
  const auto on_threads = [](std::size_t n, const std::function<void(std::size_t)>& body) {
    std::vector<std::thread> threads;
    for(std::size_t i = 0; i < n; ++i) threads.emplace_back(body, i);
    for(std::thread& t : threads) t.join();
  };
  EXPECT_TRUE(same_progressive_mesh(serial, Cyl::build_progressive_mesh(m, banded, on_threads)));
  EXPECT_FALSE(same_progressive_mesh(serial, Cyl::build_progressive_mesh(m, whole)));
  EXPECT_FALSE(same_progressive_mesh(serial, Cyl::build_progressive_mesh(m, one_round)));
}

// The input of the progressive method renumbered (Breadth_first_order.h), from a tube
// whose vertices and faces are shuffled: a permutation that keeps every point, label,
// face and corner rotation, with neighbours close in the new order; a map of the
// renumbered tube, computed from the geometry, comes back as the map the same formula
// gives on the shuffled tube itself.
TEST(BreadthFirstOrder, RenumbersAShuffledTubeWithNeighboursCloseAndMapsBack)
{
  const int around = 16, rings = 40;
  const Tube_mesh tube = make_tube(around, rings, 0.05, 0.01, true, 5);
  std::mt19937 rng(11);
  std::vector<int> vertex_to(tube.points.size()), face_to(tube.faces.size());
  for(std::size_t i = 0; i < vertex_to.size(); ++i) vertex_to[i] = static_cast<int>(i);
  for(std::size_t i = 0; i < face_to.size(); ++i) face_to[i] = static_cast<int>(i);
  std::shuffle(vertex_to.begin(), vertex_to.end(), rng);
  std::shuffle(face_to.begin(), face_to.end(), rng);
  Tube_mesh shuffled = tube;
  for(std::size_t v = 0; v < vertex_to.size(); ++v) {
    shuffled.points[vertex_to[v]] = tube.points[v];
    shuffled.boundary[vertex_to[v]] = tube.boundary[v];
  }
  for(std::size_t f = 0; f < face_to.size(); ++f)
    for(int i = 0; i < 3; ++i) shuffled.faces[face_to[f]][i] = vertex_to[tube.faces[f][i]];

  const Cyl::Renumbered_tube r = Cyl::renumber_breadth_first(shuffled);
  const int nv = shuffled.number_of_vertices(), nf = shuffled.number_of_faces();
  std::vector<int> vertices = r.original_vertex, faces = r.original_face;
  std::sort(vertices.begin(), vertices.end());
  std::sort(faces.begin(), faces.end());
  for(int v = 0; v < nv; ++v) ASSERT_EQ(vertices[v], v);
  for(int f = 0; f < nf; ++f) ASSERT_EQ(faces[f], f);
  std::vector<int> new_vertex(nv);
  for(int v = 0; v < nv; ++v) {
    new_vertex[r.original_vertex[v]] = v;
    EXPECT_EQ(r.mesh.points[v], shuffled.points[r.original_vertex[v]]);
    EXPECT_EQ(r.mesh.boundary[v], shuffled.boundary[r.original_vertex[v]]);
  }
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      EXPECT_EQ(r.original_vertex[r.mesh.faces[f][i]], shuffled.faces[r.original_face[f]][i]);

  // breadth first from the first boundary: every later vertex has an earlier neighbour;
  // faces by their lowest vertex
  EXPECT_EQ(r.mesh.boundary[0], Cyl::FIRST_BOUNDARY);
  std::vector<int> earliest_neighbour(nv, nv);
  int lowest_before = 0, widest_edge = 0, widest_edge_shuffled = 0;
  for(int f = 0; f < nf; ++f) {
    const Triangle& t = r.mesh.faces[f];
    const int lowest = *std::min_element(t.begin(), t.end());
    EXPECT_GE(lowest, lowest_before);
    lowest_before = lowest;
    for(int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3];
      earliest_neighbour[a] = std::min(earliest_neighbour[a], b);
      earliest_neighbour[b] = std::min(earliest_neighbour[b], a);
      widest_edge = std::max(widest_edge, std::abs(a - b));
      widest_edge_shuffled = std::max(widest_edge_shuffled, std::abs(r.original_vertex[a] - r.original_vertex[b]));
    }
  }
  for(int v = 1; v < nv; ++v) EXPECT_LT(earliest_neighbour[v], v) << v;
  // a breadth-first layer of this tube is about a ring, so an edge spans a few rings at most
  EXPECT_LE(widest_edge, 3 * around);
  EXPECT_GT(widest_edge_shuffled, nv / 2);

  // the angle and height of each point, and the turns of each corner from those angles
  const auto map_from_geometry = [](const Tube_mesh& m) {
    Cyl::Cylindrical_map map;
    map.height = 4;
    for(const Cyl::Vec3& p : m.points) {
      map.u.push_back(CGAL::Surface_mesh_parameterization::Cylinder_domain_traits::wrap(
        std::atan2(p[1], p[0]) / (2 * 3.14159265358979323846)));
      map.v.push_back(p[2]);
    }
    for(const Triangle& t : m.faces)
      for(int i = 0; i < 3; ++i)
        map.turns.push_back(CGAL::Surface_mesh_parameterization::Cylinder_domain_traits::shortest_turns(
          map.u[t[i]], map.u[t[(i + 1) % 3]]));
    return map;
  };
  const Cyl::Cylindrical_map back = Cyl::map_of_original(r, map_from_geometry(r.mesh));
  const Cyl::Cylindrical_map expected = map_from_geometry(shuffled);
  EXPECT_EQ(back.height, expected.height);
  EXPECT_EQ(back.u, expected.u);
  EXPECT_EQ(back.v, expected.v);
  EXPECT_EQ(back.turns, expected.turns);
  int turning = 0;
  for(int k : expected.turns) turning += (k != 0);
  EXPECT_GT(turning, 0); // the corners crossing u = 0 are told apart from the others
}

} // namespace
