// A tube from points and triangles held in memory (a file's soup, or arrays handed over
// by another language): the soup is checked before the mesh is built, so broken input is
// reported with its precise defect instead of failing inside the mesh builder, then the
// mesh is checked and the one defect the paper repairs is repaired. The file reader and
// the Python module share this one path, so both give the same verdicts and messages.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_TUBULAR_MESH_FROM_POLYGON_SOUP_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_TUBULAR_MESH_FROM_POLYGON_SOUP_H

#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <cstddef>
#include <new>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationInput
/// What `tubular_mesh_from_polygon_soup()` did.
struct Tubular_mesh_from_soup
{
  Tube_check_result check;        ///< the final verdict on the mesh
  std::size_t repaired_edges = 0; ///< edges split by `repair_tubular_mesh()`
};

/// \ingroup PkgCylindricalParameterizationInput
///
/// \brief builds `tm` (cleared first) from `points` and `polygons` when the soup passes
/// `check_tubular_polygon_soup()`, checks it with `check_tubular_mesh()` and, when
/// `repair` is true, repairs interior edges joining one boundary.
///
/// Vertex `i` of `tm` is `points[i]` and face `f` is `polygons[f]` (up to a rotation of
/// its corners); a repair appends vertices and faces. On any failure `check` says why
/// and `tm` is left empty; running out of memory gives `ERROR_OUT_OF_MEMORY`.
template <class PointRange, class PolygonRange, class TriangleMesh>
Tubular_mesh_from_soup tubular_mesh_from_polygon_soup(const PointRange& points, const PolygonRange& polygons,
                                                      TriangleMesh& tm, bool repair = true)
{
  Tubular_mesh_from_soup result;
  clear(tm);
  try
  {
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
  }
  catch(const std::bad_alloc&)
  {
    result.check = internal::Cylindrical::make_defect(ERROR_OUT_OF_MEMORY, Tube_defect::Empty_mesh,
                                                      "out of memory while checking the mesh");
  }
  if(!result.check.is_valid())
    clear(tm);
  return result;
}

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_TUBULAR_MESH_FROM_POLYGON_SOUP_H
