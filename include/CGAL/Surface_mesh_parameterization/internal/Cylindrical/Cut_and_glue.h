// The planar cut-and-glue baseline on arrays (Zöckler et al. 2000, the approach the paper
// argues against): cut the tube along a shortest path between its boundaries, map the
// cut disk (a CGAL `Seam_mesh`) onto a rectangle with CGAL's own planar parameterizers,
// the cut's two sides on u = 0 and u = 1 at matching heights, glue the seam (the same
// positions read on the cylinder, with turns across the cut) and optimize the symmetric
// stretch on the cylinder with the progressive method's optimizers (global Newton, then
// local sweeps). Every stage is kept and measured, flips included: the
// benchmark compares each of them with the paper's method.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_CUT_AND_GLUE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_CUT_AND_GLUE_H

#if !defined(CGAL_EIGEN3_ENABLED)
#error "The cut-and-glue baseline uses CGAL's planar parameterizers, which need CGAL_EIGEN3_ENABLED (link CGAL::Eigen3_support)"
#endif

#include <CGAL/Surface_mesh_parameterization/Cut_and_glue_stages.h>
#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_error_code.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Corner_opposites.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Face_metric.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Global_stretch_optimizer.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Local_optimizer.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_mesh.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_parameterization.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Symmetric_stretch.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {

namespace internal {
namespace Cylindrical {

// ------------------------------------------------------------------------------ cut

/// The shortest path along edges (Euclidean lengths, Dijkstra from every vertex of the
/// first boundary at once) to a vertex of the second boundary. Its edges are interior
/// edges and its inner vertices interior vertices. Empty if the boundaries are not
/// connected.
inline std::vector<int> shortest_cut(const Tube_mesh& mesh, double& length)
{
  const int nv = mesh.number_of_vertices();
  // undirected adjacency (each edge from both faces: harmless duplicates)
  std::vector<int> begin(nv + 1, 0), neighbours;
  for(const Triangle& t : mesh.faces)
    for(int i = 0; i < 3; ++i)
      begin[t[i] + 1] += 2;
  for(int v = 0; v < nv; ++v)
    begin[v + 1] += begin[v];
  neighbours.resize(begin[nv]);
  std::vector<int> fill(begin.begin(), begin.end() - 1);
  for(const Triangle& t : mesh.faces)
    for(int i = 0; i < 3; ++i)
    {
      neighbours[fill[t[i]]++] = t[(i + 1) % 3];
      neighbours[fill[t[i]]++] = t[(i + 2) % 3];
    }
  auto distance = [&](int a, int b) {
    const Vec3& p = mesh.points[a];
    const Vec3& q = mesh.points[b];
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(nv, inf);
  std::vector<int> previous(nv, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for(int v = 0; v < nv; ++v)
    if(mesh.boundary[v] == FIRST_BOUNDARY)
    {
      dist[v] = 0;
      queue.push({0.0, v});
    }
  int end = -1;
  while(!queue.empty())
  {
    const Entry e = queue.top();
    queue.pop();
    if(e.first > dist[e.second])
      continue;
    if(mesh.boundary[e.second] == SECOND_BOUNDARY)
    {
      end = e.second;
      break;
    }
    for(int k = begin[e.second]; k < begin[e.second + 1]; ++k)
    {
      const int w = neighbours[k];
      const double d = e.first + distance(e.second, w);
      if(d < dist[w])
      {
        dist[w] = d;
        previous[w] = e.second;
        queue.push({d, w});
      }
    }
  }
  std::vector<int> path;
  if(end < 0)
    return path;
  length = dist[end];
  for(int v = end; v != -1; v = previous[v])
    path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

// ---------------------------------------------------------------- the cut tube in CGAL

using Planar_kernel = CGAL::Simple_cartesian<double>;
using Planar_point = Planar_kernel::Point_2;
using Planar_graph = CGAL::Surface_mesh<Planar_kernel::Point_3>;
using Seam_edge_map = Planar_graph::Property_map<Planar_graph::Edge_index, bool>;
using Seam_vertex_map = Planar_graph::Property_map<Planar_graph::Vertex_index, bool>;
using Cut_tube = CGAL::Seam_mesh<Planar_graph, Seam_edge_map, Seam_vertex_map>;
using Cut_vertex = boost::graph_traits<Cut_tube>::vertex_descriptor;
using Cut_halfedge = boost::graph_traits<Cut_tube>::halfedge_descriptor;

/// A seam-mesh vertex is one halfedge of the underlying mesh: index the (u, v) by it.
inline std::size_t cut_vertex_slot(const Cut_vertex& v) { return static_cast<std::size_t>(v.hd.tmhd.idx()); }

/// The (u, v) of the cut tube's vertices, shared by the copies of the property maps that
/// CGAL's parameterizers make. Pinned vertices ignore writes, so CGAL's parameterizers,
/// whatever border they would choose, keep the rectangle; writes to the other vertices
/// are counted in generations (one write per free vertex each), so the state before the
/// last generation (ARAP's last iterate, when CGAL post-processes it) can be measured.
struct Planar_uv_store
{
  std::vector<Planar_point> uv, generation_start;
  std::vector<char> pinned;
  std::size_t free_vertices = 0, free_writes = 0;

  void write(std::size_t slot, const Planar_point& p)
  {
    if(pinned[slot])
      return;
    if(free_vertices > 0 && free_writes % free_vertices == 0)
      generation_start = uv;
    ++free_writes;
    uv[slot] = p;
  }
  std::size_t generations() const { return free_vertices == 0 ? 0 : free_writes / free_vertices; }
};

/// `ReadWritePropertyMap`, key a vertex of the cut tube, value its (u, v).
struct Planar_uv_map
{
  using key_type = Cut_vertex;
  using value_type = Planar_point;
  using reference = Planar_point;
  using category = boost::read_write_property_map_tag;
  std::shared_ptr<Planar_uv_store> store;

  friend Planar_point get(const Planar_uv_map& m, const Cut_vertex& v) { return m.store->uv[cut_vertex_slot(v)]; }
  friend void put(const Planar_uv_map& m, const Cut_vertex& v, const Planar_point& p) { m.store->write(cut_vertex_slot(v), p); }
};

/// `ReadWritePropertyMap`, key a vertex of the cut tube: "parameterized" is true exactly
/// for the pinned (border) vertices; writes are ignored. Given to ARAP, it keeps the
/// rectangle fixed instead of the one vertex ARAP pins with its own border choice.
struct Pinned_vertex_map
{
  using key_type = Cut_vertex;
  using value_type = bool;
  using reference = bool;
  using category = boost::read_write_property_map_tag;
  std::shared_ptr<Planar_uv_store> store;

  friend bool get(const Pinned_vertex_map& m, const Cut_vertex& v) { return m.store->pinned[cut_vertex_slot(v)] != 0; }
  friend void put(const Pinned_vertex_map&, const Cut_vertex&, bool) {}
};

/// A border parameterizer of CGAL (as `Circular_border_parameterizer_3`) for the tube cut
/// along `cut`: the border of the cut disk is the first boundary, one side of the cut,
/// the second boundary and the other side. It goes onto the rectangle `[0, W] × [0, H]`:
/// the first boundary on `y = 0`, the second on `y = H`, both by arc length, and the two
/// copies of each cut vertex on `x = 0` and `x = W` at the same height, the height of
/// its arc length along the cut. The border halfedges are laid out clockwise, as CGAL's
/// own border parameterizers do, so the faces come out counterclockwise.
class Cut_rectangle_border_parameterizer_3
{
public:
  Cut_rectangle_border_parameterizer_3(const Tube_mesh& mesh, const Planar_graph& graph,
                                       const std::vector<double>& cut_fraction, double width, double height)
    : m_mesh(&mesh), m_graph(&graph), m_cut_fraction(&cut_fraction), m_width(width), m_height(height)
  {}

  template <class VertexUVMap, class VertexIndexMap, class VertexParameterizedMap>
  Error_code parameterize(const Cut_tube& tube, Cut_halfedge bhd, VertexUVMap uvmap, VertexIndexMap,
                          VertexParameterizedMap vpmap) const
  {
    enum Kind { FIRST, SIDE, SECOND };
    std::vector<Cut_halfedge> loop;
    std::vector<Kind> kind;
    for(Cut_halfedge h : halfedges_around_face(bhd, tube))
    {
      loop.push_back(h);
      if(h.seam)
        kind.push_back(SIDE);
      else
        kind.push_back(m_mesh->boundary[vertex_index(target(h, tube))] == FIRST_BOUNDARY ? FIRST : SECOND);
    }
    const std::size_t n = loop.size();
    // start at the cut side that follows the first boundary: it goes up from v = 0
    std::size_t start = n;
    for(std::size_t k = 0; k < n && start == n; ++k)
      if(kind[k] == SIDE && kind[(k + n - 1) % n] == FIRST)
        start = k;
    if(start == n)
      return ERROR_NON_CONVEX_BORDER;
    // the runs, in order: side up, second boundary, side down, first boundary
    const Kind expected[4] = {SIDE, SECOND, SIDE, FIRST};
    std::vector<std::pair<std::size_t, std::size_t>> runs; // [begin, end) in loop order from start
    for(std::size_t k = 0; k < n; ++k)
    {
      const Kind here = kind[(start + k) % n];
      if(runs.empty() || here != kind[(start + k + n - 1) % n])
      {
        if(runs.size() == 4 || here != expected[runs.size()])
          return ERROR_NON_CONVEX_BORDER;
        runs.push_back({k, k});
      }
      runs.back().second = k + 1;
    }
    if(runs.size() != 4)
      return ERROR_NON_CONVEX_BORDER;

    for(int r = 0; r < 4; ++r)
    {
      double run_length = 0;
      for(std::size_t k = runs[r].first; k < runs[r].second; ++k)
        run_length += edge_length(tube, loop[(start + k) % n]);
      double arc = 0;
      for(std::size_t k = runs[r].first; k < runs[r].second; ++k)
      {
        const Cut_halfedge h = loop[(start + k) % n];
        const Cut_vertex s = source(h, tube);
        const int vertex = vertex_index(s);
        Planar_point p;
        switch(r)
        {
        case 0: p = Planar_point(0.0, m_height * (*m_cut_fraction)[vertex]); break;
        case 1: p = Planar_point(m_width * (arc / run_length), m_height); break;
        case 2: p = Planar_point(m_width, m_height * (*m_cut_fraction)[vertex]); break;
        default: p = Planar_point(m_width * (1.0 - arc / run_length), 0.0); break;
        }
        put(uvmap, s, p);
        put(vpmap, s, true);
        arc += edge_length(tube, h);
      }
    }
    return OK;
  }

  bool is_border_convex() const { return true; }

private:
  int vertex_index(const Cut_vertex& v) const { return static_cast<int>(CGAL::target(v.hd.tmhd, *m_graph).idx()); }
  double edge_length(const Cut_tube& tube, const Cut_halfedge& h) const
  {
    const Vec3& p = m_mesh->points[vertex_index(source(h, tube))];
    const Vec3& q = m_mesh->points[vertex_index(target(h, tube))];
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  }

  const Tube_mesh* m_mesh;
  const Planar_graph* m_graph;
  const std::vector<double>* m_cut_fraction;
  double m_width, m_height;
};

/// CGAL's default sparse LU solver traits of ARAP, counting its solves (two per ARAP
/// iteration) so the iterations can be reported.
struct Counting_ARAP_solver
  : CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType>>
{
  using Base = CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType>>;
  std::shared_ptr<int> solves = std::make_shared<int>(0);

  using Base::linear_solver;
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    ++*solves;
    return Base::linear_solver(A, B, X, D);
  }
};

// ---------------------------------------------------------- optimization on the cylinder

/// What `optimize_on_cylinder()` did.
struct Cylinder_optimization_result
{
  bool invalid_start = false;
  int global_iterations = 0, sweeps = 0;
  double energy_before = 0, energy_after_global = 0, energy_after = 0;
};

/// \brief minimizes the symmetric stretch of a valid map of the whole tube with the
/// optimizers of the progressive method's final passes, and its options: the global
/// fold-free Newton method (`minimize_symmetric_stretch()`, at most
/// `options.max_global_iterations` steps, on every vertex at once) followed by one sweep
/// of `Local_optimizer` over every vertex in index order, as the progressive method does
/// after a global step; without the global step (`max_global_iterations == 0`), sweeps
/// until one improves the energy by less than `final_tolerance` times the energy, at most
/// `max_final_sweeps`. The progressive method runs its global step on a coarse level of
/// at most `global_vertex_limit` vertices; a glued map has no coarse level, so here it
/// runs on the whole mesh, whatever its size. Nothing ever folds; boundary vertices slide
/// along their boundary line.
/// \pre `map` is valid (`check_map`); otherwise nothing moves (`invalid_start`).
inline Cylinder_optimization_result optimize_on_cylinder(const Tube_mesh& mesh, Cylindrical_map& map,
                                                         const Progressive_options& options)
{
  Cylinder_optimization_result result;
  const int nv = mesh.number_of_vertices(), nf = mesh.number_of_faces();
  // lifted u of corner c = u[vertex] + offset[c]: faces wind 0 times by construction
  std::vector<int> offset(3 * nf, 0);
  for(int f = 0; f < nf; ++f)
  {
    offset[3 * f + 1] = map.turns[3 * f];
    offset[3 * f + 2] = map.turns[3 * f] + map.turns[3 * f + 1];
  }
  // the whole mesh as a progressive mesh without splits, for its ordered 1-rings
  Progressive_mesh whole;
  whole.number_of_vertices = nv;
  whole.faces = mesh.faces;
  for(int f = 0; f < nf; ++f)
    whole.base_faces.push_back(f);
  for(int v = 0; v < nv; ++v)
    whole.base_vertices.push_back(v);
  Progressive_mesh_replay replay(whole);

  const double period = Cylinder_domain_traits::unrolled_period();
  const double scale = surface_scale(surface_area(mesh), map.height);
  auto energy = [&]() {
    double e = 0;
    for(int f = 0; f < nf; ++f)
    {
      const Triangle& t = mesh.faces[f];
      Vec2 p[3];
      for(int i = 0; i < 3; ++i)
        p[i] = {period * (map.u[t[i]] + offset[3 * f + i]), map.v[t[i]]};
      e += symmetric_stretch_energy(p[0], p[1], p[2], mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], scale);
    }
    return e;
  };
  result.energy_before = result.energy_after = result.energy_after_global = energy();
  if(!std::isfinite(result.energy_before))
  {
    result.invalid_start = true;
    return result;
  }
  int max_sweeps = options.max_final_sweeps;
  if(options.max_global_iterations > 0)
  {
    std::vector<int> all_faces(nf);
    for(int f = 0; f < nf; ++f)
      all_faces[f] = f;
    Global_optimizer_options global;
    global.max_iterations = options.max_global_iterations;
    const Global_optimizer_result g =
      minimize_symmetric_stretch(mesh, mesh.faces, all_faces, scale, map.u, map.v, offset, global);
    if(g.invalid_start)
    {
      result.invalid_start = true;
      return result;
    }
    result.global_iterations = g.iterations;
    result.energy_after_global = energy();
    max_sweeps = std::min(max_sweeps, 1);
  }

  Vertex_star star;
  Lifted_ring ring;
  Local_optimizer optimizer;
  double e = result.energy_after_global;
  for(int sweep = 0; sweep < max_sweeps; ++sweep)
  {
    double decrease = 0;
    for(int vertex = 0; vertex < nv; ++vertex)
    {
      replay.ordered_star(vertex, star);
      if(star.faces.empty())
        continue;
      ring.clear();
      ring.closed = star.closed;
      ring.centre_3 = mesh.points[vertex];
      ring.scale = scale;
      auto add = [&](int f, int neighbour) {
        const Triangle& t = mesh.faces[f];
        const double du = (map.u[neighbour] + offset[3 * f + corner_of(t, neighbour)]) -
                          (map.u[vertex] + offset[3 * f + corner_of(t, vertex)]);
        ring.points.push_back({period * du, map.v[neighbour]});
        ring.points_3.push_back(mesh.points[neighbour]);
      };
      for(std::size_t k = 0; k < star.faces.size(); ++k)
        add(star.faces[k], star.neighbors[k]);
      if(!star.closed)
        add(star.faces.back(), star.neighbors.back());
      const Vec2 start{0.0, map.v[vertex]};
      const Local_optimization_result r = optimizer.optimize(ring, start);
      if(!(r.energy_after < r.energy_before) || r.point == start)
        continue;
      decrease += r.energy_before - r.energy_after;
      const double lifted = map.u[vertex] + r.point[0] / period;
      const double wrapped = Cylinder_domain_traits::wrap(lifted);
      const int turns = static_cast<int>(std::lround(lifted - wrapped));
      map.u[vertex] = wrapped;
      if(mesh.boundary[vertex] == INTERIOR)
        map.v[vertex] = r.point[1];
      if(turns != 0)
        for(int f : replay.incident_faces(vertex))
          offset[3 * f + corner_of(mesh.faces[f], vertex)] += turns;
    }
    ++result.sweeps;
    e -= decrease;
    if(!(decrease > options.final_tolerance * e))
      break;
  }
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      map.turns[3 * f + i] = offset[3 * f + (i + 1) % 3] - offset[3 * f + i];
  result.energy_after = energy();
  return result;
}

// --------------------------------------------------------------------------- pipeline

inline void measure_stage(const Tube_mesh& mesh, const std::vector<int>& opposite, Cut_and_glue_stage& stage)
{
  stage.distortion = measure_distortion(mesh, stage.map);
  stage.check = check_map(mesh, stage.map, opposite);
}

/// \brief runs the cut-and-glue baseline on `mesh` (boundaries labelled) for the cylinder
/// of height `height`, filling every stage of `result`. Returns the code of the last
/// stage: `OK` when the optimized map was produced (the caller checks it).
/// `end_phase(name)` is called after "cut", "planar" and "optimization".
template <class PhaseCallback>
Error_code cut_and_glue(const Tube_mesh& mesh, const std::vector<int>& opposite, double height,
                        Cut_and_glue_planar_method method, Cut_and_glue_stages& result, PhaseCallback end_phase)
{
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const int nv = mesh.number_of_vertices(), nf = mesh.number_of_faces();
  result = Cut_and_glue_stages();
  result.method = method;
  result.height = height;
  result.planar.message = result.optimized.message = "not run: an earlier stage failed";

  // --- the cut and the seam mesh ---
  Clock::time_point start = Clock::now();
  result.cut = shortest_cut(mesh, result.cut_length);
  if(result.cut.size() < 2)
  {
    result.planar.code = ERROR_NOT_A_TUBE;
    result.planar.message = "no path of edges joins the two boundaries";
    return result.planar.code;
  }
  std::vector<double> cut_fraction(nv, std::numeric_limits<double>::quiet_NaN());
  {
    double along = 0;
    cut_fraction[result.cut.front()] = 0;
    for(std::size_t k = 1; k < result.cut.size(); ++k)
    {
      const Vec3& p = mesh.points[result.cut[k - 1]];
      const Vec3& q = mesh.points[result.cut[k]];
      along += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
      cut_fraction[result.cut[k]] = along / result.cut_length;
    }
    cut_fraction[result.cut.back()] = 1.0;
  }
  Planar_graph graph;
  graph.reserve(nv, 3 * nf / 2 + nv, nf);
  for(const Vec3& p : mesh.points)
    graph.add_vertex(Planar_kernel::Point_3(p[0], p[1], p[2]));
  for(const Triangle& t : mesh.faces)
    if(graph.add_face(Planar_graph::Vertex_index(t[0]), Planar_graph::Vertex_index(t[1]),
                      Planar_graph::Vertex_index(t[2])) == Planar_graph::null_face())
    {
      result.planar.code = ERROR_NOT_A_TUBE;
      result.planar.message = "the tube could not be copied into a Surface_mesh";
      return result.planar.code;
    }
  Seam_edge_map seam_edges = graph.add_property_map<Planar_graph::Edge_index, bool>("e:cut", false).first;
  Seam_vertex_map seam_vertices = graph.add_property_map<Planar_graph::Vertex_index, bool>("v:cut", false).first;
  Cut_tube tube(graph, seam_edges, seam_vertices);
  for(std::size_t k = 1; k < result.cut.size(); ++k)
    if(!tube.add_seam(Planar_graph::Vertex_index(result.cut[k - 1]), Planar_graph::Vertex_index(result.cut[k])))
    {
      result.planar.code = ERROR_NOT_A_TUBE;
      result.planar.message = "an edge of the cut is a border edge or is missing";
      return result.planar.code;
    }
  Cut_halfedge bhd;
  for(Planar_graph::Halfedge_index h : graph.halfedges())
    if(graph.is_border(h) && mesh.boundary[graph.target(h).idx()] == FIRST_BOUNDARY)
    {
      bhd = Cut_halfedge(h);
      break;
    }
  result.seconds_cut = seconds_since(start);
  end_phase("cut");

  // --- the planar map onto the rectangle, at the surface's scale (ARAP is not scale
  // invariant): [0, 2πk] × [0, hk] has the surface's area ---
  start = Clock::now();
  const double k = std::sqrt(surface_area(mesh) / (Cylinder_domain_traits::unrolled_period() * height));
  const double width = Cylinder_domain_traits::unrolled_period() * k, rectangle_height = height * k;
  Cut_rectangle_border_parameterizer_3 border(mesh, graph, cut_fraction, width, rectangle_height);
  auto store = std::make_shared<Planar_uv_store>();
  store->uv.assign(graph.number_of_halfedges(), Planar_point(0, 0));
  store->pinned.assign(graph.number_of_halfedges(), 0);
  Planar_uv_map uvmap{store};
  auto vimap = get(CGAL::dynamic_vertex_property_t<int>(), tube);
  {
    int index = 0;
    for(Cut_vertex v : vertices(tube))
      put(vimap, v, index++);
  }
  Error_code code = OK;
  try
  {
    if(method == Cut_and_glue_planar_method::Mean_value_coordinates)
    {
      Mean_value_coordinates_parameterizer_3<Cut_tube, Cut_rectangle_border_parameterizer_3> mvc(border);
      auto vpmap = get(CGAL::dynamic_vertex_property_t<bool>(), tube);
      code = mvc.parameterize(tube, bhd, uvmap, vimap, vpmap);
    }
    else
    {
      // the rectangle first, then pinned: ARAP's own initial map (mean value, circular
      // border) and its one pinned vertex cannot move it
      auto marked = get(CGAL::dynamic_vertex_property_t<bool>(), tube);
      code = border.parameterize(tube, bhd, uvmap, vimap, marked);
      if(code == OK)
      {
        std::size_t all = 0;
        for(Cut_vertex v : vertices(tube))
        {
          ++all;
          if(get(marked, v))
            store->pinned[cut_vertex_slot(v)] = 1;
        }
        store->free_vertices = all - static_cast<std::size_t>(std::count(store->pinned.begin(), store->pinned.end(), 1));
        Counting_ARAP_solver solver;
        ARAP_parameterizer_3<Cut_tube, CGAL::Default, Counting_ARAP_solver> arap(
          Two_vertices_parameterizer_3<Cut_tube>(), solver);
        code = arap.parameterize(tube, bhd, uvmap, vimap, Pinned_vertex_map{store});
        result.arap_iterations = *solver.solves / 2;
        // one generation of writes by the initial mean value map, one per iteration, one
        // more if CGAL's post-processor replaced a folded result
        result.arap_post_processed = store->generations() > std::size_t(1 + result.arap_iterations);
      }
    }
  }
  catch(const std::exception& e)
  {
    result.planar.code = ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    result.planar.message = std::string("CGAL's planar parameterizer threw: ") + e.what();
    return result.planar.code;
  }
  if(code != OK)
  {
    result.planar.code = code;
    result.planar.message = std::string("CGAL's ") + (method == Cut_and_glue_planar_method::ARAP ? "ARAP" : "mean value") +
                            " parameterizer failed: " + cylindrical_error_message(code);
    return code;
  }

  // --- glue: the same positions on the cylinder, u = x / W, turns from the corners ---
  auto read_planar = [&](const std::vector<Planar_point>& uv, Cylindrical_map& map, bool keep_corners) {
    map.height = height;
    map.u.assign(nv, 0.0);
    map.v.assign(nv, 0.0);
    map.turns.assign(3 * nf, 0);
    if(keep_corners)
      result.planar_corner_uv.assign(3 * nf, {0.0, 0.0});
    std::array<double, 3> lu;
    for(int f = 0; f < nf; ++f)
    {
      const Triangle& t = mesh.faces[f];
      for(Planar_graph::Halfedge_index h : CGAL::halfedges_around_face(graph.halfedge(Planar_graph::Face_index(f)), graph))
      {
        const int vertex = static_cast<int>(graph.target(h).idx());
        const int i = (t[0] == vertex) ? 0 : (t[1] == vertex ? 1 : 2);
        const Planar_point& p = uv[cut_vertex_slot(target(Cut_halfedge(h), tube))];
        lu[i] = p.x() / width;
        // as computed: a planar map that leaves the rectangle (ARAP can) is invalid on the
        // cylinder too, and the checker says so
        double v = p.y() / k;
        if(mesh.boundary[vertex] == FIRST_BOUNDARY)
          v = 0;
        else if(mesh.boundary[vertex] == SECOND_BOUNDARY)
          v = height;
        map.u[vertex] = Cylinder_domain_traits::wrap(lu[i]);
        map.v[vertex] = v;
        if(keep_corners)
          result.planar_corner_uv[3 * f + i] = {lu[i], v};
      }
      for(int i = 0; i < 3; ++i)
        map.turns[3 * f + i] = Cylinder_domain_traits::turns_for(map.u[t[i]], map.u[t[(i + 1) % 3]], lu[(i + 1) % 3] - lu[i]);
    }
  };
  read_planar(store->uv, result.planar.map, true);
  result.planar.code = OK;
  result.planar.seconds = seconds_since(start);
  end_phase("planar");
  measure_stage(mesh, opposite, result.planar);
  if(method == Cut_and_glue_planar_method::ARAP)
  {
    result.planar.message = "ARAP: " + std::to_string(result.arap_iterations) + " iterations";
    if(result.arap_post_processed)
    {
      Cylindrical_map raw;
      read_planar(store->generation_start, raw, false);
      result.arap_flipped_before_post_processing = static_cast<std::size_t>(count_non_positive_faces(mesh, raw));
      result.planar.message += "; ARAP folded " + std::to_string(result.arap_flipped_before_post_processing) +
                               " faces, so CGAL ran its MVC post-processor";
    }
  }
  else
    result.planar.message = "mean value coordinates";
  if(result.planar.distortion.flipped_faces > 0)
    result.planar.message += "; " + std::to_string(result.planar.distortion.flipped_faces) + " flipped faces";
  if(!result.planar.check.valid)
    result.planar.message += "; not a valid cylindrical map: " + result.planar.check.message;

  // --- optimize on the cylinder ---
  start = Clock::now();
  result.optimized.map = result.planar.map;
  if(!result.planar.check.valid)
  {
    result.optimized.code = ERROR_NO_1_TO_1_MAPPING;
    result.optimized.message = "the glued planar map is not valid (" + result.planar.check.message +
                               "): the fold-free optimizer cannot start from it";
    result.optimized.map = Cylindrical_map();
    return result.optimized.code;
  }
  const Cylinder_optimization_result r = optimize_on_cylinder(mesh, result.optimized.map, Progressive_options());
  result.optimized.seconds = seconds_since(start);
  end_phase("optimization");
  result.optimization_sweeps = r.sweeps;
  result.global_iterations = r.global_iterations;
  result.energy_after_global = r.energy_after_global;
  result.energy_planar = r.energy_before;
  result.energy_optimized = r.energy_after;
  if(r.invalid_start)
  {
    result.optimized.code = ERROR_NO_1_TO_1_MAPPING;
    result.optimized.message = "the optimizer found the glued map invalid";
    return result.optimized.code;
  }
  result.optimized.code = OK;
  result.optimized.message = std::to_string(r.global_iterations) + " global Newton steps, " +
                             std::to_string(r.sweeps) + (r.sweeps == 1 ? " local sweep" : " local sweeps");
  measure_stage(mesh, opposite, result.optimized);
  return OK;
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_CUT_AND_GLUE_H
