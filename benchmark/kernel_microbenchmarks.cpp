// Google Benchmark microbenchmarks of the hot kernels of the progressive method, on rings
// taken from a real map (a bent tube, linear map at its conformal height):
//  - one local optimization (`Local_optimizer::optimize`) of an interior vertex from the
//    kernel centroid, and of a boundary vertex (1-D);
//  - one kernel clip and placement (`Star_kernel::place`), floating point and with the
//    exact fallback of a kernel too thin for doubles;
//  - one vertex split of the progressive mesh (`Progressive_mesh_replay::apply_next_split`
//    and the ordered 1-ring of the new vertex), replaying a 20k-face tube from its base.
//   cylindrical_kernel_microbenchmarks [--benchmark_filter=REGEX] [...Google Benchmark flags]
#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Corner_opposites.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Harmonic_cylindrical_solver.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Local_optimizer.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Progressive_mesh.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Star_kernel.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace CI = CGAL::Surface_mesh_parameterization::internal::Cylindrical;

namespace {

/// A generated tube as arrays, its first ring on the first boundary, its last on the second.
CI::Tube_mesh generated_tube(SMP::Tube_shape shape, int faces)
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  SMP::make_tube_soup(shape, faces, points, triangles);
  const std::size_t n_around = SMP::tube_resolution(shape, faces).first;
  CI::Tube_mesh mesh;
  mesh.points = points;
  for(const auto& t : triangles)
    mesh.faces.push_back({int(t[0]), int(t[1]), int(t[2])});
  mesh.boundary.assign(points.size(), CI::INTERIOR);
  for(std::size_t i = 0; i < n_around; ++i)
  {
    mesh.boundary[i] = CI::FIRST_BOUNDARY;
    mesh.boundary[points.size() - 1 - i] = CI::SECOND_BOUNDARY;
  }
  return mesh;
}

/// The map and the 1-rings of a bent tube of about 4000 faces.
struct Mapped_tube
{
  CI::Tube_mesh mesh;
  CI::Cylindrical_map map;
  std::unique_ptr<CI::Progressive_mesh> whole;
  std::unique_ptr<CI::Progressive_mesh_replay> replay;
  double scale = 1;

  Mapped_tube()
  {
    mesh = generated_tube(SMP::Tube_shape::Bent, 4000);
    const double h = CI::conformal_height(mesh);
    if(CI::harmonic_cylindrical_map(mesh, CI::corner_opposites(mesh), SMP::Cylindrical_weights::Mean_value, h, map,
                                    [](const char*) {}) != SMP::OK)
      std::abort();
    whole.reset(new CI::Progressive_mesh);
    whole->number_of_vertices = mesh.number_of_vertices();
    whole->faces = mesh.faces;
    for(int f = 0; f < mesh.number_of_faces(); ++f)
      whole->base_faces.push_back(f);
    for(int v = 0; v < mesh.number_of_vertices(); ++v)
      whole->base_vertices.push_back(v);
    replay.reset(new CI::Progressive_mesh_replay(*whole));
    scale = CI::surface_scale(CI::surface_area(mesh), h);
  }

  /// The 1-ring of `vertex` lifted next to it (unrolled, relative x), as the progressive
  /// method lifts it.
  CI::Lifted_ring ring(int vertex) const
  {
    const CI::Vertex_star star = replay->ordered_star(vertex);
    CI::Lifted_ring ring;
    ring.closed = star.closed;
    ring.centre_3 = mesh.points[vertex];
    ring.scale = scale;
    const double period = SMP::Cylinder_domain_traits::unrolled_period();
    auto lifted = [&](int f, int w) {
      const CI::Triangle& t = mesh.faces[f];
      const auto lu = CI::lifted_face_u(mesh, map, f);
      return lu[t[0] == w ? 0 : (t[1] == w ? 1 : 2)];
    };
    auto add = [&](int f, int neighbour) {
      ring.points.push_back({period * (lifted(f, neighbour) - lifted(f, vertex)), map.v[neighbour]});
      ring.points_3.push_back(mesh.points[neighbour]);
    };
    for(std::size_t k = 0; k < star.faces.size(); ++k)
      add(star.faces[k], star.neighbors[k]);
    if(!star.closed)
      add(star.faces.back(), star.neighbors.back());
    return ring;
  }

  int interior_vertex() const
  {
    for(int v = mesh.number_of_vertices() / 2; v < mesh.number_of_vertices(); ++v)
      if(mesh.boundary[v] == CI::INTERIOR)
        return v;
    return -1;
  }
  int boundary_vertex() const { return 1; }
};

const Mapped_tube& mapped_tube()
{
  static const Mapped_tube tube;
  return tube;
}

// Newton from the kernel placement of `ring` to its optimum, as a vertex split does.
void run_local_optimization(benchmark::State& state, const CI::Lifted_ring& ring, const char* empty_kernel)
{
  CI::Star_kernel kernel;
  const CI::Kernel_placement start = kernel.place(ring);
  if(!start.placed())
    return state.SkipWithError(empty_kernel);
  CI::Local_optimizer optimizer;
  int iterations = 0;
  for(auto _ : state)
  {
    const CI::Local_optimization_result r = optimizer.optimize(ring, start.point);
    benchmark::DoNotOptimize(r.point);
    iterations = r.iterations;
  }
  state.counters["degree"] = double(ring.degree());
  state.counters["newton_steps"] = iterations;
}

void BM_local_optimization_interior(benchmark::State& state)
{
  run_local_optimization(state, mapped_tube().ring(mapped_tube().interior_vertex()), "the ring's kernel is empty");
}
BENCHMARK(BM_local_optimization_interior);

void BM_local_optimization_boundary(benchmark::State& state)
{
  // the kernel placement of a boundary fan is the middle of its interval
  run_local_optimization(state, mapped_tube().ring(mapped_tube().boundary_vertex()), "the fan's kernel is empty");
}
BENCHMARK(BM_local_optimization_boundary);

void BM_kernel_clip_floating_point(benchmark::State& state)
{
  const CI::Lifted_ring ring = mapped_tube().ring(mapped_tube().interior_vertex());
  CI::Star_kernel kernel;
  for(auto _ : state)
  {
    const CI::Kernel_placement p = kernel.place(ring);
    benchmark::DoNotOptimize(p.point);
  }
  if(kernel.place(ring).status != CI::KERNEL_PLACED_FLOATING_POINT)
    state.SkipWithError("the floating-point kernel was not trusted");
  state.counters["degree"] = double(ring.degree());
}
BENCHMARK(BM_kernel_clip_floating_point);

void BM_kernel_clip_exact_fallback(benchmark::State& state)
{
  // A notch at (0, -1 + 1e-10) leaves a kernel 1e-10 high: too thin for the
  // floating-point clip, so the kernel is clipped again in exact rationals.
  CI::Lifted_ring ring;
  ring.points = {{1, -1}, {1, 1}, {0, -1 + 1e-10}, {-1, 1}, {-1, -1}};
  ring.points_3 = {{1, -1, 0}, {1, 1, 0}, {0, -1, 0}, {-1, 1, 0}, {-1, -1, 0}};
  CI::Star_kernel kernel;
  for(auto _ : state)
  {
    const CI::Kernel_placement p = kernel.place(ring);
    benchmark::DoNotOptimize(p.point);
  }
  if(kernel.place(ring).status != CI::KERNEL_PLACED_EXACT)
    state.SkipWithError("the exact fallback did not run or did not place the vertex");
}
BENCHMARK(BM_kernel_clip_exact_fallback);

void BM_vertex_split(benchmark::State& state)
{
  static const CI::Tube_mesh mesh = generated_tube(SMP::Tube_shape::Spring, 20000);
  static const CI::Progressive_mesh pm = CI::build_progressive_mesh(mesh);
  CI::Vertex_star star;
  for(auto _ : state)
  {
    CI::Progressive_mesh_replay replay(pm);
    while(!replay.done())
    {
      const CI::Vertex_split& s = replay.apply_next_split();
      replay.ordered_star(s.removed, star);
      benchmark::DoNotOptimize(star.neighbors.data());
    }
  }
  // seconds per split (the replay's construction, O(n), included)
  state.counters["per_split"] = benchmark::Counter(double(pm.splits.size()),
                                                   benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
  state.counters["splits"] = double(pm.splits.size());
}
BENCHMARK(BM_vertex_split)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
