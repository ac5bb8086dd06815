// The progressive mesh of a tube (paper, section 3, "Progressive Mesh Construction"):
// half-edge collapses ordered by a quadric error metric, restricted so that every
// intermediate mesh is still a tube the cylindrical parameterization can handle, down to
// the 6-vertex open triangular prism. The result is stored as flat arrays made for a
// caller that re-inserts the vertices one by one (`Progressive_mesh_replay`), at O(degree)
// per vertex split. Only the standard library is used, so the header compiles fast.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PROGRESSIVE_MESH_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PROGRESSIVE_MESH_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// The reverse of one half-edge collapse `removed -> kept`.
///
/// Splitting re-inserts `removed` (which gets back its own 3D position; `kept` never
/// moved), turns the faces `changed_faces[changed_begin .. changed_end)` back from
/// `kept` to `removed`, and re-activates `left_face` and `right_face` with their stored
/// vertex triples (`Progressive_mesh::faces`). For an interior edge `left_face` contains
/// the halfedge `removed -> kept` and `right_face` the halfedge `kept -> removed`. For a
/// boundary edge (the case exactly when `removed` is a boundary vertex) `left_face` is the
/// single face of the edge, with either halfedge, and `right_face` is -1.
struct Vertex_split
{
  int removed = -1;
  int kept = -1;
  int left_face = -1;
  int right_face = -1;
  int changed_begin = 0;
  int changed_end = 0;
};

/// A progressive mesh: the base mesh and the vertex splits that rebuild the input.
///
/// Vertex and face ids are the input's and never change. `faces[f]` holds the vertex
/// triple face `f` had just before it was deleted by a collapse, or its triple in the
/// base when it survives; as the triple a deleted face has when its split re-creates it
/// is exactly the one it had when it was deleted, a replay can start from a copy of
/// `faces`. Memory is linear: 12 bytes per face, 24 per split and 4 per changed face
/// (degree - 2 of the removed vertex: about 3.4 per split on a regular grid).
struct Progressive_mesh
{
  int number_of_vertices = 0;        ///< of the input mesh (ids are in [0, number_of_vertices))
  std::vector<Triangle> faces;       ///< see above; one entry per input face
  std::vector<int> base_faces;       ///< ids of the faces alive in the base mesh, ascending
  std::vector<int> base_vertices;    ///< ids of the vertices alive in the base mesh, ascending
  std::vector<Vertex_split> splits;  ///< in order of replay (the reverse of the collapses)
  std::vector<int> changed_faces;    ///< flat array of the ranges of `splits`, in replay order
  bool reached_prism = false;        ///< the base is the 6-vertex open triangular prism
  /// Collapses made after the QEM-ordered run with geometric checks stalled, with the
  /// geometric checks ignored (0 for ordinary inputs).
  int forced_collapses = 0;
};

/// Options of `build_progressive_mesh`. The defaults suit every input; they are exposed
/// for experiments and tests.
struct Progressive_mesh_options
{
  /// In the first, QEM-ordered phase, reject a collapse that rotates the normal of one of
  /// the faces it changes by more than this angle (degrees), or makes one of them a
  /// needle or sliver (twice its area below 1e-6 times its longest edge squared).
  /// Negative: no geometric check at all.
  double max_normal_angle = 150.0;
  /// Weight of the boundary-preserving quadrics (planes through a boundary edge,
  /// perpendicular to its face, weighted by the squared edge length) relative to the
  /// area-weighted face quadrics.
  double boundary_weight = 10.0;
  /// The cost of a collapse `r -> k` is `(Q_r + Q_k)(p_k)` plus this weight times
  /// `trace(Q_r + Q_k) * |p_r - p_k|^2` (trace of the 3x3 part: the area the quadrics
  /// carry). The small term breaks the many exact ties of flat regions in favour of
  /// short edges, so the decimation stays even instead of zipping along planar strips.
  double edge_length_weight = 1e-3;
  /// Every heap key exact (the cost of the cheapest legal target), none a lower bound:
  /// slower, the same collapse sequence (for tests).
  bool exact_keys = false;
  /// Meshes of at least this many vertices are first decimated in bands of about
  /// `band_vertices` consecutive vertex ids, on their own and at the same time when the
  /// caller allows it (see `Builder::collapse_in_bands`); `band_vertices` 0: never.
  /// (The 832k-face armadillo in breadth-first order: 3.0 s without bands, 2.2 s with
  /// them on one thread, as a band's heap and arrays stay in cache, 1.7 s on two.)
  /// Bands of 50000 rather than 100000 give two threads 8 to share instead of 4, one of
  /// them busy with the height's solve at first: with 4, the last band of the first
  /// round kept the other thread idle for a fifth of the phase.
  int band_min_vertices = 200000;
  int band_vertices = 50000;
  /// ... each band down to this fraction of its vertices
  int band_reduction = 8;
  /// ... in this many rounds, each one's bands shifted by half a band from the one
  /// before, so that its borders lie inside the next one's bands: after two rounds the
  /// run on the whole mesh, on one thread, starts from 1/64 of the vertices instead of
  /// 1/8 (the 832k-face armadillo on two threads: 1.72-1.91 s to 1.59-1.61 s; the
  /// stretch of it and of the punched scans Loop-subdivided three times within -1.1 to
  /// +0.4 %)
  int band_rounds = 2;
};

#ifndef DOXYGEN_RUNNING
namespace progressive_mesh_impl {

/// A symmetric 4x4 quadric: xx xy xz xw yy yz yw zz zw ww.
struct Quadric
{
  double a[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};

  void add_plane(const Vec3& n, double d, double w)
  {
    a[0] += w * n[0] * n[0]; a[1] += w * n[0] * n[1]; a[2] += w * n[0] * n[2]; a[3] += w * n[0] * d;
    a[4] += w * n[1] * n[1]; a[5] += w * n[1] * n[2]; a[6] += w * n[1] * d;
    a[7] += w * n[2] * n[2]; a[8] += w * n[2] * d;
    a[9] += w * d * d;
  }
  Quadric& operator+=(const Quadric& q)
  {
    for(int i = 0; i < 10; ++i) a[i] += q.a[i];
    return *this;
  }
  double trace3() const { return a[0] + a[4] + a[7]; }
  double eval(const Vec3& p) const
  {
    const double x = p[0], y = p[1], z = p[2];
    return a[0] * x * x + 2 * a[1] * x * y + 2 * a[2] * x * z + 2 * a[3] * x
         + a[4] * y * y + 2 * a[5] * y * z + 2 * a[6] * y
         + a[7] * z * z + 2 * a[8] * z + a[9];
  }
};

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline bool contains(const Triangle& t, int v) { return t[0] == v || t[1] == v || t[2] == v; }

/// An indexed binary min-heap of the vertices `[first, first + count)` keyed by (cost,
/// vertex id): a total order, so the collapse sequence does not depend on the heap's
/// history. A band's heap indexes only the band's vertices.
class Vertex_heap
{
public:
  Vertex_heap(int first, int count) : m_first(first), m_pos(count, -1), m_key(count, 0.0) {}
  bool empty() const { return m_heap.empty(); }
  int top() const { return m_heap.front(); }
  bool contains(int v) const { return pos(v) >= 0; }
  double key(int v) const { return m_key[index(v)]; }
  void set(int v, double key)
  {
    if(pos(v) < 0) {
      m_key[index(v)] = key;
      pos(v) = static_cast<int>(m_heap.size());
      m_heap.push_back(v);
      up(pos(v));
    } else {
      const double old = m_key[index(v)];
      m_key[index(v)] = key;
      if(less_key(key, v, old, v)) up(pos(v)); else down(pos(v));
    }
  }
  void remove(int v)
  {
    const int i = pos(v);
    if(i < 0) return;
    const int last = m_heap.back();
    m_heap.pop_back();
    pos(v) = -1;
    if(last == v) return;
    m_heap[i] = last;
    pos(last) = i;
    up(i);
    down(pos(last));
  }

private:
  std::size_t index(int v) const
  {
    assert(v >= m_first && v - m_first < static_cast<int>(m_pos.size()));
    return static_cast<std::size_t>(v - m_first);
  }
  int& pos(int v) { return m_pos[index(v)]; }
  int pos(int v) const { return m_pos[index(v)]; }
  static bool less_key(double ka, int a, double kb, int b) { return ka < kb || (ka == kb && a < b); }
  bool less(int i, int j) const
  {
    return less_key(m_key[index(m_heap[i])], m_heap[i], m_key[index(m_heap[j])], m_heap[j]);
  }
  void swap_at(int i, int j)
  {
    std::swap(m_heap[i], m_heap[j]);
    pos(m_heap[i]) = i;
    pos(m_heap[j]) = j;
  }
  void up(int i)
  {
    while(i > 0) {
      const int p = (i - 1) / 2;
      if(!less(i, p)) break;
      swap_at(i, p);
      i = p;
    }
  }
  void down(int i)
  {
    const int n = static_cast<int>(m_heap.size());
    for(;;) {
      int c = 2 * i + 1;
      if(c >= n) break;
      if(c + 1 < n && less(c + 1, c)) ++c;
      if(!less(c, i)) break;
      swap_at(i, c);
      i = c;
    }
  }
  int m_first;
  std::vector<int> m_heap, m_pos; // m_pos and m_key by vertex - m_first
  std::vector<double> m_key;
};

/// The collapse engine. Each alive vertex `v` that may have a legal collapse sits in the
/// heap, keyed either by the cost of its cheapest legal target ("exact") or by the cost
/// of its cheapest target, legal or not (a lower bound, made exact only when it reaches
/// the top: most entries are replaced before they do, and the legality tests are most of
/// the cost). A popped exact entry is then the cheapest legal collapse of the whole mesh,
/// as every other entry's exact key is at least its bound: the sequence is the one of a
/// heap of exact keys. A collapse `r -> k` changes the neighbourhoods of `k` and of the
/// neighbours of `r`, all of them neighbours of `k` afterwards, and the quadric of `k`;
/// the legality or cost of a collapse `w -> x` can only change when `w` or `x` is one of
/// them and `w` is adjacent to `k` (otherwise their common neighbours, the faces of `w`
/// and both quadrics are unchanged), so re-keying `k` and its neighbours keeps every exact
/// entry exact, except for the boundary-size rule, which only ever forbids more and is
/// re-checked when an entry is popped.
class Builder
{
public:
  /// `run_each(n, body)`: `body(i)` for every `i` in `[0, n)`, in any order, at the same
  /// time or not (the bands do not depend on it).
  using Run_each = std::function<void(std::size_t, const std::function<void(std::size_t)>&)>;

  Builder(const Tube_mesh& mesh, const Progressive_mesh_options& options, const Run_each& run_each)
    : m_mesh(mesh), m_options(options), m_run_each(run_each), m_n(mesh.number_of_vertices()),
      m_faces(mesh.faces), m_face_alive(mesh.faces.size(), 1), m_vf(m_n), m_q(m_n),
      m_alive(m_n, 0), m_target(m_n, -1), m_exact(m_n, 0), m_mark(m_n, 0), m_mark2(m_n, 0), m_front(0, m_n)
  {
    m_geometric = options.max_normal_angle >= 0;
    m_cos_max = std::cos(options.max_normal_angle * 3.14159265358979323846 / 180.0);
  }

  Progressive_mesh run()
  {
    init();
    for(int round = 0; round < m_options.band_rounds; ++round)
      collapse_in_bands(round % 2 == 1);
    Front& fr = m_front;
    for(int v = 0; v < m_n; ++v)
      if(m_alive[v]) schedule_vertex(fr, v);
    int forced = 0;
    bool forcing = false;
    for(;;) {
      while(m_alive_count > 6 && !fr.heap.empty())
        if(collapse_cheapest(fr)) {
          --m_alive_count;
          if(forcing) ++forced;
        }
      if(m_alive_count <= 6 || !m_geometric) break;
      // Stalled on the geometric checks: go on with any collapse that keeps a valid tube.
      m_geometric = false;
      forcing = true;
      for(int v = 0; v < m_n; ++v)
        if(m_alive[v]) schedule_vertex(fr, v);
    }
    return result(forced);
  }

private:
  /// What one sequence of collapses owns: its heap, scratch, stamps and the collapses it
  /// made. With `movable`, only vertices marked there are removed or kept (a band).
  struct Front
  {
    Front(int first, int count) : heap(first, count) {}
    Vertex_heap heap;
    unsigned stamp = 0, stamp2 = 0;
    std::vector<int> nbrs, ring;
    std::vector<std::pair<double, int>> candidates;
    std::vector<Vertex_split> splits;
    std::vector<int> changed;
    std::vector<double> keys; // of a band's collapses, in order
    const std::vector<char>* movable = nullptr;
    bool may_move(int v) const { return !movable || (*movable)[v]; }
  };

  void init()
  {
    m_front.splits.reserve(m_n); // every collapse removes a vertex: no copies as they grow
    const int nf = static_cast<int>(m_faces.size());
    std::vector<int> degree(m_n, 0);
    for(const Triangle& t : m_faces)
      for(int v : t) ++degree[v];
    for(int v = 0; v < m_n; ++v) m_vf[v].reserve(degree[v] + 2);
    for(int f = 0; f < nf; ++f)
      for(int v : m_faces[f]) m_vf[v].push_back(f);
    m_alive_count = 0;
    for(int v = 0; v < m_n; ++v)
      if(!m_vf[v].empty()) {
        m_alive[v] = 1;
        ++m_alive_count;
        const int b = m_mesh.boundary[v];
        if(b == FIRST_BOUNDARY || b == SECOND_BOUNDARY) ++m_boundary_count[b];
      }

    // Face quadrics, area weighted.
    const std::vector<Vec3>& p = m_mesh.points;
    for(int f = 0; f < nf; ++f) {
      const Triangle& t = m_faces[f];
      Vec3 n = cross(sub(p[t[1]], p[t[0]]), sub(p[t[2]], p[t[0]]));
      const double len = std::sqrt(dot(n, n));
      if(!(len > 0)) continue;
      const double area = 0.5 * len;
      n = {n[0] / len, n[1] / len, n[2] / len};
      Quadric q;
      q.add_plane(n, -dot(n, p[t[0]]), area);
      for(int v : t) m_q[v] += q;
    }
    // Boundary quadrics: for a boundary halfedge a -> b of face f (the opposite halfedge
    // is in no face), the plane through the edge perpendicular to f.
    if(m_options.boundary_weight > 0) {
      for(int f = 0; f < nf; ++f) {
        const Triangle& t = m_faces[f];
        for(int i = 0; i < 3; ++i) {
          const int a = t[i], b = t[(i + 1) % 3];
          if(m_mesh.boundary[a] == INTERIOR || m_mesh.boundary[b] == INTERIOR) continue;
          if(edge_face_count(a, b) != 1) continue;
          const Vec3 e = sub(p[b], p[a]);
          const Vec3 fn = cross(sub(p[t[1]], p[t[0]]), sub(p[t[2]], p[t[0]]));
          Vec3 n = cross(e, fn);
          const double len = std::sqrt(dot(n, n));
          if(!(len > 0)) continue;
          n = {n[0] / len, n[1] / len, n[2] / len};
          Quadric q;
          q.add_plane(n, -dot(n, p[a]), m_options.boundary_weight * dot(e, e));
          m_q[a] += q;
          m_q[b] += q;
        }
      }
    }
  }

  /// Large meshes: first, bands of consecutive vertex ids collapse on their own, each its
  /// cheapest collapses first, at the same time when `m_run_each` allows, until a band has
  /// `1 / band_reduction` of its (movable) vertices left. A band removes and keeps only its
  /// interior vertices whose neighbours are all in the band; the faces and vertices such a
  /// collapse reads or writes are then all in the band, so the bands' collapses commute,
  /// and merged in the order of their costs they are one sequence of the whole mesh. The
  /// bands depend only on the mesh, not on the threads: `n / band_vertices` of equal width
  /// cover the ids, and a `shifted` round's are moved by half a width (so that its borders
  /// lie inside the bands of the round before, with a half band at each end). A round's
  /// sequence follows the one before. The cheapest-first run on the whole mesh then goes
  /// on from there, every alive vertex scheduled anew (which also resets the bands' exact
  /// keys and targets).
  void collapse_in_bands(bool shifted)
  {
    const int size = m_options.band_vertices;
    if(!(size > 0) || m_n < std::max(m_options.band_min_vertices, 2 * size)) return;
    const int count = m_n / size; // at least 2
    const int width = (m_n + count - 1) / count;
    const int shift = shifted ? width / 2 : 0;
    const int bands = (m_n - 1 + shift) / width + 1;
    const auto band_of = [width, shift](int v) { return (v + shift) / width; };
    const auto begin_of = [&](int band) { return std::max(0, band * width - shift); };
    const auto end_of = [&](int band) { return std::min(m_n, (band + 1) * width - shift); };
    std::vector<char> movable(m_n, 0);
    for(int v = 0; v < m_n; ++v)
      movable[v] = m_alive[v] && label(v) == INTERIOR;
    for(std::size_t f = 0; f < m_faces.size(); ++f)
    {
      if(!m_face_alive[f]) continue;
      const Triangle& t = m_faces[f];
      for(int i = 0; i < 3; ++i)
        if(band_of(t[i]) != band_of(t[(i + 1) % 3])) movable[t[i]] = movable[t[(i + 1) % 3]] = 0;
    }
    // the wide bands first, so that a half band ends the round
    std::vector<int> order(bands);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return end_of(a) - begin_of(a) > end_of(b) - begin_of(b); });
    std::vector<std::unique_ptr<Front>> fronts(bands);
    m_run_each(static_cast<std::size_t>(bands), [&](std::size_t i) {
      const int band = order[i];
      const int begin = begin_of(band), end = end_of(band);
      fronts[band].reset(new Front(begin, end - begin)); // a band moves only its own vertices
      Front& fr = *fronts[band];
      fr.movable = &movable;
      fr.stamp = m_front.stamp; // above the marks of the rounds before
      fr.stamp2 = m_front.stamp2;
      int left = 0;
      for(int v = begin; v < end; ++v)
        if(movable[v]) {
          schedule_vertex(fr, v);
          ++left;
        }
      const int stop = left / m_options.band_reduction;
      fr.splits.reserve(left - stop); // no copies as they grow
      fr.keys.reserve(left - stop);
      while(left > stop && !fr.heap.empty())
        if(collapse_cheapest(fr)) --left;
      fr.heap = Vertex_heap(0, 0); // its memory back before the others finish
    });
    // merge by (cost, band); the stamps go on above every band's
    std::vector<std::size_t> next(bands, 0);
    for(;;) {
      int best = -1;
      for(int b = 0; b < bands; ++b)
        if(next[b] < fronts[b]->splits.size() &&
           (best < 0 || fronts[b]->keys[next[b]] < fronts[best]->keys[next[best]]))
          best = b;
      if(best < 0) break;
      Front& from = *fronts[best];
      Vertex_split s = from.splits[next[best]++];
      const int begin = static_cast<int>(m_front.changed.size());
      m_front.changed.insert(m_front.changed.end(), from.changed.begin() + s.changed_begin,
                             from.changed.begin() + s.changed_end);
      s.changed_end = begin + (s.changed_end - s.changed_begin);
      s.changed_begin = begin;
      m_front.splits.push_back(s);
      --m_alive_count;
    }
    for(const auto& fr : fronts) {
      m_front.stamp = std::max(m_front.stamp, fr->stamp);
      m_front.stamp2 = std::max(m_front.stamp2, fr->stamp2);
    }
  }

  /// The top of `fr`'s heap: collapses it if its key is exact and its collapse still
  /// legal (the cheapest legal collapse of the front), else makes its key exact; returns
  /// whether it collapsed.
  bool collapse_cheapest(Front& fr)
  {
    const int r = fr.heap.top();
    const int k = m_target[r];
    int edge_faces[2];
    int n_edge_faces;
    // an exact key's collapse is illegal only by the boundary-size rule
    if(!m_exact[r] || !is_legal(fr, r, k, edge_faces, n_edge_faces)) {
      update_vertex(fr, r);
      return false;
    }
    if(fr.movable) fr.keys.push_back(fr.heap.key(r));
    collapse(fr, r, k, edge_faces, n_edge_faces);
    return true;
  }

  int label(int v) const { return m_mesh.boundary[v]; }

  int edge_face_count(int a, int b) const
  {
    int c = 0;
    for(int f : m_vf[a])
      if(contains(m_faces[f], b)) ++c;
    return c;
  }

  double cost(int r, int k) const
  {
    Quadric q = m_q[r];
    q += m_q[k];
    const Vec3& pr = m_mesh.points[r];
    const Vec3& pk = m_mesh.points[k];
    const Vec3 e = sub(pr, pk);
    return q.eval(pk) + m_options.edge_length_weight * q.trace3() * dot(e, e);
  }

  /// The alive neighbours of `v`, each once, into `out`, in the order of their first
  /// corner in its faces. Without a branch per corner: whether a corner is new is
  /// unpredictable (52k-face armadillo, one core: the progressive mesh 8 % faster).
  void neighbors(Front& fr, int v, std::vector<int>& out)
  {
    const unsigned s = ++fr.stamp2;
    out.resize(3 * m_vf[v].size());
    std::size_t n = 0;
    for(int f : m_vf[v])
      for(int w : m_faces[f]) {
        const bool first = (w != v) & (m_mark2[w] != s);
        m_mark2[w] = (w == v) ? m_mark2[w] : s; // a store either way: no branch
        out[n] = w;
        n += first;
      }
    out.resize(n);
  }

  /// Is the collapse `r -> k` legal now? On success, the faces of the edge.
  bool is_legal(Front& fr, int r, int k, int* edge_faces, int& n_edge_faces)
  {
    const int lr = label(r), lk = label(k);
    if(lr != INTERIOR) {
      // A boundary vertex goes only into its own boundary, which keeps >= 3 vertices.
      if(lk != lr || m_boundary_count[lr] <= 3) return false;
    }
    n_edge_faces = 0;
    for(int f : m_vf[r])
      if(contains(m_faces[f], k)) {
        if(n_edge_faces == 2) return false;
        edge_faces[n_edge_faces++] = f;
      }
    if(n_edge_faces == 0) return false;
    // ... and only along a boundary edge.
    if(lr != INTERIOR && n_edge_faces != 1) return false;

    // Link condition: the common neighbours of r and k are the opposite vertices of the
    // edge's faces. New edges k-w must not be interior edges joining two vertices of one
    // boundary; k-w is a boundary edge afterwards exactly when r-w was one.
    const unsigned s = ++fr.stamp;
    for(int f : m_vf[k])
      for(int w : m_faces[f]) m_mark[w] = s;
    const unsigned s2 = ++fr.stamp2;
    int common = 0;
    for(int f : m_vf[r]) {
      for(int w : m_faces[f]) {
        if(w == r || w == k || m_mark2[w] == s2) continue;
        m_mark2[w] = s2;
        if(m_mark[w] == s) {
          ++common;
        } else if(lk != INTERIOR && label(w) == lk) {
          if(lr == INTERIOR || edge_face_count(r, w) != 1) return false;
        }
      }
    }
    if(common != n_edge_faces) return false;
    return !m_geometric || geometry_ok(r, k);
  }

  /// The faces of `r` that `k` takes over keep roughly their orientation and shape.
  bool geometry_ok(int r, int k) const
  {
    const std::vector<Vec3>& p = m_mesh.points;
    for(int f : m_vf[r]) {
      const Triangle& t = m_faces[f];
      if(contains(t, k)) continue;
      const int i = corner_of(t, r);
      const Vec3& a = p[t[(i + 1) % 3]];
      const Vec3& b = p[t[(i + 2) % 3]];
      const Vec3 ea = sub(a, p[r]), eb = sub(b, p[r]);
      const Vec3 fa = sub(a, p[k]), fb = sub(b, p[k]), ab = sub(b, a);
      const Vec3 n0 = cross(ea, eb);
      const Vec3 n1 = cross(fa, fb);
      const double l1 = std::sqrt(dot(n1, n1));
      const double longest = std::max(dot(fa, fa), std::max(dot(fb, fb), dot(ab, ab)));
      if(!(l1 > 1e-6 * longest)) return false;
      if(dot(n0, n1) < m_cos_max * std::sqrt(dot(n0, n0)) * l1) return false;
    }
    return true;
  }

  /// The targets `v` may collapse into, with their costs, into `fr.candidates`.
  void candidates(Front& fr, int v)
  {
    neighbors(fr, v, fr.nbrs);
    fr.candidates.clear();
    const int lv = label(v);
    for(int x : fr.nbrs) {
      if(lv != INTERIOR && (label(x) != lv || m_boundary_count[lv] <= 3)) continue;
      if(!fr.may_move(x)) continue;
      fr.candidates.emplace_back(cost(v, x), x);
    }
  }

  /// Puts `v` in the heap keyed by its cheapest target, legal or not (a lower bound of
  /// its exact key), or takes it out when it has none.
  void schedule_vertex(Front& fr, int v)
  {
    if(m_options.exact_keys) {
      update_vertex(fr, v);
      return;
    }
    m_exact[v] = 0;
    m_target[v] = -1;
    if(!m_alive[v]) {
      fr.heap.remove(v);
      return;
    }
    candidates(fr, v);
    if(fr.candidates.empty()) {
      fr.heap.remove(v);
      return;
    }
    fr.heap.set(v, std::min_element(fr.candidates.begin(), fr.candidates.end())->first);
  }

  /// Puts `v` in the heap with its cheapest legal collapse (an exact key), or takes it out.
  void update_vertex(Front& fr, int v)
  {
    m_exact[v] = 1;
    if(!m_alive[v]) {
      fr.heap.remove(v);
      return;
    }
    candidates(fr, v);
    std::sort(fr.candidates.begin(), fr.candidates.end());
    int edge_faces[2];
    int n_edge_faces;
    for(const auto& c : fr.candidates) {
      if(is_legal(fr, v, c.second, edge_faces, n_edge_faces)) {
        m_target[v] = c.second;
        fr.heap.set(v, c.first);
        return;
      }
    }
    m_target[v] = -1;
    fr.heap.remove(v);
  }

  void remove_from(std::vector<int>& list, int f)
  {
    for(std::size_t i = 0; i < list.size(); ++i)
      if(list[i] == f) {
        list[i] = list.back();
        list.pop_back();
        return;
      }
  }

  /// Collapses `r` into `k`, then re-keys `k` and its neighbours. A neighbour's lower
  /// bound stays a bound, so it is kept rather than recomputed (a quarter of the time of
  /// the whole build, with the same sequence): the neighbour's targets lose `r`, the
  /// costs into `k` only grow with `k`'s quadric, the others do not change; a new
  /// neighbour of `k` takes the least of its bound and its cost into `k`. An exact key
  /// is recomputed: the collapse may make one of the vertex's cheaper targets legal.
  void collapse(Front& fr, int r, int k, const int* edge_faces, int n_edge_faces)
  {
    const unsigned s_k = ++fr.stamp; // the neighbours of k before the collapse
    for(int f : m_vf[k])
      for(int w : m_faces[f]) m_mark[w] = s_k;
    Vertex_split s;
    s.removed = r;
    s.kept = k;
    s.left_face = edge_faces[0];
    if(n_edge_faces == 2) {
      s.right_face = edge_faces[1];
      const Triangle& t = m_faces[s.left_face];
      if(t[(corner_of(t, r) + 1) % 3] != k) std::swap(s.left_face, s.right_face);
    }
    for(int i = 0; i < n_edge_faces; ++i) {
      const int f = edge_faces[i];
      m_face_alive[f] = 0;
      for(int w : m_faces[f])
        if(w != r) remove_from(m_vf[w], f);
    }
    s.changed_begin = static_cast<int>(fr.changed.size());
    for(int f : m_vf[r]) {
      if(!m_face_alive[f]) continue;
      Triangle& t = m_faces[f];
      t[corner_of(t, r)] = k;
      m_vf[k].push_back(f);
      fr.changed.push_back(f);
    }
    s.changed_end = static_cast<int>(fr.changed.size());
    std::vector<int>().swap(m_vf[r]);
    fr.splits.push_back(s);

    m_q[k] += m_q[r];
    m_alive[r] = 0;
    if(label(r) != INTERIOR) --m_boundary_count[label(r)];
    fr.heap.remove(r);
    m_target[r] = -1;

    neighbors(fr, k, fr.ring);
    schedule_vertex(fr, k);
    for(int w : fr.ring) {
      if(!fr.may_move(w)) continue; // a band's border: its neighbours are another band's
      if(m_exact[w] || !fr.heap.contains(w))
        schedule_vertex(fr, w);
      else if(m_mark[w] != s_k) // a new neighbour of k: the new target may be the cheapest
        fr.heap.set(w, std::min(fr.heap.key(w), cost(w, k)));
    }
  }

  Progressive_mesh result(int forced)
  {
    Progressive_mesh pm;
    pm.number_of_vertices = m_n;
    pm.forced_collapses = forced;
    for(int f = 0; f < static_cast<int>(m_faces.size()); ++f)
      if(m_face_alive[f]) pm.base_faces.push_back(f);
    for(int v = 0; v < m_n; ++v)
      if(m_alive[v]) pm.base_vertices.push_back(v);
    pm.reached_prism = (m_alive_count == 6);
    // Replay order: reverse the splits and the flat array, remapping the ranges.
    const int total = static_cast<int>(m_front.changed.size());
    pm.changed_faces.assign(m_front.changed.rbegin(), m_front.changed.rend());
    pm.splits.assign(m_front.splits.rbegin(), m_front.splits.rend());
    for(Vertex_split& s : pm.splits) {
      const int b = total - s.changed_end, e = total - s.changed_begin;
      s.changed_begin = b;
      s.changed_end = e;
    }
    pm.faces = std::move(m_faces);
    return pm;
  }

  const Tube_mesh& m_mesh;
  Progressive_mesh_options m_options;
  Run_each m_run_each;
  int m_n;
  std::vector<Triangle> m_faces;
  std::vector<char> m_face_alive;
  std::vector<std::vector<int>> m_vf;
  std::vector<Quadric> m_q;
  std::vector<char> m_alive;
  std::vector<int> m_target;
  std::vector<char> m_exact; // the heap key of the vertex is exact, not a lower bound
  std::vector<unsigned> m_mark, m_mark2; // stamped by one front at a time per vertex
  Front m_front; // the cheapest-first run on the whole mesh
  int m_alive_count = 0;
  int m_boundary_count[2] = {0, 0};
  bool m_geometric = true;
  double m_cos_max = -1;
};

} // namespace progressive_mesh_impl
#endif // DOXYGEN_RUNNING

/// \brief builds the progressive mesh of a tube by half-edge collapses.
///
/// Collapses are ordered by a quadric error metric (Garland-Heckbert face quadrics plus
/// boundary-preserving quadrics; the cost of `r -> k` is `(Q_r + Q_k)(p_k)`, see
/// `Progressive_mesh_options`); `k` keeps its 3D position. A collapse is legal when
/// - the common neighbours of `r` and `k` are exactly the opposite vertices of the edge's
///   one or two faces (link condition: the mesh stays a manifold tube, Euler
///   characteristic 0);
/// - `r` interior: `k` is anything; `r` on a boundary: `k` is on the same boundary, `r k`
///   is a boundary edge, and that boundary keeps at least 3 vertices;
/// - afterwards no interior edge joins two vertices of the same boundary (which also
///   rules out triangles with three vertices on one boundary);
/// - in the first phase only, no face it changes flips its normal by more than
///   `options.max_normal_angle` or becomes a sliver.
/// When the first phase stalls above 6 vertices, collapsing goes on, still cheapest first,
/// with the geometric check off (`forced_collapses` counts these); when no legal collapse
/// is left the base is returned as it is, with `reached_prism == false` if it has more
/// than 6 vertices. Vertices without faces are ignored (in no base, no split). A mesh of
/// at least `options.band_min_vertices` vertices (and twice `options.band_vertices`) is
/// first decimated in bands of consecutive vertex ids, through `run_each` (at the same
/// time, if it runs them so; the widest first); the sequence does not depend on how
/// `run_each` runs them.
///
/// \pre `mesh` satisfies the input contract: manifold, consistently oriented, two
/// boundary loops of at least 3 vertices labelled in `mesh.boundary`, Euler
/// characteristic 0, no interior edge joining two vertices of the same boundary.
/// Runs in O(n log n) for meshes of bounded degree.
inline Progressive_mesh build_progressive_mesh(const Tube_mesh& mesh,
                                               const Progressive_mesh_options& options = Progressive_mesh_options(),
                                               const progressive_mesh_impl::Builder::Run_each& run_each =
                                                 [](std::size_t n, const std::function<void(std::size_t)>& body) {
                                                   for(std::size_t i = 0; i < n; ++i) body(i);
                                                 })
{
  progressive_mesh_impl::Builder builder(mesh, options, run_each);
  return builder.run();
}

/// The 1-ring of a vertex: its neighbours in ccw order (with respect to the orientation
/// of the faces) and the faces between them: `faces[i]` is the face `(v, neighbors[i],
/// neighbors[i+1])` up to rotation, indices modulo the size when `closed`. A closed star
/// (interior vertex) has as many faces as neighbours and starts anywhere; an open fan
/// (boundary vertex) has one face less and starts at the neighbour `n0` such that
/// `n0 -> v` is the boundary halfedge (in no face), so it ends with `v -> n_last` the
/// other boundary halfedge.
struct Vertex_star
{
  std::vector<int> neighbors;
  std::vector<int> faces;
  bool closed = false;
};

/// Scratch arrays of `Progressive_mesh_replay::ordered_star`, per vertex: one per thread.
struct Star_scratch
{
  std::vector<int> slot;
  std::vector<unsigned> slot_stamp, pred_stamp;
  unsigned stamp = 0;

  void fit(std::size_t number_of_vertices)
  {
    if(slot.size() >= number_of_vertices)
      return;
    slot.assign(number_of_vertices, -1);
    slot_stamp.assign(number_of_vertices, 0);
    pred_stamp.assign(number_of_vertices, 0);
    stamp = 0;
  }
};

/// \brief replays a `Progressive_mesh` from its base, one vertex split at a time.
///
/// Holds the current vertex triple of every face (indexed by input face id), an active
/// flag per face and the incident active faces of every vertex. Each split costs
/// O(degree of the two vertices). After all splits the active faces are the input faces,
/// with the same ids and vertex triples.
class Progressive_mesh_replay
{
public:
  explicit Progressive_mesh_replay(const Progressive_mesh& pm)
    : m_pm(pm), m_faces(pm.faces), m_active(pm.faces.size(), 0), m_vf(pm.number_of_vertices)
  {
    for(int f : pm.base_faces) activate(f);
    m_active_vertices = static_cast<int>(pm.base_vertices.size());
  }

  const Progressive_mesh& progressive_mesh() const { return m_pm; }
  bool done() const { return m_next == m_pm.splits.size(); }
  /// Index in `progressive_mesh().splits` of the next split to apply.
  std::size_t next_split_index() const { return m_next; }

  /// \brief applies the next split and returns it. \pre `!done()`
  const Vertex_split& apply_next_split()
  {
    assert(!done());
    const Vertex_split& s = m_pm.splits[m_next++];
    const int r = s.removed, k = s.kept;
    for(int i = s.changed_begin; i < s.changed_end; ++i) {
      const int f = m_pm.changed_faces[i];
      Triangle& t = m_faces[f];
      t[corner_of(t, k)] = r;
      m_vf[r].push_back(f);
    }
    std::vector<int>& fk = m_vf[k];
    fk.erase(std::remove_if(fk.begin(), fk.end(),
                            [&](int f) { return !progressive_mesh_impl::contains(m_faces[f], k); }),
             fk.end());
    activate(s.left_face);
    if(s.right_face >= 0) activate(s.right_face);
    ++m_active_vertices;
    return s;
  }

  /// The current vertex triple of face `f` (meaningful when `is_active_face(f)`).
  const Triangle& face(int f) const { return m_faces[f]; }
  /// The current triples of all faces, indexed by face id (inactive ones included).
  const std::vector<Triangle>& faces() const { return m_faces; }
  bool is_active_face(int f) const { return m_active[f] != 0; }
  bool is_active_vertex(int v) const { return !m_vf[v].empty(); }
  int number_of_active_faces() const { return m_active_faces; }
  int number_of_active_vertices() const { return m_active_vertices; }
  /// The active faces around `v`, in no particular order.
  const std::vector<int>& incident_faces(int v) const { return m_vf[v]; }

  /// \brief the ccw 1-ring of `v` (see `Vertex_star`), in O(degree). Uses scratch arrays
  /// of the object: not thread safe.
  void ordered_star(int v, Vertex_star& star) const { ordered_star(v, star, m_scratch); }

  /// \brief the same with the caller's scratch arrays: threads that each have their own
  /// can find stars at the same time (while no split is applied).
  void ordered_star(int v, Vertex_star& star, Star_scratch& scratch) const
  {
    star.neighbors.clear();
    star.faces.clear();
    star.closed = false;
    const std::vector<int>& fv = m_vf[v];
    if(fv.empty()) return;
    scratch.fit(m_vf.size());
    const unsigned s = ++scratch.stamp;
    for(int f : fv) {
      const Triangle& t = m_faces[f];
      const int i = corner_of(t, v);
      const int a = t[(i + 1) % 3], b = t[(i + 2) % 3];
      scratch.slot[a] = f;
      scratch.slot_stamp[a] = s;
      scratch.pred_stamp[b] = s;
    }
    int start = -1;
    for(int f : fv) {
      const Triangle& t = m_faces[f];
      const int a = t[(corner_of(t, v) + 1) % 3];
      if(scratch.pred_stamp[a] != s) { start = a; break; }
    }
    star.closed = (start < 0);
    if(star.closed) {
      const Triangle& t = m_faces[fv.front()];
      start = t[(corner_of(t, v) + 1) % 3];
    }
    int n = start;
    for(std::size_t steps = 0; steps <= fv.size(); ++steps) {
      star.neighbors.push_back(n);
      if(scratch.slot_stamp[n] != s) break; // end of an open fan
      const int f = scratch.slot[n];
      scratch.slot_stamp[n] = 0;            // each face once, even on broken input
      star.faces.push_back(f);
      const Triangle& t = m_faces[f];
      n = t[(corner_of(t, v) + 2) % 3];
      if(n == start) break;
    }
  }

  Vertex_star ordered_star(int v) const
  {
    Vertex_star star;
    ordered_star(v, star);
    return star;
  }

private:
  void activate(int f)
  {
    m_active[f] = 1;
    ++m_active_faces;
    for(int w : m_faces[f]) m_vf[w].push_back(f);
  }

  const Progressive_mesh& m_pm;
  std::vector<Triangle> m_faces;
  std::vector<char> m_active;
  std::vector<std::vector<int>> m_vf;
  std::size_t m_next = 0;
  int m_active_faces = 0;
  int m_active_vertices = 0;
  mutable Star_scratch m_scratch;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PROGRESSIVE_MESH_H
