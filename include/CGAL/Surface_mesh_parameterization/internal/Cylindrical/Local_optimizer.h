// The local optimization of one vertex inside its lifted 1-ring (doc/design.md, "The progressive
// method", step 4): minimize the sum of the symmetric stretch energies of the ring's
// faces over the position of the centre, which never leaves the kernel. This is the hot
// loop of the progressive parameterizer, so one call allocates nothing once its object
// has seen a ring of that degree, and a step costs a few dozen flops per face.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_LOCAL_OPTIMIZER_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_LOCAL_OPTIMIZER_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Free_corner_batch.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Star_kernel.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Symmetric_stretch.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// \brief the symmetric stretch energy of the faces of `ring` with its centre at `p`:
/// the sum over the faces of `A3D · (Γ² + γ² + Γ⁻² + γ⁻²)/4`, the surface scaled by
/// `ring.scale`; `+infinity` when a face is not positively oriented (in floating point).
inline double ring_energy(const Lifted_ring& ring, const Vec2& p)
{
  double e = 0;
  for(std::size_t i = 0, faces = ring.number_of_faces(); i < faces; ++i) {
    const std::size_t j = ring.next(i);
    e += symmetric_stretch_energy(p, ring.points[i], ring.points[j],
                                  ring.centre_3, ring.points_3[i], ring.points_3[j], ring.scale);
  }
  return e;
}

/// Options of `Local_optimizer`.
struct Local_optimizer_options
{
  int max_iterations = 20;         ///< accepted steps at most
  double relative_tolerance = 1e-10; ///< stop after a step that decreases the energy by less than this fraction
  int max_backtracking = 40;       ///< step halvings at most in one line search
  /// near the minimum, one last Newton step on the strength of the gradient (see
  /// `Local_optimizer`); without it the position converges to the square root of the
  /// precision only, which is enough for a vertex that moves again later
  bool final_newton_step = true;
  /// verify the final point exactly (`is_strictly_inside_kernel`); off only for a caller
  /// that verifies the move itself, exactly, before it keeps it
  bool exact_check = true;
};

/// How `Local_optimizer::optimize` stopped.
enum Local_optimization_status
{
  LOCAL_OPTIMIZATION_CONVERGED,          ///< tiny decrease, or a stationary point
  LOCAL_OPTIMIZATION_MAX_ITERATIONS,     ///< `max_iterations` steps taken
  LOCAL_OPTIMIZATION_LINE_SEARCH_FAILED, ///< no acceptable step along a descent direction
  LOCAL_OPTIMIZATION_EXACT_CHECK_REFUSED,///< the last point passed the floating-point test but not the exact one
  LOCAL_OPTIMIZATION_INVALID_START       ///< the start is not inside the kernel (in floating point), or a surface triangle is degenerate
};

/// The result of `Local_optimizer::optimize`.
struct Local_optimization_result
{
  Vec2 point{{0, 0}};   ///< the start, or a point strictly inside the kernel (exactly verified)
  double energy_before = std::numeric_limits<double>::infinity();
  /// At `point`; not above `energy_before` but for rounding (a last step is taken at the
  /// noise level of the energy, guided by the gradient).
  double energy_after = std::numeric_limits<double>::infinity();
  int iterations = 0;   ///< accepted steps
  Local_optimization_status status = LOCAL_OPTIMIZATION_INVALID_START;
};

/// \brief minimizes the symmetric stretch of a lifted 1-ring over the position of its
/// centre, without leaving the kernel.
///
/// Newton's method with the exact Hessian (shifted to positive definite when it is not,
/// or the gradient when even that fails), and an Armijo backtracking line search whose
/// first trial stays short of the nearest kernel edge along the direction (the energy
/// is infinite on it). Trial points must pass a floating-point orientation test with a
/// safety margin covering its rounding; the final point is then verified exactly
/// (`is_strictly_inside_kernel`, unless `Local_optimizer_options::exact_check` is off),
/// and if it fails the previous point (verified in turn) or the start is returned
/// instead. Near the minimum, where the energy no longer resolves the decrease, one last
/// Newton step is taken on the strength of the gradient, so that the position converges
/// to the precision of the coordinates rather than to its square root
/// (`Local_optimizer_options::final_newton_step`). An open fan (boundary vertex) keeps
/// the `y` of its start: only `x` moves.
///
/// Coordinates are taken relative to the start point, so the accuracy depends on the
/// size of the ring, not on its position on the unrolled cylinder.
///
/// An object holds scratch buffers: reuse it to avoid allocations; not thread safe.
class Local_optimizer
{
public:
  explicit Local_optimizer(const Local_optimizer_options& options = Local_optimizer_options())
    : m_options(options)
  {}

  const Local_optimizer_options& options() const { return m_options; }
  void set_options(const Local_optimizer_options& options) { m_options = options; }

  /// \brief moves the centre of `ring` from `start` to a position of lower energy.
  /// \pre `start` is strictly inside the kernel of `ring` (for an open fan, on its line);
  /// the surface triangles are not degenerate. Otherwise the result is the start with
  /// status `LOCAL_OPTIMIZATION_INVALID_START`.
  Local_optimization_result optimize(const Lifted_ring& ring, const Vec2& start)
  {
    Local_optimization_result result;
    result.point = start;
    if(!setup(ring, start)) return result;
    const bool free_y = ring.closed;
    const double eps = std::numeric_limits<double>::epsilon();
    double x = 0, y = 0, g[2] = {0, 0}, h[3] = {0, 0, 0};
    double e = value_gradient_hessian(x, y, g, h);
    result.energy_before = result.energy_after = e;
    if(!std::isfinite(e)) return result;
    result.status = LOCAL_OPTIMIZATION_MAX_ITERATIONS;
    // The point before the last accepted one, in case the last fails the exact test.
    Vec2 previous_point = start;
    double previous_energy = e;

    while(result.iterations < m_options.max_iterations) {
      // Direction.
      double dx = 0, dy = 0;
      bool newton = true, pure_newton = true;
      if(free_y) {
        if(!newton_direction(g, h, dx, dy, pure_newton)) { dx = -g[0]; dy = -g[1]; newton = pure_newton = false; }
      } else if(h[0] > 0 && std::isfinite(h[0])) {
        dx = -g[0] / h[0];
      } else {
        dx = -g[0];
        newton = pure_newton = false;
      }
      const double slope = g[0] * dx + g[1] * dy;
      if(!(slope < 0)) { result.status = LOCAL_OPTIMIZATION_CONVERGED; break; }
      // Below this the energy cannot tell a step from no step (it is quadratic in the
      // distance to the minimum, which is then about sqrt(precision) times the ring size).
      const bool at_noise_level = -slope <= 64 * eps * e;
      if(at_noise_level && (!pure_newton || !m_options.final_newton_step)) {
        result.status = LOCAL_OPTIMIZATION_CONVERGED;
        break;
      }

      // The largest step keeping every face positive (D is affine along the line).
      const double t_max = m_faces.max_positive_step(x, y, dx, dy);
      double xt = x + dx, yt = y + dy;
      if(at_noise_level) {
        // Take the full Newton step once, guided by the gradient, which is still
        // accurate: the position converges to the precision of the coordinates. Not
        // worth it when the step would not change the point.
        result.status = LOCAL_OPTIMIZATION_CONVERGED;
        if((std::max)(std::abs(dx), std::abs(dy)) <= m_margin_abs || !(t_max > 2)) break;
        const double et = trial_value(xt, yt);
        if(!(et <= e * (1 + 4 * eps))) break;
        accept(xt, yt, et, x, y, e, result, previous_point, previous_energy);
        break;
      }
      double t = newton ? (std::min)(1.0, 0.9 * t_max) : 0.5 * t_max;
      if(!std::isfinite(t) || !(t > 0)) t = 1.0;

      // Armijo backtracking; trial points must be safely inside the kernel.
      bool accepted = false;
      double et = e;
      for(int k = 0; k < m_options.max_backtracking; ++k, t *= 0.5) {
        xt = x + t * dx;
        yt = y + t * dy;
        et = trial_value(xt, yt);
        if(et <= e + 1e-4 * t * slope) { accepted = true; break; }
      }
      if(!accepted) {
        // At the noise level of the energy near a minimum, no step passes Armijo.
        result.status = (-slope <= 1e-8 * e) ? LOCAL_OPTIMIZATION_CONVERGED
                                             : LOCAL_OPTIMIZATION_LINE_SEARCH_FAILED;
        break;
      }
      const double before = e;
      accept(xt, yt, et, x, y, e, result, previous_point, previous_energy);
      g[0] = g[1] = h[0] = h[1] = h[2] = 0;
      e = value_gradient_hessian(x, y, g, h);
      if(before - e <= m_options.relative_tolerance * e) {
        result.status = LOCAL_OPTIMIZATION_CONVERGED;
        break;
      }
    }
    // The floating-point margin makes this test all but redundant; it is the guarantee.
    if(m_options.exact_check && result.iterations > 0 && !is_strictly_inside_kernel(ring, result.point)) {
      result.status = LOCAL_OPTIMIZATION_EXACT_CHECK_REFUSED;
      if(result.iterations > 1 && is_strictly_inside_kernel(ring, previous_point)) {
        result.point = previous_point;
        result.energy_after = previous_energy;
      } else {
        result.point = start;
        result.energy_after = result.energy_before;
      }
    }
    return result;
  }

private:
  // Fills m_faces in coordinates relative to `origin`; false if a surface triangle is
  // degenerate or a coordinate is not finite.
  bool setup(const Lifted_ring& ring, const Vec2& origin)
  {
    m_origin = origin;
    const std::size_t faces = ring.number_of_faces();
    if(faces == 0 || ring.points_3.size() != ring.points.size() || !m_faces.assign(ring, origin)) return false;
    double extent = 0; // of the faces' corners, which are all the ring's points
    for(const Vec2& p : ring.points)
      extent = (std::max)(extent, (std::max)(std::abs(p[0] - origin[0]), std::abs(p[1] - origin[1])));
    if(!std::isfinite(extent) || !std::isfinite(origin[0]) || !std::isfinite(origin[1])) return false;
    // Rounding of origin + offset when a trial point becomes absolute.
    m_margin_abs = 2 * std::numeric_limits<double>::epsilon() *
                   ((std::max)(std::abs(origin[0]), std::abs(origin[1])) + extent);
    return true;
  }

  // Moves to the trial point (xt, yt) of energy et.
  void accept(double xt, double yt, double et, double& x, double& y, double& e,
              Local_optimization_result& result, Vec2& previous_point, double& previous_energy) const
  {
    previous_point = result.point;
    previous_energy = result.energy_after;
    x = xt;
    y = yt;
    e = et;
    result.point = Vec2{{m_origin[0] + xt, m_origin[1] + yt}}; // yt == 0 for a fan: same y
    result.energy_after = et;
    ++result.iterations;
  }

  // The energy at (x, y), or +infinity unless every face is positive with a margin
  // covering the rounding of the floating-point orientation and of the conversion back to
  // absolute coordinates.
  double trial_value(double x, double y) const
  {
    return m_faces.value_with_margin(x, y, 16 * std::numeric_limits<double>::epsilon(), m_margin_abs);
  }

  double value_gradient_hessian(double x, double y, double g[2], double h[3]) const
  {
    return m_faces.value_gradient_hessian(x, y, g, h);
  }

  // Newton direction of the 2x2 system, the Hessian shifted to positive definite if its
  // smallest eigenvalue is not safely positive; false if it has no positive eigenvalue.
  static bool newton_direction(const double g[2], const double h[3], double& dx, double& dy, bool& pure)
  {
    const double half_trace = 0.5 * (h[0] + h[2]);
    const double disc = std::sqrt(0.25 * (h[0] - h[2]) * (h[0] - h[2]) + h[1] * h[1]);
    const double l_max = half_trace + disc, l_min = half_trace - disc;
    if(!(l_max > 0) || !std::isfinite(l_max)) return false;
    const double shift = (l_min < 1e-10 * l_max) ? 1e-3 * l_max - l_min : 0.0;
    pure = (shift == 0);
    const double a = h[0] + shift, b = h[1], c = h[2] + shift;
    const double det = a * c - b * b;
    if(!(det > 0)) return false;
    dx = -(c * g[0] - b * g[1]) / det;
    dy = -(a * g[1] - b * g[0]) / det;
    return std::isfinite(dx) && std::isfinite(dy);
  }

  Local_optimizer_options m_options;
  Free_corner_batch m_faces;
  Vec2 m_origin{{0, 0}};
  double m_margin_abs = 0;
};

/// \brief `Local_optimizer::optimize` with a per-thread optimizer.
inline Local_optimization_result optimize_in_ring(const Lifted_ring& ring, const Vec2& start,
                                                  const Local_optimizer_options& options = Local_optimizer_options())
{
  static thread_local Local_optimizer optimizer;
  optimizer.set_options(options);
  return optimizer.optimize(ring, start);
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_LOCAL_OPTIMIZER_H
