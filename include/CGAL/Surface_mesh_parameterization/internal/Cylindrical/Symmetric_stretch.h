// The symmetric stretch energy of one face as a function of one free corner, with its
// exact gradient and Hessian: the objective of the local optimization of a vertex
// (doc/design.md, "The progressive method", step 4). Everything lives in the unrolled plane
// x = 2πu, y = v. The Jacobian of the affine map parameter -> surface is computed once,
// by `scaled_jacobian_of_edges`, and both the plain face energy and the free-corner
// energy are built on it.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SYMMETRIC_STRETCH_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SYMMETRIC_STRETCH_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <array>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

using Vec2 = std::array<double, 2>;

/// The Jacobian of the affine map from the parameter triangle `(p0, p1, p2)` to the
/// surface triangle, times twice the signed parameter area `D`: `tx = D·S_x`,
/// `ty = D·S_y`. Kept unnormalized so that it stays finite for degenerate triangles.
struct Scaled_jacobian
{
  Vec3 tx{{0, 0, 0}};
  Vec3 ty{{0, 0, 0}};
  double two_area = 0; ///< D = 2·(signed area of the parameter triangle)
};

/// \brief the scaled Jacobian of the face `(p0, p1, p2)` whose surface triangle has the
/// edge vectors `e1 = q1 - q0` and `e2 = q2 - q0` (already scaled by the caller).
/// Translation invariant in both the parameter and the surface points.
inline Scaled_jacobian scaled_jacobian_of_edges(const Vec2& p0, const Vec2& p1, const Vec2& p2,
                                                const Vec3& e1, const Vec3& e2)
{
  // S_x = sum q_i (y_{i+1} - y_{i+2}) / D, S_y = sum q_i (x_{i+2} - x_{i+1}) / D
  // (Sander et al. 2001); with the coefficients summing to zero, q0 drops out.
  const double x1 = p1[0] - p0[0], y1 = p1[1] - p0[1];
  const double x2 = p2[0] - p0[0], y2 = p2[1] - p0[1];
  Scaled_jacobian j;
  for(int k = 0; k < 3; ++k) {
    j.tx[k] = e1[k] * y2 - e2[k] * y1;
    j.ty[k] = e2[k] * x1 - e1[k] * x2;
  }
  j.two_area = x1 * y2 - x2 * y1;
  return j;
}

/// \brief the area of the triangle with edge vectors `e1`, `e2`.
inline double area_of_edges(const Vec3& e1, const Vec3& e2)
{
  const double nx = e1[1] * e2[2] - e1[2] * e2[1];
  const double ny = e1[2] * e2[0] - e1[0] * e2[2];
  const double nz = e1[0] * e2[1] - e1[1] * e2[0];
  return 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
}

/// \brief the symmetric stretch energy `A3D · (Γ² + γ² + Γ⁻² + γ⁻²)/4` of the face
/// `(p0, p1, p2) -> scale·(q0, q1, q2)`, where `A3D` is the scaled surface area and
/// `Γ, γ` the singular values of the map parameter -> surface. It is `A3D` exactly for
/// an isometry and larger otherwise; `+infinity` when the parameter triangle is not
/// positively oriented.
inline double symmetric_stretch_energy(const Vec2& p0, const Vec2& p1, const Vec2& p2,
                                       const Vec3& q0, const Vec3& q1, const Vec3& q2,
                                       double scale = 1.0)
{
  Vec3 e1, e2;
  for(int k = 0; k < 3; ++k) {
    e1[k] = scale * (q1[k] - q0[k]);
    e2[k] = scale * (q2[k] - q0[k]);
  }
  const Scaled_jacobian j = scaled_jacobian_of_edges(p0, p1, p2, e1, e2);
  if(!(j.two_area > 0)) return std::numeric_limits<double>::infinity();
  const double area_3 = area_of_edges(e1, e2);
  // a + c = N / D², ac - b² = (2 A3D / D)², with N = |tx|² + |ty|².
  const double n = j.tx[0] * j.tx[0] + j.tx[1] * j.tx[1] + j.tx[2] * j.tx[2] +
                   j.ty[0] * j.ty[0] + j.ty[1] * j.ty[1] + j.ty[2] * j.ty[2];
  const double d2 = j.two_area * j.two_area;
  return area_3 * 0.25 * (n / d2) * (1.0 + d2 / (4.0 * area_3 * area_3));
}

/// \brief the symmetric stretch energy of one face as a function of its free corner
/// `p = (x, y)`, the two other corners and the three surface points being fixed.
///
/// With `D(p)` twice the signed parameter area (affine in `p`), `N(p) = D²(a + c)` (a
/// quadratic in `p`) and `A3D` the scaled surface area,
/// `E(p) = A3D·N/(4D²) + N/(16·A3D)`. Coordinates are relative to an origin chosen by
/// the caller (typically the start point of the optimization, for accuracy); `p1`, `p2`
/// must be given in the same frame.
/// \pre the surface triangle is not degenerate (`surface_area() > 0`).
class Free_corner_stretch
{
public:
  Free_corner_stretch() = default;

  /// The face `(p, p1, p2) -> scale·(q0, q1, q2)`, `p` free.
  Free_corner_stretch(const Vec2& p1, const Vec2& p2,
                      const Vec3& q0, const Vec3& q1, const Vec3& q2, double scale)
  {
    Vec3 e1, e2, d;
    for(int k = 0; k < 3; ++k) {
      e1[k] = scale * (q1[k] - q0[k]);
      e2[k] = scale * (q2[k] - q0[k]);
      d[k] = e2[k] - e1[k];
    }
    // At p = (x, y): tx(p) = tx(0) + y·d, ty(p) = ty(0) - x·d.
    const Scaled_jacobian j = scaled_jacobian_of_edges(Vec2{{0, 0}}, p1, p2, e1, e2);
    const double txd = j.tx[0] * d[0] + j.tx[1] * d[1] + j.tx[2] * d[2];
    const double tyd = j.ty[0] * d[0] + j.ty[1] * d[1] + j.ty[2] * d[2];
    m_n0 = j.tx[0] * j.tx[0] + j.tx[1] * j.tx[1] + j.tx[2] * j.tx[2] +
           j.ty[0] * j.ty[0] + j.ty[1] * j.ty[1] + j.ty[2] * j.ty[2];
    m_nx = -2.0 * tyd;
    m_ny = 2.0 * txd;
    m_n2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    m_area_3 = area_of_edges(e1, e2);
    m_k1 = 0.25 * m_area_3;
    m_k2 = 1.0 / (16.0 * m_area_3);
    m_x1 = p1[0]; m_y1 = p1[1];
    m_x2 = p2[0]; m_y2 = p2[1];
  }

  /// The (scaled) surface area `A3D`: the energy of an isometric face.
  double surface_area() const { return m_area_3; }

  /// `D(p)`, twice the signed area of the parameter triangle `(p, p1, p2)`.
  double two_area(double x, double y) const
  {
    return (m_x1 - x) * (m_y2 - y) - (m_x2 - x) * (m_y1 - y);
  }
  /// `|(x1 - x)(y2 - y)| + |(x2 - x)(y1 - y)|`: the magnitude of the terms of `two_area`,
  /// which bounds its rounding error.
  double two_area_magnitude(double x, double y) const
  {
    return std::abs((m_x1 - x) * (m_y2 - y)) + std::abs((m_x2 - x) * (m_y1 - y));
  }
  /// The gradient of `D`, constant: `(y1 - y2, x2 - x1)`.
  double two_area_dx() const { return m_y1 - m_y2; }
  double two_area_dy() const { return m_x2 - m_x1; }

  /// `E(p)`, `+infinity` when `D(p) <= 0`.
  double value(double x, double y) const
  {
    const double d = two_area(x, y);
    if(!(d > 0)) return std::numeric_limits<double>::infinity();
    const double n = m_n0 + m_nx * x + m_ny * y + m_n2 * (x * x + y * y);
    return n * (m_k1 / (d * d) + m_k2);
  }

  /// `E(p)`; adds its gradient to `grad` and its Hessian `(xx, xy, yy)` to `hess`
  /// (untouched when `D(p) <= 0`, where it returns `+infinity`).
  double add_value_gradient_hessian(double x, double y, double grad[2], double hess[3]) const
  {
    const double d = two_area(x, y);
    if(!(d > 0)) return std::numeric_limits<double>::infinity();
    const double n = m_n0 + m_nx * x + m_ny * y + m_n2 * (x * x + y * y);
    const double nx = m_nx + 2.0 * m_n2 * x, ny = m_ny + 2.0 * m_n2 * y;
    const double dx = two_area_dx(), dy = two_area_dy();
    const double inv_d = 1.0 / d, inv_d2 = inv_d * inv_d;
    // E = N·u with u = k1/D² + k2: grad u = beta·grad D, Hess u = gamma·grad D grad D^T.
    const double u = m_k1 * inv_d2 + m_k2;
    const double beta = -2.0 * m_k1 * inv_d2 * inv_d;
    const double gamma = 6.0 * m_k1 * inv_d2 * inv_d2;
    grad[0] += u * nx + n * beta * dx;
    grad[1] += u * ny + n * beta * dy;
    const double diag = 2.0 * m_n2 * u;
    hess[0] += diag + 2.0 * beta * nx * dx + n * gamma * dx * dx;
    hess[1] += beta * (nx * dy + ny * dx) + n * gamma * dx * dy;
    hess[2] += diag + 2.0 * beta * ny * dy + n * gamma * dy * dy;
    return n * u;
  }

private:
  double m_x1 = 0, m_y1 = 0, m_x2 = 0, m_y2 = 0;
  double m_n0 = 0, m_nx = 0, m_ny = 0, m_n2 = 0; // N(p) = n0 + nx x + ny y + n2 (x² + y²)
  double m_k1 = 0, m_k2 = 0;                     // E = N (k1 / D² + k2)
  double m_area_3 = 0;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SYMMETRIC_STRETCH_H
