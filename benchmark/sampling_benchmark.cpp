// Benchmark of the sampling of a map: point location (the package's uniform grid against
// CGAL's AABB tree over the same lifted triangles, seam copies included), building the
// structure, and geometry images of 257 x 257 and 1024 x 1024 samples, on a trefoil-knot
// tube of about 50,000 faces mapped by the harmonic parameterizer.
//   build/bin/cylindrical_sampling_benchmark [--benchmark_filter=...]
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_point_location.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include <benchmark/benchmark.h>

#include <iostream>
#include <memory>
#include <random>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;
using Locator = SMP::Cylindrical_point_location<Mesh>;

namespace {

struct Mapped_knot
{
  Mesh mesh;
  UV_map uv;
  Turns_map turns;
  double height = 0;
  std::unique_ptr<Locator> locator;
  std::vector<Kernel::Point_2> random_queries;

  Mapped_knot()
  {
    SMP::make_tube(SMP::Tube_shape::Knot, 50000, mesh);
    uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
    turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> parameterizer(
      turns, SMP::parameters::automatic_cylinder_height(true));
    if(parameterizer.parameterize(mesh, SMP::first_boundary_halfedge(mesh), uv) != SMP::OK)
      std::cerr << "the harmonic map failed: " << parameterizer.report().message << "\n";
    height = parameterizer.report().height;
    locator.reset(new Locator(mesh, uv, turns, height));
    std::mt19937 random(1);
    std::uniform_real_distribution<double> u(0, 1), v(0, height);
    for(int k = 0; k < 100000; ++k)
      random_queries.emplace_back(u(random), v(random));
    std::cerr << "knot tube: " << num_faces(mesh) << " faces, height " << height << ", grid "
              << locator->grid().columns() << " x " << locator->grid().rows() << ", "
              << locator->grid().number_of_entries() << " entries\n";
  }
};

const Mapped_knot& knot()
{
  static const Mapped_knot k;
  return k;
}

// CGAL's AABB tree over the lifted triangles in the plane z = 0, with a copy one turn
// over of every face that crosses the seam.
struct Lifted_AABB_tree
{
  using Triangles = std::vector<Kernel::Triangle_3>;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  Triangles triangles;
  std::vector<int> face_of;
  Tree tree;

  explicit Lifted_AABB_tree(const Locator& locator)
  {
    namespace ic = SMP::internal::Cylindrical;
    const auto& mesh = locator.tube_mesh();
    const auto& map = locator.cylindrical_map();
    for(int f = 0; f < mesh.number_of_faces(); ++f)
    {
      const auto lu = ic::lifted_face_u(mesh, map, f);
      const double low = std::min({lu[0], lu[1], lu[2]}), high = std::max({lu[0], lu[1], lu[2]});
      for(int shift = -1; shift <= 1; ++shift)
        if(shift == 0 || (shift == -1 && high > 1) || (shift == 1 && low < 0))
        {
          const auto& t = mesh.faces[f];
          triangles.emplace_back(Kernel::Point_3(lu[0] + shift, map.v[t[0]], 0),
                                 Kernel::Point_3(lu[1] + shift, map.v[t[1]], 0),
                                 Kernel::Point_3(lu[2] + shift, map.v[t[2]], 0));
          face_of.push_back(f);
        }
    }
    tree.insert(triangles.begin(), triangles.end());
    tree.build();
  }
};

void BM_grid_locate_random(benchmark::State& state)
{
  const Mapped_knot& k = knot();
  std::vector<Locator::Location> out;
  out.reserve(k.random_queries.size());
  for(auto _ : state)
  {
    out.clear();
    for(const auto& q : k.random_queries)
      out.push_back(k.locator->locate(q));
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * k.random_queries.size());
}
BENCHMARK(BM_grid_locate_random)->Unit(benchmark::kMillisecond);

void BM_grid_locate_batch_scanlines(benchmark::State& state)
{
  const Mapped_knot& k = knot();
  std::vector<Kernel::Point_2> queries;
  for(int j = 0; j < 256; ++j)
    for(int i = 0; i < 391; ++i)
      queries.emplace_back(i / 391.0, k.height * j / 255.0);
  std::vector<Locator::Location> out;
  out.reserve(queries.size());
  for(auto _ : state)
  {
    out.clear();
    k.locator->locate(queries, std::back_inserter(out));
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * queries.size());
}
BENCHMARK(BM_grid_locate_batch_scanlines)->Unit(benchmark::kMillisecond);

// The grid's density: cells per face is the first argument / 4 (the default, 1, is
// argument 4); the second is 0 for random queries, 1 for the scan lines of a 257 x 257 image.
void BM_grid_density(benchmark::State& state)
{
  const Mapped_knot& k = knot();
  const double cells_per_face = state.range(0) / 4.0;
  const SMP::internal::Cylindrical::Lifted_face_grid grid(k.locator->tube_mesh(), k.locator->cylindrical_map(),
                                                          cells_per_face);
  std::vector<Kernel::Point_2> scan;
  for(int j = 0; j < 257; ++j)
    for(int i = 0; i < 257; ++i)
      scan.emplace_back(i / 256.0, k.height * j / 256.0);
  const std::vector<Kernel::Point_2>& queries = state.range(1) == 0 ? k.random_queries : scan;
  for(auto _ : state)
  {
    int hint = -1;
    for(const auto& q : queries)
    {
      const auto l = grid.locate(q.x(), q.y(), hint);
      hint = l.face;
      benchmark::DoNotOptimize(l);
    }
  }
  state.SetItemsProcessed(state.iterations() * queries.size());
  state.counters["entries_per_face"] = double(grid.number_of_entries()) / num_faces(k.mesh);
}
BENCHMARK(BM_grid_density)
  ->ArgsProduct({{1, 2, 4, 8, 16}, {0, 1}})
  ->Unit(benchmark::kMillisecond);

void BM_aabb_tree_locate_random(benchmark::State& state)
{
  const Mapped_knot& k = knot();
  const Lifted_AABB_tree aabb(*k.locator);
  std::size_t misses = 0;
  for(auto _ : state)
    for(const auto& q : k.random_queries)
    {
      const auto hit = aabb.tree.any_intersected_primitive(Kernel::Point_3(q.x(), q.y(), 0));
      misses += hit ? 0 : 1;
      benchmark::DoNotOptimize(hit);
    }
  state.SetItemsProcessed(state.iterations() * k.random_queries.size());
  state.counters["misses"] = double(misses);
}
BENCHMARK(BM_aabb_tree_locate_random)->Unit(benchmark::kMillisecond);

// The robust form (what PMP::locate_with_AABB_tree does): the closest lifted triangle.
void BM_aabb_tree_closest_random(benchmark::State& state)
{
  const Mapped_knot& k = knot();
  Lifted_AABB_tree aabb(*k.locator);
  aabb.tree.accelerate_distance_queries();
  for(auto _ : state)
    for(const auto& q : k.random_queries)
      benchmark::DoNotOptimize(aabb.tree.closest_point_and_primitive(Kernel::Point_3(q.x(), q.y(), 0)));
  state.SetItemsProcessed(state.iterations() * k.random_queries.size());
}
BENCHMARK(BM_aabb_tree_closest_random)->Unit(benchmark::kMillisecond);

void BM_build_grid_locator(benchmark::State& state)
{
  const Mapped_knot& k = knot();
  for(auto _ : state)
  {
    Locator locator(k.mesh, k.uv, k.turns, k.height);
    benchmark::DoNotOptimize(&locator);
  }
}
BENCHMARK(BM_build_grid_locator)->Unit(benchmark::kMillisecond);

void BM_build_aabb_tree(benchmark::State& state)
{
  const Mapped_knot& k = knot();
  for(auto _ : state)
  {
    Lifted_AABB_tree aabb(*k.locator);
    benchmark::DoNotOptimize(&aabb);
  }
}
BENCHMARK(BM_build_aabb_tree)->Unit(benchmark::kMillisecond);

void BM_geometry_image(benchmark::State& state)
{
  const Mapped_knot& k = knot();
  const int n = static_cast<int>(state.range(0));
  for(auto _ : state)
    benchmark::DoNotOptimize(SMP::make_cylindrical_geometry_image(*k.locator, n, n));
  state.SetItemsProcessed(state.iterations() * n * n);
}
BENCHMARK(BM_geometry_image)->Arg(257)->Arg(1024)->Unit(benchmark::kMillisecond);

// The same into an image whose storage is reused: the sampling alone, no allocation.
void BM_geometry_image_reused(benchmark::State& state)
{
  const Mapped_knot& k = knot();
  const int n = static_cast<int>(state.range(0));
  SMP::Cylindrical_geometry_image image;
  for(auto _ : state)
  {
    SMP::make_cylindrical_geometry_image(*k.locator, n, n, image);
    benchmark::DoNotOptimize(image.positions.data());
  }
  state.SetItemsProcessed(state.iterations() * n * n);
}
BENCHMARK(BM_geometry_image_reused)->Arg(257)->Arg(1024)->Unit(benchmark::kMillisecond);

// From the user's mesh and maps to the image: the locator's construction included.
void BM_geometry_image_from_mesh(benchmark::State& state)
{
  const Mapped_knot& k = knot();
  const int n = static_cast<int>(state.range(0));
  for(auto _ : state)
    benchmark::DoNotOptimize(SMP::make_cylindrical_geometry_image(k.mesh, k.uv, k.turns, k.height, n, n));
  state.SetItemsProcessed(state.iterations() * n * n);
}
BENCHMARK(BM_geometry_image_from_mesh)->Arg(257)->Arg(1024)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
