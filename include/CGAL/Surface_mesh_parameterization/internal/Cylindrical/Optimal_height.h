// The symmetric stretch of a fixed map as a function of the cylinder height, in closed
// form, and the height that minimizes it. Hold the map's u and its relative height
// t = v / h fixed and let h vary: the surface is scaled by s, s² = 2πh / A, and the
// face Jacobian column along the axis by 1 / h, so the 3D-area-weighted sum of the
// face energies is E(h) = P·h² + Q (P, Q >= 0 sums over the faces) and the mean
// symmetric stretch is σ(h) = E(h) / (2πh) = (P·h + Q / h) / 2π, minimal at
// h* = sqrt(Q / P). The progressive method alternates this exact 1-D minimization with
// its vertex optimization; both lower σ, and a change of h only rescales v, which keeps
// every face's orientation.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_OPTIMAL_HEIGHT_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_OPTIMAL_HEIGHT_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Face_metric.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// Accumulates `P` and `Q` of `σ(h) = (P·h² + Q) / (2πh)` over the faces of a map
/// drawn at height `height` of a surface of total area `surface_area`.
class Height_stretch_model
{
public:
  Height_stretch_model(double height, double surface_area)
    : m_height(height),
      m_kappa(Cylinder_domain_traits::unrolled_period() / surface_area)
  {}

  /// Adds the face `(p0, p1, p2)` (unrolled plane, `y = v` at the current height) ->
  /// `(q0, q1, q2)`; returns false (and adds nothing) if it is not positively oriented.
  bool add_face(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec3& q0, const Vec3& q1, const Vec3& q2)
  {
    // a, c of the unscaled surface at the current height; along the axis t = v / h, so
    // |dq/dt|² = h²·c. G²g² from the areas (as in measure_distortion).
    const Face_metric m = face_metric(p0, p1, p2, q0, q1, q2, 1.0);
    if(!(m.parameter_area > 0) || !(m.surface_area > 0))
    {
      m_valid = false;
      return false;
    }
    const double ratio = m.surface_area / m.parameter_area;
    const double det = ratio * ratio;              // ac - b² at scale 1, current height
    const double h2 = m_height * m_height;
    // E_f(h') = A/4 · (a h'² + c h²) · (κ² + 1 / (h² det))
    const double w = 0.25 * m.surface_area * (m_kappa * m_kappa + 1.0 / (h2 * det));
    if(!std::isfinite(w) || !std::isfinite(m.a + m.c))
    {
      m_valid = false;
      return false;
    }
    m_p += w * m.a;
    m_q += w * m.c * h2;
    return true;
  }

  /// Adds the faces of `other` (a model of the same height and surface area).
  void add(const Height_stretch_model& other)
  {
    m_p += other.m_p;
    m_q += other.m_q;
    m_valid = m_valid && other.m_valid;
  }

  /// every face added was positively oriented and finite
  bool valid() const { return m_valid && m_p > 0 && m_q > 0; }

  /// `σ(h)`: the mean symmetric stretch of the map with its v rescaled to height `h`
  double stretch(double h) const
  {
    if(!valid() || !(h > 0))
      return std::numeric_limits<double>::infinity();
    return (m_p * h * h + m_q) / (Cylinder_domain_traits::unrolled_period() * h);
  }

  /// `h* = sqrt(Q / P)`, the minimizer of `σ`; the current height if not `valid()`
  double best_height() const { return valid() ? std::sqrt(m_q / m_p) : m_height; }

  double p() const { return m_p; }
  double q() const { return m_q; }

private:
  double m_height, m_kappa;
  double m_p = 0, m_q = 0;
  bool m_valid = true;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_OPTIMAL_HEIGHT_H
