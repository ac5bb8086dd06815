// Tests of the tool on maps that carry data, as a user runs it: --attribute images equal
// to the position image's channels (from PLY properties and from a .vtp written by VTK),
// an unknown name listing the file's arrays, .vtp and .ply outputs read back by VTK with
// u, v and the arrays, --start-boundary on each end, --angle-origin with the per-face
// stretch unchanged, and a batch of three inputs with one broken.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/IO/Vertex_attributes.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#ifdef CGAL_CYLINDRICAL_HAVE_VTK
#include "vtk_test_files.h"

#include <vtkCellData.h>
#include <vtkPLYReader.h>
#include <vtkXMLPolyDataReader.h>
#endif

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Point_3 = CGAL::Simple_cartesian<double>::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;

namespace {

std::string stderr_path()
{
  return std::string("cli_data_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_stderr.txt";
}

int run_tool(const std::string& arguments)
{
  const std::string command = std::string(CYLINDRICAL_TOOL_PATH) + " " + arguments + " 2> " + stderr_path();
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string text_of(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A PFM's size, channels and floats (little-endian, as the tool writes them).
struct Pfm
{
  int width = 0, height = 0, channels = 0;
  std::vector<float> values;
};

Pfm read_pfm(const std::string& path)
{
  Pfm p;
  std::ifstream in(path, std::ios::binary);
  std::string kind;
  double scale = 0;
  in >> kind >> p.width >> p.height >> scale;
  in.get();
  p.channels = kind == "PF" ? 3 : (kind == "Pf" ? 1 : 0);
  p.values.resize(static_cast<std::size_t>(p.width) * p.height * p.channels);
  in.read(reinterpret_cast<char*>(p.values.data()), static_cast<std::streamsize>(p.values.size() * sizeof(float)));
  if(!in || scale >= 0)
    p.channels = 0;
  return p;
}

// An ASCII PLY of `mesh` with the properties x_coordinate (= x) and position_x/_y/_z.
std::string write_ply_with_properties(const Mesh& mesh, const std::string& path)
{
  std::ofstream out(path);
  out.precision(17);
  out << "ply\nformat ascii 1.0\nelement vertex " << mesh.number_of_vertices()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty double x_coordinate\n"
         "property double position_x\nproperty double position_y\nproperty double position_z\nelement face "
      << mesh.number_of_faces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for(auto v : vertices(mesh))
  {
    const Point_3& p = mesh.point(v);
    out << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << p.x() << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  for(auto f : faces(mesh))
  {
    out << 3;
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
      out << ' ' << v.idx();
    out << '\n';
  }
  return path;
}

// Counts the samples where `attribute` differs from channel `channel` (or all three
// channels, `channel` = -1) of the position image `positions`.
std::size_t differing_samples(const Pfm& positions, const Pfm& attribute, int channel)
{
  if(positions.channels != 3 || attribute.width != positions.width || attribute.height != positions.height)
    return std::size_t(-1);
  std::size_t differing = 0;
  const std::size_t n = static_cast<std::size_t>(positions.width) * positions.height;
  for(std::size_t k = 0; k < n; ++k)
    if(channel >= 0)
      differing += attribute.channels != 1 || attribute.values[k] != positions.values[3 * k + channel];
    else
      for(int c = 0; c < 3; ++c)
        differing += attribute.channels != 3 || attribute.values[3 * k + c] != positions.values[3 * k + c];
  return differing;
}

// u and v of every vertex, from a PLY output of the tool (its properties "u" and "v").
bool read_uv(const std::string& ply, std::size_t vertices, std::vector<double>& u, std::vector<double>& v)
{
  std::vector<SMP::IO::Vertex_attribute> properties;
  if(!SMP::IO::read_PLY_vertex_attributes(ply, vertices, properties))
    return false;
  const auto *pu = SMP::IO::find_vertex_attribute(properties, "u"), *pv = SMP::IO::find_vertex_attribute(properties, "v");
  if(!pu || !pv)
    return false;
  u = pu->values;
  v = pv->values;
  return true;
}

} // namespace

TEST(CommandLineData, PlyPropertyImagesEqualThePositionChannels)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Knot, 1500, mesh);
  const std::string input = write_ply_with_properties(mesh, "cli_data_knot.ply");
  ASSERT_EQ(run_tool(input + " --method harmonic -o cli_data_knot_cyl.obj --geometry-image 65x33 "
                             "--geometry-image-output cli_data_knot --attribute x_coordinate --attribute position"),
            0)
    << text_of(stderr_path());
  const Pfm positions = read_pfm("cli_data_knot.pfm");
  ASSERT_EQ(positions.channels, 3);
  EXPECT_EQ(positions.width, 65);
  EXPECT_EQ(positions.height, 33);
  EXPECT_EQ(differing_samples(positions, read_pfm("cli_data_knot_x_coordinate.pfm"), 0), 0u);
  EXPECT_EQ(differing_samples(positions, read_pfm("cli_data_knot_position.pfm"), -1), 0u);
}

TEST(CommandLineData, UnknownAttributeListsTheFilesArraysAndWritesNothing)
{
  Mesh mesh;
  SMP::make_straight_tube(mesh, 1.0, 4.0, 10, 5);
  const std::string input = write_ply_with_properties(mesh, "cli_data_unknown.ply");
  std::remove("cli_data_unknown_cyl.obj");
  std::remove("cli_data_unknown.pfm");
  EXPECT_EQ(run_tool(input + " --geometry-image 9x9 --geometry-image-output cli_data_unknown --attribute wss"), 1);
  const std::string said = text_of(stderr_path());
  EXPECT_NE(said.find("--attribute wss"), std::string::npos) << said;
  EXPECT_NE(said.find("x_coordinate, position_x, position_y, position_z, position"), std::string::npos) << said;
  EXPECT_FALSE(std::filesystem::exists("cli_data_unknown_cyl.obj"));
  EXPECT_FALSE(std::filesystem::exists("cli_data_unknown.pfm"));
  // and --attribute without a geometry image is a bad option
  EXPECT_EQ(run_tool(input + " --attribute x_coordinate"), 2);
}

TEST(CommandLineData, EachEndAsStartBoundaryAndTheAngleOriginLandmark)
{
  // the straight tube from z = 0 to z = 4, radius 1
  Mesh mesh;
  SMP::make_straight_tube(mesh, 1.0, 4.0, 12, 6);
  CGAL::IO::write_polygon_mesh("cli_data_straight.off", mesh, CGAL::parameters::stream_precision(17));
  for(const double end : {0.0, 4.0})
  {
    const std::string point = "0.1,0.2," + std::to_string(end < 1 ? -1.0 : 5.0);
    ASSERT_EQ(run_tool("cli_data_straight.off --method harmonic -o cli_data_straight_cyl.ply --start-boundary " + point +
                       " --angle-origin 3,0.5," + std::to_string(end)),
              0)
      << text_of(stderr_path());
    std::vector<double> u, v;
    ASSERT_TRUE(read_uv("cli_data_straight_cyl.ply", mesh.number_of_vertices(), u, v));
    std::size_t wrong = 0, at_start = 0;
    double nearest = 1e300;
    std::size_t origin = 0;
    for(auto x : vertices(mesh))
    {
      if(!mesh.is_border(x))
        continue;
      const Point_3& p = mesh.point(x);
      const bool on_start = std::abs(p.z() - end) < 1e-12;
      at_start += on_start;
      wrong += on_start ? v[x.idx()] != 0.0 : v[x.idx()] == 0.0;
      const double d = CGAL::squared_distance(p, Point_3(3, 0.5, end));
      if(on_start && d < nearest)
      {
        nearest = d;
        origin = x.idx();
      }
    }
    EXPECT_EQ(at_start, 12u);
    EXPECT_EQ(wrong, 0u) << "start boundary at z = " << end;
    EXPECT_EQ(u[origin], 0.0) << "start boundary at z = " << end;
  }
}

TEST(CommandLineData, BatchOfThreeWithOneBrokenWritesTwoAndThreeSummaryLines)
{
  Mesh a, b;
  SMP::make_tube(SMP::Tube_shape::Bent, 600, a);
  SMP::make_tube(SMP::Tube_shape::Spring, 600, b);
  std::filesystem::create_directories("cli_data_batch_in");
  CGAL::IO::write_polygon_mesh("cli_data_batch_in/bent.off", a, CGAL::parameters::stream_precision(17));
  CGAL::IO::write_polygon_mesh("cli_data_batch_in/spring.off", b, CGAL::parameters::stream_precision(17));
  std::ofstream("cli_data_batch_in/broken.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"; // a disk
  std::filesystem::remove_all("cli_data_batch_out");
  std::remove("cli_data_batch.jsonl");
  EXPECT_EQ(run_tool("cli_data_batch_in/bent.off cli_data_batch_in/broken.off cli_data_batch_in/spring.off "
                     "--method harmonic --output-dir cli_data_batch_out --jobs 2 --summary cli_data_batch.jsonl"),
            1)
    << text_of(stderr_path());
  EXPECT_TRUE(std::filesystem::exists("cli_data_batch_out/bent_cyl.obj"));
  EXPECT_TRUE(std::filesystem::exists("cli_data_batch_out/spring_cyl.obj"));
  std::size_t files = 0;
  for(const auto& entry : std::filesystem::directory_iterator("cli_data_batch_out"))
    files += entry.is_regular_file();
  EXPECT_EQ(files, 2u);
  std::istringstream summary(text_of("cli_data_batch.jsonl"));
  std::vector<std::string> lines;
  for(std::string line; std::getline(summary, line);)
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  // input order; the broken one failed with the reader's message and no numbers
  EXPECT_NE(lines[0].find("\"input\":\"cli_data_batch_in/bent.off\",\"status\":\"mapped\""), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("\"input\":\"cli_data_batch_in/broken.off\",\"status\":\"failed\""), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("\"height\":null"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("not a tube"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("\"input\":\"cli_data_batch_in/spring.off\",\"status\":\"mapped\""), std::string::npos) << lines[2];
  EXPECT_EQ(lines[2].find("\"symmetric_stretch\":null"), std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find("\"output\":\"cli_data_batch_out/spring_cyl.obj\""), std::string::npos) << lines[2];
  // all good: exit 0
  EXPECT_EQ(run_tool("cli_data_batch_in/bent.off cli_data_batch_in/spring.off --method harmonic "
                     "--output-dir cli_data_batch_out --output-format ply"),
            0)
    << text_of(stderr_path());
  EXPECT_TRUE(std::filesystem::exists("cli_data_batch_out/spring_cyl.ply"));
}

#ifdef CGAL_CYLINDRICAL_HAVE_VTK

TEST(CommandLineData, VtpArrayImagesEqualThePositionChannels)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Star_pipe, 1500, mesh);
  write_vtp(polydata_of(mesh), "cli_data_star.vtp"); // binary, appended, zlib: as VMTK writes
  ASSERT_EQ(run_tool("cli_data_star.vtp --method harmonic -o cli_data_star_cyl.obj --geometry-image 65x33 "
                     "--geometry-image-output cli_data_star --attribute x --attribute position --attribute thickness"),
            0)
    << text_of(stderr_path());
  const Pfm positions = read_pfm("cli_data_star.pfm");
  EXPECT_EQ(differing_samples(positions, read_pfm("cli_data_star_x.pfm"), 0), 0u);
  EXPECT_EQ(differing_samples(positions, read_pfm("cli_data_star_position.pfm"), -1), 0u);
  // thickness = 0.1 + 0.01 z, linear: the image is that of the z channel to float precision
  const Pfm thickness = read_pfm("cli_data_star_thickness.pfm");
  ASSERT_EQ(thickness.channels, 1);
  double worst = 0;
  for(std::size_t k = 0; k < thickness.values.size(); ++k)
    worst = std::max(worst, std::abs(thickness.values[k] - (0.1 + 0.01 * positions.values[3 * k + 2])));
  EXPECT_LT(worst, 1e-6);
}

// The tool links no VTK: it loads the module next to it for VTK files only. A copy of the
// tool without the module maps other formats and says clearly what VTK files need.
TEST(CommandLineData, WithoutItsVTKModuleTheToolSaysWhatVtpNeeds)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Bent, 800, mesh);
  write_vtp(polydata_of(mesh), "cli_data_no_module.vtp");
  std::filesystem::create_directories("cli_data_no_module");
  const std::string lone_tool = "cli_data_no_module/cylindrical_parameterization";
  std::filesystem::copy_file(CYLINDRICAL_TOOL_PATH, lone_tool, std::filesystem::copy_options::overwrite_existing);
  const auto run_lone_tool = [&](const std::string& arguments) {
    const int status = std::system((lone_tool + " " + arguments + " 2> " + stderr_path()).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  std::remove("cli_data_no_module_cyl.obj");
  EXPECT_EQ(run_lone_tool("cli_data_no_module.vtp -o cli_data_no_module_cyl.obj"), 1);
  EXPECT_NE(text_of(stderr_path()).find(".vtp files need VTK, and this build of the tool has no VTK"), std::string::npos)
    << text_of(stderr_path());
  EXPECT_FALSE(std::filesystem::exists("cli_data_no_module_cyl.obj"));
  ASSERT_TRUE(CGAL::IO::write_polygon_mesh("cli_data_no_module.off", mesh, CGAL::parameters::stream_precision(17)));
  EXPECT_EQ(run_lone_tool("cli_data_no_module.off --method harmonic -o cli_data_no_module_cyl.vtp"), 1);
  EXPECT_NE(text_of(stderr_path()).find("cannot write 'cli_data_no_module_cyl.vtp': .vtp files need VTK"),
            std::string::npos)
    << text_of(stderr_path());
  EXPECT_EQ(run_lone_tool("cli_data_no_module.off --method harmonic -o cli_data_no_module_cyl.obj"), 0)
    << text_of(stderr_path());
}

TEST(CommandLineData, VtpAndPlyOutputsAreReadBackByVTKWithTheArrays)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Bent, 800, mesh);
  write_vtp(polydata_of(mesh), "cli_data_bent.vtp");
  for(const char* extension : {"vtp", "ply"})
  {
    const std::string output = std::string("cli_data_bent_cyl.") + extension;
    ASSERT_EQ(run_tool("cli_data_bent.vtp --method harmonic --height 5 -o " + output), 0) << text_of(stderr_path());
    vtkSmartPointer<vtkPolyData> data;
    if(std::string(extension) == "vtp")
    {
      auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      reader->SetFileName(output.c_str());
      reader->Update();
      data = reader->GetOutput();
      ASSERT_NE(data->GetPointData()->GetArray("position"), nullptr);
      ASSERT_NE(data->GetPointData()->GetArray("thickness"), nullptr);
      ASSERT_NE(data->GetCellData()->GetArray("symmetric_stretch"), nullptr);
    }
    else
    {
      auto reader = vtkSmartPointer<vtkPLYReader>::New();
      reader->SetFileName(output.c_str());
      reader->Update();
      data = reader->GetOutput();
      std::vector<SMP::IO::Vertex_attribute> properties;
      ASSERT_TRUE(SMP::IO::read_PLY_vertex_attributes(output, mesh.number_of_vertices(), properties));
      EXPECT_NE(SMP::IO::find_vertex_attribute(properties, "thickness"), nullptr);
      EXPECT_NE(SMP::IO::find_vertex_attribute(properties, "position"), nullptr);
    }
    ASSERT_EQ(data->GetNumberOfPoints(), static_cast<vtkIdType>(mesh.number_of_vertices())) << extension;
    ASSERT_EQ(data->GetNumberOfPolys(), static_cast<vtkIdType>(mesh.number_of_faces())) << extension;
    vtkDataArray* uv = data->GetPointData()->GetTCoords();
    ASSERT_NE(uv, nullptr) << extension;
    // VTK's PLY reader keeps points in float and takes the texture coordinates from the
    // per-corner texcoord, whose u is lifted (up to one turn past 1 across the seam)
    const bool vtp = std::string(extension) == "vtp";
    const double u_end = vtp ? 1.0 : 2.0, tolerance = vtp ? 1e-12 : 1e-5;
    std::size_t outside = 0, points_moved = 0;
    for(vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
    {
      outside += !(uv->GetComponent(i, 0) >= 0 && uv->GetComponent(i, 0) < u_end && uv->GetComponent(i, 1) >= 0 &&
                   uv->GetComponent(i, 1) <= 5 + 1e-6);
      const Point_3& p = mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(i)));
      points_moved += std::abs(data->GetPoint(i)[0] - p.x()) > tolerance;
    }
    EXPECT_EQ(outside, 0u) << extension;
    EXPECT_EQ(points_moved, 0u) << extension;
  }
}

TEST(CommandLineData, AngleOriginKeepsEveryFacesStretch)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Spring, 1000, mesh);
  write_vtp(polydata_of(mesh), "cli_data_spring.vtp");
  std::vector<std::vector<double>> stretch;
  for(const std::string origin : {"", " --angle-origin 2,1,0"})
  {
    ASSERT_EQ(run_tool("cli_data_spring.vtp -o cli_data_spring_cyl.vtp" + origin), 0) << text_of(stderr_path());
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName("cli_data_spring_cyl.vtp");
    reader->Update();
    vtkDataArray* s = reader->GetOutput()->GetCellData()->GetArray("symmetric_stretch");
    ASSERT_NE(s, nullptr);
    stretch.emplace_back();
    for(vtkIdType f = 0; f < s->GetNumberOfTuples(); ++f)
      stretch.back().push_back(s->GetComponent(f, 0));
    vtkDataArray* u = reader->GetOutput()->GetPointData()->GetArray("u");
    std::size_t at_zero = 0;
    for(vtkIdType i = 0; i < u->GetNumberOfTuples(); ++i)
      at_zero += u->GetComponent(i, 0) == 0.0;
    if(!origin.empty())
      EXPECT_GE(at_zero, 1u);
  }
  ASSERT_EQ(stretch[0].size(), stretch[1].size());
  double worst = 0;
  for(std::size_t f = 0; f < stretch[0].size(); ++f)
    worst = std::max(worst, std::abs(stretch[1][f] - stretch[0][f]) / stretch[0][f]);
  EXPECT_LT(worst, 1e-9);
}

TEST(CommandLineData, BrokenVtpFilesFailWithTheirReasonAndWriteNothing)
{
  Mesh mesh;
  SMP::make_straight_tube(mesh, 1.0, 4.0, 8, 4);
  std::filesystem::create_directories("cli_data_broken");
  write_broken_vtk_files(mesh, "cli_data_broken");
  for(const char* name : {"broken_lines.vtp", "broken_quad.vtp", "broken_truncated.vtp", "broken_corrupt_zlib.vtp",
                          "broken_short_array.vtp", "broken_unstructured.vtk"})
  {
    std::remove("cli_data_broken_cyl.obj");
    EXPECT_EQ(run_tool(std::string("cli_data_broken/") + name + " -o cli_data_broken_cyl.obj"), 1) << name;
    const std::string said = text_of(stderr_path());
    EXPECT_NE(said.find(name), std::string::npos) << said;
    EXPECT_EQ(said.find("ERROR: In"), std::string::npos) << said; // VTK's own print
    EXPECT_FALSE(std::filesystem::exists("cli_data_broken_cyl.obj")) << name;
  }
}

#endif // CGAL_CYLINDRICAL_HAVE_VTK
