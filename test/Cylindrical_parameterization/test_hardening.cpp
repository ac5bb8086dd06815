// Hardening tests: the bad inputs of the issue that the other test files do not already
// cover (each with its specific error and no output written), cancellation at any
// point, and numerical robustness (far from the origin, tiny and huge scales, triangles
// with angles below 0.01 degree) for both methods, every result through the checker.
//
// Already covered elsewhere, not repeated here: the broken soups through the API and
// from a file (test_tubular_mesh_check.cpp), the disk, torus, non-manifold edge and three
// boundaries through the tool, empty / garbage / truncated / missing files and
// unwritable OBJ and JSON paths through the tool (test_command_line.cpp), cancellation
// at the third progress call (test_cylindrical_parameterizer.cpp).
#include "broken_inputs.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace TS = CGAL::Surface_mesh_parameterization::test_surfaces;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;

// Files of the running test: CTest runs tests in parallel in one folder.
inline std::string test_file(const std::string& suffix)
{
  return std::string("hardening_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + suffix;
}

namespace {

constexpr double pi = 3.14159265358979323846;

// --- files and the tool ---

int run_tool(const std::string& arguments)
{
  const std::string command =
    std::string(CYLINDRICAL_TOOL_PATH) + " " + arguments + " --quiet 2> " + test_file("stderr.txt");
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool exists(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0;
}

std::string read_text(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// The straight tube of broken_inputs.h (16 around, 12 along, radius 1, length 4).
TS::Polygon_soup small_tube() { return TS::detail::straight_tube(); }

/// The tube with one face repeated: in the same orientation, or reversed.
TS::Polygon_soup tube_with_duplicate_face(bool reversed)
{
  TS::Polygon_soup soup = small_tube();
  std::vector<std::size_t> f = soup.polygons[40];
  if(reversed)
    std::swap(f[1], f[2]);
  soup.polygons.push_back(f);
  return soup;
}

/// The tube with one face turned over: its three edges disagree with their neighbours.
TS::Polygon_soup tube_with_flipped_face()
{
  TS::Polygon_soup soup = small_tube();
  std::swap(soup.polygons[40][1], soup.polygons[40][2]);
  return soup;
}

/// The tube plus a point no face uses.
TS::Polygon_soup tube_with_isolated_vertex()
{
  TS::Polygon_soup soup = small_tube();
  soup.points.push_back({0, 0, 2});
  return soup;
}

/// The tube with a face naming one vertex twice.
TS::Polygon_soup tube_with_repeated_vertex_face()
{
  TS::Polygon_soup soup = small_tube();
  soup.polygons[40][2] = soup.polygons[40][1];
  return soup;
}

/// A Moebius strip of 24 quads split in two: one boundary, not orientable.
TS::Polygon_soup moebius_strip()
{
  TS::Polygon_soup soup;
  const int n = 24;
  for(int i = 0; i < n; ++i)
  {
    const double theta = 2 * pi * i / n;
    const double radial[3] = {std::cos(theta), std::sin(theta), 0};
    for(double w : {0.3, -0.3})
      soup.points.push_back({radial[0] * (1 + w * std::cos(theta / 2)),
                             radial[1] * (1 + w * std::cos(theta / 2)), w * std::sin(theta / 2)});
  }
  auto a = [](int i) { return std::size_t(2 * i); };
  auto b = [](int i) { return std::size_t(2 * i + 1); };
  for(int i = 0; i < n; ++i)
  {
    // After a full turn the strip comes back upside down: a(n) is b(0) and b(n) is a(0).
    const std::size_t an = (i + 1 < n) ? a(i + 1) : b(0), bn = (i + 1 < n) ? b(i + 1) : a(0);
    soup.polygons.push_back({a(i), b(i), bn});
    soup.polygons.push_back({a(i), bn, an});
  }
  return soup;
}

/// The soup through the API, as the tool reads it: the polygon soup check, then the mesh check.
SMP::Tube_check_result api_verdict(const TS::Polygon_soup& soup)
{
  SMP::Tube_check_result r = SMP::check_tubular_polygon_soup(soup.points, soup.polygons);
  if(!r.is_valid())
    return r;
  std::vector<Kernel::Point_3> points;
  for(const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.polygons, mesh);
  return SMP::check_tubular_mesh(mesh);
}

SMP::Tube_check_result file_verdict(const std::string& path)
{
  Mesh mesh;
  const SMP::IO::Tubular_mesh_reading reading = SMP::IO::read_tubular_mesh(path, mesh);
  if(!reading.check.is_valid())
    EXPECT_EQ(num_vertices(mesh), 0u) << path << ": a rejected file must leave the mesh empty";
  return reading.check;
}

/// Runs the tool on `input`; expects exit status 1, neither the OBJ nor the JSON (nor
/// their temporary files) written, and `expected` in the message.
void expect_rejected_by_tool(const std::string& input, const std::string& expected)
{
  for(const std::string& f : {test_file("out.obj"), test_file("out.json")})
    std::remove(f.c_str());
  EXPECT_EQ(run_tool(input + " -o " + test_file("out.obj") + " --stats-json " + test_file("out.json")), 1) << input;
  for(const std::string& f : {test_file("out.obj"), test_file("out.json"), test_file("out.obj.partial"),
                              test_file("out.json.partial")})
    EXPECT_FALSE(exists(f)) << input << " left " << f;
  const std::string message = read_text(test_file("stderr.txt"));
  EXPECT_NE(message.find(expected), std::string::npos)
    << input << ": the message '" << message << "' does not say '" << expected << "'";
}

// --- maps ---

struct Mapped
{
  SMP::Error_code code = SMP::OK;
  std::string message;
  double height = 0;
  UV_map uv;
  Turns_map turns;
};

const Kernel::Point_2 untouched_uv(-7, -7);
constexpr int untouched_turns = 77;

/// Maps `mesh` with `Method` (a parameterizer class taking a turns map first); the maps
/// are attached to the mesh, initialized to values no run writes.
template <class Method, class NamedParameters>
Mapped map_with(Mesh& mesh, const NamedParameters& np)
{
  Mapped m;
  m.uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:hardening_uv").first;
  m.turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:hardening_turns").first;
  for(auto v : vertices(mesh))
    m.uv[v] = untouched_uv;
  for(auto h : halfedges(mesh))
    m.turns[h] = untouched_turns;
  Method parameterizer(m.turns, np);
  m.code = SMP::parameterize(mesh, parameterizer, SMP::first_boundary_halfedge(mesh), m.uv);
  m.message = parameterizer.report().message;
  m.height = parameterizer.report().height;
  return m;
}

using Progressive = SMP::Cylindrical_parameterizer_3<Mesh, Turns_map>;
using Harmonic = SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map>;

bool maps_untouched(const Mesh& mesh, const Mapped& m)
{
  for(auto v : vertices(mesh))
    if(m.uv[v] != untouched_uv)
      return false;
  for(auto h : halfedges(mesh))
    if(m.turns[h] != untouched_turns)
      return false;
  return true;
}

void expect_valid_map(const Mesh& mesh, const Mapped& m, const std::string& what)
{
  ASSERT_EQ(m.code, SMP::OK) << what << ": " << m.message;
  const SMP::Cylindrical_map_check check =
    SMP::check_cylindrical_parameterization(mesh, SMP::first_boundary_halfedge(mesh), m.uv, m.turns, m.height);
  EXPECT_TRUE(check.valid) << what << ": " << check.message;
  const auto d = SMP::measure_cylindrical_distortion(mesh, m.uv, m.turns, m.height);
  EXPECT_EQ(d.flipped_faces, 0u) << what;
  EXPECT_TRUE(std::isfinite(d.symmetric_stretch)) << what;
}

/// The smallest angle of any face of `mesh`, in degrees (atan2 of cross and dot: accurate
/// for angles near 0 and 180 degrees).
double smallest_angle_degrees(const Mesh& mesh)
{
  double smallest = 180;
  for(auto f : faces(mesh))
  {
    std::vector<Kernel::Point_3> p;
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
      p.push_back(mesh.point(v));
    for(int i = 0; i < 3; ++i)
    {
      const Kernel::Vector_3 a = p[(i + 1) % 3] - p[i], b = p[(i + 2) % 3] - p[i];
      const double angle = std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b);
      smallest = std::min(smallest, angle * 180 / pi);
    }
  }
  return smallest;
}

} // namespace

// ---------------------------------------------------------------------------------------
// Bad files: each with its specific error, through the reader and through the tool.
// ---------------------------------------------------------------------------------------

TEST(Hardening, EmptyTruncatedAndWrongFormatFilesGetSpecificErrors)
{
  struct File_case
  {
    const char* path;
    std::string content;
    const char* expected; // in the reader's message and the tool's
  };
  const File_case cases[] = {
    {"hardening_empty.off", "", "is empty"},
    {"hardening_header_only.off", "OFF\n", "not a valid OFF file"},
    {"hardening_truncated_points.off", "OFF\n100 50 0\n0 0 0\n1 0 0\n", "truncated or corrupt OFF file"},
    {"hardening_truncated_points_2.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n", "not a valid OFF file"},
    {"hardening_truncated_faces.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2", "not a valid OFF file"},
    {"hardening_garbage.off", "this is not a mesh\n", "not a valid OFF file"},
    {"hardening_n_dimensional.off", "nOFF\n3\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "is not supported"},
    {"hardening_binary_garbage.ply", std::string("\x01\x02\x03\xff\xfe", 5), "not a valid PLY file"},
    // CGAL's ASCII STL reader stops at the broken facet and returns what it has read
    {"hardening_truncated.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "no faces"},
    {"hardening_no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces"},
    {"hardening_no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "not a valid OBJ file"},
    {"hardening_ply_property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n",
     "not a valid PLY file"},
    {"hardening_ply_integer_coordinate.ply",
     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty uint z\n"
     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
     "cannot be of type uint"},
    {"hardening_ply_huge_list.ply",
     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
     "element face 1\nproperty list uint int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n",
     "truncated or corrupt PLY file"},
    {"hardening_unknown.xyz", "0 0 0\n1 0 0\n", "format"},
    {"hardening_no_extension", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "format"},
    // a header announcing far more than the file holds: refused before any allocation
    {"hardening_huge_header.off", "OFF\n2000000000 2000000000 0\n0 0 0\n", "truncated or corrupt"},
    {"hardening_huge_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1500000000 0 1 2\n", "announces 1500000000 vertices"},
    {"hardening_negative_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n", "announces -1 vertices"},
    {"hardening_negative_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "refers to vertex -1"},
    {"hardening_binary_off_huge_counts.off", std::string("OFF BINARY\n\x7f\xff\xff\xff\x7f\xff\xff\xff\0\0\0\0", 23), "truncated or corrupt OFF file"},
    {"hardening_index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "not a valid OFF file"},
  };
  for(const File_case& c : cases)
  {
    write_text(c.path, c.content);
    const SMP::Tube_check_result r = file_verdict(c.path);
    EXPECT_FALSE(r.is_valid()) << c.path;
    EXPECT_EQ(r.code, SMP::ERROR_EMPTY_MESH) << c.path << ": " << r.message;
    EXPECT_NE(r.message.find(c.expected), std::string::npos) << c.path << ": " << r.message;
    expect_rejected_by_tool(c.path, c.expected);
    std::remove(c.path);
  }
}

TEST(Hardening, InfiniteAndNanCoordinates)
{
  for(double bad : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::quiet_NaN()})
  {
    TS::Polygon_soup soup = small_tube();
    soup.points[37][1] = bad;
    // through the API: the soup check and the mesh check
    const SMP::Tube_check_result r = api_verdict(soup);
    EXPECT_EQ(r.code, SMP::ERROR_DEGENERATE_INPUT) << bad;
    EXPECT_EQ(r.defect, SMP::Tube_defect::Non_finite_point) << bad;
    Mesh mesh;
    SMP::make_straight_tube(mesh, 1, 4, 16, 12);
    mesh.point(*std::next(vertices(mesh).begin(), 37)) = Kernel::Point_3(0, bad, 1);
    EXPECT_EQ(SMP::check_tubular_mesh(mesh).defect, SMP::Tube_defect::Non_finite_point);
    // both parameterizers refuse it and write nothing
    for(int method = 0; method < 2; ++method)
    {
      const Mapped m = method == 0 ? map_with<Progressive>(mesh, SMP::parameters::cylinder_height(4.0))
                                   : map_with<Harmonic>(mesh, SMP::parameters::cylinder_height(4.0));
      EXPECT_EQ(m.code, SMP::ERROR_DEGENERATE_INPUT) << m.message;
      EXPECT_NE(m.message.find("NaN or infinite"), std::string::npos) << m.message;
      EXPECT_TRUE(maps_untouched(mesh, m));
    }
    // a binary STL stores the float as it is: read, then reported as non-finite
    TS::write_soup_binary_stl("hardening_nonfinite.stl", soup, "binary STL written by test_hardening");
    const SMP::Tube_check_result from_stl = file_verdict("hardening_nonfinite.stl");
    EXPECT_EQ(from_stl.defect, SMP::Tube_defect::Non_finite_point) << from_stl.message;
    expect_rejected_by_tool("hardening_nonfinite.stl", "NaN or infinite");
    std::remove("hardening_nonfinite.stl");
    // a text file spells it "inf" or "nan": the reader says so
    TS::write_soup_off("hardening_nonfinite.off", soup);
    const SMP::Tube_check_result from_off = file_verdict("hardening_nonfinite.off");
    EXPECT_EQ(from_off.code, SMP::ERROR_DEGENERATE_INPUT) << from_off.message;
    EXPECT_EQ(from_off.defect, SMP::Tube_defect::Non_finite_point) << from_off.message;
    expect_rejected_by_tool("hardening_nonfinite.off", "NaN or infinite");
    std::remove("hardening_nonfinite.off");
  }
}

TEST(Hardening, EveryBrokenTubeIsRejectedByTheToolWithItsMessage)
{
  struct Case
  {
    const char* name;
    TS::Polygon_soup soup;
    SMP::Tube_defect defect;
    SMP::Error_code code;
  };
  const Case cases[] = {
    {"duplicate_face", tube_with_duplicate_face(false), SMP::Tube_defect::Duplicate_face, SMP::ERROR_NOT_A_TUBE},
    {"duplicate_face_reversed", tube_with_duplicate_face(true), SMP::Tube_defect::Duplicate_face, SMP::ERROR_NOT_A_TUBE},
    {"zero_area_face", TS::make_broken_degenerate_face(), SMP::Tube_defect::Degenerate_face, SMP::ERROR_DEGENERATE_INPUT},
    {"nonmanifold_vertex", TS::make_broken_nonmanifold_vertex(), SMP::Tube_defect::Non_manifold_vertex,
     SMP::ERROR_NOT_A_TUBE},
    {"nonmanifold_edge", TS::make_broken_nonmanifold_edge(), SMP::Tube_defect::Non_manifold_edge, SMP::ERROR_NOT_A_TUBE},
    {"flipped_face", tube_with_flipped_face(), SMP::Tube_defect::Inconsistent_orientation, SMP::ERROR_NOT_A_TUBE},
    {"moebius", moebius_strip(), SMP::Tube_defect::Inconsistent_orientation, SMP::ERROR_NOT_A_TUBE},
    {"isolated_vertex", tube_with_isolated_vertex(), SMP::Tube_defect::Isolated_vertex, SMP::ERROR_NOT_A_TUBE},
    {"repeated_vertex", tube_with_repeated_vertex_face(), SMP::Tube_defect::Invalid_face, SMP::ERROR_DEGENERATE_INPUT},
    {"quad", TS::make_broken_quad_face(), SMP::Tube_defect::Not_triangle_mesh, SMP::ERROR_NON_TRIANGULAR_MESH},
    // wrong topology, every kind: 0, 1 and 3 boundaries, handles, components
    {"sphere", TS::make_broken_sphere(), SMP::Tube_defect::Wrong_boundary_count, SMP::ERROR_NOT_A_TUBE},
    {"disk", TS::make_broken_disk(), SMP::Tube_defect::Wrong_boundary_count, SMP::ERROR_NOT_A_TUBE},
    {"torus", TS::make_broken_torus(), SMP::Tube_defect::Wrong_boundary_count, SMP::ERROR_NOT_A_TUBE},
    {"three_boundaries", TS::make_broken_three_boundaries(), SMP::Tube_defect::Wrong_boundary_count,
     SMP::ERROR_NOT_A_TUBE},
    {"genus_one", TS::make_broken_genus_one(), SMP::Tube_defect::Not_genus_zero, SMP::ERROR_NOT_A_TUBE},
    {"two_components", TS::make_broken_two_components(), SMP::Tube_defect::Multiple_components, SMP::ERROR_NOT_A_TUBE},
  };
  for(const Case& c : cases)
  {
    const SMP::Tube_check_result api = api_verdict(c.soup);
    EXPECT_EQ(api.defect, c.defect) << c.name << ": " << api.message;
    EXPECT_EQ(api.code, c.code) << c.name << ": " << api.message;
    const std::string path = std::string("hardening_") + c.name + ".off";
    ASSERT_TRUE(TS::write_soup_off(path, c.soup));
    const SMP::Tube_check_result from_file = file_verdict(path);
    EXPECT_EQ(from_file.defect, c.defect) << c.name << " from a file: " << from_file.message;
    EXPECT_EQ(from_file.code, c.code) << c.name;
    // the tool prints the code's message and the check's, and writes nothing
    expect_rejected_by_tool(path, std::string(SMP::cylindrical_error_message(api.code)) + ": " + api.message);
    std::remove(path.c_str());
  }
}

TEST(Hardening, OutOfRangeIndexInAnObjFile)
{
  // CGAL's OBJ reader refuses an index past the vertices, as the OFF readers do (a case
  // above): the file is unreadable, not a soup with a bad face.
  write_text("hardening_bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 9\n");
  const SMP::Tube_check_result r = file_verdict("hardening_bad_index.obj");
  EXPECT_FALSE(r.is_valid());
  EXPECT_EQ(r.defect, SMP::Tube_defect::Empty_mesh) << r.message;
  EXPECT_EQ(r.code, SMP::ERROR_EMPTY_MESH) << r.message;
  EXPECT_NE(r.message.find("not a valid OBJ file"), std::string::npos) << r.message;
  expect_rejected_by_tool("hardening_bad_index.obj", r.message);
  std::remove("hardening_bad_index.obj");
}

TEST(Hardening, BoundaryOfTwoVerticesThroughTheParameterizers)
{
  // Not expressible in an index-based file (the two edges would be glued): the API only.
  for(int method = 0; method < 2; ++method)
  {
    Mesh mesh;
    TS::make_broken_two_vertex_boundary(mesh);
    const Mapped m = method == 0 ? map_with<Progressive>(mesh, SMP::parameters::cylinder_height(4.0))
                                 : map_with<Harmonic>(mesh, SMP::parameters::automatic_cylinder_height(true));
    EXPECT_EQ(m.code, SMP::ERROR_BORDER_TOO_SHORT) << m.message;
    EXPECT_NE(m.message.find("has 2 vertices"), std::string::npos) << m.message;
    EXPECT_TRUE(maps_untouched(mesh, m));
  }
}

TEST(Hardening, NonManifoldVertexInAMeshThroughTheParameterizers)
{
  // A halfedge mesh holds a vertex with two open fans: the straight tube with its end
  // ring's first vertex replaced by the start ring's, so both boundaries pass through it.
  TS::Polygon_soup soup = small_tube();
  const std::size_t pinched = 16 * 12; // vertex (0, 12)
  for(auto& f : soup.polygons)
    for(std::size_t& i : f)
      if(i == pinched)
        i = 0;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for(const auto& p : soup.points)
    v.push_back(mesh.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  for(const auto& f : soup.polygons)
    ASSERT_NE(CGAL::Euler::add_face(std::vector<Mesh::Vertex_index>{v[f[0]], v[f[1]], v[f[2]]}, mesh),
              Mesh::null_face());
  mesh.remove_vertex(v[pinched]);
  mesh.collect_garbage();
  EXPECT_EQ(SMP::check_tubular_polygon_soup(soup.points, soup.polygons).defect,
            SMP::Tube_defect::Non_manifold_vertex);
  EXPECT_EQ(SMP::check_tubular_mesh(mesh).defect, SMP::Tube_defect::Non_manifold_vertex);
  for(int method = 0; method < 2; ++method)
  {
    const Mapped m = method == 0 ? map_with<Progressive>(mesh, SMP::parameters::cylinder_height(4.0))
                                 : map_with<Harmonic>(mesh, SMP::parameters::cylinder_height(4.0));
    EXPECT_EQ(m.code, SMP::ERROR_NOT_A_TUBE) << m.message;
    EXPECT_NE(m.message.find("more than one fan"), std::string::npos) << m.message;
    EXPECT_TRUE(maps_untouched(mesh, m));
  }
}

// ---------------------------------------------------------------------------------------
// Outputs that cannot be written.
// ---------------------------------------------------------------------------------------

TEST(Hardening, OutputPathsThatCannotBeWritten)
{
  TS::write_soup_off("hardening_tube.off", small_tube());
  ::mkdir("hardening_directory", 0755);
  write_text("hardening_plain_file", "x");
  // an existing directory as the output file, a path below a regular file, a missing folder
  for(const std::string& output :
      {std::string("hardening_directory"), std::string("hardening_plain_file/out.obj"),
       std::string("hardening_missing_folder/out.obj")})
  {
    EXPECT_EQ(run_tool("hardening_tube.off -o " + output), 1) << output;
    EXPECT_FALSE(read_text(test_file("stderr.txt")).empty()) << output;
    EXPECT_FALSE(exists(output + ".partial")) << output;
  }
  struct stat s;
  EXPECT_TRUE(::stat("hardening_directory", &s) == 0 && S_ISDIR(s.st_mode)) << "the directory must survive";
  EXPECT_EQ(read_text("hardening_plain_file"), "x");
  // a JSON path that cannot be written must not leave the OBJ behind
  std::remove("hardening_ok.obj");
  EXPECT_EQ(run_tool("hardening_tube.off -o hardening_ok.obj --stats-json hardening_directory"), 1);
  EXPECT_FALSE(exists("hardening_ok.obj"));
  EXPECT_FALSE(exists("hardening_ok.obj.partial"));
  ::rmdir("hardening_directory");
  std::remove("hardening_plain_file");
  std::remove("hardening_tube.off");
}

TEST(Hardening, InterruptedToolWritesNothing)
{
  // A tube the progressive method takes seconds on; the tool is interrupted once its
  // outputs are open, that is in the middle of the computation.
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Spring, 150000, mesh);
  const std::string input = test_file("spring.off"), obj = test_file("out.obj"), json = test_file("out.json");
  ASSERT_TRUE(CGAL::IO::write_polygon_mesh(input, mesh, CGAL::parameters::stream_precision(17)));
  for(int signal_number : {SIGINT, SIGTERM})
  {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if(child == 0)
    {
      std::freopen("/dev/null", "w", stderr);
      ::execl(CYLINDRICAL_TOOL_PATH, CYLINDRICAL_TOOL_PATH, input.c_str(), "-o", obj.c_str(), "--stats-json",
              json.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    bool opened = false;
    for(int wait = 0; wait < 3000 && !opened; ++wait) // up to 30 s
    {
      opened = exists(obj + ".partial") && exists(json + ".partial");
      if(!opened)
        ::usleep(10000);
    }
    EXPECT_TRUE(opened) << "the tool never opened its outputs";
    ::kill(child, signal_number);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "the tool died of the signal instead of handling it";
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal_number);
    for(const std::string& f : {obj, json, obj + ".partial", json + ".partial"})
      EXPECT_FALSE(exists(f)) << "an interrupted run left " << f;
  }
  std::remove(input.c_str());
}

// ---------------------------------------------------------------------------------------
// Cancellation: at every progress call of a run, the maps stay untouched.
// ---------------------------------------------------------------------------------------

TEST(Hardening, CancelAtAnyProgressCallWritesNothing)
{
  Mesh reference;
  SMP::make_tube(SMP::Tube_shape::Knot, 2600, reference);
  int calls = 0;
  const std::function<bool(double)> count = [&calls](double) { ++calls; return true; };
  {
    Mesh mesh = reference;
    ASSERT_EQ(map_with<Progressive>(mesh, SMP::parameters::progress_callback(count)).code, SMP::OK);
  }
  ASSERT_GE(calls, 3);
  const int total = calls;
  for(int stop_at = 1; stop_at <= total; ++stop_at)
  {
    Mesh mesh = reference;
    calls = 0;
    const std::function<bool(double)> cancel = [&calls, stop_at](double) { return ++calls < stop_at; };
    const Mapped m = map_with<Progressive>(mesh, SMP::parameters::progress_callback(cancel));
    EXPECT_EQ(m.code, SMP::ERROR_CANCELLED) << "cancelled at call " << stop_at << " of " << total;
    EXPECT_EQ(calls, stop_at);
    EXPECT_TRUE(maps_untouched(mesh, m)) << "cancelled at call " << stop_at;
    EXPECT_FALSE(m.message.empty());
  }
}

// ---------------------------------------------------------------------------------------
// Numerical robustness: transformed tubes and near-degenerate triangles, both methods.
// ---------------------------------------------------------------------------------------

namespace {

struct Transform
{
  const char* name;
  double scale;
  double offset;
};

const Transform transforms[] = {
  {"identity", 1, 0},
  {"offset 1e6", 1, 1e6},
  {"scale 1e-6", 1e-6, 0},
  {"scale 1e6", 1e6, 0},
  {"scale 1e-6 offset 1e-3", 1e-6, 1e-3}, // 1000 times its size from the origin
};

void transform(Mesh& mesh, const Transform& t)
{
  for(auto v : vertices(mesh))
  {
    const Kernel::Point_3& p = mesh.point(v);
    mesh.point(v) = Kernel::Point_3(t.scale * p.x() + t.offset, t.scale * p.y() + t.offset,
                                    t.scale * p.z() + 0.5 * t.offset);
  }
}

} // namespace

TEST(Hardening, FarFromTheOriginAndAtExtremeScalesBothMethodsPassTheChecker)
{
  for(SMP::Tube_shape shape : {SMP::Tube_shape::Straight, SMP::Tube_shape::Knot, SMP::Tube_shape::Bow})
  {
    double reference_height = 0;
    for(const Transform& t : transforms)
    {
      Mesh mesh;
      SMP::make_tube(shape, 1500, mesh);
      transform(mesh, t);
      const std::string what = std::string(SMP::tube_shape_name(shape)) + ", " + t.name;
      const SMP::Tube_check_result input = SMP::check_tubular_mesh(mesh);
      ASSERT_TRUE(input.is_valid()) << what << ": " << input.message;

      const Mapped harmonic = map_with<Harmonic>(mesh, SMP::parameters::automatic_cylinder_height(true));
      expect_valid_map(mesh, harmonic, what + ", harmonic");
      // the conformal modulus does not depend on where the tube is or on its size
      if(t.scale == 1 && t.offset == 0)
        reference_height = harmonic.height;
      EXPECT_NEAR(harmonic.height, reference_height, 1e-6 * reference_height) << what;

      const Mapped progressive = map_with<Progressive>(mesh, SMP::parameters::automatic_cylinder_height(true));
      expect_valid_map(mesh, progressive, what + ", progressive");
    }
  }
}

namespace {

/// The straight tube (16 around, 12 along) with `count` vertices of the middle rings
/// moved onto a triangle's edge or next to a neighbour, at a relative distance `gap`.
/// `caps`: a vertex lands beside the midpoint of the opposite edge of one of its faces
/// (angles of about `gap` radians, twice, and nearly 180 degrees). Otherwise (`needles`)
/// it lands beside a neighbour (an edge `gap` times shorter than the others).
void make_near_degenerate_tube(Mesh& mesh, bool caps, double gap)
{
  SMP::make_straight_tube(mesh, 1, 4, 16, 12);
  std::vector<Mesh::Vertex_index> v(vertices(mesh).begin(), vertices(mesh).end());
  auto at = [&](int i, int j) { return v[(i % 16) + 16 * j]; };
  for(int j = 2; j <= 10; j += 2)
    for(int i = (j % 4 == 0 ? 0 : 4); i < 16; i += 8)
    {
      // vertex (i, j) and the face (i, j-1), (i+1, j-1), (i, j) below it
      const Kernel::Point_3 c = mesh.point(at(i, j));
      const Kernel::Point_3 a = mesh.point(at(i, j - 1)), b = mesh.point(at(i + 1, j - 1));
      const Kernel::Point_3 target = caps ? CGAL::midpoint(a, b) : a;
      mesh.point(at(i, j)) = target + gap * (c - target);
    }
}

} // namespace

TEST(Hardening, NearDegenerateTrianglesBothMethodsPassTheChecker)
{
  // Below a gap of 1e-8 the caps' corners of nearly 180 degrees made the mean value
  // weights cancel (infinite or negative) and the cotangent Laplacian indefinite.
  for(bool caps : {true, false})
    for(double gap : {1e-4, 1e-6, 1e-9, 1e-12})
    {
      Mesh mesh;
      make_near_degenerate_tube(mesh, caps, gap);
      const std::string what = std::string(caps ? "caps" : "needles") + " at " + std::to_string(gap);
      EXPECT_LT(smallest_angle_degrees(mesh), 0.01) << what;
      const SMP::Tube_check_result input = SMP::check_tubular_mesh(mesh);
      ASSERT_TRUE(input.is_valid()) << what << ": " << input.message;
      expect_valid_map(mesh, map_with<Harmonic>(mesh, SMP::parameters::cylinder_height(4.0)), what + ", harmonic");
      expect_valid_map(mesh, map_with<Harmonic>(mesh, SMP::parameters::automatic_cylinder_height(true)),
                       what + ", harmonic, automatic height");
      expect_valid_map(mesh, map_with<Progressive>(mesh, SMP::parameters::cylinder_height(4.0)),
                       what + ", progressive");
      expect_valid_map(mesh, map_with<Progressive>(mesh, SMP::parameters::automatic_cylinder_height(true)),
                       what + ", progressive, automatic height");
    }
}

TEST(Hardening, FlattenedTubesBothMethodsPassTheChecker)
{
  // Squashed along x to a double-layer strip 1e-12 thick: the mean value weights span
  // 10^17, beyond what a factorization resolves, unless clamped (any positive weights
  // keep the map bijective).
  for(SMP::Tube_shape shape : {SMP::Tube_shape::Straight, SMP::Tube_shape::Knot})
    for(double thickness : {1e-6, 1e-12})
    {
      Mesh mesh;
      SMP::make_tube(shape, 1000, mesh);
      for(auto v : vertices(mesh))
      {
        const Kernel::Point_3 p = mesh.point(v);
        mesh.point(v) = Kernel::Point_3(thickness * p.x(), p.y(), p.z());
      }
      const std::string what = std::string(SMP::tube_shape_name(shape)) + " flattened to " + std::to_string(thickness);
      ASSERT_TRUE(SMP::check_tubular_mesh(mesh).is_valid()) << what;
      expect_valid_map(mesh, map_with<Harmonic>(mesh, SMP::parameters::cylinder_height(4.0)), what + ", harmonic");
      expect_valid_map(mesh, map_with<Progressive>(mesh, SMP::parameters::cylinder_height(4.0)),
                       what + ", progressive");
    }
}

TEST(Hardening, CoordinatesTooLargeToSquareAreRejected)
{
  TS::Polygon_soup soup = small_tube();
  soup.points[37][0] = 1e300;
  EXPECT_EQ(api_verdict(soup).defect, SMP::Tube_defect::Non_finite_point);
  Mesh mesh;
  SMP::make_straight_tube(mesh, 1, 4, 16, 12);
  mesh.point(*std::next(vertices(mesh).begin(), 37)) = Kernel::Point_3(1e300, 0, 1);
  const Mapped m = map_with<Harmonic>(mesh, SMP::parameters::cylinder_height(4.0));
  EXPECT_EQ(m.code, SMP::ERROR_DEGENERATE_INPUT) << m.message;
  EXPECT_TRUE(maps_untouched(mesh, m));
}

TEST(Hardening, ManyThinRingsBothMethodsPassTheChecker)
{
  // 4 around and 3000 rings on a tube of length 0.5: every triangle is nearly flat in
  // the plane of its ring, at a right angle to the surface it samples.
  Mesh mesh;
  SMP::make_straight_tube(mesh, 1, 0.5, 4, 3000);
  ASSERT_TRUE(SMP::check_tubular_mesh(mesh).is_valid());
  expect_valid_map(mesh, map_with<Harmonic>(mesh, SMP::parameters::cylinder_height(0.5)), "thin rings, harmonic");
  expect_valid_map(mesh, map_with<Progressive>(mesh, SMP::parameters::cylinder_height(0.5)), "thin rings, progressive");
}
