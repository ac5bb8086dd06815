// Tests of the command-line tool as a user runs it: exit status 0 with a complete OBJ on
// a tube, status 1 and no output at all on bad input or an unwritable path, status 2 on
// bad options.
#include "broken_inputs.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace TS = CGAL::Surface_mesh_parameterization::test_surfaces;
using Mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;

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

std::size_t count_lines_starting_with(const std::string& text, const std::string& prefix)
{
  std::size_t n = 0;
  std::istringstream in(text);
  for(std::string line; std::getline(in, line);)
    if(line.compare(0, prefix.size(), prefix) == 0)
      ++n;
  return n;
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
    EXPECT_EQ(count_lines_starting_with(obj, "v "), num_vertices(mesh));
    EXPECT_EQ(count_lines_starting_with(obj, "vt "), 3 * num_faces(mesh));
    EXPECT_EQ(count_lines_starting_with(obj, "f "), num_faces(mesh));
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
  EXPECT_EQ(count_lines_starting_with(read_file("cli_threads2.obj"), "f "),
            count_lines_starting_with(read_file("cli_threads.obj"), "f "));
  for(const char* f : {"cli_threads.obj", "cli_threads2.obj", "cli_threads.json", "cli_threads.off"})
    std::remove(f);
}
