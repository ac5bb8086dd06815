// The cylinder domain and its periodic offsets. A map onto the cylinder stores, per
// vertex, (u, v) with u in [0, 1), and per halfedge an integer number of turns k: the
// edge is the helix whose unrolled u-length is u(target) - u(source) + k. This file is
// the only place that does modulo arithmetic on u; every other part of the package
// lifts, wraps and computes offsets through it.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDER_DOMAIN_TRAITS_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDER_DOMAIN_TRAITS_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/enum.h>

#include <array>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationDomain
///
/// \brief The periodic arithmetic of the cylinder of radius 1 and height `h`.
///
/// Points of the domain are `(u, v)`, `u` in `[0, 1)` (the angle over 2π) and `v` in
/// `[0, h]`. Unrolled, the cylinder is the strip `x = 2π u`, `y = v`, periodic in `x`.
/// A mesh edge maps to a helix, stored as an integer number of turns `k` per halfedge
/// with `k(opposite(h)) = -k(h)`, in the spirit of `CGAL::Periodic_2_offset_2`.
/// All functions are static: the traits carry no state.
struct Cylinder_domain_traits
{
  /// The period of `u`.
  static constexpr double period() { return 1.0; }

  /// The unrolled x-length of one turn: x = 2π u.
  static constexpr double unrolled_period() { return 6.283185307179586476925286766559; }

  /// \brief wraps `u` into `[0, 1)`.
  static double wrap(double u)
  {
    double w = u - std::floor(u);
    // `floor` of a tiny negative number gives w == 1.0 after rounding.
    return (w >= 1.0) ? 0.0 : w;
  }

  /// \brief the number of whole turns that `wrap` removes from `u`: `u = wrap(u) + turns_of(u)`.
  static int turns_of(double u) { return static_cast<int>(std::floor(u)); }

  /// \brief the unrolled u-length of a halfedge from `u_source` to `u_target` with `turns` turns.
  static double delta_u(double u_source, double u_target, int turns)
  {
    return u_target - u_source + turns;
  }

  /// \brief the turns of a halfedge whose endpoints are at `u_source` and `u_target`
  /// (both in `[0,1)`) and whose lifted u-length is `lifted_delta_u`.
  static int turns_for(double u_source, double u_target, double lifted_delta_u)
  {
    return static_cast<int>(std::lround(lifted_delta_u - (u_target - u_source)));
  }

  /// \brief the turns of the shortest helix from `u_source` to `u_target`.
  static int shortest_turns(double u_source, double u_target)
  {
    return static_cast<int>(std::lround(-(u_target - u_source)));
  }

  /// \brief lifts `u_target` next to a lifted source at `lifted_u_source` along a halfedge
  /// with `turns` turns whose source lies at `u_source` in `[0,1)`.
  static double lift(double lifted_u_source, double u_source, double u_target, int turns)
  {
    return lifted_u_source + delta_u(u_source, u_target, turns);
  }

  /// \brief the unrolled (Euclidean) point `(2π u, v)` of a lifted `(u, v)`.
  static std::array<double, 2> unroll(double u, double v) { return {unrolled_period() * u, v}; }

  /// \brief the orientation of the lifted triangle whose corner `i` lies at
  /// `(u[i] + lift[i], v[i])`, decided exactly: neither `u[i] + lift[i]` nor the
  /// determinant is rounded. This is the sign every validity decision of the package
  /// uses, on the coordinates the user reads. `COLLINEAR` if a coordinate is not finite.
  static CGAL::Orientation lifted_orientation(const std::array<double, 3>& u, const std::array<int, 3>& lift,
                                              const std::array<double, 3>& v)
  {
    for(int i = 0; i < 3; ++i)
      if(!std::isfinite(u[i]) || !std::isfinite(v[i]))
        return CGAL::COLLINEAR;
    const double a1 = u[1] - u[0], a2 = u[2] - u[0];
    const double x1 = a1 + double(lift[1] - lift[0]), x2 = a2 + double(lift[2] - lift[0]);
    const double y1 = v[1] - v[0], y2 = v[2] - v[0];
    const double det = x1 * y2 - x2 * y1;
    // Forward error of the four roundings before the products is below
    // 4 eps/2 ((|x1| + |a1|) |y2| + (|x2| + |a2|) |y1|) to first order; twice that, plus
    // the smallest normal number for underflow, is a safe static filter.
    const double bound = 4 * std::numeric_limits<double>::epsilon() *
                           ((std::abs(x1) + std::abs(a1)) * std::abs(y2) + (std::abs(x2) + std::abs(a2)) * std::abs(y1)) +
                         (std::numeric_limits<double>::min)();
    if(det > bound) return CGAL::POSITIVE;
    if(det < -bound) return CGAL::NEGATIVE;
    return exact_lifted_orientation(u, lift, v);
  }

private:
  // The rare case the filter cannot decide, apart so that the filter stays small enough to
  // be inlined where it is called (every move of the progressive method tests its faces).
  static CGAL::Orientation exact_lifted_orientation(const std::array<double, 3>& u, const std::array<int, 3>& lift,
                                                    const std::array<double, 3>& v)
  {
    typedef CGAL::Exact_rational FT;
    const FT ex1 = FT(u[1]) - FT(u[0]) + (lift[1] - lift[0]);
    const FT ex2 = FT(u[2]) - FT(u[0]) + (lift[2] - lift[0]);
    const FT ey1 = FT(v[1]) - FT(v[0]), ey2 = FT(v[2]) - FT(v[0]);
    return CGAL::sign(ex1 * ey2 - ex2 * ey1);
  }
};

namespace internal {
namespace Cylindrical {

/// The lifted u of the three corners of face `f`, starting from the wrapped u of its
/// first corner and walking its halfedges.
inline std::array<double, 3> lifted_face_u(const Tube_mesh& mesh, const Cylindrical_map& map, int f)
{
  const Triangle& t = mesh.faces[f];
  std::array<double, 3> lu;
  lu[0] = map.u[t[0]];
  lu[1] = Cylinder_domain_traits::lift(lu[0], map.u[t[0]], map.u[t[1]], map.turns[3 * f]);
  lu[2] = Cylinder_domain_traits::lift(lu[1], map.u[t[1]], map.u[t[2]], map.turns[3 * f + 1]);
  return lu;
}

/// The unrolled points (2π u, v) of the three corners of face `f`.
inline std::array<std::array<double, 2>, 3> unrolled_face(const Tube_mesh& mesh,
                                                          const Cylindrical_map& map, int f)
{
  const std::array<double, 3> lu = lifted_face_u(mesh, map, f);
  const Triangle& t = mesh.faces[f];
  std::array<std::array<double, 2>, 3> p;
  for(int i = 0; i < 3; ++i)
    p[i] = Cylinder_domain_traits::unroll(lu[i], map.v[t[i]]);
  return p;
}

/// The exact orientation of face `f` lifted from its first corner, as the user reads it:
/// corners at `(u0, v0)`, `(u1 + k0, v1)`, `(u2 + k0 + k1, v2)`.
inline CGAL::Orientation lifted_face_orientation(const Tube_mesh& mesh, const Cylindrical_map& map, int f)
{
  const Triangle& t = mesh.faces[f];
  const int k0 = map.turns[3 * f], k1 = map.turns[3 * f + 1];
  return Cylinder_domain_traits::lifted_orientation({map.u[t[0]], map.u[t[1]], map.u[t[2]]}, {0, k0, k0 + k1},
                                                    {map.v[t[0]], map.v[t[1]], map.v[t[2]]});
}

/// The sum of the unrolled u-lengths of the three halfedges of face `f`; 0 in a valid map.
inline double face_winding(const Tube_mesh& mesh, const Cylindrical_map& map, int f)
{
  const Triangle& t = mesh.faces[f];
  double s = 0;
  for(int i = 0; i < 3; ++i)
    s += Cylinder_domain_traits::delta_u(map.u[t[i]], map.u[t[(i + 1) % 3]], map.turns[3 * f + i]);
  return s;
}

} // namespace Cylindrical
} // namespace internal

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDER_DOMAIN_TRAITS_H
