// Tests of the sampling of a map: point location (vertices give back their positions,
// random points lie on the surface and in the located face's lifted triangle, wrapped u,
// edges and boundary rows, the outside), geometry images (sizes, the periodic column,
// boundary rows, the analytic straight cylinder, normals), remeshes (a valid tube with
// the seam joined, no flipped face on any generated tube), and the files (PFM read back
// through OpenImageIO, PNG, EXR, the iso-line texture set, the SVG, the tool's outputs).
#include "../../tools/Sampling_outputs.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_point_location.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/IO/Geometry_image_EXR.h>
#include <CGAL/Surface_mesh_parameterization/IO/Geometry_image_files.h>
#include <CGAL/Surface_mesh_parameterization/IO/Iso_line_texture.h>
#include <CGAL/Surface_mesh_parameterization/IO/Unrolled_domain_SVG.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Point_2 = Kernel::Point_2;
using Point_3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;
using Locator = SMP::Cylindrical_point_location<Mesh>;
using Traits = SMP::Cylinder_domain_traits;

namespace {

constexpr double pi = 3.14159265358979323846;

struct Mapped_tube
{
  Mesh mesh;
  UV_map uv;
  Turns_map turns;
  double height = 3.0;
  double diagonal = 1.0; // of the bounding box

  void attach_maps()
  {
    uv = mesh.add_property_map<Mesh::Vertex_index, Point_2>("v:uv").first;
    turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
    const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(mesh);
    diagonal = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                         CGAL::square(b.zmax() - b.zmin()));
  }
};

// A generated tube mapped by the harmonic parameterizer (any valid map would do).
Mapped_tube harmonic_tube(SMP::Tube_shape shape, int faces, double height = 3.0)
{
  Mapped_tube t;
  SMP::make_tube(shape, faces, t.mesh);
  t.attach_maps();
  t.height = height;
  SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> parameterizer(
    t.turns, SMP::parameters::cylinder_height(height));
  const auto bhd = SMP::first_boundary_halfedge(t.mesh);
  EXPECT_EQ(parameterizer.parameterize(t.mesh, bhd, t.uv), SMP::OK) << parameterizer.report().message;
  EXPECT_TRUE(SMP::check_cylindrical_parameterization(t.mesh, bhd, t.uv, t.turns, height).valid);
  return t;
}

// A generated tube mapped by the progressive (stretch-minimizing) parameterizer; height 0
// asks for the automatic height.
Mapped_tube progressive_tube(SMP::Tube_shape shape, int faces, double height)
{
  Mapped_tube t;
  SMP::make_tube(shape, faces, t.mesh);
  t.attach_maps();
  SMP::Cylindrical_parameterizer_3<Mesh, Turns_map> parameterizer(
    t.turns, SMP::parameters::cylinder_height(height > 0 ? height : 1.0).automatic_cylinder_height(height == 0));
  const auto bhd = SMP::first_boundary_halfedge(t.mesh);
  EXPECT_EQ(parameterizer.parameterize(t.mesh, bhd, t.uv), SMP::OK) << parameterizer.report().message;
  t.height = parameterizer.report().height;
  EXPECT_TRUE(SMP::check_cylindrical_parameterization(t.mesh, bhd, t.uv, t.turns, t.height).valid);
  return t;
}

// The straight tube of the generator with its exact map u = angle / 2 pi, v = z / R.
Mapped_tube analytic_straight_tube(double radius, double length, int n_around, int n_along)
{
  Mapped_tube t;
  SMP::make_straight_tube(t.mesh, radius, length, n_around, n_along);
  t.attach_maps();
  t.height = length / radius;
  for(auto v : vertices(t.mesh))
  {
    const Point_3& p = t.mesh.point(v);
    const double u = Traits::wrap(std::atan2(p.y(), p.x()) / (2 * pi));
    t.uv[v] = Point_2(u, t.mesh.is_border(v) ? (p.z() < 0.5 * length ? 0.0 : t.height) : p.z() / radius);
  }
  for(auto h : halfedges(t.mesh))
    t.turns[h] = Traits::shortest_turns(t.uv[source(h, t.mesh)].x(), t.uv[target(h, t.mesh)].x());
  EXPECT_TRUE(SMP::check_cylindrical_parameterization(t.mesh, SMP::first_boundary_halfedge(t.mesh), t.uv,
                                                      t.turns, t.height).valid);
  return t;
}

double distance(const Point_3& a, const Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

// The (u, v) that the location's barycentric coordinates give, u lifted along the face.
std::array<double, 2> interpolated_uv(const Mapped_tube& t, const Locator::Location& l)
{
  const auto h = halfedge(l.face, t.mesh);
  const auto a = source(h, t.mesh), b = target(h, t.mesh), c = target(next(h, t.mesh), t.mesh);
  const double ua = t.uv[a].x();
  const double ub = Traits::lift(ua, ua, t.uv[b].x(), t.turns[h]);
  const double uc = Traits::lift(ub, t.uv[b].x(), t.uv[c].x(), t.turns[next(h, t.mesh)]);
  const auto& w = l.barycentric;
  return {w[0] * ua + w[1] * ub + w[2] * uc, w[0] * t.uv[a].y() + w[1] * t.uv[b].y() + w[2] * t.uv[c].y()};
}

using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;

std::string temporary_folder(const std::string& name)
{
  const auto folder = std::filesystem::temp_directory_path() / ("cylindrical_sampling_" + name);
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder.string();
}

} // namespace

TEST(SamplingPointLocation, EveryVertexGivesBackItsPosition)
{
  for(SMP::Tube_shape shape : {SMP::Tube_shape::Straight, SMP::Tube_shape::Bent, SMP::Tube_shape::Spring,
                               SMP::Tube_shape::Knot, SMP::Tube_shape::Head, SMP::Tube_shape::Screwdriver})
  {
    const Mapped_tube t = harmonic_tube(shape, 3000);
    const Locator locator(t.mesh, t.uv, t.turns, t.height);
    double worst = 0;
    for(auto v : vertices(t.mesh))
    {
      const Locator::Location l = locator.locate(t.uv[v]);
      ASSERT_TRUE(l.found) << SMP::tube_shape_name(shape) << " vertex " << v;
      worst = std::max(worst, distance(l.point, t.mesh.point(v)));
    }
    EXPECT_LT(worst, 1e-9 * t.diagonal) << SMP::tube_shape_name(shape);
  }
}

TEST(SamplingPointLocation, RandomPointsLieOnTheSurfaceInTheirFace)
{
  for(SMP::Tube_shape shape : {SMP::Tube_shape::Knot, SMP::Tube_shape::Spring, SMP::Tube_shape::Star_pipe})
  {
    const Mapped_tube t = harmonic_tube(shape, 4000, 5.0);
    const Locator locator(t.mesh, t.uv, t.turns, t.height);
    Tree tree(faces(t.mesh).first, faces(t.mesh).second, t.mesh);
    tree.accelerate_distance_queries();
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-2.0, 3.0), v(0.0, t.height);
    std::vector<Point_2> queries;
    for(int k = 0; k < 3000; ++k)
      queries.emplace_back(u(random), v(random));
    std::vector<Locator::Location> found;
    locator.locate(queries, std::back_inserter(found));
    ASSERT_EQ(found.size(), queries.size());
    double worst = 0, worst_uv = 0;
    for(std::size_t k = 0; k < queries.size(); ++k)
    {
      ASSERT_TRUE(found[k].found);
      worst = std::max(worst, std::sqrt(tree.squared_distance(found[k].point)));
      // the barycentric coordinates in the face give back the query, up to whole turns
      const auto uv = interpolated_uv(t, found[k]);
      const double du = uv[0] - queries[k].x();
      worst_uv = std::max({worst_uv, std::abs(du - std::round(du)), std::abs(uv[1] - queries[k].y()) / t.height});
      EXPECT_GE(*std::min_element(found[k].barycentric.begin(), found[k].barycentric.end()), 0.0);
    }
    EXPECT_LT(worst, 1e-9 * t.diagonal) << SMP::tube_shape_name(shape);
    EXPECT_LT(worst_uv, 1e-12) << SMP::tube_shape_name(shape);
  }
}

TEST(SamplingPointLocation, WrappedUGivesTheSameAnswer)
{
  const Mapped_tube t = harmonic_tube(SMP::Tube_shape::Bent, 2000);
  const Locator locator(t.mesh, t.uv, t.turns, t.height);
  for(double v : {0.0, 0.4, 1.7, t.height})
  {
    const auto at_0 = locator.locate(0.0, v), at_1 = locator.locate(1.0, v);
    ASSERT_TRUE(at_0.found && at_1.found);
    EXPECT_EQ(at_0.face, at_1.face);
    EXPECT_EQ(at_0.point, at_1.point);
    const auto at_075 = locator.locate(0.75, v), at_minus = locator.locate(-0.25, v);
    EXPECT_EQ(at_075.face, at_minus.face);
    EXPECT_EQ(at_075.point, at_minus.point);
    EXPECT_EQ(locator.locate(0.5, v).point, locator.locate(7.5, v).point);
  }
}

TEST(SamplingPointLocation, EdgesVerticesAndBoundaryRowsAreFoundAndTheOutsideIsNot)
{
  const Mapped_tube t = harmonic_tube(SMP::Tube_shape::Head, 3000);
  const Locator locator(t.mesh, t.uv, t.turns, t.height);
  // midpoints of every edge, lifted along the halfedge (on the seam too)
  for(auto h : halfedges(t.mesh))
  {
    const double us = t.uv[source(h, t.mesh)].x(), ut = t.uv[target(h, t.mesh)].x();
    const double u = 0.5 * (us + Traits::lift(us, us, ut, t.turns[h]));
    const double v = 0.5 * (t.uv[source(h, t.mesh)].y() + t.uv[target(h, t.mesh)].y());
    const auto l = locator.locate(u, v);
    ASSERT_TRUE(l.found);
    const Point_3 mid = CGAL::midpoint(t.mesh.point(source(h, t.mesh)), t.mesh.point(target(h, t.mesh)));
    EXPECT_LT(distance(l.point, mid), 1e-9 * t.diagonal);
  }
  // the boundary rows at many u
  for(int k = 0; k <= 1000; ++k)
  {
    const auto bottom = locator.locate(k / 1000.0, 0.0), top = locator.locate(k / 1000.0, t.height);
    ASSERT_TRUE(bottom.found && top.found);
    for(const auto* l : {&bottom, &top})
    {
      // on a boundary edge: the coordinate of the face's off-boundary corner is 0
      const auto h = halfedge(l->face, t.mesh);
      const Mesh::Vertex_index corners[3] = {source(h, t.mesh), target(h, t.mesh), target(next(h, t.mesh), t.mesh)};
      const double row = (l == &bottom) ? 0.0 : t.height;
      for(int i = 0; i < 3; ++i)
        if(t.uv[corners[i]].y() != row)
          EXPECT_LT(l->barycentric[i], 1e-9);
    }
  }
  for(double v : {-1e-6, t.height * (1 + 1e-6), std::nan("")})
  {
    const auto l = locator.locate(0.3, v);
    EXPECT_FALSE(l.found);
    EXPECT_EQ(l.face_index, -1);
  }
}

TEST(SamplingGeometryImage, SizesPeriodicColumnAndBoundaryRows)
{
  const Mapped_tube t = harmonic_tube(SMP::Tube_shape::Spring, 3000, 4.0);
  const Locator locator(t.mesh, t.uv, t.turns, t.height);
  // boundary segments of the mesh, by the row of their vertices
  std::vector<Kernel::Segment_3> rows[2];
  for(auto h : halfedges(t.mesh))
    if(t.mesh.is_border(h))
      rows[t.uv[target(h, t.mesh)].y() == 0 ? 0 : 1].emplace_back(t.mesh.point(source(h, t.mesh)),
                                                                  t.mesh.point(target(h, t.mesh)));
  ASSERT_FALSE(rows[0].empty());
  ASSERT_FALSE(rows[1].empty());
  auto distance_to_row = [&rows](int r, const std::array<float, 3>& p) {
    double d = HUGE_VAL;
    for(const auto& s : rows[r])
      d = std::min(d, CGAL::squared_distance(Point_3(p[0], p[1], p[2]), s));
    return std::sqrt(d);
  };
  for(auto size : {std::make_pair(5, 5), std::make_pair(512, 64), std::make_pair(33, 33), std::make_pair(2, 2)})
  {
    const auto image = SMP::make_cylindrical_geometry_image(locator, size.first, size.second);
    ASSERT_EQ(image.nu, size.first);
    ASSERT_EQ(image.nv, size.second);
    ASSERT_EQ(image.positions.size(), 3u * size.first * size.second);
    ASSERT_EQ(image.sample_faces.size(), std::size_t(size.first) * size.second);
    for(int j = 0; j < image.nv; ++j)
      EXPECT_EQ(image.position(image.nu - 1, j), image.position(0, j)) << "row " << j;
    for(int i = 0; i < image.nu; ++i)
    {
      EXPECT_LT(distance_to_row(0, image.position(i, 0)), 1e-6 * t.diagonal);
      EXPECT_LT(distance_to_row(1, image.position(i, image.nv - 1)), 1e-6 * t.diagonal);
    }
    for(int f : image.sample_faces)
      EXPECT_GE(f, 0);
    // the image is the point location at the grid's (u, v)
    const auto l = locator.locate(image.u_of_column(image.nu / 2), image.v_of_row(image.nv / 2));
    const auto p = image.position(image.nu / 2, image.nv / 2);
    EXPECT_LT(distance(l.point, Point_3(p[0], p[1], p[2])), 1e-6 * t.diagonal);
  }
}

TEST(SamplingGeometryImage, StraightCylinderRemeshIsAnalytic)
{
  const double radius = 2, length = 6;
  const Mapped_tube t = analytic_straight_tube(radius, length, 128, 80);
  const Locator locator(t.mesh, t.uv, t.turns, t.height);
  for(auto size : {std::make_pair(65, 33), std::make_pair(257, 257), std::make_pair(5, 5)})
  {
    const auto image = SMP::make_cylindrical_geometry_image(locator, size.first, size.second);
    Mesh remesh;
    SMP::geometry_image_to_mesh(image, remesh);
    const int ring = image.nu - 1;
    ASSERT_EQ(num_vertices(remesh), std::size_t(ring) * image.nv);
    ASSERT_EQ(num_faces(remesh), 2u * ring * (image.nv - 1));
    ASSERT_TRUE(CGAL::is_valid_polygon_mesh(remesh));
    // a tube: V - E + F = 0, two boundaries of `ring` edges, no duplicated seam vertex
    EXPECT_EQ(long(num_vertices(remesh)) - long(num_edges(remesh)) + long(num_faces(remesh)), 0);
    std::size_t border = 0;
    for(auto h : halfedges(remesh))
      border += remesh.is_border(h) ? 1 : 0;
    EXPECT_EQ(border, 2u * ring);
    // the analytic positions: vertex i + ring j at angle 2 pi i/(nu-1) (plus the map's
    // rotation, 0 here), height R v_j; the sampled faces are chords of the circle
    const double chord = radius * (1 - std::cos(pi / 128)) + 1e-5;
    double worst = 0;
    for(auto v : vertices(remesh))
    {
      const int i = int(std::size_t(v) % ring), j = int(std::size_t(v) / ring);
      const double angle = 2 * pi * image.u_of_column(i);
      const Point_3 expected(radius * std::cos(angle), radius * std::sin(angle), radius * image.v_of_row(j));
      worst = std::max(worst, distance(remesh.point(v), expected));
      EXPECT_NEAR(remesh.point(v).z(), radius * image.v_of_row(j), 1e-5);
    }
    EXPECT_LT(worst, chord) << size.first << "x" << size.second;
    EXPECT_EQ(SMP::count_flipped_remesh_triangles(locator, image), 0u);
    // the check sees flips: the image mirrored in u folds every triangle against the surface
    SMP::Cylindrical_geometry_image mirrored = image;
    for(int j = 0; j < image.nv; ++j)
      for(int i = 0; i < image.nu; ++i)
      {
        mirrored.sample_faces[image.index(i, j)] = image.sample_faces[image.index(image.nu - 1 - i, j)];
        for(int c = 0; c < 3; ++c)
          mirrored.positions[3 * image.index(i, j) + c] = image.position(image.nu - 1 - i, j)[c];
      }
    EXPECT_EQ(SMP::count_flipped_remesh_triangles(locator, mirrored), num_faces(remesh));
    // normals: radial, outward
    const std::vector<float> normals = SMP::geometry_image_normals(image);
    if(image.nu >= 33)
      for(int j = 0; j < image.nv; ++j)
        for(int i = 0; i < image.nu; ++i)
        {
          const auto p = image.position(i, j);
          const std::size_t k = 3 * image.index(i, j);
          const double r = std::hypot(p[0], p[1]);
          EXPECT_GT((normals[k] * p[0] + normals[k + 1] * p[1]) / r, 0.999);
        }
  }
}

// Flipped: a remesh triangle whose normal does not agree with the input face under each
// of its samples (count_flipped_remesh_triangles). The maps are the progressive one at the
// automatic height and the harmonic one at h = 3. (A map far from its natural height is
// very anisotropic, and a uniform grid of it can make slivers that fold across creases:
// the progressive map of the spring at h = 3, a 25th of its natural height, folds 55
// of the 65,536 quads of a 257 x 257 image whichever diagonal is chosen.)
TEST(SamplingGeometryImage, RemeshHasNoFlippedFacesOnEveryGeneratedTube)
{
  for(SMP::Tube_shape shape : SMP::all_tube_shapes)
    for(bool progressive : {true, false})
    {
      const Mapped_tube t = progressive ? progressive_tube(shape, 3000, 0.0) : harmonic_tube(shape, 3000);
      const std::string what = std::string(SMP::tube_shape_name(shape)) + (progressive ? " progressive" : " harmonic");
      const Locator locator(t.mesh, t.uv, t.turns, t.height);
      for(auto size : {std::make_pair(64, 64), std::make_pair(128, 128), std::make_pair(257, 257), std::make_pair(512, 64)})
      {
        const auto image = SMP::make_cylindrical_geometry_image(locator, size.first, size.second);
        EXPECT_EQ(SMP::count_flipped_remesh_triangles(locator, image), 0u)
          << what << " " << size.first << "x" << size.second;
      }
    }
}

TEST(SamplingFiles, PfmExrAndPngReadBackThroughOpenImageIO)
{
  const Mapped_tube t = harmonic_tube(SMP::Tube_shape::Knot, 3000);
  const Locator locator(t.mesh, t.uv, t.turns, t.height);
  const auto image = SMP::make_cylindrical_geometry_image(locator, 40, 24);
  const std::string folder = temporary_folder("files");
  auto write = [&](const std::string& name, auto&& writer) {
    SMP::IO::Atomic_output_file file(folder + "/" + name, std::ios::out | std::ios::binary);
    ASSERT_TRUE(file.is_open());
    ASSERT_TRUE(writer(file.stream()));
    ASSERT_TRUE(file.commit());
  };
  write("gim.pfm", [&](std::ostream& os) { return SMP::IO::write_geometry_image_PFM(os, image); });
  write("gim.exr", [&](std::ostream& os) { return SMP::IO::write_geometry_image_EXR(os, image); });
  write("gim_normals.png", [&](std::ostream& os) {
    return SMP::IO::write_normal_map_PNG(os, image, SMP::geometry_image_normals(image));
  });
  write("gim_positions.png", [&](std::ostream& os) { return SMP::IO::write_geometry_image_PNG(os, image); });

  // OpenImageIO shows the PFM top row first; its bottom row (the first stored) is v = 0
  for(const char* name : {"gim.pfm", "gim.exr"})
  {
    auto in = OIIO::ImageInput::open(folder + "/" + name);
    ASSERT_TRUE(in) << name << ": " << OIIO::geterror();
    ASSERT_EQ(in->spec().width, image.nu);
    ASSERT_EQ(in->spec().height, image.nv);
    ASSERT_EQ(in->spec().nchannels, 3);
    std::vector<float> pixels(3 * image.nu * image.nv);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, pixels.data()));
    for(int j = 0; j < image.nv; ++j)
      for(int i = 0; i < image.nu; ++i)
        for(int c = 0; c < 3; ++c)
          ASSERT_EQ(pixels[3 * (i + image.nu * (image.nv - 1 - j)) + c], image.position(i, j)[c])
            << name << " sample " << i << ", " << j;
  }
  // the PFM header as the issue states it: colour, width Nu, height Nv, little-endian
  std::ifstream pfm(folder + "/gim.pfm", std::ios::binary);
  std::string magic, scale;
  int width = 0, height = 0;
  pfm >> magic >> width >> height >> scale;
  EXPECT_EQ(magic, "PF");
  EXPECT_EQ(width, 40);
  EXPECT_EQ(height, 24);
  EXPECT_EQ(scale, "-1.0");

  const std::vector<float> normals = SMP::geometry_image_normals(image);
  for(const char* name : {"gim_normals.png", "gim_positions.png"})
  {
    auto in = OIIO::ImageInput::open(folder + "/" + name);
    ASSERT_TRUE(in) << name;
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
    ASSERT_EQ(in->spec().width, image.nu);
    ASSERT_EQ(in->spec().height, image.nv);
    std::vector<unsigned char> rgb(3 * image.nu * image.nv);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data()));
    if(std::string(name) == "gim_normals.png")
      for(int c = 0; c < 3; ++c) // sample (3, 0) is on the bottom row of the picture
        EXPECT_NEAR(rgb[3 * (3 + image.nu * (image.nv - 1)) + c] / 255.0, 0.5 * (normals[3 * image.index(3, 0) + c] + 1), 0.003);
  }
  std::filesystem::remove_all(folder);
}

TEST(SamplingFiles, IsoLineTextureSetAndUnrolledSvg)
{
  const Mapped_tube t = harmonic_tube(SMP::Tube_shape::Spring, 2000, 2 * pi);
  SMP::IO::Iso_line_texture_parameters drawing;
  drawing.width = 512;
  drawing.u_lines = 8;
  const SMP::IO::Iso_line_texture texture = SMP::IO::make_iso_line_texture(t.height, drawing);
  EXPECT_EQ(texture.height, 512); // square cells: h = 2 pi
  EXPECT_EQ(texture.v_lines, 8);
  auto pixel = [&texture](int x, int y) {
    const unsigned char* p = &texture.rgb[3 * (x + texture.width * y)];
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  // a u line at u = 0 (both edges: periodic), a v line at u = 1/16 on the boundary rows,
  // background in the middle of a cell
  EXPECT_EQ(pixel(0, 100), pixel(texture.width - 1, 100));
  EXPECT_EQ(pixel(0, 100), (std::array<int, 3>{drawing.u_colour[0], drawing.u_colour[1], drawing.u_colour[2]}));
  EXPECT_EQ(pixel(32, 0), (std::array<int, 3>{drawing.v_colour[0], drawing.v_colour[1], drawing.v_colour[2]}));
  EXPECT_EQ(pixel(32, texture.height - 1), pixel(32, 0));
  EXPECT_EQ(pixel(32, 32), (std::array<int, 3>{drawing.background[0], drawing.background[1], drawing.background[2]}));

  std::ostringstream obj, mtl, svg;
  ASSERT_TRUE(SMP::IO::write_textured_cylindrical_OBJ(obj, t.mesh, t.uv, t.turns, t.height, "spring.mtl"));
  ASSERT_TRUE(SMP::IO::write_iso_line_MTL(mtl, "cylindrical_isolines", "spring_isolines.png"));
  EXPECT_NE(mtl.str().find("map_Kd spring_isolines.png"), std::string::npos);
  std::istringstream lines(obj.str());
  std::string line;
  std::size_t vt = 0, f = 0;
  bool mtllib = false, usemtl = false;
  while(std::getline(lines, line))
  {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if(key == "vt")
    {
      double s, tt;
      words >> s >> tt;
      EXPECT_GE(tt, 0.0);
      EXPECT_LE(tt, 1.0);
      EXPECT_GT(s, -1.0);
      EXPECT_LT(s, 2.0);
      ++vt;
    }
    f += key == "f";
    mtllib = mtllib || line == "mtllib spring.mtl";
    usemtl = usemtl || line == "usemtl cylindrical_isolines";
  }
  EXPECT_EQ(vt, 3 * num_faces(t.mesh));
  EXPECT_EQ(f, num_faces(t.mesh));
  EXPECT_TRUE(mtllib && usemtl);

  ASSERT_TRUE(SMP::IO::write_unrolled_domain_SVG(svg, t.mesh, t.uv, t.turns, t.height));
  const std::string s = svg.str();
  std::size_t polygons = 0;
  for(std::size_t at = s.find("<polygon"); at != std::string::npos; at = s.find("<polygon", at + 1))
    ++polygons;
  EXPECT_GT(polygons, num_faces(t.mesh)); // every face, and the seam's faces twice
  EXPECT_LT(polygons, 2 * num_faces(t.mesh));
  EXPECT_EQ(s.rfind("</svg>"), s.size() - 7);
}

TEST(SamplingFiles, ToolOutputsAreCheckedFirstAndWrittenWhole)
{
  const std::string folder = temporary_folder("tool");
  Command_line_options o;
  o.output = folder + "/knot_cyl.obj";
  o.geometry_image = "33x17";
  EXPECT_NE(prepare_sampling_outputs(o), ""); // nothing to write it to
  o.geometry_image_output = folder + "/knot_gim";
  EXPECT_EQ(prepare_sampling_outputs(o), "");
  for(const char* bad : {"33", "x17", "33x", "1x5", "33x17x2", "-4x8", "a x b"})
  {
    o.geometry_image = bad;
    EXPECT_NE(prepare_sampling_outputs(o), "") << bad;
  }
  o.geometry_image = "3x8";
  o.remesh = folder + "/knot_remesh.off";
  EXPECT_NE(prepare_sampling_outputs(o), "") << "3 columns give a ring of 2 vertices";
  o.geometry_image = "33x17";
  o.remesh = folder + "/knot_remesh.xyz";
  EXPECT_NE(prepare_sampling_outputs(o), "");
  o.remesh = folder + "/no/such/folder/remesh.off";
  EXPECT_NE(prepare_sampling_outputs(o), "");
  o.remesh = folder + "/knot_remesh.off";
  o.texture = true;
  ASSERT_EQ(prepare_sampling_outputs(o), "");
  EXPECT_TRUE(std::filesystem::is_empty(folder)) << "the checks leave no file behind";

  const Mapped_tube t = harmonic_tube(SMP::Tube_shape::Knot, 2000);
  ASSERT_EQ(write_sampling_outputs(o, t.mesh, t.uv, t.turns, t.height), "");
  for(const char* name : {"knot_gim.pfm", "knot_gim_normals.png", "knot_gim_positions.png", "knot_remesh.off",
                          "knot_cyl_textured.obj", "knot_cyl.mtl", "knot_cyl_isolines.png"})
    EXPECT_TRUE(std::filesystem::exists(folder + "/" + name)) << name;
  std::size_t files = 0;
  for(const auto& entry : std::filesystem::directory_iterator(folder))
    files += entry.path().extension() == ".partial" ? 100 : 1;
  EXPECT_EQ(files, 7u);
  Mesh remesh;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(folder + "/knot_remesh.off", remesh));
  EXPECT_EQ(num_vertices(remesh), 32u * 17u);
  EXPECT_EQ(num_faces(remesh), 2u * 32u * 16u);
  std::filesystem::remove_all(folder);
}
