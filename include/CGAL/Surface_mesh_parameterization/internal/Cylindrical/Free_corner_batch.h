// The faces of one lifted ring as `Free_corner_stretch` terms, stored field by field so
// that two faces are evaluated at once (Double_pair.h: SSE2, or a plain pair without
// it): the hot loops of the local optimizer. Each face's terms are computed with the
// operations of `Free_corner_stretch`, in its order, and summed in face order, so every
// result is that of the face-by-face loop to the bit. The energy with its gradient and
// Hessian at a degree-6 ring: 40 to 50 ns instead of 70 to 90 ns.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_FREE_CORNER_BATCH_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_FREE_CORNER_BATCH_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Double_pair.h>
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


/// \brief the `Free_corner_stretch` terms of the faces of one ring, evaluated two at a
/// time; every result equals that of the loop over the faces, in the ring's order.
///
/// Keeps its arrays between rings: reuse an object to avoid allocations; not thread safe.
class Free_corner_batch
{
public:
  std::size_t size() const { return m_size; }

  /// The faces of `ring`, the corners relative to `origin`: face `i` is
  /// `Free_corner_stretch(points[i] - origin, points[next(i)] - origin, centre_3,
  /// points_3[i], points_3[next(i)], scale)`, computed two at a time. False if a surface
  /// triangle's area is not positive and finite (the faces are then unspecified).
  bool assign(const Lifted_ring& ring, const Vec2& origin)
  {
    using namespace double_pair;
    m_size = 0;
    const std::size_t faces = ring.number_of_faces();
    reserve(faces);
    const Pair scale = broadcast(ring.scale), two = broadcast(2.0), minus_two = broadcast(-2.0);
    const Pair half = broadcast(0.5), quarter = broadcast(0.25), one = broadcast(1.0), sixteen = broadcast(16.0);
    Pair q0[3];
    for(int k = 0; k < 3; ++k)
      q0[k] = broadcast(ring.centre_3[k]);
    for(std::size_t i = 0; i < faces; i += 2)
    {
      // the second of a last, unpaired face is a copy of it, computed and ignored
      const std::size_t f[2] = {i, i + 1 < faces ? i + 1 : i};
      const std::size_t g[2] = {ring.next(f[0]), ring.next(f[1])};
      const auto corner = [&](const std::size_t* at, int k) {
        return make(ring.points[at[0]][k] - origin[k], ring.points[at[1]][k] - origin[k]);
      };
      const Pair x1 = corner(f, 0), y1 = corner(f, 1), x2 = corner(g, 0), y2 = corner(g, 1);
      Pair e1[3], e2[3], d[3], tx[3], ty[3];
      for(int k = 0; k < 3; ++k)
      {
        e1[k] = scale * (make(ring.points_3[f[0]][k], ring.points_3[f[1]][k]) - q0[k]);
        e2[k] = scale * (make(ring.points_3[g[0]][k], ring.points_3[g[1]][k]) - q0[k]);
        d[k] = e2[k] - e1[k];
        tx[k] = e1[k] * y2 - e2[k] * y1; // the scaled Jacobian at the origin
        ty[k] = e2[k] * x1 - e1[k] * x2;
      }
      const Pair txd = tx[0] * d[0] + tx[1] * d[1] + tx[2] * d[2];
      const Pair tyd = ty[0] * d[0] + ty[1] * d[1] + ty[2] * d[2];
      const Pair cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2], cz = e1[0] * e2[1] - e1[1] * e2[0];
      const Pair area = half * sqrt(cx * cx + cy * cy + cz * cz);
      double areas[2];
      store(areas, area);
      for(std::size_t lane = 0; lane < 2 && i + lane < faces; ++lane)
        if(!(areas[lane] > 0) || !std::isfinite(areas[lane]))
          return false;
      const Pair fields[FIELDS] = {x1, y1, x2, y2,
                                   tx[0] * tx[0] + tx[1] * tx[1] + tx[2] * tx[2] + ty[0] * ty[0] + ty[1] * ty[1] + ty[2] * ty[2],
                                   minus_two * tyd, two * txd, d[0] * d[0] + d[1] * d[1] + d[2] * d[2],
                                   quarter * area, one / (sixteen * area)};
      for(int k = 0; k < FIELDS; ++k)
        store(m_data.data() + k * m_capacity + i, fields[k]);
    }
    m_size = faces;
    return true;
  }

  /// `Σ E(x, y)`, adding `Σ grad E` to `grad` and `Σ Hess E` (xx, xy, yy) to `hess`, as
  /// `Free_corner_stretch::add_value_gradient_hessian` face after face; `+infinity` if a
  /// face has `D(x, y) <= 0`, and then `grad` and `hess` are unspecified.
  double value_gradient_hessian(double x, double y, double grad[2], double hess[3]) const
  {
    using namespace double_pair;
    const Pair px = broadcast(x), py = broadcast(y), r2 = broadcast(x * x + y * y);
    const Pair one = broadcast(1.0), two = broadcast(2.0), minus_two = broadcast(-2.0), six = broadcast(6.0);
    double energy = 0;
    bool positive = true;
    for(std::size_t i = 0; i < m_size; i += 2)
    {
      const Pair x1 = field(X1, i), y1 = field(Y1, i), x2 = field(X2, i), y2 = field(Y2, i);
      const Pair k1 = field(K1, i), n2 = field(N2, i);
      const Pair d = (x1 - px) * (y2 - py) - (x2 - px) * (y1 - py);
      const Pair n = field(N0, i) + field(NX, i) * px + field(NY, i) * py + n2 * r2;
      const Pair nx = field(NX, i) + two * n2 * px, ny = field(NY, i) + two * n2 * py;
      const Pair dx = y1 - y2, dy = x2 - x1;
      const Pair inv_d = one / d, inv_d2 = inv_d * inv_d;
      const Pair u = k1 * inv_d2 + field(K2, i);
      const Pair beta = minus_two * k1 * inv_d2 * inv_d;
      const Pair gamma = six * k1 * inv_d2 * inv_d2;
      const Pair diag = two * n2 * u;
      double terms[TERMS][2];
      store(terms[D], d);
      store(terms[E], n * u);
      store(terms[GX], u * nx + n * beta * dx);
      store(terms[GY], u * ny + n * beta * dy);
      store(terms[HXX], diag + two * beta * nx * dx + n * gamma * dx * dx);
      store(terms[HXY], beta * (nx * dy + ny * dx) + n * gamma * dx * dy);
      store(terms[HYY], diag + two * beta * ny * dy + n * gamma * dy * dy);
      for(std::size_t lane = 0; lane < 2 && i + lane < m_size; ++lane)
      {
        if(!(terms[D][lane] > 0))
        {
          positive = false;
          continue;
        }
        energy += terms[E][lane];
        grad[0] += terms[GX][lane];
        grad[1] += terms[GY][lane];
        hess[0] += terms[HXX][lane];
        hess[1] += terms[HXY][lane];
        hess[2] += terms[HYY][lane];
      }
    }
    return positive ? energy : std::numeric_limits<double>::infinity();
  }

  /// `Σ E(x, y)`, or `+infinity` unless every face has `D(x, y)` above
  /// `relative · (|(x1 - x)(y2 - y)| + |(x2 - x)(y1 - y)|) + (|dD/dx| + |dD/dy|) · absolute`.
  double value_with_margin(double x, double y, double relative, double absolute) const
  {
    using namespace double_pair;
    const Pair px = broadcast(x), py = broadcast(y), r2 = broadcast(x * x + y * y);
    const Pair rel = broadcast(relative), abs_margin = broadcast(absolute);
    double energy = 0;
    for(std::size_t i = 0; i < m_size; i += 2)
    {
      const Pair x1 = field(X1, i), y1 = field(Y1, i), x2 = field(X2, i), y2 = field(Y2, i);
      const Pair a = (x1 - px) * (y2 - py), b = (x2 - px) * (y1 - py);
      const Pair d = a - b;
      const Pair margin = rel * (abs(a) + abs(b)) + (abs(y1 - y2) + abs(x2 - x1)) * abs_margin;
      const Pair n = field(N0, i) + field(NX, i) * px + field(NY, i) * py + field(N2, i) * r2;
      double terms[3][2];
      store(terms[0], d);
      store(terms[1], margin);
      store(terms[2], n * (field(K1, i) / (d * d) + field(K2, i)));
      for(std::size_t lane = 0; lane < 2 && i + lane < m_size; ++lane)
      {
        if(!(terms[0][lane] > terms[1][lane]))
          return std::numeric_limits<double>::infinity();
        energy += terms[2][lane];
      }
    }
    return energy;
  }

  /// The least `D(x, y) / -(grad D · (dx, dy))` over the faces whose `D` decreases along
  /// `(dx, dy)` (`+infinity` if none does): the step at which the first face degenerates.
  /// Without a branch per face: which faces decrease is unpredictable, and with the
  /// branches this loop took as long as the energy's with its gradient and Hessian (52k-face
  /// armadillo, one core: the splits 5 % shorter without). The copy that pairs a last,
  /// unpaired face gives its value again, which leaves the least as it is.
  double max_positive_step(double x, double y, double dx, double dy) const
  {
    using namespace double_pair;
    const Pair px = broadcast(x), py = broadcast(y), pdx = broadcast(dx), pdy = broadcast(dy);
    const Pair infinity = broadcast(std::numeric_limits<double>::infinity());
    Pair t_max = infinity;
    for(std::size_t i = 0; i < m_size; i += 2)
    {
      const Pair x1 = field(X1, i), y1 = field(Y1, i), x2 = field(X2, i), y2 = field(Y2, i);
      const Pair dd = (y1 - y2) * pdx + (x2 - x1) * pdy;
      const Pair d = (x1 - px) * (y2 - py) - (x2 - px) * (y1 - py);
      t_max = min(if_negative(dd, d / -dd, infinity), t_max);
    }
    double lanes[2];
    store(lanes, t_max);
    return (std::min)(lanes[0], lanes[1]);
  }

private:
  enum Field { X1, Y1, X2, Y2, N0, NX, NY, N2, K1, K2, FIELDS };
  enum Term { D, E, GX, GY, HXX, HXY, HYY, TERMS };

  double_pair::Pair field(Field k, std::size_t i) const
  {
    return double_pair::load(m_data.data() + k * m_capacity + i);
  }

  // room for `faces` and the copy that pairs a last, unpaired one
  void reserve(std::size_t faces)
  {
    if(m_capacity >= faces + 1)
      return;
    m_capacity = (std::max)(std::size_t(16), 2 * (faces + 1));
    m_data.assign(FIELDS * m_capacity, 0.0);
  }

  std::vector<double> m_data; // field k of face i at k * m_capacity + i
  std::size_t m_capacity = 0, m_size = 0;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_FREE_CORNER_BATCH_H
