// Writes the seed corpus of the fuzz target (test/fuzz/corpus/): small valid tubes of
// several shapes and in every format the reader knows, one file per broken input of the
// tests, the repairable tube, and a few broken files (VTK ones too, when built with VTK).
// Every file stays under 20 KB.
// Run once and commit the output; re-run when the broken inputs change:
//   fuzz_make_seed_corpus test/fuzz/corpus
#include "../Cylindrical_parameterization/broken_inputs.h"
#ifdef CGAL_CYLINDRICAL_HAVE_VTK
#include "../Cylindrical_parameterization/vtk_test_files.h"

#include <CGAL/Surface_mesh.h>
#include <vtkPolyDataWriter.h>
#endif

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace TS = CGAL::Surface_mesh_parameterization::test_surfaces;
using Point = CGAL::Simple_cartesian<double>::Point_3;

namespace {

std::string folder;

void write_off(const std::string& name, const TS::Polygon_soup& soup, int precision)
{
  std::ofstream out(folder + "/" + name);
  out.precision(precision);
  out << "OFF\n" << soup.points.size() << ' ' << soup.polygons.size() << " 0\n";
  for(const auto& p : soup.points)
    out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(const auto& f : soup.polygons)
  {
    out << f.size();
    for(std::size_t v : f)
      out << ' ' << v;
    out << '\n';
  }
}

void write_seed_text(const std::string& name, const std::string& text)
{
  std::ofstream(folder + "/" + name, std::ios::binary) << text;
}

TS::Polygon_soup tube(SMP::Tube_shape shape, int n_around, int n_along)
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  SMP::make_tube_soup(shape, n_around, n_along, points, triangles);
  TS::Polygon_soup soup;
  soup.points = points;
  for(const auto& t : triangles)
    soup.polygons.push_back({t[0], t[1], t[2]});
  return soup;
}

void write_in_other_formats(const std::string& stem, const TS::Polygon_soup& soup)
{
  std::vector<Point> points;
  for(const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  const auto precision = CGAL::parameters::stream_precision(8);
  CGAL::IO::write_polygon_soup(folder + "/" + stem + ".obj", points, soup.polygons, precision);
  CGAL::IO::write_PLY(folder + "/" + stem + "_ascii.ply", points, soup.polygons,
                      CGAL::parameters::use_binary_mode(false).stream_precision(8));
  CGAL::IO::write_PLY(folder + "/" + stem + "_binary.ply", points, soup.polygons,
                      CGAL::parameters::use_binary_mode(true));
  CGAL::IO::write_STL(folder + "/" + stem + "_ascii.stl", points, soup.polygons,
                      CGAL::parameters::use_binary_mode(false).stream_precision(8));
  // A binary STL whose header starts with none of the words the target sniffs.
  TS::write_soup_binary_stl(folder + "/" + stem + "_binary.stl", soup, "BINARY STL seed of fuzz_tube_file");
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 2)
  {
    std::fprintf(stderr, "usage: fuzz_make_seed_corpus FOLDER\n");
    return 2;
  }
  folder = argv[1];
  // valid tubes, the smallest possible first (3 around, one ring of faces)
  write_off("valid_straight_3x1.off", tube(SMP::Tube_shape::Straight, 3, 1), 17);
  write_off("valid_straight_4x2.off", tube(SMP::Tube_shape::Straight, 4, 2), 17);
  write_off("valid_straight_8x6.off", tube(SMP::Tube_shape::Straight, 8, 6), 17);
  write_off("valid_knot_10x20.off", tube(SMP::Tube_shape::Knot, 10, 20), 8);
  write_off("valid_bow_12x10.off", tube(SMP::Tube_shape::Bow, 12, 10), 8);
  write_off("valid_head_12x10.off", tube(SMP::Tube_shape::Head, 12, 10), 8);
  write_off("valid_screwdriver_8x16.off", tube(SMP::Tube_shape::Screwdriver, 8, 16), 8);
  write_off("valid_spring_6x30.off", tube(SMP::Tube_shape::Spring, 6, 30), 8);
  write_off("valid_star_pipe_10x8.off", tube(SMP::Tube_shape::Star_pipe, 10, 8), 8);
  write_in_other_formats("valid_straight_6x3", tube(SMP::Tube_shape::Straight, 6, 3));
  write_off("repairable_boundary_ear.off", TS::make_repairable_boundary_ear(), 8);

  // the broken inputs of the tests, one defect each
  write_off("broken_disk.off", TS::make_broken_disk(), 6);
  write_off("broken_sphere.off", TS::make_broken_sphere(), 6);
  write_off("broken_torus.off", TS::make_broken_torus(), 6);
  write_off("broken_three_boundaries.off", TS::make_broken_three_boundaries(), 6);
  write_off("broken_two_components.off", TS::make_broken_two_components(), 5);
  write_off("broken_nonmanifold_vertex.off", TS::make_broken_nonmanifold_vertex(), 6);
  write_off("broken_nonmanifold_edge.off", TS::make_broken_nonmanifold_edge(), 6);
  write_off("broken_quad_face.off", TS::make_broken_quad_face(), 6);
  write_off("broken_nan_point.off", TS::make_broken_nan_point(), 6);
  write_off("broken_degenerate_face.off", TS::make_broken_degenerate_face(), 17);
  write_off("broken_genus_one.off", TS::make_broken_genus_one(), 6);
  TS::Polygon_soup duplicate = tube(SMP::Tube_shape::Straight, 6, 3);
  duplicate.polygons.push_back(duplicate.polygons[5]);
  write_off("broken_duplicate_face.off", duplicate, 8);

  // broken files
  write_seed_text("broken_truncated.off", "OFF\n8 8 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n1 0 1\n0 1 1\n");
  write_seed_text("broken_huge_counts.off", "OFF\n2000000000 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  write_seed_text("broken_huge_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1500000000 0 1 2\n");
  write_seed_text("broken_infinite.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n");
  write_seed_text("broken_huge_count.ply", "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\n"
                                      "property float y\nproperty float z\nelement face 1\n"
                                      "property list uchar int vertex_indices\nend_header\n0 0 0\n");
#ifdef CGAL_CYLINDRICAL_HAVE_VTK
  // VTK files with point data: valid ones (appended zlib as VMTK writes, and legacy),
  // and one per defect the VTK reader refuses
  CGAL::Surface_mesh<Point> small;
  SMP::make_tube(SMP::Tube_shape::Straight, 6, 3, small);
  write_vtp(polydata_of(small), folder + "/valid_straight_6x3_appended_zlib.vtp");
  write_broken_vtk_files(small, folder);
#endif
  return 0;
}
