// The paper's progressive method on arrays (section 3, Algorithm 1): the base prism on
// the cylinder, then the vertex splits in order, each new vertex placed in the kernel of
// its lifted 1-ring and optimized with its neighbours, global passes whenever the vertex
// count has grown by the refresh factor, and final passes until the energy settles.
//
// The map is kept as a wrapped u per vertex plus an integer offset per face corner: the
// lifted u of corner c of face f is u[vertex] + offset[c]. The turns of a halfedge are
// the difference of its corners' offsets, so every face winds 0 times by construction;
// a vertex whose u wraps only shifts its own corners' offsets.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PROGRESSIVE_PARAMETERIZATION_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PROGRESSIVE_PARAMETERIZATION_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_error_code.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Breadth_first_order.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Corner_opposites.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Face_metric.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Global_stretch_optimizer.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Harmonic_cylindrical_solver.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Local_optimizer.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Optimal_height.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Parallel_loop.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_mesh.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Split_batcher.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Split_prefetch.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Star_kernel.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Star_table.h>

#include <algorithm>
#include <cassert>
#include <array>
#include <atomic>
#include <cmath>
#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

struct Progressive_options
{
  double refresh_factor = 1.5;
  int max_final_sweeps = 10;
  /// final sweeps stop when one improves the energy by less than this fraction (a sweep
  /// by colours gains a little less than a sweep in vertex order, whose tolerance was 1e-4)
  double final_tolerance = 3e-5;
  /// Newton steps at most of the global optimizer (Global_stretch_optimizer.h) in each of
  /// its runs; 0: none. Sweeps alone stall on long tubes (the smooth, long-range error),
  /// and that error is settled on coarse levels already; on large meshes a Newton step
  /// costs more than all the rest (1M faces: 12 s, 1.6 GB).
  int max_global_iterations = 48;
  /// The optimizer runs on a cascade of levels, the last one with `global_vertex_limit`
  /// vertices and each one before it with half as many: on the first level with more
  /// vertices than that the splits reach (or on the final mesh, followed by one sweep
  /// instead of the final sweeps, if it is smaller), with the steps of
  /// `global_level_steps` (the coarsest level first). Each level starts from the map of
  /// the one before, whose long-range error is settled already, so the finest level,
  /// where a step costs most, takes the fewest: 48 steps on 8000 vertices alone cost
  /// 0.40 s of a 1.0 s run of the 52k-face armadillo; 48, 16 and 8 steps on 2000, 4000
  /// and 8000, 0.28 s, for a stretch within 0.1 % on every tube of
  /// benchmark/compare_tool_builds.sh.
  int global_vertex_limit = 8000;
  std::vector<int> global_level_steps{48, 16, 8};
  /// A level of the cascade with at least `cascade_end_vertices` vertices that converges
  /// within this fraction of its steps ends it; one that converges later hands over to
  /// the finest level. Smooth tubes converge in 2 to 5 of the 2000-vertex level's 48
  /// steps, and the finer levels then gain 0.0001 to 0.013 % of stretch for half the run
  /// (the 8000-vertex factorization of a wide tube takes 60 ms); real scans run out of
  /// steps on every level (the armadillo) or converge late (the dragon, 40 of 48), and
  /// the finer levels then still gain 0.2 to 1 %. A coarser level does not resolve the
  /// shape: a knot's 75-vertex level converges in a few steps too, and ending there left
  /// its stretch 0.2 % above that of the whole cascade.
  double cascade_end_fraction = 0.25;
  int cascade_end_vertices = 1000;
  /// Newton steps per factorization of the global optimizer: its steps converge only
  /// linearly on real scans, and 48 steps on 12 factorizations end as low as 30 on 30
  /// (within 0.02 % of the stretch on every tube of benchmark/compare_tool_builds.sh)
  /// at a third less time
  int global_steps_per_factorization = 4;
  /// Find the height too (Optimal_height.h): the height the caller sets is only the
  /// start; before every global pass, between rounds of the global optimizer and before
  /// every final sweep, h becomes the exact minimizer of the stretch of the current map.
  bool optimize_height = false;
  /// the height is the input's conformal modulus (`map.height` is 0), solved from the
  /// method's construction on, on a second thread if there is one, while the progressive
  /// mesh is built: neither needs the other
  bool conformal_height = false;
  /// optimize_height with a height of 0 to start from: the start is the conformal modulus
  /// of the level of the progressive mesh with this many vertices (or of the input, if
  /// smaller), not of the input: the rounds on the height move it to the fixed point
  /// anyway, and the input's own solve costs a fifth of the whole run at 800k faces
  int start_height_vertices = 4000;
  /// h moves by less than this fraction: settled
  double height_tolerance = 1e-3;
  /// the level where the height is settled: the first with more than this many vertices
  /// (or the final mesh, if smaller) gets rounds of the global optimizer, each followed
  /// by a secant step on h, `max_height_rounds` at most
  int height_settle_vertices = 1000;
  int max_height_rounds = 8;
  /// rounds of the global optimizer, with the height, on its level (if not the one above)
  int max_fine_height_rounds = 1;
  /// check the whole map after every split (quadratic: for tests; settles one split at
  /// a time)
  bool verify_each_split = false;
  /// Splits settled at once, at most: consecutive splits whose regions (the 2-ring of the
  /// split vertex, all that placing and optimizing the new vertex with its neighbours
  /// reads or writes) are disjoint are applied together, then settled in parallel, with
  /// the map of one split at a time. 0: as many as that allows (up to 64) when there is
  /// more than one thread, else 1.
  int split_batch_limit = 0;
  /// threads of the passes over all vertices (0: all the cores); the map is the same for
  /// any number
  int threads = 0;
  /// fraction done in [0, 1]; returning false cancels
  std::function<bool(double)> progress;
};

struct Progressive_statistics
{
  double seconds_progressive_mesh = 0, seconds_splits = 0, seconds_final = 0;
  int global_passes = 0, final_sweeps = 0;
  /// the global optimizer: on how many vertices, its Newton steps, energies and time
  int global_vertices = 0, global_iterations = 0;
  double global_energy_before = 0, global_energy_after = 0, seconds_global = 0;
  bool reached_prism = false;
  std::size_t exact_placements = 0;
  /// the sizes of the batches the splits were settled in, in order (all 1: one at a time)
  std::vector<int> split_batch_sizes;
  /// optimize_height: the heights set, in order (the first is the start), and the
  /// rounds of the global optimizer
  std::vector<double> heights;
  int global_rounds = 0;
  /// the active vertices of each run of the global optimizer's cascade, in order, whether
  /// it converged before its last step, and its Newton steps (over all its rounds)
  std::vector<int> cascade_vertices;
  std::vector<bool> cascade_converged;
  std::vector<int> cascade_iterations;
  /// the vertices each final sweep visited
  std::vector<std::size_t> final_sweep_visits;
};

class Progressive_parameterization
{
  using Clock = std::chrono::steady_clock;

public:
  Progressive_parameterization(const Tube_mesh& mesh, const Progressive_options& options)
    : m_input(mesh), m_options(options), m_loop(options.threads), m_exact_height_solve(start_exact_height_solve()),
      m_renumbered(renumber_breadth_first(mesh)), m_mesh(m_renumbered.mesh), m_workspaces(m_loop.slots())
  {}

  /// Fills `map` (its height set by the caller, or 0 with `optimize_height`: the method
  /// chooses the start). `message` says what failed.
  template <class PhaseCallback>
  Error_code run(Cylindrical_map& map, std::string& message, PhaseCallback end_phase)
  {
    const int nv = m_mesh.number_of_vertices();
    m_u.assign(nv, 0.0);
    m_v.assign(nv, 0.0);
    m_offset.assign(3 * m_mesh.faces.size(), 0);

    m_height = map.height;
    const auto build = [this] {
      // its bands (the mesh is in breadth-first order: each one a stretch of the tube) on
      // the threads of the loop, each taking the next band when it is free
      m_pm = build_progressive_mesh(m_mesh, Progressive_mesh_options(),
                                    [this](std::size_t n, const std::function<void(std::size_t)>& body) {
                                      m_loop.run_in_order(n, [&body](std::size_t band, int) { body(band); });
                                    });
    };
    const bool input_modulus = m_options.conformal_height && !(m_height > 0);
    if(!input_modulus)
    {
      m_exact_height_solve.reset(); // the caller chose the height after all
      build();
    }
    else if(m_loop.slots() > 1)
    {
      build(); // beside the solve: the phase "progressive_mesh" holds both
      m_height = input_conformal_height();
    }
    else
    {
      m_height = input_conformal_height();
      end_phase("height");
      build();
    }
    m_statistics.reached_prism = m_pm.reached_prism;
    if(!(m_height > 0) && m_options.optimize_height)
      m_height = conformal_height_of_level(m_options.start_height_vertices);
    if(!(m_height > 0) || !std::isfinite(m_height))
    {
      message = m_options.conformal_height
                  ? "the conformal modulus could not be computed"
                  : "the conformal modulus of a coarse level, the start of the height, could not be computed";
      return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    }
    m_statistics.heights.assign(1, m_height);
    end_phase("progressive_mesh");
    if(!report_progress(0.0))
      return cancelled(message);

    m_replay.reset(new Progressive_mesh_replay(m_pm));
    Error_code code = parameterize_base(message);
    if(code != OK)
      return code;
    m_area = active_surface_area();

    const std::size_t splits = m_pm.splits.size();
    std::size_t vertices_at_last_pass = m_pm.base_vertices.size();
    bool height_settled = !m_options.optimize_height;
    const std::size_t levels = m_options.global_level_steps.size();
    std::size_t level = 0; // of the global optimizer's cascade, the next to run
    // whether `active` vertices call for a global pass, the height or a level of the cascade
    const auto pass_due = [&](std::size_t active) {
      return active > m_options.refresh_factor * vertices_at_last_pass ||
             (!height_settled && active > static_cast<std::size_t>(m_options.height_settle_vertices)) ||
             (level < levels && active > cascade_level_vertices(level));
    };
    const std::size_t batch_limit = split_batch_limit();
    m_batcher.claim(*m_replay, 0, batch_limit);
    const bool pipelined = batch_limit > 1 && m_loop.slots() > 1;
    while(!m_replay->done())
    {
      const std::size_t first = m_replay->next_split_index();
      if(pipelined)
        code = apply_and_settle_split_batch(pass_due, batch_limit, message);
      else
      {
        m_pending.assign(m_batcher.batch().size(), Pending_split());
        m_pending.resize(apply_claimed_splits(pass_due, [](std::size_t, bool) {}));
        // while the batch is settled, the next one is claimed: the topology stays as it is
        const std::size_t next = m_replay->next_split_index();
        if(batch_limit == 1)
          prefetch_next_splits(next); // with batches, claiming them fetches their regions
        code = settle_split_batch(message, [&] { m_batcher.claim(*m_replay, next, batch_limit); });
      }
      if(code != OK)
        return code;
      const std::size_t active = m_replay->number_of_active_vertices();
      if(active > m_options.refresh_factor * vertices_at_last_pass)
      {
        update_height();
        global_pass();
        ++m_statistics.global_passes;
        vertices_at_last_pass = active;
      }
      if(!height_settled && active > static_cast<std::size_t>(m_options.height_settle_vertices))
      {
        optimize_globally(m_options.max_height_rounds, m_options.max_global_iterations);
        height_settled = true;
      }
      while(level < levels && active > cascade_level_vertices(level))
      {
        optimize_cascade_level(m_options.max_fine_height_rounds, level);
        level = next_cascade_level(level);
      }
      if(m_options.verify_each_split && !verify(message))
        return ERROR_NO_1_TO_1_MAPPING;
      // every 1024 splits, as the last split of the batch
      const std::size_t last = m_replay->next_split_index() - 1;
      if(((last >> 10) << 10) >= first && !report_progress(0.9 * double(last) / double(splits)))
        return cancelled(message);
    }
    end_phase("splits");

    // Final passes: on a mesh smaller than the cascade's last level, the global optimizer
    // (with the steps of the next level) and one sweep; else sweeps until one improves the
    // energy by less than the tolerance.
    m_area = active_surface_area();
    int sweeps = m_options.max_final_sweeps;
    if(level < levels && m_options.max_global_iterations > 0)
    {
      optimize_cascade_level(height_settled ? m_options.max_fine_height_rounds : m_options.max_height_rounds, level);
      sweeps = std::min(sweeps, 1);
    }
    double energy = total_energy();
    m_stars.build(*m_replay, m_mesh.number_of_vertices(), m_loop); // the mesh is complete: its stars stay
    for(int sweep = 0; sweep < sweeps; ++sweep)
    {
      // with the height free, a sweep after h moved by more than the tolerance is not the last
      const double height_change = update_height();
      if(height_change > 0)
        energy = total_energy();
      // after the first sweep (or a change of the height), only where the last one gained
      const bool everywhere = sweep == 0 || height_change > m_options.height_tolerance;
      std::size_t visits = 0;
      for(const std::vector<int>& vertices : m_stars.colour_classes())
        for(int vertex : vertices)
          visits += (everywhere || m_revisit[vertex]) ? 1 : 0;
      m_statistics.final_sweep_visits.push_back(visits);
      const double decrease = sweep_stars(everywhere ? nullptr : &m_revisit);
      mark_vertices_to_revisit();
      ++m_statistics.final_sweeps;
      if(!report_progress(0.9 + 0.1 * double(sweep + 1) / sweeps))
        return cancelled(message);
      if(!(decrease > m_options.final_tolerance * energy) && !(height_change > m_options.height_tolerance))
        break;
      energy -= decrease;
    }
    end_phase("final_passes");
    write_map(map);
    return OK;
  }

  const Progressive_statistics& statistics() const { return m_statistics; }

private:
  // --- the map: lifted u of a corner, and moving a vertex ---

  double lifted_u(int f, int i) const { return m_u[m_replay->face(f)[i]] + m_offset[3 * f + i]; }

  /// The corners of face `f` in the unrolled plane: (2π lifted u, v).
  std::array<Vec2, 3> unrolled_corners(int f) const
  {
    const Triangle& t = m_replay->face(f);
    std::array<Vec2, 3> p;
    for(int i = 0; i < 3; ++i)
      p[i] = {Cylinder_domain_traits::unrolled_period() * lifted_u(f, i), m_v[t[i]]};
    return p;
  }

  /// Moves `vertex` by `du` (lifted, in turns) to height `v`; its corners, in `faces`
  /// (all the faces of the vertex), absorb the wrap.
  template <class Faces>
  void move_vertex(int vertex, double du, double v, const Faces& faces)
  {
    const double lifted = m_u[vertex] + du;
    const double wrapped = Cylinder_domain_traits::wrap(lifted);
    const int turns = static_cast<int>(std::lround(lifted - wrapped));
    m_u[vertex] = wrapped;
    m_v[vertex] = v;
    if(turns != 0)
      for(int f : faces)
      {
        const Triangle& t = m_replay->face(f);
        m_offset[3 * f + corner_of(t, vertex)] += turns;
      }
  }

  /// Whether every face of `star` stays strictly positive, decided exactly on the stored
  /// (u, v) as the checker decides it, once `vertex` is moved as `move_vertex(vertex, du, v)`
  /// would move it: a point inside the kernel of the relative, unrolled ring can still
  /// round to a face of the wrong sign in the user's coordinates.
  template <class Star>
  bool stays_positive(int vertex, const Star& star, double du, double v) const
  {
    const double lifted = m_u[vertex] + du;
    const double wrapped = Cylinder_domain_traits::wrap(lifted);
    const int turns = static_cast<int>(std::lround(lifted - wrapped));
    for(int f : star.faces)
    {
      const Triangle& t = m_replay->face(f);
      std::array<double, 3> u, height;
      std::array<int, 3> lift;
      for(int i = 0; i < 3; ++i)
      {
        const bool moved = (t[i] == vertex);
        u[i] = moved ? wrapped : m_u[t[i]];
        height[i] = moved ? v : m_v[t[i]];
        lift[i] = m_offset[3 * f + i] + (moved ? turns : 0);
      }
      if(Cylinder_domain_traits::lifted_orientation(u, lift, height) != CGAL::POSITIVE)
        return false;
    }
    return true;
  }

  /// The 1-ring of `vertex` lifted next to it: x in unrolled units relative to the
  /// vertex, y = v. Written in place (52k-face armadillo, one core: with `push_back`, and
  /// a branch per corner, the splits took 4 % longer).
  template <class Star>
  void lift_ring(int vertex, const Star& star, double scale, Lifted_ring& ring) const
  {
    ring.closed = star.closed;
    ring.centre_3 = m_mesh.points[vertex];
    ring.scale = scale;
    // neighbour k is corner of face k (and of face k-1); the last of a fan only of face k-1
    const std::size_t faces = star.faces.size();
    const std::size_t points = faces + ((star.closed || faces == 0) ? 0 : 1);
    ring.points.resize(points);
    ring.points_3.resize(points);
    const double period = Cylinder_domain_traits::unrolled_period();
    const double u = m_u[vertex];
    const auto put = [&](std::size_t k, int f, int neighbour) {
      const Triangle& t = m_replay->face(f);
      const int i = corner_of(t, vertex), j = corner_of(t, neighbour);
      const double du = (m_u[neighbour] + m_offset[3 * f + j]) - (u + m_offset[3 * f + i]);
      ring.points[k] = {period * du, m_v[neighbour]};
      ring.points_3[k] = m_mesh.points[neighbour];
    };
    for(std::size_t k = 0; k < faces; ++k)
      put(k, star.faces[k], star.neighbors[k]);
    if(points > faces)
      put(faces, star.faces.back(), star.neighbors.back());
  }

  /// The local optimizations of a split stop at a relative decrease of 1e-4 and without
  /// the last Newton step at the noise level of the energy: the later splits, passes and
  /// sweeps move these vertices again, and only the final sweeps need a position converged
  /// to the precision of its coordinates. (52k-face armadillo, one core: 0.60 to 0.57 s;
  /// the stretch within 0.03 % on every tube of benchmark/compare_tool_builds.sh and the
  /// punched scans of CGAL's data set.)
  static Local_optimizer_options settling_optimizer_options()
  {
    Local_optimizer_options options = sweeping_optimizer_options();
    options.relative_tolerance = 1e-4;
    options.final_newton_step = false;
    return options;
  }

  /// Every move is verified exactly by `stays_positive`, on the coordinates the user
  /// reads, before `optimize_vertex_in` keeps it: the optimizer's own exact test of the
  /// relative ring would only repeat it (1.5 % of a 52k-face run, one core).
  static Local_optimizer_options sweeping_optimizer_options()
  {
    Local_optimizer_options options;
    options.exact_check = false;
    return options;
  }

  /// What one optimization of a vertex, or one split, needs for itself: one per thread.
  struct Vertex_workspace
  {
    Lifted_ring ring;
    Local_optimizer optimizer{sweeping_optimizer_options()}; // of the passes and sweeps
    Local_optimizer settling{settling_optimizer_options()};  // of the splits
    Star_kernel kernel;
    Vertex_star star, new_vertex_star;
    Star_scratch scratch;
  };

  /// Moves `vertex` to a better place in its star, if it finds one that stays valid;
  /// returns the decrease of the energy (0: it did not move). Writes only the vertex's
  /// own (u, v) and corner offsets, and reads only its star's: vertices of no common
  /// face can be optimized at the same time. `scale`: of the energy (surface_scale).
  template <class Star>
  double optimize_vertex_in(int vertex, const Star& star, double scale, Vertex_workspace& w,
                            Local_optimizer& optimizer)
  {
    if(star.faces.empty())
      return 0;
    lift_ring(vertex, star, scale, w.ring);
    const Vec2 start{0.0, m_v[vertex]};
    const Local_optimization_result r = optimizer.optimize(w.ring, start);
    if(!(r.energy_after < r.energy_before) || r.point == start)
      return 0;
    const double v = (m_mesh.boundary[vertex] == INTERIOR) ? r.point[1] : m_v[vertex];
    const double du = r.point[0] / Cylinder_domain_traits::unrolled_period();
    if(!stays_positive(vertex, star, du, v))
      return 0;
    move_vertex(vertex, du, v, star.faces);
    return r.energy_before - r.energy_after;
  }

  void optimize_vertex(int vertex, double scale, Vertex_workspace& w, Local_optimizer& optimizer)
  {
    m_replay->ordered_star(vertex, w.star, w.scratch);
    optimize_vertex_in(vertex, w.star, scale, w, optimizer);
  }

  /// One pass over all active vertices; returns the energy decrease.
  double global_pass()
  {
    m_stars.build(*m_replay, m_mesh.number_of_vertices(), m_loop);
    return sweep_stars();
  }

  /// One pass over the vertices of `m_stars` (those marked in `visit`, if given), one
  /// colour class after the other, the vertices of a class in parallel; returns the
  /// energy decrease, summed in vertex order so that it too is the same for any number
  /// of threads.
  double sweep_stars(const std::vector<char>* visit = nullptr)
  {
    m_area = active_surface_area();
    m_scale = surface_scale(m_area, m_height);
    m_decrease.assign(m_mesh.number_of_vertices(), 0.0);
    for(const std::vector<int>& vertices : m_stars.colour_classes())
      m_loop.run(vertices.size(), [&](std::size_t i, int slot) {
        const int vertex = vertices[i];
        if(visit == nullptr || (*visit)[vertex])
          m_decrease[vertex] = optimize_vertex_in(vertex, m_stars.star(vertex), m_scale, m_workspaces[slot],
                                                  m_workspaces[slot].optimizer);
      });
    double decrease = 0;
    for(double d : m_decrease)
      decrease += d;
    return decrease;
  }

  /// After a final sweep: the vertices of the next one, those whose decrease, or a
  /// neighbour's, was above the mean. A tenth of the vertices make 85 to 95 % of the
  /// decrease of a sweep, and go on to (the stars where the map is worst); the others
  /// have all but settled. (52k-face armadillo: the final passes 0.24 s to 0.11 s; 832k:
  /// 3.7 s to 1.6 s, for 0.01 % more stretch.)
  void mark_vertices_to_revisit()
  {
    const std::size_t nv = m_mesh.points.size();
    // the mean over the vertices with a star: their decreases and their count
    const std::pair<double, int> total = m_loop.sum_blocks(
      nv, sum_block_size, std::pair<double, int>(0.0, 0),
      [&](std::size_t begin, std::size_t end, std::pair<double, int>& partial) {
        for(std::size_t v = begin; v < end; ++v)
          if(!m_stars.star(static_cast<int>(v)).faces.empty())
            partial.first += m_decrease[v], ++partial.second;
      },
      [](std::pair<double, int>& sum, const std::pair<double, int>& block) {
        sum.first += block.first;
        sum.second += block.second;
      });
    const double mean = total.first / std::max(1, total.second);
    m_revisit.assign(nv, 0);
    m_loop.run_blocks(nv, sum_block_size, [&](std::size_t, std::size_t begin, std::size_t end, int) {
      for(std::size_t v = begin; v < end; ++v)
      {
        bool gained = m_decrease[v] > mean;
        for(int n : m_stars.star(static_cast<int>(v)).neighbors)
          gained = gained || m_decrease[n] > mean;
        m_revisit[v] = gained;
      }
    });
  }

  /// Newton's method on all active vertices at once (Global_stretch_optimizer.h); with the
  /// height free, `rounds` rounds at most, each followed by a step on h.
  ///
  /// The map optimal at h has its own best height g(h) (the exact minimizer of
  /// Optimal_height.h), and the height sought is the fixed point h = g(h). Plain
  /// alternation h <- g(h) converges only linearly (on real scans it closes about half
  /// the gap per round), so after the first round each step is a secant step on
  /// log g(h) - log h, clamped to a factor of 4; the last round's map is then
  /// followed by the exact minimizer, which never raises the stretch. Returns whether
  /// the last round converged (stopped on the tolerance before `steps` steps).
  bool optimize_globally(int rounds, int steps)
  {
    steps = std::min(steps, m_options.max_global_iterations);
    if(steps <= 0)
      return true;
    if(!m_options.optimize_height)
      rounds = 1;
    const Clock::time_point start = Clock::now();
    int iterations = 0;
    double previous_log_h = 0, previous_residual = 0;
    bool converged = false;
    for(int round = 0; round < rounds; ++round)
    {
      converged = optimize_globally_at_height(steps, round == 0);
      iterations += m_statistics.global_iterations;
      ++m_statistics.global_rounds;
      if(!m_options.optimize_height)
        break;
      const double log_h = std::log(m_height), best = active_best_height();
      const double residual = std::log(best) - log_h;
      if(!(std::abs(residual) > std::log1p(m_options.height_tolerance)) || round + 1 == rounds)
        break;
      double step = residual;
      if(round > 0 && residual != previous_residual)
        step = -residual * (log_h - previous_log_h) / (residual - previous_residual);
      step = std::max(-std::log(4.0), std::min(std::log(4.0), step));
      previous_log_h = log_h;
      previous_residual = residual;
      set_height(std::exp(log_h + step));
    }
    update_height();
    m_statistics.global_iterations = iterations;
    m_statistics.seconds_global = std::chrono::duration<double>(Clock::now() - start).count();
    return converged;
  }

  /// Sets the height to the minimizer of the stretch of the current map (its u and
  /// v / h fixed), rescaling v. Returns the relative change; 0 when the height is fixed.
  double update_height()
  {
    if(!m_options.optimize_height)
      return 0;
    const double h = active_best_height();
    const double change = std::abs(h / m_height - 1);
    set_height(h);
    return change;
  }

  /// The global optimizer with the steps of level `k` of its cascade, on the active mesh;
  /// the run is recorded in the statistics.
  void optimize_cascade_level(int rounds, std::size_t k)
  {
    const bool converged = optimize_globally(rounds, m_options.global_level_steps[k]);
    m_statistics.cascade_vertices.push_back(static_cast<int>(m_replay->number_of_active_vertices()));
    m_statistics.cascade_converged.push_back(converged);
    m_statistics.cascade_iterations.push_back(m_statistics.global_iterations);
  }

  /// The level of the cascade after level `k`, from the record of its run (`levels`:
  /// none): a level that converged early leaves nothing for the finer ones, one that
  /// converged late nothing for those between it and the finest.
  std::size_t next_cascade_level(std::size_t k) const
  {
    const std::size_t levels = m_options.global_level_steps.size();
    if(!m_statistics.cascade_converged.back())
      return k + 1;
    const int steps = std::min(m_options.global_level_steps[k], m_options.max_global_iterations);
    if(m_statistics.cascade_vertices.back() >= m_options.cascade_end_vertices &&
       m_statistics.cascade_iterations.back() <= m_options.cascade_end_fraction * steps)
      return levels;
    return std::max(k + 1, levels - 1);
  }

  /// The number of vertices past which level `k` of the global optimizer's cascade runs.
  std::size_t cascade_level_vertices(std::size_t k) const
  {
    const std::size_t finer = m_options.global_level_steps.size() - 1 - k;
    return static_cast<std::size_t>(m_options.global_vertex_limit) >> finer;
  }

  /// The exact minimizer of the stretch of the current map (active faces) over h. The
  /// faces are summed a block of them at a time on the loop's threads, then the blocks in
  /// order, so the height is the same for any number of threads (the final sweeps of an
  /// 832k-face map ask for it 10 times: 0.5 s in all on one thread).
  double active_best_height()
  {
    m_area = active_surface_area();
    const std::size_t faces = m_mesh.faces.size();
    const Height_stretch_model model = m_loop.sum_blocks(
      faces, sum_block_size, Height_stretch_model(m_height, m_area),
      [&](std::size_t begin, std::size_t end, Height_stretch_model& partial) {
        for_each_active_face(begin, end,
                             [&](const std::array<Vec2, 3>& p, const auto& a, const auto& b, const auto& c) {
                               return partial.add_face(p[0], p[1], p[2], a, b, c);
                             });
      },
      [](Height_stretch_model& sum, const Height_stretch_model& block) { sum.add(block); });
    if(!model.valid())
      return m_height; // not expected (the map is fold-free); keep the height
    const double h = model.best_height();
    return (h > 0 && std::isfinite(h)) ? h : m_height;
  }

  /// Rescales v to the height `h`; the boundaries exactly on 0 and h.
  void set_height(double h)
  {
    if(h == m_height)
      return;
    const double ratio = h / m_height;
    for(int vertex = 0; vertex < m_mesh.number_of_vertices(); ++vertex)
    {
      if(m_mesh.boundary[vertex] == FIRST_BOUNDARY)
        m_v[vertex] = 0;
      else if(m_mesh.boundary[vertex] == SECOND_BOUNDARY)
        m_v[vertex] = h;
      else
        m_v[vertex] *= ratio;
    }
    m_height = h;
    m_scale = surface_scale(m_area, m_height);
    m_statistics.heights.push_back(h);
  }

  /// One run of the global optimizer at the current height, of `steps` Newton steps at
  /// most; `first` of its level (the statistics are those of the last level).
  bool optimize_globally_at_height(int steps, bool first)
  {
    m_area = active_surface_area();
    m_scale = surface_scale(m_area, m_height);
    std::vector<int> faces;
    faces.reserve(m_replay->number_of_active_faces());
    for(int f = 0; f < static_cast<int>(m_mesh.faces.size()); ++f)
      if(m_replay->is_active_face(f))
        faces.push_back(f);
    Global_optimizer_options options;
    options.max_iterations = steps;
    options.steps_per_factorization = m_options.global_steps_per_factorization;
    const Global_optimizer_result r =
      minimize_symmetric_stretch(m_mesh, m_replay->faces(), faces, m_scale, m_u, m_v, m_offset, options);
    m_statistics.global_vertices = m_replay->number_of_active_vertices();
    m_statistics.global_iterations = r.iterations;
    if(first)
      m_statistics.global_energy_before = r.energy_before;
    m_statistics.global_energy_after = r.energy_after;
    m_statistics.seconds_global = r.seconds;
    return r.converged;
  }

  // --- base mesh and splits ---

  Error_code parameterize_base(std::string& message)
  {
    if(m_pm.reached_prism && place_prism())
      return OK;
    return embed_base_linearly(message);
  }

  /// The paper's base: three vertices per boundary 120 degrees apart, one boundary
  /// rotated so that three connecting edges are vertical.
  bool place_prism()
  {
    // order each boundary's base vertices along its face-side halfedges
    std::vector<int> next(m_mesh.number_of_vertices(), -1);
    std::vector<int> connecting; // interior edges as vertex pairs (first, second boundary)
    for(int f : m_pm.base_faces)
    {
      const Triangle& t = m_replay->face(f);
      for(int i = 0; i < 3; ++i)
      {
        const int a = t[i], b = t[(i + 1) % 3];
        if(m_mesh.boundary[a] == m_mesh.boundary[b])
          next[a] = b;
        else if(m_mesh.boundary[a] == FIRST_BOUNDARY)
          connecting.push_back(a), connecting.push_back(b);
      }
    }
    std::vector<int> first, second;
    for(int v : m_pm.base_vertices)
      if(m_mesh.boundary[v] == FIRST_BOUNDARY && first.empty())
        for(int w = v; first.size() < 3; w = next[w])
          first.push_back(w);
    for(int v : m_pm.base_vertices)
      if(m_mesh.boundary[v] == SECOND_BOUNDARY && second.empty())
        for(int w = v; second.size() < 3; w = next[w])
          second.push_back(w);
    if(first.size() != 3 || second.size() != 3 || connecting.size() != 12)
      return false;
    // The first boundary grows in u along its face-side halfedges, the second decreases.
    // Try the connecting edges as the vertical ones; keep the placement that is valid.
    for(std::size_t e = 0; e < 6; ++e)
    {
      const int a = connecting[2 * e], b = connecting[2 * e + 1];
      const int ia = static_cast<int>(std::find(first.begin(), first.end(), a) - first.begin());
      const int ib = static_cast<int>(std::find(second.begin(), second.end(), b) - second.begin());
      for(int i = 0; i < 3; ++i)
      {
        m_u[first[(ia + i) % 3]] = Cylinder_domain_traits::wrap(i / 3.0);
        m_v[first[(ia + i) % 3]] = 0;
        m_u[second[(ib + 3 - i) % 3]] = Cylinder_domain_traits::wrap(i / 3.0);
        m_v[second[(ib + 3 - i) % 3]] = m_height;
      }
      for(int f : m_pm.base_faces)
      {
        const Triangle& t = m_replay->face(f);
        m_offset[3 * f] = 0;
        for(int i = 0; i < 2; ++i)
          m_offset[3 * f + i + 1] =
            m_offset[3 * f + i] + Cylinder_domain_traits::shortest_turns(m_u[t[i]], m_u[t[i + 1]]);
      }
      std::string ignored;
      if(verify(ignored))
        return true;
    }
    return false;
  }

  /// A base that is not the prism: the bijective linear map of the base mesh.
  Error_code embed_base_linearly(std::string& message)
  {
    Tube_mesh base;
    std::vector<int> local(m_mesh.number_of_vertices(), -1);
    for(int v : m_pm.base_vertices)
    {
      local[v] = base.number_of_vertices();
      base.points.push_back(m_mesh.points[v]);
      base.boundary.push_back(m_mesh.boundary[v]);
    }
    for(int f : m_pm.base_faces)
    {
      const Triangle& t = m_replay->face(f);
      base.faces.push_back({local[t[0]], local[t[1]], local[t[2]]});
    }
    Cylindrical_map base_map;
    const Error_code code = harmonic_cylindrical_map(base, corner_opposites(base), Cylindrical_weights::Mean_value,
                                                     m_height, base_map, [](const char*) {});
    if(code != OK)
    {
      message = "the base mesh could not be embedded";
      return code;
    }
    for(int v : m_pm.base_vertices)
    {
      m_u[v] = base_map.u[local[v]];
      m_v[v] = base_map.v[local[v]];
    }
    for(std::size_t k = 0; k < m_pm.base_faces.size(); ++k)
    {
      const int f = m_pm.base_faces[k];
      m_offset[3 * f] = 0;
      m_offset[3 * f + 1] = base_map.turns[3 * k];
      m_offset[3 * f + 2] = base_map.turns[3 * k] + base_map.turns[3 * k + 1];
    }
    if(!verify(message))
    {
      message = "the linear embedding of the base mesh is not valid: " + message;
      return ERROR_NO_1_TO_1_MAPPING;
    }
    return OK;
  }

  /// Gives a re-created face the corner offsets of its neighbour across an edge that
  /// already has a lifting; the vertex not on that edge is `removed` or `kept`, which
  /// lie at the same place just after the split.
  void lift_new_face(int f, const Vertex_split& s)
  {
    const Triangle& t = m_replay->face(f);
    for(int i = 0; i < 3; ++i)
    {
      const int a = t[i], b = t[(i + 1) % 3], c = t[(i + 2) % 3];
      if(c != s.removed && c != s.kept)
        continue;
      for(int g : m_replay->incident_faces(a))
      {
        if(g == f || g == s.left_face || g == s.right_face)
          continue;
        const Triangle& tg = m_replay->face(g);
        const int jb = (tg[0] == b ? 0 : (tg[1] == b ? 1 : (tg[2] == b ? 2 : -1)));
        if(jb < 0)
          continue;
        m_offset[3 * f + i] = m_offset[3 * g + corner_of(tg, a)];
        m_offset[3 * f + (i + 1) % 3] = m_offset[3 * g + jb];
        const int other = (c == s.removed) ? s.kept : s.removed;
        m_offset[3 * f + (i + 2) % 3] = m_offset[3 * f + corner_of(t, other)];
        return;
      }
    }
  }

  std::size_t split_batch_limit() const
  {
    if(m_options.verify_each_split)
      return 1;
    if(m_options.split_batch_limit > 0)
      return static_cast<std::size_t>(m_options.split_batch_limit);
    return m_loop.slots() > 1 ? 64 : 1;
  }

  /// A split applied to the replay, its new vertex not yet placed.
  struct Pending_split
  {
    const Vertex_split* split = nullptr;
    double scale = 1; // of the energy, with the split's faces
    Error_code code = OK;
    bool exact = false; // placed with exact constructions
    std::string message;
  };

  /// Applies the claimed splits in order into `m_pending` (a slot for each), up to the
  /// first after which `stop(active vertices)` holds (a prefix of a batch is a batch),
  /// calling `applied(k, last)` once `k` are; returns how many were applied.
  template <class Stop, class Applied>
  std::size_t apply_claimed_splits(const Stop& stop, const Applied& applied)
  {
    std::size_t k = 0;
    for(std::size_t i : m_batcher.batch())
    {
      assert(i == m_replay->next_split_index());
      (void)i;
      m_pending[k++] = apply_next_split();
      const bool last = stop(static_cast<std::size_t>(m_replay->number_of_active_vertices()));
      applied(k, last);
      if(last)
        break;
    }
    return k;
  }

  /// Applies the replay's next split: its new vertex to place, with the energy's scale.
  Pending_split apply_next_split()
  {
    const Vertex_split& s = m_replay->apply_next_split();
    m_area += face_area(s.left_face) + (s.right_face >= 0 ? face_area(s.right_face) : 0.0);
    Pending_split pending;
    pending.split = &s;
    pending.scale = surface_scale(m_area, m_height);
    return pending;
  }

  /// On two threads or more, the same as `apply_claimed_splits` then `settle_split_batch`
  /// claiming the next batch, but each split is settled as soon as it is applied, while
  /// this thread applies the rest: the other threads no longer wait for the whole batch.
  /// The map is the same: the claim made the batch's regions disjoint (Split_batcher.h),
  /// so settling a split reads nothing that applying another one writes.
  template <class Stop>
  Error_code apply_and_settle_split_batch(const Stop& stop, std::size_t batch_limit, std::string& message)
  {
    const std::size_t claimed = m_batcher.batch().size();
    m_pending.assign(claimed, Pending_split());
    std::atomic<std::size_t> applied{0}, batch_size{claimed}; // `stop` may end the batch early
    const auto apply_then_claim = [&] {
      try
      {
        apply_claimed_splits(stop, [&](std::size_t k, bool last) {
          if(last)
            batch_size.store(k, std::memory_order_release);
          applied.store(k, std::memory_order_release);
        });
      }
      catch(...) // out of memory: the threads waiting for a split must not wait forever
      {
        batch_size.store(applied.load());
        throw;
      }
      m_batcher.claim(*m_replay, m_replay->next_split_index(), batch_limit);
    };
    const auto wait_until_applied = [&](std::size_t k) { // false: beyond the batch's end
      for(int spins = 0; k >= applied.load(std::memory_order_acquire); ++spins)
      {
        if(k >= batch_size.load(std::memory_order_acquire))
          return false;
        if(spins > 64)
          std::this_thread::yield();
      }
      return true;
    };
    m_loop.run_beside(
      claimed,
      [&](std::size_t k, int slot) {
        if(!wait_until_applied(k))
          return;
        if(k + 1 < applied.load(std::memory_order_acquire)) // most often the next one of this thread
          prefetch_new_vertex_ring(*m_pending[k + 1].split);
        settle_pending(k, slot);
      },
      apply_then_claim);
    m_pending.resize(batch_size.load());
    return settled_batch(message);
  }

  /// Splits one at a time: while split `next - 1` is settled, the regions of `next` and
  /// of the splits after it are fetched into the cache (Split_prefetch.h).
  void prefetch_next_splits(std::size_t next) const
  {
    prefetch_split_regions(*m_replay, next, [this](int x) { prefetch_vertex(x); });
    if(next < m_pm.splits.size())
      for(int f : m_replay->incident_faces(m_pm.splits[next].kept))
        for(int x : m_replay->face(f))
          prefetch_face_list(*m_replay, x);
  }

  /// A split of a batch, applied: what settling it reads of its new vertex's 1-ring
  /// (found in the topology, which the batch's claim has fetched already).
  void prefetch_new_vertex_ring(const Vertex_split& s) const
  {
    for(int f : m_replay->incident_faces(s.removed))
    {
      prefetch(&m_offset[3 * f]);
      for(int x : m_replay->face(f))
      {
        prefetch_vertex(x);
        prefetch_face_list(*m_replay, x);
      }
    }
  }

  /// What optimizing a vertex reads of `x` itself: its place on the map and on the surface.
  void prefetch_vertex(int x) const
  {
    prefetch(&m_u[x]);
    prefetch(&m_v[x]);
    prefetch(&m_mesh.points[x]);
  }

  /// Places and optimizes the new vertices of the batch, in parallel, while this thread
  /// runs `beside()`; the error of the first split that failed, if any.
  template <class Beside>
  Error_code settle_split_batch(std::string& message, const Beside& beside)
  {
    m_loop.run_beside(
      m_pending.size(),
      [this](std::size_t k, int slot) {
        if(k + 1 < m_pending.size()) // most often the next one of this thread
          prefetch_new_vertex_ring(*m_pending[k + 1].split);
        settle_pending(k, slot);
      },
      beside);
    return settled_batch(message);
  }

  void settle_pending(std::size_t k, int slot)
  {
    Pending_split& p = m_pending[k];
    p.code = settle_split(*p.split, p.scale, m_workspaces[slot], p.exact, p.message);
  }

  /// The batch's statistics; the error of its first split that failed, if any.
  Error_code settled_batch(std::string& message)
  {
    m_statistics.split_batch_sizes.push_back(static_cast<int>(m_pending.size()));
    for(const Pending_split& p : m_pending)
    {
      if(p.code != OK)
      {
        message = p.message;
        return p.code;
      }
      m_statistics.exact_placements += p.exact ? 1 : 0;
    }
    m_scale = m_pending.back().scale;
    return OK;
  }

  /// The new vertex of `s` placed in its kernel, then optimized with its neighbours in the
  /// paper's order: the new vertex, its neighbours, the new vertex again (its star, found
  /// for the placement, stays as it is meanwhile).
  Error_code settle_split(const Vertex_split& s, double scale, Vertex_workspace& w, bool& exact,
                          std::string& message)
  {
    const Error_code code = place_split_vertex(s, scale, w, exact, message);
    if(code != OK)
      return code;
    optimize_vertex_in(s.removed, w.new_vertex_star, scale, w, w.settling);
    for(int n : w.new_vertex_star.neighbors)
      optimize_vertex(n, scale, w, w.settling);
    optimize_vertex_in(s.removed, w.new_vertex_star, scale, w, w.settling);
    return OK;
  }

  Error_code place_split_vertex(const Vertex_split& s, double scale, Vertex_workspace& w, bool& exact,
                                std::string& message)
  {
    // The re-inserted vertex starts where `kept` is: its corners in the changed faces
    // kept their offsets; the two new faces take theirs from a neighbour.
    m_u[s.removed] = m_u[s.kept];
    m_v[s.removed] = m_v[s.kept];
    lift_new_face(s.left_face, s);
    if(s.right_face >= 0)
      lift_new_face(s.right_face, s);

    Vertex_star& star = w.new_vertex_star;
    m_replay->ordered_star(s.removed, star, w.scratch);
    lift_ring(s.removed, star, scale, w.ring);
    const bool on_boundary = (m_mesh.boundary[s.removed] != INTERIOR);
    const auto stays_valid = [&](const Vec2& p) {
      return stays_positive(s.removed, star, p[0] / Cylinder_domain_traits::unrolled_period(),
                            on_boundary ? m_v[s.kept] : p[1]);
    };
    const Kernel_placement placement = w.kernel.place(w.ring, stays_valid);
    if(!placement.placed())
    {
      message = "vertex " + std::to_string(s.removed) + " found no position inside its 1-ring's kernel";
      return ERROR_NO_1_TO_1_MAPPING;
    }
    exact = (placement.status == KERNEL_PLACED_EXACT);
    const double v = on_boundary ? m_v[s.kept] : placement.point[1];
    move_vertex(s.removed, placement.point[0] / Cylinder_domain_traits::unrolled_period(), v, star.faces);
    return OK;
  }

  // --- measures and checks ---

  double face_area(int f) const
  {
    const Triangle& t = m_replay->face(f);
    return triangle_area_3(m_mesh.points[t[0]], m_mesh.points[t[1]], m_mesh.points[t[2]]);
  }

  /// The area of the active faces, summed in face order; kept for the level it was summed
  /// on (a level is known by its face count, which every split raises): the passes and
  /// the height ask for it again and again on the complete mesh.
  double active_surface_area() const
  {
    if(m_area_level_faces == m_replay->number_of_active_faces())
      return m_area_of_level;
    double area = 0;
    for(std::size_t f = 0; f < m_mesh.faces.size(); ++f)
      if(m_replay->is_active_face(static_cast<int>(f)))
        area += face_area(static_cast<int>(f));
    m_area_level_faces = m_replay->number_of_active_faces();
    m_area_of_level = area;
    return area;
  }

  /// The energy of the active faces, summed a block of them at a time on the loop's
  /// threads, then the blocks in order: the same for any number of threads (the final
  /// sweeps of an 832k-face map with the height free ask for it after every sweep).
  double total_energy() const
  {
    const double scale = surface_scale(m_area, m_height);
    return m_loop.sum_blocks(
      m_mesh.faces.size(), sum_block_size, 0.0,
      [&](std::size_t begin, std::size_t end, double& energy) {
        for_each_active_face(begin, end,
                             [&](const std::array<Vec2, 3>& p, const auto& a, const auto& b, const auto& c) {
                               energy += symmetric_stretch_energy(p[0], p[1], p[2], a, b, c, scale);
                               return true;
                             });
      },
      [](double& sum, double block) { sum += block; });
  }

  /// `visit(corners, a, b, c)` for the active faces among `[begin, end)` in order, with
  /// their unrolled corners and their points on the surface, until it returns false.
  template <class Visit>
  void for_each_active_face(std::size_t begin, std::size_t end, const Visit& visit) const
  {
    for(std::size_t f = begin; f < end; ++f)
    {
      if(!m_replay->is_active_face(static_cast<int>(f)))
        continue;
      const Triangle& t = m_replay->face(static_cast<int>(f));
      if(!visit(unrolled_corners(static_cast<int>(f)), m_mesh.points[t[0]], m_mesh.points[t[1]], m_mesh.points[t[2]]))
        return;
    }
  }

  /// The active part of `replay` as a mesh of its own, faces in id order; `local[v]` is
  /// the id of vertex `v` in it (-1: not active).
  Tube_mesh active_mesh(const Progressive_mesh_replay& replay, std::vector<int>& local) const
  {
    Tube_mesh active;
    local.assign(m_mesh.number_of_vertices(), -1);
    for(std::size_t f = 0; f < m_mesh.faces.size(); ++f)
    {
      if(!replay.is_active_face(static_cast<int>(f)))
        continue;
      const Triangle& t = replay.face(static_cast<int>(f));
      Triangle lt;
      for(int i = 0; i < 3; ++i)
      {
        if(local[t[i]] == -1)
        {
          local[t[i]] = active.number_of_vertices();
          active.points.push_back(m_mesh.points[t[i]]);
          active.boundary.push_back(m_mesh.boundary[t[i]]);
        }
        lt[i] = local[t[i]];
      }
      active.faces.push_back(lt);
    }
    return active;
  }

  /// The input's conformal modulus, when `run()` is to solve it, started at once (beside
  /// the renumbering, too): of the input as it is, the same number as the linear map's.
  std::unique_ptr<Side_job> start_exact_height_solve()
  {
    if(!m_options.conformal_height)
      return nullptr;
    return std::make_unique<Side_job>(m_loop, [this] { m_exact_height = Cylindrical::conformal_height(m_input); });
  }

  /// The input's conformal modulus: that of the solve started with the method, waited for
  /// (or run here, if no thread has taken it up), which is then done with.
  double input_conformal_height()
  {
    if(!m_exact_height_solve)
      return Cylindrical::conformal_height(m_input); // a second run()
    m_exact_height_solve->join();
    m_exact_height_solve.reset();
    return m_exact_height;
  }

  /// The conformal modulus of the level of the progressive mesh with `vertices` vertices
  /// (or of the finest, if it has fewer).
  double conformal_height_of_level(int vertices) const
  {
    Progressive_mesh_replay level(m_pm);
    while(!level.done() && level.number_of_active_vertices() < vertices)
      level.apply_next_split();
    std::vector<int> local;
    return conformal_height(active_mesh(level, local));
  }

  /// The current (partial) map as arrays of its active part, checked by the public checker.
  bool verify(std::string& message) const
  {
    std::vector<int> local;
    const Tube_mesh active = active_mesh(*m_replay, local);
    Cylindrical_map map;
    map.height = m_height;
    map.u.resize(active.number_of_vertices());
    map.v.resize(active.number_of_vertices());
    for(int v = 0; v < m_mesh.number_of_vertices(); ++v)
      if(local[v] >= 0)
      {
        map.u[local[v]] = m_u[v];
        map.v[local[v]] = m_v[v];
      }
    for(std::size_t f = 0; f < m_mesh.faces.size(); ++f)
      if(m_replay->is_active_face(static_cast<int>(f)))
        for(int i = 0; i < 3; ++i)
          map.turns.push_back(m_offset[3 * f + (i + 1) % 3] - m_offset[3 * f + i]);
    const Cylindrical_map_check check = check_map(active, map, corner_opposites(active));
    if(!check.valid)
      message = check.message;
    return check.valid;
  }

  /// The map, of the input's vertices and faces.
  void write_map(Cylindrical_map& map) const
  {
    Cylindrical_map renumbered;
    renumbered.height = m_height;
    renumbered.u = m_u;
    renumbered.v = m_v;
    renumbered.turns.resize(m_offset.size());
    for(std::size_t f = 0; f < m_mesh.faces.size(); ++f)
      for(int i = 0; i < 3; ++i)
        renumbered.turns[3 * f + i] = m_offset[3 * f + (i + 1) % 3] - m_offset[3 * f + i];
    map = map_of_original(m_renumbered, renumbered);
  }

  bool report_progress(double fraction) const
  {
    return !m_options.progress || m_options.progress(fraction);
  }

  static Error_code cancelled(std::string& message)
  {
    message = "cancelled by the progress callback";
    return ERROR_CANCELLED;
  }

  // The method runs on the input renumbered (Breadth_first_order.h): on a large mesh its
  // time otherwise depends on the order of the file (the 832k-face armadillo
  // Loop-subdivided by CGAL, 2 threads, the method alone: 8.9-9.9 s in the file's order,
  // 7.8-8.5 s renumbered; the same file shuffled: 11.8 s, 8.8 s renumbered).
  const Tube_mesh& m_input;
  Progressive_options m_options;
  Parallel_loop m_loop;
  double m_exact_height = 0;                     // the input's modulus, solved beside
  std::unique_ptr<Side_job> m_exact_height_solve; // until run() takes its result
  const Renumbered_tube m_renumbered;
  const Tube_mesh& m_mesh; // m_renumbered.mesh
  Progressive_statistics m_statistics;
  double m_height = 1, m_area = 1, m_scale = 1;
  mutable int m_area_level_faces = -1; // of the level whose area m_area_of_level is
  mutable double m_area_of_level = 0;
  static constexpr std::size_t sum_block_size = 16384; // faces (or vertices) summed on one thread
  std::vector<double> m_u, m_v;
  std::vector<int> m_offset;
  Progressive_mesh m_pm;
  std::unique_ptr<Progressive_mesh_replay> m_replay;
  std::vector<Vertex_workspace> m_workspaces; // one per thread of m_loop
  std::vector<Pending_split> m_pending;       // the batch of splits under way
  Split_batcher m_batcher;                   // claims the next batch
  Star_table m_stars;                         // of the pass under way
  std::vector<double> m_decrease;             // per vertex, of the pass under way
  std::vector<char> m_revisit;                // per vertex, by the next final sweep
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PROGRESSIVE_PARAMETERIZATION_H
