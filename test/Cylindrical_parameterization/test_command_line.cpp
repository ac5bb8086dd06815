// Tests of the command-line tool as a user runs it: exit status 0 with an OBJ that holds
// the input's points and faces and a map that tiles the cylinder once, status 1 and no
// output at all on bad input or an unwritable path, status 2 on bad options, and the same
// map to the last digit whatever the solver's thread count.
#include "broken_inputs.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace TS = CGAL::Surface_mesh_parameterization::test_surfaces;
using Mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

// The tool's standard error for the running test: CTest runs tests in parallel in one folder.
inline std::string stderr_file()
{
  return std::string("cli_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_stderr.txt";
}

namespace {

// `environment`: variable assignments for the tool's run ("NAME=value "), or nothing.
int run_tool(const std::string& arguments, const std::string& environment = "")
{
  const std::string command = environment + CYLINDRICAL_TOOL_PATH + " " + arguments + " 2> " + stderr_file();
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

std::string read_file(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The content of a map's OBJ: `v`, `vt` and `f` lines as numbers.
struct Obj_content
{
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<double, 2>> vt;
  std::vector<std::array<std::array<long, 2>, 3>> f; // per corner: vertex, vt (1-based)
  bool parsed = true;
};

Obj_content parse_obj(const std::string& text)
{
  Obj_content o;
  std::istringstream in(text);
  for(std::string line; std::getline(in, line);)
  {
    std::istringstream l(line);
    std::string key;
    l >> key;
    if(key == "v")
    {
      std::array<double, 3> p;
      o.parsed = o.parsed && static_cast<bool>(l >> p[0] >> p[1] >> p[2]);
      o.v.push_back(p);
    }
    else if(key == "vt")
    {
      std::array<double, 2> t;
      o.parsed = o.parsed && static_cast<bool>(l >> t[0] >> t[1]);
      o.vt.push_back(t);
    }
    else if(key == "f")
    {
      std::array<std::array<long, 2>, 3> c;
      char slash = 0;
      for(auto& corner : c)
        o.parsed = o.parsed && static_cast<bool>(l >> corner[0] >> slash >> corner[1]) && slash == '/';
      o.f.push_back(c);
    }
  }
  return o;
}

std::string write_tube(SMP::Tube_shape shape, int faces, const std::string& name)
{
  Mesh mesh;
  SMP::make_tube(shape, faces, mesh);
  CGAL::IO::write_polygon_mesh(name, mesh, CGAL::parameters::stream_precision(17));
  return name;
}

} // namespace

TEST(CommandLine, MapsATubeAndWritesTheObjAndStats)
{
  for(const char* method : {"progressive", "harmonic"})
  {
    const std::string input = write_tube(SMP::Tube_shape::Knot, 1200, "cli_knot.off");
    std::remove("cli_knot_cyl.obj");
    ASSERT_EQ(run_tool(input + " --method " + method + " --height auto --stats-json cli_stats.json"), 0)
      << read_file(stderr_file());
    const std::string obj = read_file("cli_knot_cyl.obj");
    Mesh mesh;
    CGAL::IO::read_polygon_mesh(input, mesh);
    const Obj_content o = parse_obj(obj);
    ASSERT_TRUE(o.parsed) << method;
    // the input's points, exactly, in its vertex order
    ASSERT_EQ(o.v.size(), num_vertices(mesh));
    for(auto v : vertices(mesh))
      EXPECT_EQ(o.v[v.idx()], (std::array<double, 3>{mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()}));
    // each input face, its corners in a rotation of its order, with vt 3f+1..3f+3
    ASSERT_EQ(o.f.size(), num_faces(mesh));
    ASSERT_EQ(o.vt.size(), 3 * num_faces(mesh));
    double height = 0, twice_area = 0;
    std::size_t f_index = 0;
    for(auto f : faces(mesh))
    {
      std::vector<long> input_face;
      for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
        input_face.push_back(static_cast<long>(v.idx()) + 1);
      const auto& c = o.f[f_index];
      const auto at = std::find(input_face.begin(), input_face.end(), c[0][0]) - input_face.begin();
      std::array<std::array<double, 2>, 3> t;
      for(int i = 0; i < 3; ++i)
      {
        EXPECT_EQ(c[i][0], input_face[(at + i) % 3]) << method << ": face " << f_index;
        EXPECT_EQ(c[i][1], static_cast<long>(3 * f_index + i + 1)) << method << ": face " << f_index;
        t[i] = o.vt[3 * f_index + i];
        height = std::max(height, t[i][1]);
      }
      // the lifted corners make a strictly positive triangle (exact predicate on the values written)
      EXPECT_EQ(CGAL::orientation(Epick::Point_2(t[0][0], t[0][1]), Epick::Point_2(t[1][0], t[1][1]),
                                  Epick::Point_2(t[2][0], t[2][1])),
                CGAL::POSITIVE)
        << method << ": face " << f_index;
      twice_area += (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
      ++f_index;
    }
    // the lifted faces tile the cylinder of one turn and height h once
    EXPECT_NEAR(0.5 * twice_area, height, 1e-9 * height) << method;
    const std::string stats = read_file("cli_stats.json");
    EXPECT_NE(stats.find("\"flipped_faces\": 0,"), std::string::npos) << stats;
    EXPECT_NE(stats.find("\"height_automatic\": true"), std::string::npos);
    EXPECT_FALSE(exists("cli_knot_cyl.obj.partial"));
    std::remove("cli_knot_cyl.obj");
    std::remove("cli_stats.json");
    std::remove(input.c_str());
  }
}

TEST(CommandLine, HeightOptimalIsTheDefaultAndReported)
{
  const std::string input = write_tube(SMP::Tube_shape::Bow, 1500, "cli_height_bow.off");
  // one run per height option: its height, mode and stretch from --stats-json
  struct Run { double height = 0, stretch = 0; std::string mode, summary; };
  auto run = [&](const std::string& options) {
    Run r;
    EXPECT_EQ(run_tool(input + " " + options + " -o cli_height_bow.obj --stats-json cli_height.json"), 0)
      << options << ": " << read_file(stderr_file());
    const auto j = nlohmann::json::parse(read_file("cli_height.json"), nullptr, false);
    if(j.is_discarded())
      return r;
    r.height = j.value("height", 0.0);
    r.mode = j.value("height_mode", "");
    r.stretch = j["measures"].value("symmetric_stretch", 0.0);
    r.summary = read_file(stderr_file());
    return r;
  };
  const Run by_default = run(""), optimal = run("--height optimal"), automatic = run("--height auto"),
            fixed = run("--height 2.5");
  EXPECT_EQ(by_default.mode, "optimal");
  EXPECT_EQ(by_default.height, optimal.height);
  EXPECT_NE(by_default.summary.find("(optimal: found, least stretch; progressive)"), std::string::npos)
    << by_default.summary;
  EXPECT_NE(by_default.summary.find("height " + std::to_string(by_default.height).substr(0, 4)), std::string::npos)
    << by_default.summary;
  EXPECT_EQ(automatic.mode, "conformal");
  EXPECT_NE(automatic.height, optimal.height);
  EXPECT_LE(optimal.stretch, automatic.stretch);
  EXPECT_EQ(fixed.mode, "fixed");
  EXPECT_EQ(fixed.height, 2.5);
  // the linear map's optimal height is its conformal modulus
  const Run linear_optimal = run("--method harmonic"), linear_auto = run("--method harmonic --height auto");
  EXPECT_EQ(linear_optimal.mode, "optimal");
  EXPECT_EQ(linear_optimal.height, linear_auto.height);
  EXPECT_EQ(run_tool(input + " --height best"), 2);
  EXPECT_NE(read_file(stderr_file()).find("'auto' or 'optimal'"), std::string::npos) << read_file(stderr_file());
  for(const char* f : {"cli_height_bow.off", "cli_height_bow.obj", "cli_height.json"})
    std::remove(f);
}

TEST(CommandLine, BadInputWritesNothing)
{
  const std::pair<const char*, TS::Polygon_soup> cases[] = {
    {"cli_disk.off", TS::make_broken_disk()},
    {"cli_torus.off", TS::make_broken_torus()},
    {"cli_nonmanifold.off", TS::make_broken_nonmanifold_edge()},
    {"cli_three.off", TS::make_broken_three_boundaries()},
  };
  for(const auto& c : cases)
  {
    ASSERT_TRUE(TS::write_soup_off(c.first, c.second));
    EXPECT_EQ(run_tool(std::string(c.first) + " -o cli_out.obj --stats-json cli_out.json"), 1) << c.first;
    EXPECT_FALSE(exists("cli_out.obj")) << c.first;
    EXPECT_FALSE(exists("cli_out.json")) << c.first;
    EXPECT_FALSE(read_file(stderr_file()).empty());
    std::remove(c.first);
  }
  { // an empty file, a truncated file and a file in no mesh format
    std::ofstream("cli_empty.off").close();
    std::ofstream("cli_garbage.off") << "this is not a mesh\n";
    std::ofstream("cli_truncated.off") << "OFF\n100 50 0\n0 0 0\n1 0 0\n";
    for(const char* file : {"cli_empty.off", "cli_garbage.off", "cli_truncated.off", "cli_missing.off"})
    {
      EXPECT_EQ(run_tool(std::string(file) + " -o cli_out.obj"), 1) << file;
      EXPECT_FALSE(exists("cli_out.obj")) << file;
      std::remove(file);
    }
  }
}

TEST(CommandLine, UnwritableOutputFailsCleanly)
{
  const std::string input = write_tube(SMP::Tube_shape::Straight, 600, "cli_straight.off");
  EXPECT_EQ(run_tool(input + " -o /nonexistent_directory/out.obj"), 1);
  EXPECT_NE(read_file(stderr_file()).find("cannot write"), std::string::npos);
  // an unwritable JSON path must not leave the OBJ behind either
  std::remove("cli_ok.obj");
  EXPECT_EQ(run_tool(input + " -o cli_ok.obj --stats-json /nonexistent_directory/s.json"), 1);
  EXPECT_FALSE(exists("cli_ok.obj"));
  std::remove(input.c_str());
}

TEST(CommandLine, BadOptionsExitWithStatusTwo)
{
  EXPECT_EQ(run_tool(""), 2);
  EXPECT_EQ(run_tool("a.off --height -3"), 2);
  EXPECT_EQ(run_tool("a.off --height"), 2);
  EXPECT_EQ(run_tool("a.off --method magic"), 2);
  EXPECT_EQ(run_tool("a.off --refresh-factor 0.5"), 2);
  EXPECT_EQ(run_tool("a.off --no-such-option"), 2);
  EXPECT_EQ(run_tool("a.off --threads 0"), 2);
  EXPECT_EQ(run_tool("a.off --threads 1.5"), 2);
  EXPECT_EQ(run_tool("a.off --threads many"), 2);
  EXPECT_EQ(run_tool("--help"), 0);
}

TEST(CommandLine, SamplingOutputs)
{
  const std::string input = write_tube(SMP::Tube_shape::Spring, 1500, "cli_spring.off");
  ASSERT_EQ(run_tool(input + " -o cli_spring_cyl.obj --geometry-image 7x5 --geometry-image-output cli_gi"
                             " --remesh cli_remesh.off --texture"), 0)
    << read_file(stderr_file());
  const std::string pfm = read_file("cli_gi.pfm");
  EXPECT_EQ(pfm.compare(0, 7, "PF\n7 5\n"), 0) << "colour PFM, width Nu = 7, height Nv = 5";
  Mesh remesh;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh("cli_remesh.off", remesh));
  EXPECT_EQ(num_vertices(remesh), (7u - 1u) * 5u) << "the remesh of the 7 x 5 image, seam column joined";
  for(const char* file : {"cli_gi_normals.png", "cli_gi_positions.png", "cli_remesh.off", "cli_spring_cyl_textured.obj",
                          "cli_spring_cyl.mtl", "cli_spring_cyl_isolines.png"})
  {
    EXPECT_TRUE(exists(file)) << file;
    std::remove(file);
  }
  std::remove("cli_gi.pfm");

  // a bad resolution is refused before any work: nothing at all is written
  std::remove("cli_spring_cyl.obj");
  EXPECT_EQ(run_tool(input + " -o cli_spring_cyl.obj --geometry-image 1x0 --geometry-image-output cli_bad"), 1);
  EXPECT_FALSE(exists("cli_spring_cyl.obj"));
  EXPECT_FALSE(exists("cli_bad.pfm"));
  std::remove(input.c_str());
}

// The solver's thread count is the user's when given, and reported; the tool also runs
// when the environment opts out of the transparent huge pages it asks for by default.
TEST(CommandLine, ThreadsOptionAndHugePagesOptOut)
{
  const std::string input = write_tube(SMP::Tube_shape::Straight, 800, "cli_threads.off");
  ASSERT_EQ(run_tool(input + " --method harmonic --threads 1 -o cli_threads.obj --stats-json cli_threads.json"), 0)
    << read_file(stderr_file());
  EXPECT_NE(read_file("cli_threads.json").find("\"solver_threads\": 1,"), std::string::npos);
  ASSERT_EQ(run_tool(input + " --method harmonic -o cli_threads2.obj", "GLIBC_TUNABLES=glibc.malloc.hugetlb=0 "), 0)
    << read_file(stderr_file());
  // the same map, to the last digit, whatever the threads and pages
  const std::string one_thread = read_file("cli_threads.obj"), default_threads = read_file("cli_threads2.obj");
  EXPECT_FALSE(one_thread.empty());
  EXPECT_TRUE(one_thread == default_threads) << "the two runs wrote different maps";
  for(const char* f : {"cli_threads.obj", "cli_threads2.obj", "cli_threads.json", "cli_threads.off"})
    std::remove(f);
}

// CHOLMOD's supernodal factorization (above 100000 unknowns) runs its dense kernels on
// the threads OpenBLAS is given: one and two threads must write the same map, to the
// last digit (a supernodal Cholesky with a fixed ordering adds in the same order).
TEST(CommandLine, OneAndTwoSolverThreadsWriteTheSameMap)
{
  Mesh mesh;
  SMP::make_straight_tube(mesh, 1.0, 4.0, 320, 330); // 105280 interior vertices
  ASSERT_GT(num_vertices(mesh) - 2 * 320, 100000u);
  CGAL::IO::write_polygon_mesh("cli_big.off", mesh, CGAL::parameters::stream_precision(17));
  for(const char* threads : {"1", "2"})
  {
    ASSERT_EQ(run_tool(std::string("cli_big.off --method harmonic --height 4 --quiet --threads ") + threads +
                       " -o cli_big_" + threads + ".obj --stats-json cli_big_" + threads + ".json"),
              0)
      << read_file(stderr_file());
    EXPECT_NE(read_file(std::string("cli_big_") + threads + ".json").find(std::string("\"solver_threads\": ") + threads + ","),
              std::string::npos);
  }
  const std::string one = read_file("cli_big_1.obj"), two = read_file("cli_big_2.obj");
  EXPECT_GT(one.size(), 1000000u);
  EXPECT_TRUE(one == two) << "one and two solver threads wrote different maps";
  for(const char* f : {"cli_big.off", "cli_big_1.obj", "cli_big_2.obj", "cli_big_1.json", "cli_big_2.json"})
    std::remove(f);
}
