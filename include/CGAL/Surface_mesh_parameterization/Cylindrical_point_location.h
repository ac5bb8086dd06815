// Point location in the domain of a map onto the cylinder: given (u, v), the face of the
// tube whose lifted triangle contains it, the barycentric coordinates there and the
// surface point. The lifted triangles are bucketed in a uniform grid over the unrolled
// strip, periodic in u: a face that crosses the seam is in the cells at both ends, each
// entry with the whole number of turns that brings a wrapped query into its lifted
// range. Built once, it answers a query in constant expected time.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_POINT_LOCATION_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_POINT_LOCATION_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Vertex_point_map.h>

#include <CGAL/Default.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
#ifndef DOXYGEN_RUNNING
namespace internal {
namespace Cylindrical {

/// Where a point of the domain lies: a face index and barycentric coordinates with
/// respect to its corners `faces[face][0..2]`, or `face == -1` outside `[0, h]`.
struct Lifted_location
{
  int face = -1;
  std::array<double, 3> barycentric{{0, 0, 0}};
  /// the smallest barycentric coordinate before clamping: >= 0 when the face contains
  /// the point, a tiny negative number for a point on an edge up to rounding
  double containment = -std::numeric_limits<double>::infinity();
};

/// A uniform grid of the lifted faces of a map, over `[0, 1) x [0, h]`, periodic in u.
class Lifted_face_grid
{
public:
  /// Barycentric coordinates down to `-tolerance` count as inside: a point on an edge
  /// or vertex is found in one of its faces whatever the rounding.
  static constexpr double tolerance() { return 1e-9; }

  Lifted_face_grid() = default;

  /// `cells_per_face`: the number of grid cells per face. Scan-line (geometry image)
  /// queries run as fast with 0.5 to 4; random queries are fastest with few entries
  /// per cell, 0.25 to 1 (benchmark/README.md).
  Lifted_face_grid(const Tube_mesh& mesh, const Cylindrical_map& map, double cells_per_face = 1.0)
    : m_height(map.height)
  {
    const int nf = mesh.number_of_faces();
    m_faces.resize(nf);
    for(int f = 0; f < nf; ++f)
    {
      const std::array<double, 3> lu = lifted_face_u(mesh, map, f);
      Lifted_face& r = m_faces[f];
      for(int i = 0; i < 3; ++i)
      {
        r.u[i] = lu[i];
        r.v[i] = map.v[mesh.faces[f][i]];
      }
      const double d = (r.u[1] - r.u[0]) * (r.v[2] - r.v[0]) - (r.u[2] - r.u[0]) * (r.v[1] - r.v[0]);
      r.inverse_double_area = (d != 0 && std::isfinite(d)) ? 1.0 / d : 0.0;
    }

    // Square cells in the unrolled plane (x = 2 pi u, y = v), about `cells_per_face` per face.
    const double h = (m_height > 0 && std::isfinite(m_height)) ? m_height : 1.0;
    const double unrolled_width = Cylinder_domain_traits::unrolled_period();
    const double cells = std::max(1.0, cells_per_face * std::max(1, nf));
    const double side = std::sqrt(unrolled_width * h / cells);
    m_nx = static_cast<int>(std::min(4096.0, std::max(1.0, std::round(unrolled_width / side))));
    m_ny = static_cast<int>(std::min(4096.0, std::max(1.0, std::round(h / side))));
    m_cell_v = m_ny / h;

    // Two passes (count, fill) into one array of entries sorted by cell.
    std::vector<int> count(static_cast<std::size_t>(m_nx) * m_ny + 1, 0);
    auto for_each_cell = [this](const Lifted_face& r, auto&& visit) {
      const double u_min = std::min({r.u[0], r.u[1], r.u[2]}), u_max = std::max({r.u[0], r.u[1], r.u[2]});
      const double v_min = std::min({r.v[0], r.v[1], r.v[2]}), v_max = std::max({r.v[0], r.v[1], r.v[2]});
      if(!(std::isfinite(u_min) && std::isfinite(u_max) && std::isfinite(v_min) && std::isfinite(v_max)))
        return;
      const int i0 = static_cast<int>(std::floor(u_min * m_nx));
      // a face at most one turn wide (any valid map) spans at most m_nx + 1 columns
      const int i1 = std::min(static_cast<int>(std::floor(u_max * m_nx)), i0 + m_nx);
      const int j0 = row(v_min), j1 = row(v_max);
      for(int i = i0; i <= i1; ++i)
      {
        // column i of the lifted plane is column `i - shift * m_nx` of the grid: a query
        // there at wrapped u lies in this face's lifted range at u + shift
        const int shift = Cylinder_domain_traits::turns_of((i + 0.5) / m_nx);
        const int column = i - shift * m_nx;
        for(int j = j0; j <= j1; ++j)
          visit(column + m_nx * j, shift);
      }
    };
    for(const Lifted_face& r : m_faces)
      for_each_cell(r, [&count](int cell, int) { ++count[cell + 1]; });
    for(std::size_t c = 1; c < count.size(); ++c)
      count[c] += count[c - 1];
    m_cell_start = count;
    m_entries.resize(count.back());
    for(int f = 0; f < nf; ++f)
      for_each_cell(m_faces[f], [&, f](int cell, int shift) { m_entries[count[cell]++] = {f, shift}; });
  }

  double height() const { return m_height; }
  int columns() const { return m_nx; }
  int rows() const { return m_ny; }
  std::size_t number_of_entries() const { return m_entries.size(); }

  /// Locates `(u, v)`; `u` is wrapped first. `hint`: a face to try first (the previous
  /// answer of a coherent batch). Outside `[0, h]` (or NaN) the result has `face == -1`.
  Lifted_location locate(double u, double v, int hint = -1) const
  {
    Lifted_location best;
    if(!(v >= 0 && v <= m_height) || !std::isfinite(u) || m_faces.empty())
      return best;
    const double w = Cylinder_domain_traits::wrap(u);
    if(hint >= 0 && try_face(hint, w, v, best))
      return finish(best);
    const int column = std::min(m_nx - 1, static_cast<int>(w * m_nx));
    const int r = row(v);
    if(scan_cell(column + m_nx * r, w, v, best))
      return finish(best);
    if(best.containment < -tolerance())
    {
      // rounding at a cell border, or a gap in an invalid map: widen to the 8 neighbours
      for(int dj = -1; dj <= 1; ++dj)
        for(int di = -1; di <= 1; ++di)
        {
          const int j = r + dj;
          if((di == 0 && dj == 0) || j < 0 || j >= m_ny)
            continue;
          int i = column + di;
          i = (i < 0) ? i + m_nx : (i >= m_nx ? i - m_nx : i);
          if(scan_cell(i + m_nx * j, w, v, best))
            return finish(best);
        }
    }
    return finish(best);
  }

private:
  struct Lifted_face
  {
    double u[3], v[3];
    double inverse_double_area;
  };
  struct Entry
  {
    int face;
    int shift; ///< turns added to a wrapped query u
  };

  int row(double v) const
  {
    return std::max(0, std::min(m_ny - 1, static_cast<int>(v * m_cell_v)));
  }

  /// barycentric coordinates of (u, v) in face `f`; false for a degenerate face
  bool barycentric(int f, double u, double v, std::array<double, 3>& b) const
  {
    const Lifted_face& r = m_faces[f];
    if(r.inverse_double_area == 0)
      return false;
    const double a0 = r.u[0] - u, a1 = r.u[1] - u, a2 = r.u[2] - u;
    const double c0 = r.v[0] - v, c1 = r.v[1] - v, c2 = r.v[2] - v;
    b[0] = (a1 * c2 - a2 * c1) * r.inverse_double_area;
    b[1] = (a2 * c0 - a0 * c2) * r.inverse_double_area;
    b[2] = (a0 * c1 - a1 * c0) * r.inverse_double_area;
    return true;
  }

  /// tests face `f` at lifted `u`; true when it contains the point (no better answer exists)
  bool test(int f, double u, double v, Lifted_location& best) const
  {
    std::array<double, 3> b;
    if(!barycentric(f, u, v, b))
      return false;
    const double m = std::min({b[0], b[1], b[2]});
    if(m > best.containment)
    {
      best.face = f;
      best.barycentric = b;
      best.containment = m;
    }
    return m >= 0;
  }

  bool try_face(int f, double w, double v, Lifted_location& best) const
  {
    const Lifted_face& r = m_faces[f];
    const double u_max = std::max({r.u[0], r.u[1], r.u[2]});
    // the lift of w at or below the face's right end; a face is narrower than one turn
    const double lifted = w + Cylinder_domain_traits::turns_of(u_max - w);
    return test(f, lifted, v, best);
  }

  bool scan_cell(int cell, double w, double v, Lifted_location& best) const
  {
    for(int e = m_cell_start[cell]; e < m_cell_start[cell + 1]; ++e)
      if(test(m_entries[e].face, w + m_entries[e].shift, v, best))
        return true;
    return false;
  }

  /// clamps the coordinates of the best face onto it: non-negative, summing to 1
  static Lifted_location finish(Lifted_location best)
  {
    if(best.face < 0)
      return best;
    double sum = 0;
    for(double& b : best.barycentric)
      sum += (b = std::max(0.0, b));
    for(double& b : best.barycentric)
      b /= sum;
    return best;
  }

  double m_height = 1.0;
  int m_nx = 1, m_ny = 1;
  double m_cell_v = 1.0;
  std::vector<Lifted_face> m_faces;
  std::vector<int> m_cell_start;
  std::vector<Entry> m_entries;
};

} // namespace Cylindrical
} // namespace internal
#endif // DOXYGEN_RUNNING

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief locates points of the cylinder `(u, v)` on a tube mapped onto it: the face
/// containing the point, its barycentric coordinates and the surface point.
///
/// Built once from the mesh and its map (`O(n)`), then each query takes constant
/// expected time: the lifted triangles are bucketed in a uniform grid over the unrolled
/// strip, about one cell per face, with the faces crossing the seam present at both
/// ends. It measured about 4 times faster than CGAL's AABB tree over the same lifted
/// triangles (`benchmark/README.md`). `u` is wrapped (`u = 1` is
/// `u = 0`, `u = -0.25` is `u = 0.75`); `v` must lie in `[0, h]`, its ends included. A
/// point on an edge, a vertex or a boundary row is found in one of its faces (barycentric
/// coordinates down to `-1e-9` count as inside; failing that the best face is returned,
/// its coordinates clamped onto it). The answer does not depend on the map's method:
/// any valid map (`check_cylindrical_parameterization()`) works.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexPointMap the type of the vertex point map whose value type is the
///         returned point type; by default the mesh's internal one. Its value type must
///         be constructible from three `double`s.
template <class TriangleMesh, class VertexPointMap = CGAL::Default>
class Cylindrical_point_location
{
public:
  /// the face type of the mesh
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// the vertex point map type: `VertexPointMap`, or the mesh's internal one
  using Vpm = typename CGAL::Default::Get<
    VertexPointMap, typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::type;
  /// the point type of the mesh, of the returned surface points
  using Point_3 = typename boost::property_traits<Vpm>::value_type;

  /// The answer to a query.
  struct Location
  {
    /// false exactly when `v` is outside `[0, h]` (or not a number): nothing else is set
    bool found = false;
    /// the face whose lifted triangle contains the point
    face_descriptor face;
    /// with respect to `source(halfedge(face))`, `target(halfedge(face))`,
    /// `target(next(halfedge(face)))`, as `CGAL::Polygon_mesh_processing::Face_location`;
    /// non-negative, summing to 1
    std::array<double, 3> barycentric{{0, 0, 0}};
    /// the surface point: the barycentric combination of the face's corners
    Point_3 point;
    /// index of `face` in the order of `faces(tm)`, -1 when not found
    int face_index = -1;
  };

  /// \brief builds the structure for the map `(uvmap, turns_map)` of `tm` onto the
  /// cylinder of height `height`.
  /// \tparam VertexUVMap a `ReadablePropertyMap`, key `vertex_descriptor`, value a `Point_2`
  /// \tparam HalfedgeTurnsMap a `ReadablePropertyMap`, key `halfedge_descriptor`, value `int`
  /// \param tm the tube
  /// \param uvmap `(u, v)` per vertex, `u` in `[0, 1)`, `v` in `[0, height]`
  /// \param turns_map the turns of every halfedge
  /// \param height the height `h` of the cylinder
  /// \param np optional `vertex_point_map` (of type `VertexPointMap`)
  /// \pre the map is valid and `height > 0`
  template <class VertexUVMap, class HalfedgeTurnsMap,
            class NamedParameters = parameters::Default_named_parameters>
  Cylindrical_point_location(const TriangleMesh& tm, VertexUVMap uvmap, HalfedgeTurnsMap turns_map,
                             double height, const NamedParameters& np = parameters::default_values())
  {
    CGAL_precondition(height > 0);
    const Vpm vpm = internal::Cylindrical::const_vertex_point_map(tm, np);
    internal::Cylindrical::Tube_mesh_view<TriangleMesh> view(tm, vpm);
    m_map = internal::Cylindrical::read_cylindrical_map(view, uvmap, turns_map, height);
    m_mesh = view.mesh();
    m_faces = view.face_descriptors();
    m_grid = internal::Cylindrical::Lifted_face_grid(m_mesh, m_map);
  }

  /// the height `h` of the cylinder
  double height() const { return m_map.height; }

  /// \brief locates `(u, v)`; `u` is wrapped into `[0, 1)`.
  Location locate(double u, double v) const { return make_location(m_grid.locate(u, v)); }

  /// \brief locates a point with `x()` = `u` and `y()` = `v`.
  template <class Point_2>
  Location locate(const Point_2& uv) const
  {
    return locate(CGAL::to_double(uv.x()), CGAL::to_double(uv.y()));
  }

  /// \brief locates every point of `uvs` (with `x()` = `u`, `y()` = `v`) and writes their
  /// `Location`s to `out` in order. Successive nearby queries (a scan line) are faster:
  /// each query first tries the previous answer's face.
  template <class PointRange, class OutputIterator>
  OutputIterator locate(const PointRange& uvs, OutputIterator out) const
  {
    int hint = -1;
    for(const auto& uv : uvs)
    {
      const internal::Cylindrical::Lifted_location l =
        m_grid.locate(CGAL::to_double(uv.x()), CGAL::to_double(uv.y()), hint);
      hint = l.face;
      *out++ = make_location(l);
    }
    return out;
  }

  /// \brief the surface point of a location in index form (face index, barycentrics).
  Point_3 point(int face_index, const std::array<double, 3>& b) const
  {
    const auto p = surface_point(face_index, b);
    return Point_3(p[0], p[1], p[2]);
  }

#ifndef DOXYGEN_RUNNING
  // The index-based machinery, for the geometry image and the writers of this package.
  const internal::Cylindrical::Tube_mesh& tube_mesh() const { return m_mesh; }
  const internal::Cylindrical::Cylindrical_map& cylindrical_map() const { return m_map; }
  const internal::Cylindrical::Lifted_face_grid& grid() const { return m_grid; }
  const std::vector<face_descriptor>& face_descriptors() const { return m_faces; }

  std::array<double, 3> surface_point(int f, const std::array<double, 3>& b) const
  {
    const auto& t = m_mesh.faces[f];
    const auto& p0 = m_mesh.points[t[0]];
    const auto& p1 = m_mesh.points[t[1]];
    const auto& p2 = m_mesh.points[t[2]];
    return {b[0] * p0[0] + b[1] * p1[0] + b[2] * p2[0], b[0] * p0[1] + b[1] * p1[1] + b[2] * p2[1],
            b[0] * p0[2] + b[1] * p1[2] + b[2] * p2[2]};
  }
#endif

private:
  Location make_location(const internal::Cylindrical::Lifted_location& l) const
  {
    Location r;
    if(l.face < 0)
      return r;
    r.found = true;
    r.face = m_faces[l.face];
    r.face_index = l.face;
    r.barycentric = l.barycentric;
    r.point = point(l.face, l.barycentric);
    return r;
  }

  internal::Cylindrical::Tube_mesh m_mesh;
  internal::Cylindrical::Cylindrical_map m_map;
  std::vector<face_descriptor> m_faces;
  internal::Cylindrical::Lifted_face_grid m_grid;
};

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_POINT_LOCATION_H
