// Reads a tube from any file CGAL's IO reads (OFF, OBJ, PLY, STL, ...), through a polygon
// soup so that broken files (non-manifold edges, mixed polygons, NaNs) are reported with
// their precise defect instead of failing inside the mesh builder, and repairs the one
// defect the paper repairs.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_READ_TUBULAR_MESH_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_READ_TUBULAR_MESH_H

#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <fstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace IO {

/// \ingroup PkgCylindricalParameterizationIO
/// What `read_tubular_mesh()` did.
struct Tubular_mesh_reading
{
  Tube_check_result check;        ///< the final verdict on the mesh
  std::size_t repaired_edges = 0; ///< edges split by `repair_tubular_mesh()`
  bool read = false;              ///< the file could be opened and parsed
};

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief reads `path` into `tm` (cleared first), checks that it is a tube and repairs
/// interior edges joining one boundary when `repair` is true.
///
/// On any failure `check` says why (`ERROR_EMPTY_MESH` for an unreadable or empty file,
/// with a message naming the file) and `tm` is left empty.
template <class TriangleMesh>
Tubular_mesh_reading read_tubular_mesh(const std::string& path, TriangleMesh& tm, bool repair = true)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  Tubular_mesh_reading result;
  clear(tm);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  {
    std::ifstream probe(path);
    if(!probe)
    {
      result.check = internal::Cylindrical::make_defect(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
                                                        "cannot open '" + path + "'");
      return result;
    }
  }
  bool parsed = false;
  try
  {
    parsed = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  }
  catch(...)
  {
    parsed = false;
  }
  if(!parsed)
  {
    result.check = internal::Cylindrical::make_defect(
      ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
      "cannot read '" + path + "': not a valid OFF, OBJ, PLY or STL file (or truncated)");
    return result;
  }
  result.read = true;
  result.check = check_tubular_polygon_soup(points, polygons);
  if(!result.check.is_valid())
    return result;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, tm);
  result.check = check_tubular_mesh(tm);
  if(repair && result.check.is_repairable())
  {
    result.repaired_edges = repair_tubular_mesh(tm);
    result.check = check_tubular_mesh(tm);
  }
  if(!result.check.is_valid())
    clear(tm);
  return result;
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_READ_TUBULAR_MESH_H
