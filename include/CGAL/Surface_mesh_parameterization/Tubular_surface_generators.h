// Analytic tubular test surfaces: a straight cylinder, a screwdriver, a pipe whose section
// morphs into a star, a bent tube, a spring, an open trefoil knot, a head and a bow. Each
// is a triangle mesh with one component and exactly two boundaries, built ring by ring from
// its start boundary by one sweep, so the tests, examples and benchmarks of the package
// share inputs whose first boundary, orientation and (for the straight tube) exact map onto
// the cylinder are known.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_TUBULAR_SURFACE_GENERATORS_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_TUBULAR_SURFACE_GENERATORS_H

#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief The analytic tubes of this header, for `make_tube()` and `make_tube_soup()`.
/// Each value names the generator `make_<shape>_...()` with its default parameters.
enum class Tube_shape
{
  Straight,    ///< `make_straight_tube()`: a cylinder of radius 1 and length 4
  Screwdriver, ///< `make_screwdriver_tube()`: a thin shaft and a handle three times as thick
  Star_pipe, ///< `make_star_pipe()`: a section morphing from a circle to a five-pointed star and back
  Bent,      ///< `make_bent_tube()`: a torus arc of 300 degrees
  Spring,    ///< `make_spring_tube()`: a helical tube of three turns
  Knot,      ///< `make_knot_tube()`: a tube along 94% of a trefoil knot
  Head, ///< `make_head_surface()`: a sphere with a nose and ears, open at the neck and the crown
  Bow   ///< `make_bow_tube()`: a tapered tube of flat elliptic section bent over 180 degrees
};

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief every value of `Tube_shape`, in declaration order, to loop over.
inline constexpr Tube_shape all_tube_shapes[] = {
  Tube_shape::Straight, Tube_shape::Screwdriver, Tube_shape::Star_pipe, Tube_shape::Bent,
  Tube_shape::Spring,   Tube_shape::Knot,        Tube_shape::Head,      Tube_shape::Bow};

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief the lower-case name of `shape` (`"straight"`, `"screwdriver"`, `"star_pipe"`,
/// `"bent"`, `"spring"`, `"knot"`, `"head"`, `"bow"`), usable in file and test names.
inline const char* tube_shape_name(Tube_shape shape)
{
  switch(shape)
  {
  case Tube_shape::Straight: return "straight";
  case Tube_shape::Screwdriver: return "screwdriver";
  case Tube_shape::Star_pipe: return "star_pipe";
  case Tube_shape::Bent: return "bent";
  case Tube_shape::Spring: return "spring";
  case Tube_shape::Knot: return "knot";
  case Tube_shape::Head: return "head";
  case Tube_shape::Bow: return "bow";
  }
  return "unknown";
}

#ifndef DOXYGEN_RUNNING
namespace internal {
namespace Cylindrical {
namespace generators {

constexpr double generator_pi = 3.14159265358979323846;

inline Vec3 operator+(const Vec3& a, const Vec3& b)
{
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a) { return (1.0 / length(a)) * a; }

/// C2 step from 0 (x <= 0) to 1 (x >= 1).
inline double smoother_step(double x)
{
  x = (std::min)(1.0, (std::max)(0.0, x));
  return x * x * x * (x * (6 * x - 15) + 10);
}

/// A tube as a map `(s, t) -> point`, periodic of period 1 in `s` (around), `t` in `[0, 1]`
/// (along, `t = 0` is the start boundary). The derivative in `s` crossed with the derivative
/// in `t` points out of the tube, so faces swept in `(s, t)` order are oriented outward.
using Tube_surface = std::function<Vec3(double s, double t)>;

struct Tube_description
{
  Tube_surface surface;
  /// Place the rings so that every strip between two rings has the same ratio of along
  /// length to around length (conformal spacing); otherwise rings are uniform in `t`.
  /// Needed where the circumference varies, so triangles stay close to equilateral.
  bool uniform_aspect;
  /// Space the points of each ring evenly by arc length; otherwise evenly in `s`.
  /// Needed where the section is not a circle.
  bool uniform_around;
};

/// The cumulated ratio along length / circumference over `t`: `tau[k]` at `t = k / K`.
/// `tau.back()` is the aspect of the whole tube (length over circumference, `L / 2πR` for
/// a straight tube), i.e. the conformal modulus of the surface divided by 2π.
struct Ring_profile
{
  std::vector<double> tau;

  double aspect() const { return tau.back(); }

  /// the `t` where `tau` reaches `fraction * aspect()`.
  double parameter_at(double fraction) const
  {
    const int K = static_cast<int>(tau.size()) - 1;
    if(fraction <= 0)
      return 0;
    if(fraction >= 1)
      return 1;
    const double target = fraction * aspect();
    const int k =
      static_cast<int>(std::upper_bound(tau.begin(), tau.end(), target) - tau.begin()) - 1;
    const int kk = (std::min)((std::max)(k, 0), K - 1);
    const double w = (target - tau[kk]) / (tau[kk + 1] - tau[kk]);
    return (kk + w) / K;
  }
};

inline Ring_profile ring_profile(const Tube_surface& f, int K = 512, int M = 128)
{
  Ring_profile profile;
  profile.tau.assign(K + 1, 0.0);
  std::vector<Vec3> previous(M), current(M);
  double previous_perimeter = 0;
  for(int k = 0; k <= K; ++k)
  {
    const double t = double(k) / K;
    for(int m = 0; m < M; ++m)
      current[m] = f(double(m) / M, t);
    double perimeter = 0;
    for(int m = 0; m < M; ++m)
      perimeter += length(current[(m + 1) % M] - current[m]);
    if(k > 0)
    {
      double along = 0;
      for(int m = 0; m < M; ++m)
        along += length(current[m] - previous[m]);
      along /= M;
      profile.tau[k] = profile.tau[k - 1] + along / (0.5 * (perimeter + previous_perimeter));
    }
    std::swap(previous, current);
    previous_perimeter = perimeter;
  }
  return profile;
}

/// The number of ring strips that makes the triangles of `n_around`-vertex rings close to
/// equilateral: the rings are staggered by half a step, so the along spacing should be
/// `sqrt(3)/2` of the around spacing.
inline int along_count(double aspect, int n_around)
{
  return (std::max)(1, static_cast<int>(std::lround(aspect * n_around * 2.0 / std::sqrt(3.0))));
}

/// `(n_around, n_along)` close to equilateral triangles and `2 * n_around * n_along` close to
/// `target_faces`.
inline std::pair<int, int> resolution_for(double aspect, int target_faces)
{
  const int n_around = (std::max)(
    3, static_cast<int>(std::lround(std::sqrt(std::sqrt(3.0) * target_faces / (4.0 * aspect)))));
  const int n_along = (std::max)(1, static_cast<int>(std::lround(target_faces / (2.0 * n_around))));
  return {n_around, n_along};
}

/// THE sweep: samples `d.surface` on `n_along + 1` rings of `n_around` points and joins
/// consecutive rings by triangles. Ring `j` is staggered by half a step per ring (point
/// `(i, j)` at `s = (i + j/2) / n_around`, or at that fraction of the ring's arc length
/// if `d.uniform_around`), and each quad is split along its short
/// diagonal, so that with the spacing of `along_count()` the triangles are equilateral.
/// Point `i + j * n_around` is point `i` of ring `j`; ring 0 is at `t = 0`, point 0 at
/// `s = 0`. `n_along == 0` chooses `along_count()`.
inline void sweep_tube(const Tube_description& d, int n_around, int n_along,
                       std::vector<Vec3>& points,
                       std::vector<std::array<std::size_t, 3>>& triangles)
{
  CGAL_precondition(n_around >= 3);
  CGAL_precondition(n_along >= 0);
  const Ring_profile profile = ring_profile(d.surface);
  if(n_along == 0)
    n_along = along_count(profile.aspect(), n_around);

  points.clear();
  triangles.clear();
  points.reserve(std::size_t(n_around) * (n_along + 1));
  triangles.reserve(2 * std::size_t(n_around) * n_along);
  // For arc-length spacing: the cumulated chord length of a fine sampling of the ring.
  const int M = (std::max)(256, 8 * n_around);
  std::vector<double> arc(M + 1);
  for(int j = 0; j <= n_along; ++j)
  {
    const double fraction = double(j) / n_along;
    const double t = d.uniform_aspect ? profile.parameter_at(fraction) : fraction;
    if(d.uniform_around)
    {
      Vec3 previous = d.surface(0, t);
      for(int m = 1; m <= M; ++m)
      {
        const Vec3 p = d.surface(double(m) / M, t);
        arc[m] = arc[m - 1] + length(p - previous);
        previous = p;
      }
    }
    const double shift = std::fmod(0.5 * j, double(n_around));
    for(int i = 0; i < n_around; ++i)
    {
      double s = std::fmod(i + shift, double(n_around)) / n_around;
      if(d.uniform_around)
      {
        const double target = s * arc[M];
        const int m = (std::min)(
          M - 1,
          static_cast<int>(std::upper_bound(arc.begin(), arc.end(), target) - arc.begin()) - 1);
        s = (m + (target - arc[m]) / (arc[m + 1] - arc[m])) / M;
      }
      points.push_back(d.surface(s, t));
    }
  }
  const std::size_t n = std::size_t(n_around);
  for(std::size_t j = 0; j < std::size_t(n_along); ++j)
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::size_t a = j * n + i, b = j * n + (i + 1) % n; // ring j
      const std::size_t c = a + n, e = b + n;                   // ring j + 1, half a step ahead
      triangles.push_back({a, b, c});
      triangles.push_back({b, e, c});
    }
}

template <class Mesh>
void tube_soup_to_mesh(const std::vector<Vec3>& points,
                       const std::vector<std::array<std::size_t, 3>>& triangles, Mesh& mesh)
{
  typedef boost::graph_traits<Mesh> GT;
  typedef typename boost::property_map<Mesh, CGAL::vertex_point_t>::type Vertex_point_map;
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point;

  CGAL::clear(mesh);
  reserve(mesh, static_cast<typename GT::vertices_size_type>(points.size()),
          static_cast<typename GT::edges_size_type>(points.size() + triangles.size()),
          static_cast<typename GT::faces_size_type>(triangles.size()));
  Vertex_point_map vpm = get(CGAL::vertex_point, mesh);
  std::vector<typename GT::vertex_descriptor> vertices;
  vertices.reserve(points.size());
  for(const Vec3& p : points)
  {
    vertices.push_back(add_vertex(mesh));
    put(vpm, vertices.back(), Point(p[0], p[1], p[2]));
  }
  std::array<typename GT::vertex_descriptor, 3> face_vertices;
  for(const std::array<std::size_t, 3>& t : triangles)
  {
    for(int i = 0; i < 3; ++i)
      face_vertices[i] = vertices[t[i]];
    CGAL_assertion_code(typename GT::face_descriptor f =)
      CGAL::Euler::add_face(face_vertices, mesh);
    CGAL_assertion(f != GT::null_face());
  }
}

template <class Mesh>
void make_tube_mesh(const Tube_description& d, int n_around, int n_along, Mesh& mesh)
{
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  sweep_tube(d, n_around, n_along, points, triangles);
  tube_soup_to_mesh(points, triangles, mesh);
}

/// Rotation-minimizing frames of a space curve `c(t)`, `t` in `[0, 1]`, by the double
/// reflection method (Wang et al. 2008) on a fixed sampling, so the frame does not depend
/// on the resolution of the tube. The first normal is `normal_hint` made orthogonal to the
/// tangent. `(T, N, B)` is right-handed. Tangents are central differences, so `c` must be
/// defined a little beyond `[0, 1]`.
class Curve_frames
{
public:
  Curve_frames(std::function<Vec3(double)> curve, const Vec3& normal_hint, int samples = 4096)
    : m_curve(std::move(curve)), m_normals(samples + 1)
  {
    Vec3 x = m_curve(0), T = tangent(0);
    m_normals[0] = normalized(normal_hint - dot(normal_hint, T) * T);
    for(int k = 0; k < samples; ++k)
    {
      const double t1 = double(k + 1) / samples;
      const Vec3 x1 = m_curve(t1), T1 = tangent(t1);
      const Vec3 r = x1 - x;
      const double c1 = dot(r, r);
      const Vec3 N_l = m_normals[k] - (2.0 / c1) * dot(r, m_normals[k]) * r;
      const Vec3 T_l = T - (2.0 / c1) * dot(r, T) * r;
      const Vec3 v = T1 - T_l;
      const double c2 = dot(v, v);
      m_normals[k + 1] = (c2 > 0) ? N_l - (2.0 / c2) * dot(v, N_l) * v : N_l;
      x = x1;
      T = T1;
    }
  }

  Vec3 point(double t) const { return m_curve(t); }

  Vec3 tangent(double t) const
  {
    const double h = 1e-6;
    return normalized(m_curve(t + h) - m_curve(t - h));
  }

  /// the normal and binormal at `t`.
  std::pair<Vec3, Vec3> normal_binormal(double t) const
  {
    const int K = static_cast<int>(m_normals.size()) - 1;
    const double x = (std::min)(1.0, (std::max)(0.0, t)) * K;
    const int k = (std::min)(static_cast<int>(x), K - 1);
    const double w = x - k;
    const Vec3 T = tangent(t);
    Vec3 N = (1 - w) * m_normals[k] + w * m_normals[k + 1];
    N = normalized(N - dot(N, T) * T);
    return {N, cross(T, N)};
  }

private:
  std::function<Vec3(double)> m_curve;
  std::vector<Vec3> m_normals;
};

/// A tube along `curve` whose section at `t`, in the normal plane, is the closed curve
/// `theta -> section(theta, t) = (a, b)` (counterclockwise), placed at `curve(t) + a N + b B`.
inline Tube_surface tube_along_curve(std::function<Vec3(double)> curve, const Vec3& normal_hint,
                                     std::function<std::array<double, 2>(double, double)> section)
{
  std::shared_ptr<const Curve_frames> frames =
    std::make_shared<const Curve_frames>(std::move(curve), normal_hint);
  return [frames, section](double s, double t) {
    const std::pair<Vec3, Vec3> nb = frames->normal_binormal(t);
    const std::array<double, 2> ab = section(2 * generator_pi * s, t);
    return frames->point(t) + ab[0] * nb.first + ab[1] * nb.second;
  };
}

/// The circle of radius `r` as a section for `tube_along_curve()`.
inline std::function<std::array<double, 2>(double, double)> circle_section(double r)
{
  return [r](double theta, double) {
    return std::array<double, 2>{r * std::cos(theta), r * std::sin(theta)};
  };
}

/// A surface of revolution about the z axis: `radius(theta, t)` at height `height(t)`.
inline Tube_surface revolution_surface(std::function<double(double, double)> radius,
                                       std::function<double(double)> height)
{
  return [radius, height](double s, double t) {
    const double theta = 2 * generator_pi * s;
    const double r = radius(theta, t);
    return Vec3{r * std::cos(theta), r * std::sin(theta), height(t)};
  };
}

inline Tube_description straight_tube(double radius = 1, double length = 4)
{
  CGAL_precondition(radius > 0 && length > 0);
  return {revolution_surface([radius](double, double) { return radius; },
                             [length](double t) { return length * t; }),
          false, false};
}

inline Tube_description screwdriver_tube(double shaft_radius = 0.25, double handle_radius = 0.75,
                                         double length = 6)
{
  CGAL_precondition(shaft_radius > 0 && handle_radius > 0 && length > 0);
  // Shaft on [0, 0.55], a smooth shoulder on [0.55, 0.65], a bulging handle up to 1.
  auto radius = [shaft_radius, handle_radius](double, double t) {
    const double handle =
      handle_radius * (0.85 + 0.15 * std::sin(generator_pi * (t - 0.55) / 0.45));
    return shaft_radius + (handle - shaft_radius) * smoother_step((t - 0.55) / 0.1);
  };
  return {revolution_surface(radius, [length](double t) { return length * t; }), true, false};
}

inline Tube_description star_pipe(double radius = 1, double length = 4,
                                  double star_amplitude = 0.35)
{
  CGAL_precondition(radius > 0 && length > 0 && star_amplitude >= 0 && star_amplitude < 1);
  // Circle at both ends, the full star on [0.4, 0.6], smooth blends in between.
  auto r = [radius, star_amplitude](double theta, double t) {
    const double blend = smoother_step((t - 0.15) / 0.25) * smoother_step((0.85 - t) / 0.25);
    return radius * (1 + star_amplitude * blend * std::cos(5 * theta));
  };
  return {revolution_surface(r, [length](double t) { return length * t; }), true, true};
}

/// A planar arc of radius `bend_radius` in the xy plane, starting at (bend_radius, 0, 0).
inline std::function<Vec3(double)> planar_arc(double bend_radius, double arc_degrees)
{
  const double arc = arc_degrees * generator_pi / 180;
  return [bend_radius, arc](double t) {
    return Vec3{bend_radius * std::cos(arc * t), bend_radius * std::sin(arc * t), 0.0};
  };
}

inline Tube_description bent_tube(double bend_radius = 3, double tube_radius = 1,
                                  double arc_degrees = 300)
{
  CGAL_precondition(tube_radius > 0 && bend_radius > tube_radius);
  CGAL_precondition(arc_degrees > 0 && arc_degrees < 360);
  return {tube_along_curve(planar_arc(bend_radius, arc_degrees), Vec3{1, 0, 0},
                           circle_section(tube_radius)),
          false, false};
}

inline Tube_description spring_tube(double turns = 3, double coil_radius = 2,
                                    double tube_radius = 0.5, double pitch = 2)
{
  CGAL_precondition(turns > 0 && tube_radius > 0 && coil_radius > tube_radius);
  CGAL_precondition(pitch > 2 * tube_radius);
  auto helix = [turns, coil_radius, pitch](double t) {
    const double phi = 2 * generator_pi * turns * t;
    return Vec3{coil_radius * std::cos(phi), coil_radius * std::sin(phi), pitch * turns * t};
  };
  return {tube_along_curve(helix, Vec3{1, 0, 0}, circle_section(tube_radius)), false, false};
}

inline Tube_description knot_tube(double tube_radius = 0.3, double loop_fraction = 0.94)
{
  // The trefoil (sin p + 2 sin 2p, cos p - 2 cos 2p, -sin 3p): its strands come no closer
  // than 1.21 and its radius of curvature is at least 1.28, so a tube of radius < 0.6
  // does not self-intersect; the gap left by loop_fraction < 1 keeps the ends apart.
  CGAL_precondition(tube_radius > 0 && tube_radius < 0.6);
  CGAL_precondition(loop_fraction > 0 && loop_fraction < 1);
  auto trefoil = [loop_fraction](double t) {
    const double p = 2 * generator_pi * loop_fraction * t;
    return Vec3{std::sin(p) + 2 * std::sin(2 * p), std::cos(p) - 2 * std::cos(2 * p),
                -std::sin(3 * p)};
  };
  return {tube_along_curve(trefoil, Vec3{0, 0, 1}, circle_section(tube_radius)), false, false};
}

inline Tube_description head_surface(double radius = 1)
{
  CGAL_precondition(radius > 0);
  // Polar angle from the bottom pole: neck opening at 40 degrees, crown hole at 165.
  const double alpha0 = 40 * generator_pi / 180, alpha1 = 165 * generator_pi / 180;
  auto bump = [](double theta, double alpha, double theta_c, double alpha_c, double sigma) {
    const double dt = std::remainder(theta - theta_c, 2 * generator_pi), da = alpha - alpha_c;
    return std::exp(-(dt * dt + da * da) / (2 * sigma * sigma));
  };
  auto surface = [=](double s, double t) {
    const double theta = 2 * generator_pi * s;
    const double alpha = alpha0 + (alpha1 - alpha0) * t;
    const double rho = radius
                       * (1 + 0.22 * bump(theta, alpha, 0, 1.75, 0.18)                // nose
                          + 0.10 * bump(theta, alpha, 0.5 * generator_pi, 1.65, 0.15) // ears
                          + 0.10 * bump(theta, alpha, -0.5 * generator_pi, 1.65, 0.15));
    return Vec3{rho * std::sin(alpha) * std::cos(theta), rho * std::sin(alpha) * std::sin(theta),
                -1.15 * rho * std::cos(alpha)};
  };
  return {surface, true, true};
}

inline Tube_description bow_tube(double bend_radius = 3, double half_thickness = 0.3,
                                 double half_width = 0.9, double arc_degrees = 180)
{
  CGAL_precondition(half_thickness > 0 && half_width > 0 && bend_radius > half_thickness);
  CGAL_precondition(arc_degrees > 0 && arc_degrees < 360);
  // Thin in the bending plane, wide across it, tapering to 60% at both tips.
  return {tube_along_curve(planar_arc(bend_radius, arc_degrees), Vec3{1, 0, 0},
                           [half_thickness, half_width](double theta, double t) {
                             const double taper = 1 - 0.4 * (2 * t - 1) * (2 * t - 1);
                             return std::array<double, 2>{taper * half_thickness * std::cos(theta),
                                                          taper * half_width * std::sin(theta)};
                           }),
          true, true};
}

inline Tube_description tube_description(Tube_shape shape)
{
  switch(shape)
  {
  case Tube_shape::Straight: return straight_tube();
  case Tube_shape::Screwdriver: return screwdriver_tube();
  case Tube_shape::Star_pipe: return star_pipe();
  case Tube_shape::Bent: return bent_tube();
  case Tube_shape::Spring: return spring_tube();
  case Tube_shape::Knot: return knot_tube();
  case Tube_shape::Head: return head_surface();
  case Tube_shape::Bow: return bow_tube();
  }
  CGAL_error();
  return straight_tube();
}

} // namespace generators
} // namespace Cylindrical
} // namespace internal
#endif // DOXYGEN_RUNNING

/// \name Tubes of one shape
/// Every generator clears `mesh` and fills it with `n_along + 1` rings of `n_around`
/// vertices, ring 0 on the start boundary (parameter `t = 0`), in that order: vertex
/// `i + j * n_around` is vertex `i` of ring `j`, and vertex 0 is the first one created.
/// Consecutive rings are staggered by half a step and joined by `2 * n_around` triangles
/// oriented with their normals pointing out of the tube. The result is a valid triangle
/// mesh, one component, two boundaries of `n_around` vertices, Euler characteristic 0,
/// without degenerate faces; without self-intersections too at any resolution that
/// resolves the shape (not, say, a knot of three ring strips). `n_along == 0` chooses the
/// number of strips that makes the triangles close to equilateral.
///
/// \tparam Mesh a model of `MutableFaceGraph` with an internal property map for
///         `CGAL::vertex_point_t` whose value type is constructible from three `double`s.
/// \pre `n_around >= 3`, `n_along >= 0`.
/// @{

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief a cylinder of radius `radius` about the z axis, from `z = 0` (start) to
/// `z = length`. Vertex `(i, j)` is at angle `2π (i + j/2) / n_around` and height
/// `length * j / n_along`. Its exact conformal map onto the cylinder of radius 1 is
/// `u = angle / 2π`, `v = z / radius` (height `length / radius`).
template <class Mesh>
void make_straight_tube(Mesh& mesh, double radius = 1, double length = 4, int n_around = 32,
                        int n_along = 0)
{
  namespace gen = internal::Cylindrical::generators;
  gen::make_tube_mesh(gen::straight_tube(radius, length), n_around, n_along, mesh);
}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief a surface of revolution about the z axis from `z = 0` (start, the shaft's tip)
/// to `z = length`: a shaft of radius `shaft_radius` over 55% of the length, a smooth
/// shoulder, and a handle bulging to `handle_radius`. Rings are spaced in proportion to
/// the local radius, so the shaft has smaller triangles of the same shape.
template <class Mesh>
void make_screwdriver_tube(Mesh& mesh, double shaft_radius = 0.25, double handle_radius = 0.75,
                           double length = 6, int n_around = 32, int n_along = 0)
{
  namespace gen = internal::Cylindrical::generators;
  gen::make_tube_mesh(gen::screwdriver_tube(shaft_radius, handle_radius, length), n_around, n_along,
                      mesh);
}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief a pipe along the z axis from `z = 0` to `z = length` whose section is the circle
/// of radius `radius` at both ends and the rounded five-pointed star
/// `r = radius (1 + star_amplitude cos 5θ)` in the middle fifth, blended smoothly. Ring
/// points are spaced evenly by arc length, rings in proportion to the local perimeter.
/// \pre `0 <= star_amplitude < 1`.
template <class Mesh>
void make_star_pipe(Mesh& mesh, double radius = 1, double length = 4, double star_amplitude = 0.35,
                    int n_around = 48, int n_along = 0)
{
  namespace gen = internal::Cylindrical::generators;
  gen::make_tube_mesh(gen::star_pipe(radius, length, star_amplitude), n_around, n_along, mesh);
}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief a tube of radius `tube_radius` along an arc of `arc_degrees` of the circle of
/// radius `bend_radius` in the xy plane, starting at `(bend_radius, 0, 0)` (a torus with a
/// wedge removed: the ends do not touch).
/// \pre `bend_radius > tube_radius > 0`, `0 < arc_degrees < 360`.
template <class Mesh>
void make_bent_tube(Mesh& mesh, double bend_radius = 3, double tube_radius = 1,
                    double arc_degrees = 300, int n_around = 32, int n_along = 0)
{
  namespace gen = internal::Cylindrical::generators;
  gen::make_tube_mesh(gen::bent_tube(bend_radius, tube_radius, arc_degrees), n_around, n_along,
                      mesh);
}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief a tube of radius `tube_radius` along the helix of radius `coil_radius` about the
/// z axis rising by `pitch` per turn over `turns` turns, starting at `(coil_radius, 0, 0)`.
/// Sections follow a rotation-minimizing frame.
/// \pre `coil_radius > tube_radius > 0`, `pitch > 2 tube_radius` (coils do not touch).
template <class Mesh>
void make_spring_tube(Mesh& mesh, double turns = 3, double coil_radius = 2,
                      double tube_radius = 0.5, double pitch = 2, int n_around = 16,
                      int n_along = 0)
{
  namespace gen = internal::Cylindrical::generators;
  gen::make_tube_mesh(gen::spring_tube(turns, coil_radius, tube_radius, pitch), n_around, n_along,
                      mesh);
}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief a tube of radius `tube_radius` along the trefoil knot
/// `(sin p + 2 sin 2p, cos p - 2 cos 2p, -sin 3p)` for `p` in `[0, 2π loop_fraction]`:
/// knotted but open, its two ends apart. Sections follow a rotation-minimizing frame.
/// \pre `0 < tube_radius < 0.6` (the tube does not self-intersect), `0 < loop_fraction < 1`.
template <class Mesh>
void make_knot_tube(Mesh& mesh, double tube_radius = 0.3, double loop_fraction = 0.94,
                    int n_around = 16, int n_along = 0)
{
  namespace gen = internal::Cylindrical::generators;
  gen::make_tube_mesh(gen::knot_tube(tube_radius, loop_fraction), n_around, n_along, mesh);
}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief a head: the sphere of radius `radius` stretched by 1.15 along z, with a nose
/// (toward +x) and two ears, cut open at the bottom (a neck opening, the start boundary,
/// 40 degrees from the south pole) and at the crown (a small hole 15 degrees from the north
/// pole). Rings are spaced in proportion to the local radius (Mercator-like), ring points
/// evenly by arc length.
template <class Mesh>
void make_head_surface(Mesh& mesh, double radius = 1, int n_around = 48, int n_along = 0)
{
  namespace gen = internal::Cylindrical::generators;
  gen::make_tube_mesh(gen::head_surface(radius), n_around, n_along, mesh);
}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief a bow: a tube along an arc of `arc_degrees` of the circle of radius
/// `bend_radius` in the xy plane, of elliptic section with half-axes `half_thickness` in
/// the bending plane and `half_width` along z, tapering to 60% at both tips. Ring points
/// are spaced evenly by arc length.
/// \pre `bend_radius > half_thickness > 0`, `half_width > 0`, `0 < arc_degrees < 360`.
template <class Mesh>
void make_bow_tube(Mesh& mesh, double bend_radius = 3, double half_thickness = 0.3,
                   double half_width = 0.9, double arc_degrees = 180, int n_around = 32,
                   int n_along = 0)
{
  namespace gen = internal::Cylindrical::generators;
  gen::make_tube_mesh(gen::bow_tube(bend_radius, half_thickness, half_width, arc_degrees), n_around,
                      n_along, mesh);
}

/// @}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief the resolution `(n_around, n_along)` for `shape` that makes its triangles close
/// to equilateral and their number `2 * n_around * n_along` close to `target_faces`
/// (within 5% for `target_faces >= 1000`; the rounding error is at most `n_around` faces).
/// The ratio `n_along / n_around` follows the shape's aspect, its length over its
/// circumference measured on the surface.
/// \pre `target_faces >= 6`.
inline std::pair<int, int> tube_resolution(Tube_shape shape, int target_faces)
{
  CGAL_precondition(target_faces >= 6);
  namespace gen = internal::Cylindrical::generators;
  const gen::Tube_description d = gen::tube_description(shape);
  return gen::resolution_for(gen::ring_profile(d.surface).aspect(), target_faces);
}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief fills `mesh` with the tube `shape` at resolution `n_around` by `n_along`
/// (`n_along == 0`: close to equilateral triangles), as the generator that `shape` names
/// does with its default parameters.
/// \tparam Mesh as for `make_straight_tube()`.
/// \pre `n_around >= 3`, `n_along >= 0`.
template <class Mesh>
void make_tube(Tube_shape shape, int n_around, int n_along, Mesh& mesh)
{
  namespace gen = internal::Cylindrical::generators;
  gen::make_tube_mesh(gen::tube_description(shape), n_around, n_along, mesh);
}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief fills `mesh` with the tube `shape` with about `target_faces` close to
/// equilateral triangles, at the resolution `tube_resolution(shape, target_faces)`.
/// \tparam Mesh as for `make_straight_tube()`.
/// \pre `target_faces >= 6`.
template <class Mesh>
void make_tube(Tube_shape shape, int target_faces, Mesh& mesh)
{
  const std::pair<int, int> resolution = tube_resolution(shape, target_faces);
  make_tube(shape, resolution.first, resolution.second, mesh);
}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief the tube `shape` at resolution `n_around` by `n_along` as a triangle soup:
/// `points` gets `n_around * (n_along + 1)` points, `triangles` `2 * n_around * n_along`
/// index triples, in the order and orientation of the mesh generators.
/// \pre `n_around >= 3`, `n_along >= 0`.
inline void make_tube_soup(Tube_shape shape, int n_around, int n_along,
                           std::vector<std::array<double, 3>>& points,
                           std::vector<std::array<std::size_t, 3>>& triangles)
{
  namespace gen = internal::Cylindrical::generators;
  gen::sweep_tube(gen::tube_description(shape), n_around, n_along, points, triangles);
}

/// \ingroup PkgCylindricalParameterizationGenerators
///
/// \brief the tube `shape` with about `target_faces` triangles as a triangle soup.
/// \pre `target_faces >= 6`.
inline void make_tube_soup(Tube_shape shape, int target_faces,
                           std::vector<std::array<double, 3>>& points,
                           std::vector<std::array<std::size_t, 3>>& triangles)
{
  const std::pair<int, int> resolution = tube_resolution(shape, target_faces);
  make_tube_soup(shape, resolution.first, resolution.second, points, triangles);
}

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_TUBULAR_SURFACE_GENERATORS_H
