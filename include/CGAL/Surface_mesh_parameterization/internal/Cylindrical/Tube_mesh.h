// A compact, index-based copy of a tubular triangle mesh and of its map onto the
// cylinder. Every algorithm of the package (checks, measures, linear and progressive
// parameterizers) runs on these arrays: they are cache friendly, need no template
// instantiation per mesh type, and are converted from and to the user's FaceGraph once.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TUBE_MESH_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TUBE_MESH_H

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

using Vec3 = std::array<double, 3>;
using Triangle = std::array<int, 3>;

/// Which boundary a vertex lies on.
enum Boundary_label : std::int8_t { INTERIOR = -1, FIRST_BOUNDARY = 0, SECOND_BOUNDARY = 1 };

/// A triangle mesh as arrays. Faces are oriented consistently (as in the input). The
/// halfedge of corner `c = 3*f + i` goes from `faces[f][i]` to `faces[f][(i+1)%3]`.
struct Tube_mesh
{
  std::vector<Vec3> points;
  std::vector<Triangle> faces;
  /// Per vertex: `INTERIOR`, `FIRST_BOUNDARY` (mapped to v = 0) or `SECOND_BOUNDARY` (v = h).
  std::vector<std::int8_t> boundary;

  int number_of_vertices() const { return static_cast<int>(points.size()); }
  int number_of_faces() const { return static_cast<int>(faces.size()); }
};

inline int corner_source(const Tube_mesh& m, int c) { return m.faces[c / 3][c % 3]; }
inline int corner_target(const Tube_mesh& m, int c) { return m.faces[c / 3][(c % 3 + 1) % 3]; }

/// The corner of `t` at `v`, which must be one of its vertices. Without a branch: which
/// corner it is cannot be predicted, and finding corners is the inner step of walking
/// stars and replaying splits (52k-face armadillo, one core: the splits 5 % shorter than
/// with a branch per corner).
inline int corner_of(const Triangle& t, int v) { return (t[1] == v) + 2 * (t[2] == v); }

/// A map of a `Tube_mesh` onto the cylinder of radius 1 and height `height`.
/// `u` is in [0, 1), `v` in [0, height]. `turns[c]` is the periodic offset k of the
/// halfedge of corner c: its unrolled u-length is `u[target] - u[source] + turns[c]`.
struct Cylindrical_map
{
  double height = 1.0;
  std::vector<double> u;
  std::vector<double> v;
  std::vector<int> turns; // 3 per face
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TUBE_MESH_H
