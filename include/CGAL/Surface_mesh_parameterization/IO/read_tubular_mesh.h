// Reads a tube from any file CGAL's IO reads (OFF, OBJ, PLY, STL, ...), through a polygon
// soup so that broken files (non-manifold edges, mixed polygons, NaNs) are reported with
// their precise defect instead of failing inside the mesh builder, and repairs the one
// defect the paper repairs. A file is never trusted: a header announcing more elements
// than the file can hold is refused before anything is allocated for them.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_READ_TUBULAR_MESH_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_READ_TUBULAR_MESH_H

#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_from_polygon_soup.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Untrusted_file.h>

#include <CGAL/IO/polygon_soup_io.h>

#include <cctype>
#include <fstream>
#include <new>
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
/// The format follows the extension (`.off`, `.obj`, `.ply`, `.stl`, `.ts`, any case).
/// On any failure `check` says why and `tm` is left empty: `ERROR_EMPTY_MESH` for a file
/// that cannot be opened, is empty, has no known extension, cannot be parsed, is
/// truncated or announces more elements than it holds (each with its own message, which
/// names the file); `ERROR_DEGENERATE_INPUT` for a NaN or infinite coordinate, even one
/// the parser stops at; `ERROR_OUT_OF_MEMORY`; or the verdict of
/// `check_tubular_polygon_soup()` and `check_tubular_mesh()`.
template <class TriangleMesh>
Tubular_mesh_reading read_tubular_mesh(const std::string& path, TriangleMesh& tm, bool repair = true)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  namespace untrusted = Surface_mesh_parameterization::internal::Cylindrical;
  const auto reading_failure = [](Error_code code, Tube_defect defect, const std::string& message) {
    return Surface_mesh_parameterization::internal::Cylindrical::make_defect(code, defect, message);
  };
  Tubular_mesh_reading result;
  clear(tm);

  std::size_t bytes = 0;
  {
    std::ifstream probe(path, std::ios::binary | std::ios::ate);
    if(!probe)
    {
      result.check = reading_failure(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh, "cannot open '" + path + "'");
      return result;
    }
    const std::streamoff end = probe.tellg();
    bytes = end > 0 ? static_cast<std::size_t>(end) : 0;
  }
  if(bytes == 0)
  {
    result.check = reading_failure(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh, "'" + path + "' is empty");
    return result;
  }
  const std::string ext = untrusted::lower_case_extension(path);
  if(ext != "off" && ext != "obj" && ext != "ply" && ext != "stl" && ext != "ts")
  {
    result.check = reading_failure(
      ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
      "cannot read '" + path + "': " + (ext.empty() ? std::string("no file extension") : "unknown extension '." + ext + "'") +
        " (the format is told by the extension: .off, .obj, .ply, .stl or .ts)");
    return result;
  }
  std::string format = ext;
  for(char& c : format)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if(ext == "stl")
    if(const std::size_t bad = untrusted::binary_stl_non_finite_corners(path, bytes))
    {
      result.check = reading_failure(ERROR_DEGENERATE_INPUT, Tube_defect::Non_finite_point,
                                     "'" + path + "': " + std::to_string(bad) +
                                       " facet corners have NaN or infinite coordinates");
      return result;
    }
  if(ext == "ply")
  {
    const std::string problem = untrusted::check_ply_structure(path, bytes);
    if(!problem.empty())
    {
      result.check = reading_failure(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
                                     "cannot read '" + path + "': " + problem);
      return result;
    }
  }

  untrusted::Bounded_vector<Point, 3> points;
  untrusted::Bounded_vector<untrusted::Bounded_vector<std::size_t, 1>, 1> polygons;
  bool parsed = false;
  try
  {
    const untrusted::File_size_scope bound(bytes);
    // ASCII OFF, the package's own format, by our strict reader; the rest by CGAL's.
    untrusted::Off_reading off = untrusted::Off_reading::Not_handled;
    if(ext == "off")
    {
      std::string problem;
      off = untrusted::read_ascii_off<Point>(path, bytes, points, polygons, problem);
      if(off == untrusted::Off_reading::Not_handled)
        problem = untrusted::check_off_header(path, bytes);
      if(!problem.empty())
      {
        result.check = reading_failure(
          off == untrusted::Off_reading::Non_finite ? ERROR_DEGENERATE_INPUT : ERROR_EMPTY_MESH,
          off == untrusted::Off_reading::Non_finite ? Tube_defect::Non_finite_point : Tube_defect::Empty_mesh,
          "cannot read '" + path + "': " + problem);
        return result;
      }
    }
    parsed = (off == untrusted::Off_reading::Read) ||
             CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  }
  catch(const untrusted::Count_exceeds_file& e)
  {
    result.check = reading_failure(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
                                   "cannot read '" + path + "': truncated or corrupt " + format + " file (it asks for " +
                                     std::to_string(e.count) + " elements, more than its " +
                                     std::to_string(bytes) + " bytes can hold)");
    return result;
  }
  catch(const std::bad_alloc&)
  {
    result.check = reading_failure(ERROR_OUT_OF_MEMORY, Tube_defect::Empty_mesh,
                                   "out of memory while reading '" + path + "'");
    return result;
  }
  catch(...)
  {
    parsed = false;
  }
  if(!parsed)
  {
    if(ext != "stl" && untrusted::has_non_finite_number_token(path))
      result.check = reading_failure(ERROR_DEGENERATE_INPUT, Tube_defect::Non_finite_point,
                                     "cannot read '" + path + "': a coordinate is NaN or infinite");
    else
      result.check = reading_failure(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
                                     "cannot read '" + path + "': not a valid " + format + " file (or truncated)");
    points.clear();
    polygons.clear();
    return result;
  }
  result.read = true;
  const Tubular_mesh_from_soup built = tubular_mesh_from_polygon_soup(points, polygons, tm, repair);
  result.check = built.check;
  result.repaired_edges = built.repaired_edges;
  if(result.check.code == ERROR_OUT_OF_MEMORY) // the file's name tells the user more
    result.check.message = "out of memory while checking '" + path + "'";
  return result;
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_READ_TUBULAR_MESH_H
