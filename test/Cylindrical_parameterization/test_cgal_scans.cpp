// Real scans: the tubes of CGAL's own data set (Debian's libcgal-demo, which
// cmake/install_dependencies.sh installs), read from their files as a user would, mapped
// with both methods; every result passes the checker without a flipped face, and the
// progressive method, which minimizes the symmetric stretch, ends below the linear map.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;

namespace {

const char* const cgal_data = "/usr/share/doc/libcgal-demo/data.tar.gz";

struct Mapped
{
  double height = 0;
  SMP::Cylindrical_distortion distortion;
};

template <class Parameterizer>
Mapped map_and_check(Mesh& mesh, const char* what)
{
  const auto bhd = SMP::first_boundary_halfedge(mesh);
  const UV_map uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>(std::string("v:uv_") + what).first;
  const Turns_map turns = mesh.add_property_map<Mesh::Halfedge_index, int>(std::string("h:turns_") + what, 0).first;
  Parameterizer parameterizer(turns, SMP::parameters::automatic_cylinder_height(true));
  Mapped m;
  EXPECT_EQ(parameterizer.parameterize(mesh, bhd, uv), SMP::OK) << what << ": " << parameterizer.report().message;
  m.height = parameterizer.report().height;
  const auto check = SMP::check_cylindrical_parameterization(mesh, bhd, uv, turns, m.height);
  EXPECT_TRUE(check.valid) << what << ": " << check.message;
  m.distortion = SMP::measure_cylindrical_distortion(mesh, uv, turns, m.height);
  EXPECT_EQ(m.distortion.flipped_faces, 0u) << what;
  return m;
}

} // namespace

TEST(CgalScans, EveryTubeOfCgalsDataMapsWithBothMethods)
{
  ASSERT_TRUE(std::filesystem::exists(cgal_data))
    << cgal_data << " is missing: run cmake/install_dependencies.sh (Debian package libcgal-demo)";
  const std::string folder = "cgal_scans";
  std::filesystem::create_directories(folder);
  const char* const scans[] = {"ChineseDragon-10kv", "blade", "triangular_hole"};
  std::string members;
  for(const char* scan : scans)
    members += std::string(" data/meshes/") + scan + ".off";
  ASSERT_EQ(std::system(("tar -xzf " + std::string(cgal_data) + " -C " + folder + members).c_str()), 0);

  for(const char* scan : scans)
  {
    Mesh mesh;
    const auto reading = SMP::IO::read_tubular_mesh(folder + "/data/meshes/" + scan + ".off", mesh);
    ASSERT_TRUE(reading.check.is_valid()) << scan << ": " << reading.check.message;
    const Mapped linear = map_and_check<SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map>>(mesh, "linear");
    const Mapped progressive = map_and_check<SMP::Cylindrical_parameterizer_3<Mesh, Turns_map>>(mesh, "progressive");
    EXPECT_NEAR(linear.height, progressive.height, 1e-10 * progressive.height) << scan;
    EXPECT_LT(progressive.distortion.symmetric_stretch, linear.distortion.symmetric_stretch) << scan;
  }
  std::filesystem::remove_all(folder);
}
