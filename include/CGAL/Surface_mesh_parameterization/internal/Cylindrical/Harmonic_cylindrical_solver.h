// The linear cylindrical map on arrays: v harmonic with v = 0 and v = h on the two
// boundaries, u a harmonic one-form of period 1 around the tube, and the conformal
// modulus that gives the automatic height. The period enters through a closed one-form
// dual to a path of faces from one boundary to the other: the cut exists only in the
// right-hand side of the solve, never in the result.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_HARMONIC_CYLINDRICAL_SOLVER_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_HARMONIC_CYLINDRICAL_SOLVER_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_weights.h>
#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_error_code.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Sparse_cholesky.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Two_level_cg.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {

namespace internal {
namespace Cylindrical {

/// Symmetric edge weights, one per corner halfedge (twins share the value), such that
/// the energy is sum over edges of w (f_j - f_i)^2.
///
/// Both kinds stay exact in sign and consistent on nearly degenerate triangles (angles
/// of 1e-8 degree and less): the mean value weights take tan(theta/2) by whichever of
/// sin/(1 + cos) and (1 - cos)/sin does not cancel, so a corner of nearly 180 degrees
/// gives a large positive weight, not an infinite or negative one; the cotangents of a
/// face share one area, from the cross product of its two shortest edges, so the face's
/// stiffness stays positive semi-definite (separate cross products per corner made the
/// Laplacian indefinite). A cross product below its own rounding error is clamped to it.
inline std::vector<double> edge_weights(const Tube_mesh& mesh, Cylindrical_weights kind)
{
  auto sub = [](const Vec3& a, const Vec3& b) { return Vec3{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  auto dot = [](const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto cross_norm = [](const Vec3& a, const Vec3& b) {
    const double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
    return std::sqrt(x * x + y * y + z * z);
  };
  const double eps = std::numeric_limits<double>::epsilon();
  // half-weights per corner halfedge; twins are summed by the caller's assembly
  std::vector<double> w(3 * mesh.faces.size(), 0.0);
  for(int f = 0; f < mesh.number_of_faces(); ++f)
  {
    const Triangle& t = mesh.faces[f];
    if(kind == Cylindrical_weights::Cotangent)
    {
      // e[k]: the edge opposite corner k, from corner k+1 to corner k+2. The angle at k
      // lies between -e[k+2] and e[k+1]: cot = -(e[k+1] . e[k+2]) / (2 area).
      Vec3 e[3];
      double length2[3];
      for(int k = 0; k < 3; ++k)
      {
        e[k] = sub(mesh.points[t[(k + 2) % 3]], mesh.points[t[(k + 1) % 3]]);
        length2[k] = dot(e[k], e[k]);
      }
      const int longest = (length2[0] >= length2[1] && length2[0] >= length2[2]) ? 0 : (length2[1] >= length2[2] ? 1 : 2);
      const Vec3& u = e[(longest + 1) % 3];
      const Vec3& v = e[(longest + 2) % 3];
      const double twice_area = (std::max)(cross_norm(u, v), eps * std::sqrt(dot(u, u) * dot(v, v)));
      // corner i -> i+1 is the edge opposite corner i+2
      for(int i = 0; i < 3; ++i)
      {
        const int k = (i + 2) % 3;
        w[3 * f + i] = -0.5 * dot(e[(k + 1) % 3], e[(k + 2) % 3]) / twice_area;
      }
      continue;
    }
    for(int i = 0; i < 3; ++i)
    {
      // tan(theta/2) of the angle at i, over the edge length, for both edges at i:
      // lambda_ij + lambda_ji is symmetrized by averaging (halved once more below)
      const Vec3& pi = mesh.points[t[i]];
      const Vec3& pj = mesh.points[t[(i + 1) % 3]];
      const Vec3& pk = mesh.points[t[(i + 2) % 3]];
      const Vec3 a = sub(pj, pi), b = sub(pk, pi);
      const double la = std::sqrt(dot(a, a)), lb = std::sqrt(dot(b, b)), c = dot(a, b);
      const double sine = (std::max)(cross_norm(a, b), eps * la * lb); // |a||b| sin(theta)
      const double tan_half = (c >= 0) ? sine / (la * lb + c) : (la * lb - c) / sine;
      w[3 * f + i] += 0.25 * tan_half / la;
      w[3 * f + (i + 2) % 3] += 0.25 * tan_half / lb;
    }
  }
  return w;
}

/// Clamps positive weights to within `ratio` of their median, either way. Any positive
/// weights make the Tutte-style map bijective, so this keeps the guarantee while it
/// bounds the condition number of the system: on a nearly flattened tube the mean value
/// weights span 10^17 and more, beyond what a double-precision factorization resolves.
/// Ordinary meshes are far inside the bounds and keep their weights exactly.
inline void clamp_positive_weights(std::vector<double>& w, double ratio = 1e8)
{
  if(w.empty())
    return;
  std::vector<double> sorted(w);
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  if(!(median > 0) || !std::isfinite(median))
    return;
  for(double& x : w)
    x = (std::min)(median * ratio, (std::max)(median / ratio, x));
}

/// A closed one-form (one integer per corner halfedge, twins opposite) whose sum is +1
/// around the first boundary (face-side halfedges) and -1 around the second: it crosses
/// a shortest path of faces between the two boundaries.
inline std::vector<int> period_one_form(const Tube_mesh& mesh, const std::vector<int>& opposite)
{
  const int nf = mesh.number_of_faces();
  std::vector<int> form(3 * nf, 0);
  auto boundary_corner = [&](int f, std::int8_t label) {
    for(int i = 0; i < 3; ++i)
    {
      const int c = 3 * f + i;
      if(opposite[c] == -1 && mesh.boundary[corner_source(mesh, c)] == label &&
         mesh.boundary[corner_target(mesh, c)] == label)
        return c;
    }
    return -1;
  };
  std::vector<int> entry(nf, -1); // corner through which BFS entered each face
  std::queue<int> queue;
  for(int f = 0; f < nf; ++f)
  {
    const int c = boundary_corner(f, FIRST_BOUNDARY);
    if(c != -1)
    {
      entry[f] = c;
      queue.push(f);
    }
  }
  int last = -1, exit_corner = -1;
  while(!queue.empty() && last == -1)
  {
    const int f = queue.front();
    queue.pop();
    const int c2 = boundary_corner(f, SECOND_BOUNDARY);
    if(c2 != -1)
    {
      last = f;
      exit_corner = c2;
      break;
    }
    for(int i = 0; i < 3; ++i)
    {
      const int o = opposite[3 * f + i];
      if(o != -1 && entry[o / 3] == -1)
      {
        entry[o / 3] = o;
        queue.push(o / 3);
      }
    }
  }
  if(last == -1)
    return {};
  // Walk back: the path leaves each face through `exit` (+1 on its side, -1 on the
  // twin) and enters through `entry`; negated so the first boundary winds +1.
  for(int f = last, out = exit_corner;;)
  {
    form[out] -= 1;
    if(opposite[out] != -1)
      form[opposite[out]] += 1;
    const int in = entry[f];
    if(opposite[in] == -1)
    {
      form[in] += 1; // the path came in from the first boundary
      break;
    }
    out = opposite[in];
    f = out / 3;
  }
  return form;
}

/// Sum over edges of w (f_j - f_i + form_ij)^2 halved per corner (each edge is seen once
/// from each side, boundary edges once with their full weight folded in by assembly).
struct Laplacian_system
{
  Eigen::SparseMatrix<double> matrix;
  std::vector<int> unknown; // vertex -> row, or -1 for fixed vertices
};

/// Assembles the Laplacian restricted to the vertices with `is_free`, for the energy
/// sum over edges of w_e (x_j - x_i)^2 (w_e the sum of its corners' weights).
inline Laplacian_system assemble_laplacian(const Tube_mesh& mesh, const std::vector<double>& w,
                                           const std::vector<char>& is_free)
{
  Laplacian_system s;
  s.unknown.assign(mesh.number_of_vertices(), -1);
  int n = 0;
  for(int i = 0; i < mesh.number_of_vertices(); ++i)
    if(is_free[i])
      s.unknown[i] = n++;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(3 * w.size() + n);
  std::vector<double> diagonal(n, 0.0);
  for(std::size_t c = 0; c < w.size(); ++c)
  {
    const int i = s.unknown[corner_source(mesh, static_cast<int>(c))];
    const int j = s.unknown[corner_target(mesh, static_cast<int>(c))];
    if(i != -1) diagonal[i] += w[c];
    if(j != -1) diagonal[j] += w[c];
    if(i != -1 && j != -1)
    {
      triplets.emplace_back(std::max(i, j), std::min(i, j), -w[c]);
    }
  }
  for(int i = 0; i < n; ++i)
    triplets.emplace_back(i, i, diagonal[i]);
  s.matrix.resize(n, n);
  s.matrix.setFromTriplets(triplets.begin(), triplets.end()); // lower triangle, duplicates summed
  return s;
}

/// Right-hand side of the energy sum_c w_c (x_t - x_s + jump_c)^2 for the free vertices,
/// with the fixed vertices at `x`.
inline Eigen::VectorXd laplacian_rhs(const Tube_mesh& mesh, const Laplacian_system& s,
                                     const std::vector<double>& w, const std::vector<double>& x,
                                     const std::vector<double>* jump)
{
  Eigen::VectorXd b = Eigen::VectorXd::Zero(s.matrix.rows());
  for(std::size_t c = 0; c < w.size(); ++c)
  {
    const int vs = corner_source(mesh, static_cast<int>(c)), vt = corner_target(mesh, static_cast<int>(c));
    const int i = s.unknown[vs], j = s.unknown[vt];
    const double g = jump ? (*jump)[c] : 0.0;
    // d/dx_s of w (x_t - x_s + g)^2 / 2 -> rows gather w * (fixed neighbours + g)
    if(i != -1) b[i] += w[c] * ((j == -1 ? x[vt] : 0.0) + g);
    if(j != -1) b[j] += w[c] * ((i == -1 ? x[vs] : 0.0) - g);
  }
  return b;
}

/// Writes the solution `sol` of the system `s` into the free vertices of `x`.
inline void put_free_values(const Laplacian_system& s, const Eigen::VectorXd& sol, std::vector<double>& x)
{
  for(std::size_t i = 0; i < s.unknown.size(); ++i)
    if(s.unknown[i] != -1)
      x[i] = sol[s.unknown[i]];
}

inline bool solve_free(const Tube_mesh& mesh, const Laplacian_system& s, const Sparse_cholesky& solver,
                       const std::vector<double>& w, std::vector<double>& x, const std::vector<double>* jump)
{
  Eigen::VectorXd sol;
  if(!solver.solve(laplacian_rhs(mesh, s, w, x, jump), sol))
    return false;
  put_free_values(s, sol, x);
  return true;
}

/// Cotangent weights of the conformal modulus: the weight of each corner halfedge.
inline std::vector<char> interior_vertices(const Tube_mesh& mesh)
{
  std::vector<char> free(mesh.number_of_vertices());
  for(int i = 0; i < mesh.number_of_vertices(); ++i)
    free[i] = (mesh.boundary[i] == INTERIOR);
  return free;
}

/// A factorization used as the preconditioner of Eigen's conjugate gradient: the factor
/// of another Laplacian on the same unknowns (it ignores the matrix it is given).
class Factor_preconditioner
{
public:
  explicit Factor_preconditioner(const Sparse_cholesky* factor = nullptr) : m_factor(factor) {}
  template <class Matrix>
  Factor_preconditioner& analyzePattern(const Matrix&) { return *this; }
  template <class Matrix>
  Factor_preconditioner& factorize(const Matrix&) { return *this; }
  template <class Matrix>
  Factor_preconditioner& compute(const Matrix&) { return *this; }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const
  {
    Eigen::VectorXd x;
    if(!m_factor->solve(b, x))
      x = b; // never taken for a factor that solved before; CG then only slows down
    return x;
  }
  Eigen::ComputationInfo info() const { return Eigen::Success; }

private:
  const Sparse_cholesky* m_factor;
};

/// Solves the system `s` (right-hand side from the fixed values of `x`) by conjugate
/// gradients preconditioned with `factor`, a factorization of a spectrally close
/// Laplacian on the same unknowns, to a relative residual of 1e-10 (the conformal height
/// then agrees with a direct solve's to 1e-13). False when it does not converge within
/// `max_iterations`.
inline bool solve_free_preconditioned(const Tube_mesh& mesh, const Laplacian_system& s, const Sparse_cholesky& factor,
                                      const std::vector<double>& w, std::vector<double>& x, int max_iterations)
{
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower, Factor_preconditioner> cg;
  cg.preconditioner() = Factor_preconditioner(&factor);
  cg.setTolerance(1e-10);
  cg.setMaxIterations(max_iterations);
  cg.compute(s.matrix);
  const Eigen::VectorXd b = laplacian_rhs(mesh, s, w, x, nullptr);
  const Eigen::VectorXd sol = cg.solve(b);
  if(cg.info() != Eigen::Success || !sol.allFinite())
    return false;
  put_free_values(s, sol, x);
  return true;
}

/// Solves the system `s` by conjugate gradients preconditioned on two levels
/// (Two_level_cg.h) to a relative residual of 1e-9: the energy's error is quadratic in
/// the solution's, and the conformal height then agrees with a direct solve's to 1e-13.
/// False when that takes more than `max_iterations`.
inline bool solve_free_two_level(const Tube_mesh& mesh, const Laplacian_system& s, const std::vector<double>& w,
                                 std::vector<double>& x, int max_iterations)
{
  Two_level_cg cg;
  Eigen::VectorXd sol;
  if(!cg.compute(s.matrix) || !cg.solve(laplacian_rhs(mesh, s, w, x, nullptr), sol, 1e-9, max_iterations))
    return false;
  put_free_values(s, sol, x);
  return true;
}

/// How `conformal_height` solves without a factor of another Laplacian: `By_size` takes
/// the two-level conjugate gradients above 10^5 unknowns (where `Sparse_cholesky` would
/// take CHOLMOD's supernodal factorization), a factorization below. At 416k unknowns (the
/// armadillo subdivided twice) the solve takes 0.7 s instead of 2.3 s, and the run's peak
/// memory is 210 MB lower (a copy of the matrix instead of the factor).
enum class Modulus_solver { By_size, Factorization, Two_level_cg };

/// Iterations of the two-level solve before it gives way to a factorization: about the
/// cost of one (20 to 40 on CGAL's scans, 90 on the camel's thin triangles).
constexpr int two_level_modulus_iterations = 150;

/// The height of the cylinder of radius 1 conformally equivalent to the tube: 2 pi / E,
/// E the Dirichlet energy of the harmonic function 0 on one boundary and 1 on the other.
/// `interior_factor`, if given, is a factorization of another Laplacian on the interior
/// vertices (numbered as `assemble_laplacian` numbers them): the cotangent system is then
/// solved by conjugate gradients preconditioned with it, at most `max_iterations`
/// back-substitutions (a dozen on the generated tubes, 40 to 70 on CGAL's scans).
/// Without it, `solver` says how; a solve that does not converge falls back to a
/// factorization of its own. Returns a non-positive number when the solve fails.
inline double conformal_height(const Tube_mesh& mesh, const Sparse_cholesky* interior_factor = nullptr,
                               int max_iterations = 0, Modulus_solver solver = Modulus_solver::By_size)
{
  const std::vector<double> w = edge_weights(mesh, Cylindrical_weights::Cotangent);
  const Laplacian_system s = assemble_laplacian(mesh, w, interior_vertices(mesh));
  std::vector<double> f(mesh.number_of_vertices());
  for(int i = 0; i < mesh.number_of_vertices(); ++i)
    f[i] = (mesh.boundary[i] == SECOND_BOUNDARY) ? 1.0 : 0.0;
  const bool two_level = interior_factor == nullptr &&
                         (solver == Modulus_solver::Two_level_cg ||
                          (solver == Modulus_solver::By_size &&
                           Sparse_cholesky::method_for(s.matrix.rows()) == Sparse_cholesky::Default));
  const bool solved =
    s.matrix.rows() == 0 ||
    (interior_factor != nullptr && max_iterations > 0 &&
     solve_free_preconditioned(mesh, s, *interior_factor, w, f, max_iterations)) ||
    (two_level && solve_free_two_level(mesh, s, w, f, two_level_modulus_iterations));
  if(!solved)
  {
    Sparse_cholesky factor(Sparse_cholesky::method_for(s.matrix.rows()));
    if(!factor.factorize(s.matrix) || !solve_free(mesh, s, factor, w, f, nullptr))
      return -1;
  }
  double energy = 0;
  for(std::size_t c = 0; c < w.size(); ++c)
  {
    const double d = f[corner_target(mesh, static_cast<int>(c))] - f[corner_source(mesh, static_cast<int>(c))];
    energy += w[c] * d * d;
  }
  return Cylinder_domain_traits::unrolled_period() / energy;
}

/// Fixes the lifted u of the boundary vertices by arc length, consistent with `form`:
/// along the first boundary's face-side halfedges u grows by length / perimeter, along
/// the second's it decreases. The second boundary starts at 0 (the twist is added later).
inline void boundary_arc_length_u(const Tube_mesh& mesh, const std::vector<int>& opposite,
                                  const std::vector<int>& form, std::vector<double>& u)
{
  std::vector<int> next_corner(mesh.number_of_vertices(), -1);
  for(std::size_t c = 0; c < opposite.size(); ++c)
    if(opposite[c] == -1)
      next_corner[corner_source(mesh, static_cast<int>(c))] = static_cast<int>(c);
  auto length = [&](int c) {
    const Vec3& a = mesh.points[corner_source(mesh, c)];
    const Vec3& b = mesh.points[corner_target(mesh, c)];
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  };
  std::vector<char> done(mesh.number_of_vertices(), 0);
  for(int start = 0; start < mesh.number_of_vertices(); ++start)
  {
    if(mesh.boundary[start] == INTERIOR || done[start])
      continue;
    const double direction = (mesh.boundary[start] == FIRST_BOUNDARY) ? 1.0 : -1.0;
    double arc = 0;
    for(int v = start, c; !(v == start && arc > 0); v = corner_target(mesh, c))
    {
      c = next_corner[v];
      arc += length(c);
    }
    // An edge shorter than 1e-12 of the boundary counts as that long: with edge lengths
    // 16 orders of magnitude apart, the short edge's u step rounds to 0 and the face on
    // it is flat. Ordinary boundaries have no such edge: their u is plain arc length.
    const double shortest = 1e-12 * arc;
    auto step = [&](int c) { return std::max(length(c), shortest); };
    double perimeter = 0;
    for(int v = start, c; !(v == start && perimeter > 0); v = corner_target(mesh, c))
    {
      c = next_corner[v];
      perimeter += step(c);
    }
    u[start] = 0;
    done[start] = 1;
    for(int v = start, c; ; v = corner_target(mesh, c))
    {
      c = next_corner[v];
      const int t = corner_target(mesh, c);
      if(t == start)
        break;
      u[t] = u[v] - form[c] + direction * step(c) / perimeter;
      done[t] = 1;
    }
  }
}

/// Wraps lifted values into a map: u in [0,1) and turns per corner.
inline void wrap_into_map(const Tube_mesh& mesh, const std::vector<double>& lifted_u,
                          const std::vector<int>& form, Cylindrical_map& map)
{
  map.u.resize(mesh.number_of_vertices());
  for(int i = 0; i < mesh.number_of_vertices(); ++i)
    map.u[i] = Cylinder_domain_traits::wrap(lifted_u[i]);
  map.turns.resize(3 * mesh.faces.size());
  for(std::size_t c = 0; c < map.turns.size(); ++c)
  {
    const int s = corner_source(mesh, static_cast<int>(c)), t = corner_target(mesh, static_cast<int>(c));
    map.turns[c] = Cylinder_domain_traits::turns_for(map.u[s], map.u[t], lifted_u[t] - lifted_u[s] + form[c]);
  }
}

/// Computes the linear map of `mesh` (boundaries labelled) onto the cylinder of height
/// `height`, or of the conformal height if `height` is 0 (then `map.height` says which;
/// the cotangent system is preconditioned with this map's factorization). Does not check
/// the result.
template <class PhaseCallback>
Error_code harmonic_cylindrical_map(const Tube_mesh& mesh, const std::vector<int>& opposite,
                                    Cylindrical_weights weights, double height,
                                    Cylindrical_map& map, PhaseCallback end_phase)
{
  const int nv = mesh.number_of_vertices();
  std::vector<double> w = edge_weights(mesh, weights);
  if(weights == Cylindrical_weights::Mean_value)
    clamp_positive_weights(w);
  const std::vector<int> form = period_one_form(mesh, opposite);
  if(form.empty())
    return ERROR_NOT_A_TUBE;
  std::vector<double> jump(form.begin(), form.end());

  // v: Dirichlet on both boundaries.
  const Laplacian_system interior = assemble_laplacian(mesh, w, interior_vertices(mesh));
  end_phase("assemble");
  Sparse_cholesky interior_solver(Sparse_cholesky::method_for(interior.matrix.rows()));
  if(interior.matrix.rows() > 0 && !interior_solver.factorize(interior.matrix))
    return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  end_phase("factorize");

  // v / h: 0 on the first boundary, 1 on the second; scaled once the height is known.
  map.v.assign(nv, 0.0);
  for(int i = 0; i < nv; ++i)
    if(mesh.boundary[i] == SECOND_BOUNDARY)
      map.v[i] = 1.0;
  if(interior.matrix.rows() > 0 && !solve_free(mesh, interior, interior_solver, w, map.v, nullptr))
    return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  if(height <= 0)
  {
    // Conjugate gradients preconditioned with this factor, given as many iterations
    // (each about one solve) as a factorization of its own takes flops per solve, at
    // least 100 (a dozen on the generated tubes, 40 to 70 on CGAL's scans), at most
    // 1000: about the cost of the factorization at worst, usually a fraction of it. A
    // budget of measured seconds made the fallback, and so the last bits of the height,
    // depend on the load of the machine.
    const double per_solve = interior.matrix.rows() > 0 ? interior_solver.factorization_per_solve() : 0.0;
    const int budget = static_cast<int>((std::min)(1000.0, (std::max)(100.0, per_solve)));
    height = conformal_height(mesh, interior.matrix.rows() > 0 ? &interior_solver : nullptr, budget);
    if(!(height > 0) || !std::isfinite(height))
      return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    end_phase("height"); // with the v solve above
  }
  map.height = height;
  for(int i = 0; i < nv; ++i) // the maximum principle holds up to rounding
    map.v[i] = height * (mesh.boundary[i] == INTERIOR ? std::min(1.0, std::max(0.0, map.v[i])) : map.v[i]);

  std::vector<double> u(nv, 0.0);
  if(weights == Cylindrical_weights::Mean_value)
  {
    // u: arc length on both boundaries, harmonic inside; then the twist t of the second
    // boundary that minimizes the energy: u + t * v / h, since v / h is the harmonic
    // function 0 on the first boundary and 1 on the second.
    boundary_arc_length_u(mesh, opposite, form, u);
    if(interior.matrix.rows() > 0 && !solve_free(mesh, interior, interior_solver, w, u, &jump))
      return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    double cross = 0, square = 0;
    for(std::size_t c = 0; c < w.size(); ++c)
    {
      const int s = corner_source(mesh, static_cast<int>(c)), t = corner_target(mesh, static_cast<int>(c));
      const double du = u[t] - u[s] + jump[c], dphi = (map.v[t] - map.v[s]) / height;
      cross += w[c] * du * dphi;
      square += w[c] * dphi * dphi;
    }
    const double twist = -cross / square;
    for(int i = 0; i < nv; ++i)
      u[i] += twist * map.v[i] / height;
  }
  else
  {
    // u: free everywhere (natural boundary conditions) but one vertex pinned at 0.
    std::vector<char> free(nv, 1);
    free[0] = 0;
    const Laplacian_system all = assemble_laplacian(mesh, w, free);
    Sparse_cholesky all_solver(Sparse_cholesky::method_for(all.matrix.rows()));
    if(!all_solver.factorize(all.matrix) || !solve_free(mesh, all, all_solver, w, u, &jump))
      return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  }
  end_phase("solve");
  wrap_into_map(mesh, u, form, map);
  return OK;
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_HARMONIC_CYLINDRICAL_SOLVER_H
