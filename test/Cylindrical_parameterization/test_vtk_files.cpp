// Tests of the files that carry data (built with VTK only): .vtp written by VTK itself
// (binary, appended, zlib) and legacy .vtk read with their point data, an x-coordinate
// array giving the x channel of the geometry image bit for bit, vector arrays per
// component, PLY vertex properties the same, the .vtp and .ply outputs read back by VTK,
// and broken VTK files (no polygons, quads, truncated, a corrupt zlib block, an array of
// the wrong length) refused with their code, an empty mesh, and nothing on stderr.
#ifdef CGAL_CYLINDRICAL_HAVE_VTK

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_attribute_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/IO/Cylindrical_PLY.h>
#include <CGAL/Surface_mesh_parameterization/IO/VTK_tubular_mesh.h>
#include <CGAL/Surface_mesh_parameterization/IO/Vertex_attributes.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include "vtk_test_files.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Point_2 = Kernel::Point_2;
using Point_3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using Vertex = Mesh::Vertex_index;
using Halfedge = Mesh::Halfedge_index;
using UV_map = Mesh::Property_map<Vertex, Point_2>;
using Turns_map = Mesh::Property_map<Halfedge, int>;

namespace {

std::string scratch(const std::string& name)
{
  const auto folder = std::filesystem::temp_directory_path() / ("cylindrical_vtk_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  return (folder / name).string();
}

struct Map
{
  UV_map uv;
  Turns_map turns;
  double height = 0;
};

Map harmonic_map(Mesh& mesh)
{
  Map m;
  m.uv = mesh.add_property_map<Vertex, Point_2>("v:uv").first;
  m.turns = mesh.add_property_map<Halfedge, int>("h:turns", 0).first;
  SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> p(m.turns, SMP::parameters::cylinder_height(3.0));
  const Halfedge bhd = SMP::first_boundary_halfedge(mesh);
  EXPECT_EQ(p.parameterize(mesh, bhd, m.uv), SMP::OK);
  m.height = p.report().height;
  EXPECT_TRUE(SMP::check_cylindrical_parameterization(mesh, bhd, m.uv, m.turns, m.height).valid);
  return m;
}

// The samples of the 33x17 images `xs` (an attribute equal to x) and `ps` (one equal to
// the position) that differ from the geometry image's channels.
std::size_t samples_differing_from_positions(const SMP::Cylindrical_geometry_image& geometry,
                                             const SMP::Cylindrical_attribute_image& xs,
                                             const SMP::Cylindrical_attribute_image& ps)
{
  std::size_t differing = 0;
  for(int j = 0; j < 17; ++j)
    for(int i = 0; i < 33; ++i)
    {
      const auto p = geometry.position(i, j);
      differing += xs.value(i, j) != p[0];
      for(int c = 0; c < 3; ++c)
        differing += ps.value(i, j, c) != p[c];
    }
  return differing;
}

// Reads `path`, maps it, and checks that the attribute "x" (scalar) and "position"
// (vector) give the geometry image's channels bit for bit.
void expect_attributes_match_positions(const std::string& path, bool vtk)
{
  Mesh mesh;
  std::vector<SMP::IO::Vertex_attribute> attributes;
  const auto reading = vtk ? SMP::IO::read_VTK_tubular_mesh(path, mesh, attributes)
                           : SMP::IO::read_tubular_mesh_with_attributes(path, mesh, attributes);
  ASSERT_TRUE(reading.check.is_valid()) << reading.check.message;
  const auto* x = SMP::IO::find_vertex_attribute(attributes, "x");
  const auto* position = SMP::IO::find_vertex_attribute(attributes, "position");
  ASSERT_NE(x, nullptr) << SMP::IO::vertex_attribute_names(attributes);
  ASSERT_NE(position, nullptr) << SMP::IO::vertex_attribute_names(attributes);
  EXPECT_EQ(x->components, 1u);
  EXPECT_EQ(position->components, 3u);
  ASSERT_EQ(x->size(), mesh.number_of_vertices());
  const Map m = harmonic_map(mesh);
  const SMP::Cylindrical_point_location<Mesh> locator(mesh, m.uv, m.turns, m.height);
  const auto geometry = SMP::make_cylindrical_geometry_image(locator, 33, 17);
  const auto xs = SMP::make_cylindrical_attribute_image(mesh, locator, SMP::IO::make_vertex_attribute_map(mesh, *x), 33, 17);
  const auto ps =
    SMP::make_cylindrical_attribute_image(mesh, locator, SMP::IO::make_vertex_attribute_map(mesh, *position), 33, 17);
  ASSERT_EQ(xs.channels, 1u);
  ASSERT_EQ(ps.channels, 3u);
  EXPECT_EQ(samples_differing_from_positions(geometry, xs, ps), 0u) << path;
}

// Reads a broken file: the code, an empty mesh and no attributes, and VTK printed nothing.
void expect_refused(const std::string& path, SMP::Error_code code, const std::string& words)
{
  Mesh mesh;
  std::vector<SMP::IO::Vertex_attribute> attributes;
  testing::internal::CaptureStderr();
  const auto reading = SMP::IO::read_VTK_tubular_mesh(path, mesh, attributes);
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(reading.check.code, code) << reading.check.message;
  EXPECT_NE(reading.check.message.find(words), std::string::npos) << reading.check.message;
  EXPECT_EQ(mesh.number_of_vertices(), 0u);
  EXPECT_TRUE(attributes.empty());
  EXPECT_EQ(printed, "");
}

} // namespace

TEST(VTKFiles, CompressedAppendedVtpAndLegacyVtkGiveThePositionChannels)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Bent, 1200, mesh);
  const auto data = polydata_of(mesh);
  const std::string vtp = scratch("bent.vtp"), vtk = scratch("bent.vtk"), ascii = scratch("bent_ascii.vtp");
  write_vtp(data, vtp);
  write_vtp(data, ascii, true);
  // VTK wrote what VMTK writes: raw appended data, zlib
  const std::string text = file_text(vtp);
  EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(text.find("format=\"appended\""), std::string::npos);
  EXPECT_NE(text.find("encoding=\"raw\""), std::string::npos);
  auto legacy = vtkSmartPointer<vtkPolyDataWriter>::New();
  legacy->SetInputData(data);
  legacy->SetFileName(vtk.c_str());
  legacy->SetFileTypeToBinary();
  ASSERT_EQ(legacy->Write(), 1);
  expect_attributes_match_positions(vtp, true);
  expect_attributes_match_positions(ascii, true);
  expect_attributes_match_positions(vtk, true);
}

TEST(VTKFiles, PlyVertexPropertiesAreAttributes)
{
  // a PLY with x y z, a scalar "x" copy and a vector position_x/_y/_z, written by hand
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Spring, 800, mesh);
  std::ostringstream out;
  out.precision(17);
  out << "ply\nformat ascii 1.0\nelement vertex " << mesh.number_of_vertices()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty double thickness\n"
         "property double position_x\nproperty double position_y\nproperty double position_z\n"
      << "element face " << mesh.number_of_faces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for(Vertex v : vertices(mesh))
  {
    const Point_3& p = mesh.point(v);
    out << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << 0.5 << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  for(auto f : faces(mesh))
  {
    out << 3;
    for(Vertex v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
      out << ' ' << v.idx();
    out << '\n';
  }
  // "x" is the name of the coordinate: the copy is the x of "position"
  const std::string path = scratch("spring.ply");
  write_text(path, out.str());
  Mesh read;
  std::vector<SMP::IO::Vertex_attribute> attributes;
  ASSERT_TRUE(SMP::IO::read_tubular_mesh_with_attributes(path, read, attributes).check.is_valid());
  EXPECT_NE(SMP::IO::find_vertex_attribute(attributes, "thickness"), nullptr) << SMP::IO::vertex_attribute_names(attributes);
  const auto* position = SMP::IO::find_vertex_attribute(attributes, "position");
  ASSERT_NE(position, nullptr) << SMP::IO::vertex_attribute_names(attributes);
  // rename position_x into the scalar "x" the helper expects
  SMP::IO::Vertex_attribute x = *SMP::IO::find_vertex_attribute(attributes, "position_x");
  x.name = "x";
  attributes.push_back(x);
  const Map m = harmonic_map(read);
  const SMP::Cylindrical_point_location<Mesh> locator(read, m.uv, m.turns, m.height);
  const auto geometry = SMP::make_cylindrical_geometry_image(locator, 33, 17);
  const auto xs = SMP::make_cylindrical_attribute_image(read, locator, SMP::IO::make_vertex_attribute_map(read, x), 33, 17);
  const auto ps =
    SMP::make_cylindrical_attribute_image(read, locator, SMP::IO::make_vertex_attribute_map(read, *position), 33, 17);
  EXPECT_EQ(samples_differing_from_positions(geometry, xs, ps), 0u);
}

TEST(VTKFiles, VtpAndPlyOutputsAreReadBackByVTK)
{
  Mesh mesh;
  SMP::make_tube(SMP::Tube_shape::Star_pipe, 600, mesh);
  write_vtp(polydata_of(mesh), scratch("star.vtp"));
  Mesh read;
  std::vector<SMP::IO::Vertex_attribute> attributes;
  ASSERT_TRUE(SMP::IO::read_VTK_tubular_mesh(scratch("star.vtp"), read, attributes).check.is_valid());
  const Map m = harmonic_map(read);
  std::string error;
  const std::string vtp = scratch("star_cyl.vtp"), ply = scratch("star_cyl.ply");
  {
    std::ofstream out(vtp, std::ios::binary);
    ASSERT_TRUE(SMP::IO::write_cylindrical_VTP(out, read, m.uv, m.turns, m.height, attributes, error)) << error;
  }
  {
    std::ofstream out(ply, std::ios::binary);
    ASSERT_TRUE(SMP::IO::write_cylindrical_PLY(out, read, m.uv, m.turns, m.height, attributes));
  }
  const double stretch = SMP::measure_cylindrical_distortion(read, m.uv, m.turns, m.height).symmetric_stretch;

  // the .vtp by VTK's reader: u, v, the attributes, the stretch whose area-weighted mean is the map's
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(vtp.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  ASSERT_EQ(data->GetNumberOfPoints(), static_cast<vtkIdType>(read.number_of_vertices()));
  ASSERT_EQ(data->GetNumberOfPolys(), static_cast<vtkIdType>(read.number_of_faces()));
  vtkDataArray* u = data->GetPointData()->GetArray("u");
  vtkDataArray* v = data->GetPointData()->GetArray("v");
  vtkDataArray* thickness = data->GetPointData()->GetArray("thickness");
  vtkDataArray* position = data->GetPointData()->GetArray("position");
  vtkDataArray* face_stretch = data->GetCellData()->GetArray("symmetric_stretch");
  ASSERT_TRUE(u && v && thickness && position && face_stretch);
  EXPECT_EQ(position->GetNumberOfComponents(), 3);
  std::size_t differing = 0;
  for(Vertex x : vertices(read))
  {
    const vtkIdType i = static_cast<vtkIdType>(x.idx());
    differing += u->GetComponent(i, 0) != m.uv[x].x() || v->GetComponent(i, 0) != m.uv[x].y();
    differing += position->GetComponent(i, 2) != read.point(x).z();
    differing += thickness->GetComponent(i, 0) != SMP::IO::find_vertex_attribute(attributes, "thickness")->values[i];
  }
  EXPECT_EQ(differing, 0u);
  double weighted = 0, area = 0;
  for(auto f : faces(read))
  {
    const double a = CGAL::Polygon_mesh_processing::face_area(f, read);
    weighted += a * face_stretch->GetComponent(static_cast<vtkIdType>(f.idx()), 0);
    area += a;
  }
  EXPECT_NEAR(weighted / area, stretch, 1e-9 * stretch);

  // the .ply by VTK's reader (points, faces, u v as texture coordinates) and its
  // attributes by CGAL's
  auto ply_reader = vtkSmartPointer<vtkPLYReader>::New();
  ply_reader->SetFileName(ply.c_str());
  ply_reader->Update();
  vtkPolyData* ply_data = ply_reader->GetOutput();
  ASSERT_EQ(ply_data->GetNumberOfPoints(), static_cast<vtkIdType>(read.number_of_vertices()));
  EXPECT_EQ(ply_data->GetNumberOfPolys(), static_cast<vtkIdType>(read.number_of_faces()));
  vtkDataArray* tcoords = ply_data->GetPointData()->GetTCoords();
  ASSERT_NE(tcoords, nullptr);
  differing = 0;
  for(Vertex x : vertices(read))
  {
    const vtkIdType i = static_cast<vtkIdType>(x.idx());
    differing += std::abs(tcoords->GetComponent(i, 0) - m.uv[x].x()) > 1e-6 ||
                 std::abs(tcoords->GetComponent(i, 1) - m.uv[x].y()) > 1e-6 * m.height;
  }
  EXPECT_EQ(differing, 0u);
  std::vector<SMP::IO::Vertex_attribute> back;
  ASSERT_TRUE(SMP::IO::read_PLY_vertex_attributes(ply, read.number_of_vertices(), back));
  const auto* back_position = SMP::IO::find_vertex_attribute(back, "position");
  const auto* back_thickness = SMP::IO::find_vertex_attribute(back, "thickness");
  ASSERT_TRUE(back_position && back_thickness) << SMP::IO::vertex_attribute_names(back);
  EXPECT_EQ(back_position->values, SMP::IO::find_vertex_attribute(attributes, "position")->values);
  EXPECT_EQ(back_thickness->values, SMP::IO::find_vertex_attribute(attributes, "thickness")->values);
}

TEST(VTKFiles, BrokenFilesAreRefusedWithTheirCodeAndSilently)
{
  Mesh mesh;
  SMP::make_straight_tube(mesh, 1.0, 4.0, 8, 4);
  const std::string folder = scratch("broken");
  std::filesystem::create_directories(folder);
  write_broken_vtk_files(mesh, folder);
  expect_refused(folder + "/broken_lines.vtp", SMP::ERROR_EMPTY_MESH, "0 polygons");
  expect_refused(folder + "/broken_quad.vtp", SMP::ERROR_NON_TRIANGULAR_MESH, "has 4 vertices");
  expect_refused(folder + "/broken_truncated.vtp", SMP::ERROR_EMPTY_MESH, "broken_truncated.vtp");
  expect_refused(folder + "/broken_corrupt_zlib.vtp", SMP::ERROR_EMPTY_MESH, "broken_corrupt_zlib.vtp");
  expect_refused(folder + "/broken_short_array.vtp", SMP::ERROR_EMPTY_MESH, "broken_short_array.vtp");
  expect_refused(folder + "/broken_unstructured.vtk", SMP::ERROR_EMPTY_MESH, "not legacy VTK PolyData");
  expect_refused(scratch("missing.vtp"), SMP::ERROR_EMPTY_MESH, "cannot open");
}

// A legacy file cut inside its FIELD arrays (the fuzzer's input that crashed VTK's legacy
// reader, then in the caller's process): refused with its code, the process goes on, and
// a good file reads after it.
TEST(VTKFiles, LegacyFileCutInsideItsFieldDataIsRefused)
{
  Mesh mesh;
  SMP::make_straight_tube(mesh, 1.0, 4.0, 6, 3);
  auto legacy = vtkSmartPointer<vtkPolyDataWriter>::New();
  const std::string good = scratch("good_ascii.vtk"), cut = scratch("cut_field.vtk");
  legacy->SetInputData(polydata_of(mesh));
  legacy->SetFileName(good.c_str());
  ASSERT_EQ(legacy->Write(), 1);
  const std::string text = file_text(good);
  const std::size_t field = text.find("FIELD FieldData");
  ASSERT_NE(field, std::string::npos);
  write_text(cut, text.substr(0, text.find('\n', text.find('\n', field) + 1) + 10));
  expect_refused(cut, SMP::ERROR_EMPTY_MESH, "cut_field.vtk");
  std::vector<SMP::IO::Vertex_attribute> attributes;
  EXPECT_TRUE(SMP::IO::read_VTK_tubular_mesh(good, mesh, attributes).check.is_valid());
  EXPECT_EQ(mesh.number_of_vertices(), 24u); // 6 around, 4 rings
}

#endif // CGAL_CYLINDRICAL_HAVE_VTK

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Isolated_call.h>

#include <gtest/gtest.h>

#include <csignal>
#include <stdexcept>
#include <string>
#include <vector>

// The child process the VTK readers run in: what it returns comes back whole; a crash,
// an exception or a kill comes back as a failure, and the caller goes on.
TEST(IsolatedCall, CrashesAndExceptionsOfTheChildAreFailures)
{
  namespace CYL = CGAL::Surface_mesh_parameterization::internal::Cylindrical;
  const CYL::Isolated_result big = CYL::run_isolated([](bool in_child) {
    return std::string(3 << 20, in_child ? 'x' : 'p') + "end";
  });
  EXPECT_TRUE(big.completed);
  EXPECT_EQ(big.bytes.size(), (3u << 20) + 3);
  EXPECT_EQ(big.bytes.substr(big.bytes.size() - 3), "end");
  EXPECT_EQ(big.bytes[0], 'x'); // made in the child
  const CYL::Isolated_result crash = CYL::run_isolated([](bool) -> std::string {
    std::signal(SIGSEGV, SIG_DFL); // the default action, also under a sanitizer's handler
    std::raise(SIGSEGV);
    return "not reached";
  });
  EXPECT_FALSE(crash.completed);
  EXPECT_TRUE(crash.bytes.empty());
  EXPECT_NE(crash.failure.find("signal " + std::to_string(SIGSEGV)), std::string::npos) << crash.failure;
  const CYL::Isolated_result thrown = CYL::run_isolated([](bool) -> std::string { throw std::runtime_error("no"); });
  EXPECT_FALSE(thrown.completed);
  EXPECT_EQ(thrown.failure, "failed with an exception");

  CYL::Byte_writer out;
  out.put(std::vector<double>{1.5, -2.0});
  out.put(std::string("name"));
  const std::string cut = out.bytes.substr(0, out.bytes.size() - 1);
  std::vector<double> values;
  std::string name;
  CYL::Byte_reader whole(out.bytes), truncated(cut);
  EXPECT_TRUE(whole.get(values) && whole.get(name));
  EXPECT_EQ(values, (std::vector<double>{1.5, -2.0}));
  EXPECT_EQ(name, "name");
  EXPECT_TRUE(truncated.get(values));
  EXPECT_FALSE(truncated.get(name));
}
