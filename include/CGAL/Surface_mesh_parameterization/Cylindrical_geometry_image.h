// Cylindrical geometry images: the surface sampled on a regular Nu x Nv grid of the
// cylinder (doc/design.md: sample (i, j) at u = i/(Nu-1), v = h j/(Nv-1), so the last column
// repeats the first and the first and last rows lie on the two boundaries), its normal
// map, and its remesh as a tube with the seam joined. Nothing here writes files or
// depends on an image library: the writers are in IO/Geometry_image_files.h.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_GEOMETRY_IMAGE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_GEOMETRY_IMAGE_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_point_location.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief a surface sampled on the regular `nu x nv` grid of the cylinder.
///
/// Sample `(i, j)`, `0 <= i < nu`, `0 <= j < nv`, is the surface point at `u = i/(nu-1)`,
/// `v = h j/(nv-1)`: column `nu - 1` repeats column 0 (`u = 1` is `u = 0`), row 0 lies on
/// the first boundary (`v = 0`), row `nv - 1` on the second (`v = h`). Positions are
/// stored row by row, `x, y, z` of sample `(i, j)` at `positions[3 * (i + nu * j)]`.
struct Cylindrical_geometry_image
{
  int nu = 0;            ///< columns (around the cylinder), the last one repeating the first
  int nv = 0;            ///< rows (along the cylinder), from `v = 0` to `v = h`
  double height = 0;     ///< the cylinder's height `h`
  std::vector<float> positions;   ///< `3 * nu * nv` floats, row by row
  std::vector<int> sample_faces;  ///< per sample, the index (in `faces(tm)` order) of the face it lies on

  /// the index of sample `(i, j)` in `sample_faces` (and a third of its index in `positions`)
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(i) + static_cast<std::size_t>(nu) * j; }
  /// the position of sample `(i, j)`
  std::array<float, 3> position(int i, int j) const
  {
    const std::size_t k = 3 * index(i, j);
    return {positions[k], positions[k + 1], positions[k + 2]};
  }
  /// `u` of column `i`: `i / (nu - 1)`
  double u_of_column(int i) const { return static_cast<double>(i) / (nu - 1); }
  /// `v` of row `j`: `h j / (nv - 1)`, exactly `h` on the last row
  double v_of_row(int j) const { return j == nv - 1 ? height : height * static_cast<double>(j) / (nv - 1); }
};

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief samples the geometry image of `nu x nv` samples of a located map into
/// `image`, reusing its storage (sampling many images of one size allocates once).
/// Linear in the number of samples: 257 x 257 samples of a 50k-face map take a few
/// milliseconds (`benchmark/README.md`).
/// \pre `nu >= 2`, `nv >= 2`
template <class TriangleMesh, class VertexPointMap>
void make_cylindrical_geometry_image(const Cylindrical_point_location<TriangleMesh, VertexPointMap>& locator,
                                     int nu, int nv, Cylindrical_geometry_image& image)
{
  CGAL_precondition(nu >= 2 && nv >= 2);
  image.nu = nu;
  image.nv = nv;
  image.height = locator.height();
  image.positions.resize(3 * static_cast<std::size_t>(nu) * nv);
  image.sample_faces.resize(static_cast<std::size_t>(nu) * nv);
  const auto& grid = locator.grid();
  for(int j = 0; j < nv; ++j)
  {
    const double v = image.v_of_row(j);
    int hint = -1;
    for(int i = 0; i < nu; ++i)
    {
      const auto l = grid.locate(image.u_of_column(i), v, hint);
      hint = l.face;
      const std::size_t k = image.index(i, j);
      image.sample_faces[k] = l.face;
      // every v of the grid is in [0, h]: a sample always finds a face
      CGAL_assertion(l.face >= 0);
      const auto p = l.face >= 0 ? locator.surface_point(l.face, l.barycentric) : std::array<double, 3>{{0, 0, 0}};
      for(int c = 0; c < 3; ++c)
        image.positions[3 * k + c] = static_cast<float>(p[c]);
    }
  }
}

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief the geometry image of `nu x nv` samples of a located map.
/// \pre `nu >= 2`, `nv >= 2`
template <class TriangleMesh, class VertexPointMap>
Cylindrical_geometry_image
make_cylindrical_geometry_image(const Cylindrical_point_location<TriangleMesh, VertexPointMap>& locator,
                                int nu, int nv)
{
  Cylindrical_geometry_image image;
  make_cylindrical_geometry_image(locator, nu, nv, image);
  return image;
}

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief the geometry image of the map `(uvmap, turns_map)` of `tm` onto the cylinder of
/// height `height`; builds a `Cylindrical_point_location` (use the overload that takes
/// one to sample several images of the same map).
/// \param tm the tube
/// \param uvmap `(u, v)` per vertex
/// \param turns_map the turns of every halfedge
/// \param height the height `h` of the cylinder
/// \param nu the number of columns, the last repeating the first
/// \param nv the number of rows, from `v = 0` to `v = h`
/// \param np optional `vertex_point_map`
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap,
          class NamedParameters = parameters::Default_named_parameters>
Cylindrical_geometry_image make_cylindrical_geometry_image(const TriangleMesh& tm, VertexUVMap uvmap,
                                                           HalfedgeTurnsMap turns_map, double height,
                                                           int nu, int nv,
                                                           const NamedParameters& np = parameters::default_values())
{
  const Cylindrical_point_location<TriangleMesh> locator(tm, uvmap, turns_map, height, np);
  return make_cylindrical_geometry_image(locator, nu, nv);
}

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief the normal map of a geometry image: per sample, the unit normal
/// `P_u x P_v / |P_u x P_v|` by central differences on the grid (periodic in `u`,
/// one-sided on the boundary rows); `3 * nu * nv` floats laid out as `positions`.
/// Since the map preserves orientation, the normals point to the side the mesh's faces
/// face (outward for an outward-oriented tube). A sample whose differences vanish gets
/// the zero vector.
inline std::vector<float> geometry_image_normals(const Cylindrical_geometry_image& image)
{
  const int nu = image.nu, nv = image.nv;
  std::vector<float> normals(3 * static_cast<std::size_t>(nu) * nv, 0.f);
  if(nu < 3 || nv < 2)
    return normals;
  for(int j = 0; j < nv; ++j)
  {
    const int j0 = j == 0 ? 0 : j - 1, j1 = j == nv - 1 ? j : j + 1;
    for(int i = 0; i < nu; ++i)
    {
      // column nu - 1 is column 0: neighbours skip it
      const int c = (i == nu - 1) ? 0 : i;
      const int left = (c == 0) ? nu - 2 : c - 1, right = c + 1;
      const auto pl = image.position(left, j), pr = image.position(right, j);
      const auto pd = image.position(c, j0), pu = image.position(c, j1);
      const double du[3] = {double(pr[0]) - pl[0], double(pr[1]) - pl[1], double(pr[2]) - pl[2]};
      const double dv[3] = {double(pu[0]) - pd[0], double(pu[1]) - pd[1], double(pu[2]) - pd[2]};
      const double n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2],
                           du[0] * dv[1] - du[1] * dv[0]};
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if(!(length > 0))
        continue;
      const std::size_t k = 3 * image.index(i, j);
      for(int a = 0; a < 3; ++a)
        normals[k + a] = static_cast<float>(n[a] / length);
    }
  }
  return normals;
}

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief the triangles of the remesh of `image` as indices of its vertices: vertex
/// `i + (nu - 1) j` is sample `(i, j)`, `0 <= i < nu - 1` (column `nu - 1` is column 0,
/// so the seam is joined). Each grid quad is split along its shorter 3D diagonal; the
/// triangles are counterclockwise in `(u, v)`, so they have the orientation of the input.
/// \pre `nu >= 4` (at least three vertices per ring), `nv >= 2`
inline std::vector<std::array<std::size_t, 3>> geometry_image_triangles(const Cylindrical_geometry_image& image)
{
  CGAL_precondition(image.nu >= 4 && image.nv >= 2);
  const int ring = image.nu - 1;
  auto vertex = [ring](int i, int j) { return static_cast<std::size_t>(i == ring ? 0 : i) + static_cast<std::size_t>(ring) * j; };
  auto squared_distance = [&image](int i0, int j0, int i1, int j1) {
    const auto a = image.position(i0, j0), b = image.position(i1, j1);
    double s = 0;
    for(int c = 0; c < 3; ++c)
      s += (double(a[c]) - b[c]) * (double(a[c]) - b[c]);
    return s;
  };
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(2 * static_cast<std::size_t>(ring) * (image.nv - 1));
  for(int j = 0; j + 1 < image.nv; ++j)
    for(int i = 0; i < ring; ++i)
    {
      const std::size_t a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
      if(squared_distance(i, j, i + 1, j + 1) <= squared_distance(i + 1, j, i, j + 1))
      {
        triangles.push_back({a, b, c});
        triangles.push_back({a, c, d});
      }
      else
      {
        triangles.push_back({a, b, d});
        triangles.push_back({b, c, d});
      }
    }
  return triangles;
}

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief the remesh of `image` as a triangle soup: `(nu - 1) nv` points (vertex
/// `i + (nu - 1) j` at sample `(i, j)`) and the triangles of `geometry_image_triangles()`.
/// \tparam Point_3 constructible from three `double`s
template <class Point_3>
void geometry_image_remesh(const Cylindrical_geometry_image& image, std::vector<Point_3>& points,
                           std::vector<std::array<std::size_t, 3>>& triangles)
{
  points.clear();
  points.reserve(static_cast<std::size_t>(image.nu - 1) * image.nv);
  for(int j = 0; j < image.nv; ++j)
    for(int i = 0; i + 1 < image.nu; ++i)
    {
      const auto p = image.position(i, j);
      points.push_back(Point_3(p[0], p[1], p[2]));
    }
  triangles = geometry_image_triangles(image);
}

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief clears `mesh` and fills it with the remesh of `image`: a tube of
/// `(nu - 1) nv` vertices, in the order of `geometry_image_remesh()`, and
/// `2 (nu - 1)(nv - 1)` triangles; its boundaries are rows 0 and `nv - 1`.
/// \tparam PolygonMesh a model of `MutableFaceGraph` whose point type is constructible
///         from three `double`s
/// \pre `nu >= 4`, `nv >= 2`
template <class PolygonMesh>
void geometry_image_to_mesh(const Cylindrical_geometry_image& image, PolygonMesh& mesh)
{
  using Point_3 = typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  geometry_image_remesh(image, points, triangles);
  CGAL::clear(mesh);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, mesh);
}

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief the number of triangles of the remesh of `image` that are flipped or
/// degenerate with respect to the input surface: a triangle counts when its 3D normal
/// does not have a positive dot product with the normal of the input face under each of
/// its three samples. Zero means the remesh folds nowhere against the surface it samples.
template <class TriangleMesh, class VertexPointMap>
std::size_t count_flipped_remesh_triangles(const Cylindrical_point_location<TriangleMesh, VertexPointMap>& locator,
                                           const Cylindrical_geometry_image& image)
{
  const auto& mesh = locator.tube_mesh();
  auto face_normal = [&mesh](int f) {
    const auto& t = mesh.faces[f];
    const auto &p = mesh.points[t[0]], &q = mesh.points[t[1]], &r = mesh.points[t[2]];
    const double e[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    const double g[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    return std::array<double, 3>{e[1] * g[2] - e[2] * g[1], e[2] * g[0] - e[0] * g[2], e[0] * g[1] - e[1] * g[0]};
  };
  const int ring = image.nu - 1;
  std::size_t flipped = 0;
  for(const auto& t : geometry_image_triangles(image))
  {
    std::array<std::array<float, 3>, 3> p;
    std::array<std::size_t, 3> sample;
    for(int k = 0; k < 3; ++k)
    {
      const int i = static_cast<int>(t[k] % ring), j = static_cast<int>(t[k] / ring);
      sample[k] = image.index(i, j);
      p[k] = image.position(i, j);
    }
    const double e[3] = {double(p[1][0]) - p[0][0], double(p[1][1]) - p[0][1], double(p[1][2]) - p[0][2]};
    const double g[3] = {double(p[2][0]) - p[0][0], double(p[2][1]) - p[0][1], double(p[2][2]) - p[0][2]};
    const double n[3] = {e[1] * g[2] - e[2] * g[1], e[2] * g[0] - e[0] * g[2], e[0] * g[1] - e[1] * g[0]};
    bool agrees = true;
    for(int k = 0; k < 3 && agrees; ++k)
    {
      const int f = image.sample_faces[sample[k]];
      if(f < 0)
      {
        agrees = false;
        break;
      }
      const auto m = face_normal(f);
      agrees = n[0] * m[0] + n[1] * m[1] + n[2] * m[2] > 0;
    }
    flipped += agrees ? 0 : 1;
  }
  return flipped;
}

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_GEOMETRY_IMAGE_H
