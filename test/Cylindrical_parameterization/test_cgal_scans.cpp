// Real scans: the tubes of CGAL's own data set (Debian's libcgal-demo, which
// cmake/install_dependencies.sh installs), read from their files as a user would, mapped
// with every method; every result passes the checker and the independent oracle without
// a flipped face, and the progressive method, which minimizes the symmetric stretch,
// ends below the linear map.
#include "independent_map_oracle.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cut_and_glue_cylindrical_parameterizer_3.h>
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

const char* const scans[] = {"ChineseDragon-10kv", "blade", "triangular_hole"};

/// Extracts the scans into a folder of the test's own (CTest runs tests in parallel) and
/// removes it at the end.
class CgalScans : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ASSERT_TRUE(std::filesystem::exists(cgal_data))
      << cgal_data << " is missing: run cmake/install_dependencies.sh (Debian package libcgal-demo)";
    m_folder = std::string("cgal_scans_") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(m_folder);
    std::string members;
    for(const char* scan : scans)
      members += std::string(" data/meshes/") + scan + ".off";
    ASSERT_EQ(std::system(("tar -xzf " + std::string(cgal_data) + " -C " + m_folder + members).c_str()), 0);
  }
  void TearDown() override { std::filesystem::remove_all(m_folder); }
  void read(const char* scan, Mesh& mesh) const
  {
    const auto reading = SMP::IO::read_tubular_mesh(m_folder + "/data/meshes/" + scan + ".off", mesh);
    ASSERT_TRUE(reading.check.is_valid()) << scan << ": " << reading.check.message;
  }

private:
  std::string m_folder;
};

/// Maps `mesh` at its automatic height; expects `expected`, and when it is OK a map that
/// the checker and the independent oracle accept, without a flipped face.
template <class Parameterizer, class... Options>
Mapped map_and_check(Mesh& mesh, const std::string& what, SMP::Error_code expected, Options... options)
{
  const auto bhd = SMP::first_boundary_halfedge(mesh);
  const UV_map uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv_" + what).first;
  const Turns_map turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns_" + what, 0).first;
  Parameterizer parameterizer(turns, options...);
  Mapped m;
  const SMP::Error_code code = parameterizer.parameterize(mesh, bhd, uv);
  EXPECT_EQ(code, expected) << what << ": " << parameterizer.report().message;
  if(code != SMP::OK)
    return m;
  m.height = parameterizer.report().height;
  const auto check = SMP::check_cylindrical_parameterization(mesh, bhd, uv, turns, m.height);
  EXPECT_TRUE(check.valid) << what << ": " << check.message;
  const auto oracle = independent_oracle::check_map_independently(mesh, bhd, uv, turns, m.height);
  EXPECT_TRUE(oracle.valid) << what << ": " << oracle.message;
  m.distortion = SMP::measure_cylindrical_distortion(mesh, uv, turns, m.height);
  EXPECT_EQ(m.distortion.flipped_faces, 0u) << what;
  return m;
}

using Linear = SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map>;
using Glue = SMP::Cut_and_glue_cylindrical_parameterizer_3<Mesh, Turns_map>;
const auto automatic = SMP::parameters::automatic_cylinder_height(true);

} // namespace

TEST_F(CgalScans, EveryTubeOfCgalsDataMapsWithBothMethods)
{
  for(const char* scan : scans)
  {
    Mesh mesh;
    read(scan, mesh);
    const std::string name(scan);
    const Mapped linear = map_and_check<Linear>(mesh, name + "/linear", SMP::OK, automatic);
    const Mapped progressive =
      map_and_check<SMP::Cylindrical_parameterizer_3<Mesh, Turns_map>>(mesh, name + "/progressive", SMP::OK, automatic);
    EXPECT_NEAR(linear.height, progressive.height, 1e-10 * progressive.height) << scan;
    EXPECT_LT(progressive.distortion.symmetric_stretch, linear.distortion.symmetric_stretch) << scan;
  }
}

TEST_F(CgalScans, CotangentWeightsFoldOnTheDragonOnly)
{
  // The discrete conformal map folds where the dragon's scan has obtuse triangles; the
  // driver reports it (the checker rejects the result) instead of returning it.
  for(const char* scan : scans)
  {
    Mesh mesh;
    read(scan, mesh);
    const bool dragon = std::string(scan) == "ChineseDragon-10kv";
    map_and_check<Linear>(mesh, std::string(scan) + "/cotangent", dragon ? SMP::ERROR_NO_1_TO_1_MAPPING : SMP::OK,
                          automatic.cylindrical_weights(SMP::Cylindrical_weights::Cotangent));
  }
}

TEST_F(CgalScans, CutAndGlueMapsEveryScanExceptArapOnTheDragon)
{
  // ARAP's planar map of the dragon's cut disk folds (face 44 among others): the
  // fold-free optimizer cannot start from it. Mean value coordinates never fold.
  for(const char* scan : scans)
  {
    Mesh mesh;
    read(scan, mesh);
    const bool dragon = std::string(scan) == "ChineseDragon-10kv";
    map_and_check<Glue>(mesh, std::string(scan) + "/cut and glue (MVC)", SMP::OK,
                        SMP::Cut_and_glue_planar_method::Mean_value_coordinates, automatic);
    map_and_check<Glue>(mesh, std::string(scan) + "/cut and glue (ARAP)", dragon ? SMP::ERROR_NO_1_TO_1_MAPPING : SMP::OK,
                        SMP::Cut_and_glue_planar_method::ARAP, automatic);
  }
}
