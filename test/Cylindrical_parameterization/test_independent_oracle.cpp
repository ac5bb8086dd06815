// The maps of every method on every generated tube (and on a Polyhedron_3) judged by the
// independent oracle, which shares no code with the package's checker: every map a
// method returns as OK is a bijection by brute force, and the checker agrees. The exact
// outcome of each method is pinned, and the oracle's point location agrees with the
// face the package's geometry image samples each grid point on.
#include "independent_map_oracle.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cut_and_glue_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;

namespace {

enum class Method { Progressive, Linear_mean_value, Linear_cotangent, Cut_and_glue_mvc, Cut_and_glue_arap };
const Method all_methods[] = {Method::Progressive, Method::Linear_mean_value, Method::Linear_cotangent,
                              Method::Cut_and_glue_mvc, Method::Cut_and_glue_arap};

const char* method_name(Method m)
{
  switch(m)
  {
  case Method::Progressive: return "progressive";
  case Method::Linear_mean_value: return "linear (mean value)";
  case Method::Linear_cotangent: return "linear (cotangent)";
  case Method::Cut_and_glue_mvc: return "cut and glue (MVC)";
  case Method::Cut_and_glue_arap: return "cut and glue (ARAP)";
  }
  return "";
}

struct Method_run
{
  SMP::Error_code code = SMP::OK;
  std::string message;
  double height = 0;
};

template <class P>
Method_run finish(P& parameterizer, const Mesh& mesh, UV_map uv)
{
  Method_run r;
  r.code = parameterizer.parameterize(mesh, SMP::first_boundary_halfedge(mesh), uv);
  r.message = parameterizer.report().message;
  r.height = parameterizer.report().height;
  return r;
}

Method_run run_method(Method m, const Mesh& mesh, UV_map uv, Turns_map turns, double h)
{
  const auto np = SMP::parameters::cylinder_height(h);
  switch(m)
  {
  case Method::Progressive:
  {
    SMP::Cylindrical_parameterizer_3<Mesh, Turns_map> p(turns, np);
    return finish(p, mesh, uv);
  }
  case Method::Linear_mean_value:
  {
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> p(turns, np);
    return finish(p, mesh, uv);
  }
  case Method::Linear_cotangent:
  {
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> p(
      turns, np.cylindrical_weights(SMP::Cylindrical_weights::Cotangent));
    return finish(p, mesh, uv);
  }
  case Method::Cut_and_glue_mvc:
  {
    SMP::Cut_and_glue_cylindrical_parameterizer_3<Mesh, Turns_map> p(
      turns, SMP::Cut_and_glue_planar_method::Mean_value_coordinates, np);
    return finish(p, mesh, uv);
  }
  case Method::Cut_and_glue_arap:
  {
    SMP::Cut_and_glue_cylindrical_parameterizer_3<Mesh, Turns_map> p(turns, SMP::Cut_and_glue_planar_method::ARAP, np);
    return finish(p, mesh, uv);
  }
  }
  return Method_run();
}

} // namespace

TEST(IndependentOracle, EveryMethodOnEveryGeneratedTube)
{
  // The (tube, method) pairs that do not return OK at 1500 faces, with their code: none
  // (measured: even the cotangent weights and ARAP map every generated tube). Every other
  // pair must return OK; a pair that starts failing belongs here, with its reason.
  const std::map<std::string, SMP::Error_code> expected_failures = {};
  const double h = 3.0;
  for(SMP::Tube_shape shape : SMP::all_tube_shapes)
  {
    Mesh mesh;
    SMP::make_tube(shape, 1500, mesh);
    UV_map uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
    Turns_map turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns").first;
    for(Method m : all_methods)
    {
      const std::string what = std::string(SMP::tube_shape_name(shape)) + "/" + method_name(m);
      const Method_run r = run_method(m, mesh, uv, turns, h);
      const auto expected = expected_failures.find(what);
      if(expected != expected_failures.end())
      {
        EXPECT_EQ(r.code, expected->second) << what << ": " << r.message;
        continue;
      }
      ASSERT_EQ(r.code, SMP::OK) << what << ": " << r.message;
      ASSERT_EQ(r.height, h) << what;
      const auto bhd = SMP::first_boundary_halfedge(mesh);
      const independent_oracle::Oracle_verdict oracle = independent_oracle::check_map_independently(mesh, bhd, uv, turns, h);
      EXPECT_TRUE(oracle.valid) << what << ": " << oracle.message;
      EXPECT_TRUE(oracle.area_is_h) << what;
      EXPECT_EQ(oracle.points_tested, 3000u + 64u * 33u) << what;
      EXPECT_TRUE(SMP::check_cylindrical_parameterization(mesh, bhd, uv, turns, h).valid) << what;
    }
  }
}

TEST(IndependentOracle, LocatesGridPointsOnTheFacesOfTheGeometryImage)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Knot, 3000, mesh);
  UV_map uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  Turns_map turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns").first;
  ASSERT_EQ(run_method(Method::Progressive, mesh, uv, turns, 5.0).code, SMP::OK);
  const auto bhd = SMP::first_boundary_halfedge(mesh);
  const int nu = 129, nv = 65;
  const SMP::Cylindrical_geometry_image image = SMP::make_cylindrical_geometry_image(mesh, uv, turns, 5.0, nu, nv);
  const independent_oracle::Independent_map_oracle<Mesh, UV_map, Turns_map> oracle(mesh, bhd, uv, turns, 5.0);
  int compared = 0;
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i + 1 < nu; ++i)
    {
      const int f = oracle.face_containing(image.u_of_column(i), image.v_of_row(j));
      if(f < 0)
        continue; // on an edge: either neighbour is right
      ++compared;
      EXPECT_EQ(image.sample_faces[image.index(i, j)], f) << "sample " << i << ", " << j;
    }
  // the boundary rows lie on edges; almost every other sample is inside one face
  EXPECT_GT(compared, (nu - 1) * (nv - 2) * 9 / 10);
}

TEST(IndependentOracle, PolyhedronThroughGraphTraits)
{
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  using Vertex = boost::graph_traits<Polyhedron>::vertex_descriptor;
  using Halfedge = boost::graph_traits<Polyhedron>::halfedge_descriptor;
  Polyhedron tube;
  SMP::make_tube(SMP::Tube_shape::Spring, 2000, tube);
  std::map<Vertex, Kernel::Point_2> uv_storage;
  std::map<Halfedge, int> turns_storage;
  boost::associative_property_map<std::map<Vertex, Kernel::Point_2>> uv(uv_storage);
  boost::associative_property_map<std::map<Halfedge, int>> turns(turns_storage);
  SMP::Cylindrical_parameterizer_3<Polyhedron, decltype(turns)> parameterizer(turns, SMP::parameters::cylinder_height(6.0));
  const auto bhd = SMP::first_boundary_halfedge(tube);
  ASSERT_EQ(parameterizer.parameterize(tube, bhd, uv), SMP::OK) << parameterizer.report().message;
  const auto oracle = independent_oracle::check_map_independently(tube, bhd, uv, turns, 6.0);
  EXPECT_TRUE(oracle.valid) << oracle.message;
}
