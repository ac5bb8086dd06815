// The metric of the affine map from a parameter triangle (unrolled plane) to its
// surface triangle: the one computation behind every stretch measure and the energy.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_FACE_METRIC_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_FACE_METRIC_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <array>
#include <cmath>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

using Vec2 = std::array<double, 2>;

/// With S_x, S_y the Jacobian columns of the map parameter -> surface:
/// a = S_x.S_x, b = S_x.S_y, c = S_y.S_y; the singular values satisfy
/// G^2 + g^2 = a + c and G^2 g^2 = ac - b^2.
struct Face_metric
{
  double a = 0, b = 0, c = 0;
  double parameter_area = 0; ///< signed area of the parameter triangle
  double surface_area = 0;   ///< area of the (scaled) surface triangle

  double largest_singular_value() const
  {
    const double m = 0.5 * (a + c), d = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
    return std::sqrt(m + d);
  }
  double smallest_singular_value() const
  {
    const double m = 0.5 * (a + c), d = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
    return std::sqrt(std::max(0.0, m - d));
  }
};

/// The metric of face (p0, p1, p2) -> (q0, q1, q2), the surface scaled by `scale`.
inline Face_metric face_metric(const Vec2& p0, const Vec2& p1, const Vec2& p2,
                               const Vec3& q0, const Vec3& q1, const Vec3& q2, double scale)
{
  Face_metric m;
  const double two_area = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]);
  m.parameter_area = 0.5 * two_area;
  double sx[3], sy[3];
  for(int k = 0; k < 3; ++k)
  {
    sx[k] = scale * (q0[k] * (p1[1] - p2[1]) + q1[k] * (p2[1] - p0[1]) + q2[k] * (p0[1] - p1[1])) / two_area;
    sy[k] = scale * (q0[k] * (p2[0] - p1[0]) + q1[k] * (p0[0] - p2[0]) + q2[k] * (p1[0] - p0[0])) / two_area;
  }
  m.a = sx[0] * sx[0] + sx[1] * sx[1] + sx[2] * sx[2];
  m.b = sx[0] * sy[0] + sx[1] * sy[1] + sx[2] * sy[2];
  m.c = sy[0] * sy[0] + sy[1] * sy[1] + sy[2] * sy[2];
  const Vec3 e1{q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2]};
  const Vec3 e2{q2[0] - q0[0], q2[1] - q0[1], q2[2] - q0[2]};
  const Vec3 n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  m.surface_area = 0.5 * scale * scale * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  return m;
}

inline double triangle_area_3(const Vec3& q0, const Vec3& q1, const Vec3& q2)
{
  const Vec3 e1{q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2]};
  const Vec3 e2{q2[0] - q0[0], q2[1] - q0[1], q2[2] - q0[2]};
  const Vec3 n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

inline double surface_area(const Tube_mesh& mesh)
{
  double area = 0;
  for(const Triangle& t : mesh.faces)
    area += triangle_area_3(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
  return area;
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_FACE_METRIC_H
