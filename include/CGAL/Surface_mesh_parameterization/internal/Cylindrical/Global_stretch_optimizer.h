// A global, fold-free, second-order minimizer of the symmetric stretch energy over all
// vertex positions at once. Vertex-by-vertex descent (Local_optimizer) removes the
// high-frequency error fast but stalls on the smooth, long-range error of long tubes
// (twist and slide along the tube: a 20k-face knot ended at stretch 1.126 against the
// linear map's 1.013); a Newton step couples every vertex and removes it. The
// progressive method runs it once, on the finest level it can afford (see
// Progressive_options::global_vertex_limit): the long-range error is settled there, and
// the later splits and sweeps keep it settled.
//
// Newton's method with the exact Hessian, each face's block projected to positive
// semi-definite (Teran et al. 2005) in closed form: for this energy only the "twist"
// eigenvalue of the Hessian with respect to the face Jacobian can be negative (Smith et
// al. 2019), and its eigenvector is known, so a rank-one update clamps it; no eigensolver.
// Its first step from a poor map is short, so by default the first step uses SLIM's
// proxy matrix (Rabinovich et al. 2017) instead, which takes one step where Newton takes
// three or four; SLIM alone then converges only linearly. Both cost the same per step
// (one factorization of the same pattern). The 6x6 face blocks go into a sparse matrix of
// fixed pattern, analyzed once and refactorized numerically for each step that takes a new
// factor; a step that solves with the last one (`steps_per_factorization`) assembles only
// the gradient (the 52k-face armadillo's cascade evaluates its states in 0.028 s instead
// of 0.050 s). A fold-free line search bounds the step by the first root of every face's
// signed area (a quadratic in the step) and backtracks (Armijo); every accepted state is
// verified with exact orientation predicates, and a failure restores the last verified
// state.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_GLOBAL_STRETCH_OPTIMIZER_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_GLOBAL_STRETCH_OPTIMIZER_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Sparse_cholesky.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// The matrix of the Newton system.
enum class Global_step_matrix
{
  /// the exact Hessian with each face's negative eigenvalue clamped to 0: quadratic
  /// convergence near the minimum
  Projected_newton,
  /// SLIM's reweighted proxy (Rabinovich et al. 2017): positive definite, much longer
  /// first steps far from the minimum, then only linear convergence
  Slim,
  /// `slim_steps` SLIM steps, then projected Newton: the best of both on the maps the
  /// progressive method hands over (far from the minimum, one SLIM step does what takes
  /// Newton three or four; near it, it costs one step more)
  Adaptive
};

/// Options of `minimize_symmetric_stretch()`.
struct Global_optimizer_options
{
  int max_iterations = 30;          ///< Newton steps at most
  double relative_tolerance = 1e-6; ///< stop after a step that lowers the energy by less than this fraction
  Global_step_matrix matrix = Global_step_matrix::Adaptive;
  int slim_steps = 1;               ///< `Adaptive`: SLIM steps before Newton's
  double armijo = 1e-4;             ///< sufficient decrease of the line search
  double flip_fraction = 0.9;       ///< first trial at this fraction of the first fold along the direction
  int max_backtracking = 40;        ///< step halvings at most in one line search
  /// Newton steps per factorization: the steps between two factorizations solve with the
  /// last factor (a positive definite matrix: still a descent direction). A step with an
  /// old factor that the line search rejects is retried with a new one.
  int steps_per_factorization = 1;
};

/// What `minimize_symmetric_stretch()` did.
struct Global_optimizer_result
{
  int iterations = 0;               ///< accepted steps
  double energy_before = std::numeric_limits<double>::infinity();
  double energy_after = std::numeric_limits<double>::infinity();
  /// the energy after each accepted step, `energies[0] == energy_before`
  std::vector<double> energies;
  /// stopped on the tolerance (or at a stationary point), not on the iteration count or a failure
  bool converged = false;
  /// a step passed the floating-point test but not the exact one: its start was kept
  bool restored = false;
  /// the start was not a valid fold-free map (or a surface triangle is degenerate): nothing moved
  bool invalid_start = false;
  int factorizations = 0;           ///< numerical factorizations (more than `iterations` if one needed a shift)
  double seconds = 0;               ///< wall time of the call
  double seconds_setup = 0, seconds_analyze = 0, seconds_factorize = 0, seconds_solve = 0,
         seconds_evaluate = 0, seconds_line_search = 0;
};

namespace global_stretch_impl {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// A face's constant data: its energy weight `A3D / 4` and the inverse `M` (upper
/// triangular) of its scaled surface triangle's edge matrix in a local frame, so that the
/// Jacobian surface -> parameter plane is `J = [p1 - p0, p2 - p0] · M`.
struct Face_frame
{
  double weight = 0;
  double m00 = 0, m01 = 0, m11 = 0;
};

inline bool face_frame(const Vec3& q0, const Vec3& q1, const Vec3& q2, double scale, Face_frame& frame)
{
  Vec3 e1, e2;
  for(int k = 0; k < 3; ++k)
  {
    e1[k] = scale * (q1[k] - q0[k]);
    e2[k] = scale * (q2[k] - q0[k]);
  }
  const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  const double nx = e1[1] * e2[2] - e1[2] * e2[1];
  const double ny = e1[2] * e2[0] - e1[0] * e2[2];
  const double nz = e1[0] * e2[1] - e1[1] * e2[0];
  const double two_area = std::sqrt(nx * nx + ny * ny + nz * nz);
  if(!(two_area > 0) || !(l1 > 0) || !std::isfinite(two_area))
    return false;
  // R = [[l1, e1.e2 / l1], [0, 2A / l1]], M = R^-1
  const double d12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
  frame.weight = 0.125 * two_area;
  frame.m00 = 1.0 / l1;
  frame.m01 = -d12 / (l1 * two_area);
  frame.m11 = l1 / two_area;
  return std::isfinite(frame.m01) && std::isfinite(frame.m11);
}

/// `D = 2·signed area` of the triangle with edges `e1`, `e2`, and a bound on its rounding.
inline bool safely_positive(double e1x, double e1y, double e2x, double e2y)
{
  const double a = e1x * e2y, b = e2x * e1y;
  return a - b > 16 * std::numeric_limits<double>::epsilon() * (std::abs(a) + std::abs(b));
}

/// The energy `w·(|J|² + |J^-1|²)` of a face with edges `e1 = p1 - p0`, `e2 = p2 - p0`;
/// `+infinity` unless it is safely positive.
inline double face_energy(const Face_frame& f, double e1x, double e1y, double e2x, double e2y)
{
  if(!safely_positive(e1x, e1y, e2x, e2y))
    return std::numeric_limits<double>::infinity();
  const double j00 = e1x * f.m00, j10 = e1y * f.m00;
  const double j01 = e1x * f.m01 + e2x * f.m11, j11 = e1y * f.m01 + e2y * f.m11;
  const double i2 = j00 * j00 + j10 * j10 + j01 * j01 + j11 * j11;
  const double i3 = j00 * j11 - j01 * j10;
  return f.weight * i2 * (1.0 + 1.0 / (i3 * i3));
}

/// The terms of a face's energy at its edges `e1 = p1 - p0`, `e2 = p2 - p0` that its
/// gradient and its Newton matrix share.
struct Face_jacobian_terms
{
  double j[4];    // (J00, J10, J01, J11), column-major
  double c[4];    // dI3/dJ
  double i2, r2, r3, a, b; // I2 = |J|², r = 1/I3, a = 2(1 + r²), b = 2 I2 r³
  double energy;
};

inline Face_jacobian_terms face_jacobian_terms(const Face_frame& f, double e1x, double e1y, double e2x, double e2y)
{
  Face_jacobian_terms t;
  t.j[0] = e1x * f.m00; t.j[1] = e1y * f.m00;
  t.j[2] = e1x * f.m01 + e2x * f.m11; t.j[3] = e1y * f.m01 + e2y * f.m11;
  const double* j = t.j;
  t.c[0] = j[3]; t.c[1] = -j[2]; t.c[2] = -j[1]; t.c[3] = j[0];
  t.i2 = j[0] * j[0] + j[1] * j[1] + j[2] * j[2] + j[3] * j[3];
  const double i3 = j[0] * j[3] - j[2] * j[1];
  const double r = 1.0 / i3;
  t.r2 = r * r;
  t.r3 = t.r2 * r;
  t.energy = f.weight * t.i2 * (1.0 + t.r2);
  t.a = 2.0 * (1.0 + t.r2);
  t.b = 2.0 * t.i2 * t.r3;
  return t;
}

/// The gradient of a face's energy with respect to its edges, `g = dE/d(e1x, e1y, e2x, e2y)`.
inline void face_energy_gradient(const Face_frame& f, const Face_jacobian_terms& t, double g[4])
{
  // dPsi/dJ = 2(1 + I3^-2) J - 2 I2 I3^-3 c, Psi = I2 (1 + I3^-2); then through
  // vec J = K vec E, K = [[m00,0,0,0],[0,m00,0,0],[m01,0,m11,0],[0,m01,0,m11]].
  double gj[4];
  for(int k = 0; k < 4; ++k)
    gj[k] = f.weight * (t.a * t.j[k] - t.b * t.c[k]);
  g[0] = f.m00 * gj[0] + f.m01 * gj[2];
  g[1] = f.m00 * gj[1] + f.m01 * gj[3];
  g[2] = f.m11 * gj[2];
  g[3] = f.m11 * gj[3];
}

/// The 4x4 matrix `h` (row-major) of the Newton system of a face in its edge variables.
inline void face_newton_matrix(const Face_frame& f, const Face_jacobian_terms& terms, Global_step_matrix kind,
                               double h[16])
{
  const double* j = terms.j;
  const double* c = terms.c;
  const double i2 = terms.i2, r2 = terms.r2, r3 = terms.r3, a = terms.a, b = terms.b;
  double hj[16]; // in J variables, times the weight
  if(kind == Global_step_matrix::Projected_newton)
  {
    // d²Psi = a I - 4 I3^-3 (j c' + c j') + 6 I2 I3^-4 c c' - b d²I3
    const double p = -4.0 * r3, q = 6.0 * i2 * r2 * r2;
    for(int k = 0; k < 4; ++k)
      for(int l = 0; l < 4; ++l)
        hj[4 * k + l] = p * (j[k] * c[l] + c[k] * j[l]) + q * c[k] * c[l];
    for(int k = 0; k < 4; ++k)
      hj[5 * k] += a;
    hj[3] -= b; hj[12] -= b;  // d²I3/dJ00 dJ11 = 1
    hj[6] += b; hj[9] += b;   // d²I3/dJ10 dJ01 = -1
    // The twist (rotation) eigenvector t = vec(R90 · polar rotation of J) / sqrt 2 has the
    // eigenvalue a - b, the only one that can be negative (Smith et al. 2019): clamp it.
    const double twist = a - b;
    if(twist < 0)
    {
      const double cs = j[0] + j[3], sn = j[1] - j[2];
      const double norm2 = 2.0 * (cs * cs + sn * sn);
      const double t[4] = {sn, -cs, cs, sn};
      const double s = -twist / norm2;
      for(int k = 0; k < 4; ++k)
        for(int l = 0; l < 4; ++l)
          hj[4 * k + l] += s * t[k] * t[l];
    }
  }
  else
  {
    // SLIM: 2 W² on each column of J, W² = U diag(w_i²) U' from the singular values of J,
    // w² = f'(σ) / (2 (σ - 1)) = (σ + 1)(σ² + 1) / σ³ for f(σ) = σ² + σ^-2.
    const double s00 = j[0] * j[0] + j[2] * j[2], s01 = j[0] * j[1] + j[2] * j[3],
                 s11 = j[1] * j[1] + j[3] * j[3]; // J J'
    const double mean = 0.5 * (s00 + s11);
    const double half_gap = std::sqrt(0.25 * (s00 - s11) * (s00 - s11) + s01 * s01);
    const double l1 = mean + half_gap, l2 = std::max(mean - half_gap, 1e-300);
    auto w2 = [](double sigma2) {
      const double s = std::sqrt(sigma2);
      return (s + 1) * (sigma2 + 1) / (sigma2 * s);
    };
    const double w1 = w2(l1), w2v = w2(l2);
    const double alpha = 0.5 * (w1 + w2v);
    const double beta = (half_gap > 1e-8 * mean) ? (w1 - w2v) / (2.0 * half_gap) : 0.0;
    const double W00 = alpha + beta * (s00 - mean), W01 = beta * s01, W11 = alpha + beta * (s11 - mean);
    std::fill(hj, hj + 16, 0.0);
    for(int col = 0; col < 2; ++col)
    {
      const int o = 2 * col;
      hj[4 * o + o] = 2 * W00;
      hj[4 * o + o + 1] = hj[4 * (o + 1) + o] = 2 * W01;
      hj[4 * (o + 1) + o + 1] = 2 * W11;
    }
  }

  // Chain rule to the edges: vec J = K vec E with E = (e1x, e1y, e2x, e2y),
  // K = [[m00,0,0,0],[0,m00,0,0],[m01,0,m11,0],[0,m01,0,m11]].
  const double K[16] = {f.m00, 0, 0, 0, 0, f.m00, 0, 0, f.m01, 0, f.m11, 0, 0, f.m01, 0, f.m11};
  double hk[16]; // hj K
  for(int k = 0; k < 4; ++k)
    for(int l = 0; l < 4; ++l)
    {
      double s = 0;
      for(int m = 0; m < 4; ++m)
        s += hj[4 * k + m] * K[4 * m + l];
      hk[4 * k + l] = s;
    }
  for(int k = 0; k < 4; ++k)
    for(int l = 0; l < 4; ++l)
    {
      double s = 0;
      for(int m = 0; m < 4; ++m)
        s += K[4 * m + k] * hk[4 * m + l];
      h[4 * k + l] = f.weight * s;
    }
}

/// The energy of a face, its gradient with respect to the edges and its Newton matrix.
/// \pre the face is positive
inline double face_energy_gradient_matrix(const Face_frame& f, double e1x, double e1y, double e2x,
                                          double e2y, Global_step_matrix kind, double g[4], double h[16])
{
  const Face_jacobian_terms t = face_jacobian_terms(f, e1x, e1y, e2x, e2y);
  face_energy_gradient(f, t, g);
  face_newton_matrix(f, t, kind, h);
  return t.energy;
}

/// The smallest positive root of `c0 + c1 t + c2 t²` with `c0 > 0`, `+infinity` if none.
inline double first_positive_root(double c0, double c1, double c2)
{
  const double inf = std::numeric_limits<double>::infinity();
  if(c2 == 0)
    return (c1 < 0) ? -c0 / c1 : inf;
  const double disc = c1 * c1 - 4 * c2 * c0;
  if(disc < 0)
    return inf;
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  double t = inf;
  if(q != 0)
  {
    const double r1 = q / c2, r2 = c0 / q;
    if(r1 > 0) t = std::min(t, r1);
    if(r2 > 0) t = std::min(t, r2);
  }
  return t;
}

} // namespace global_stretch_impl

/// \brief minimizes the symmetric stretch energy `Σ A3D·(Γ² + γ² + Γ⁻² + γ⁻²)/4` of the
/// faces `face_ids` over the positions of their vertices, without ever folding a face.
///
/// The map is the wrapped `u` per vertex plus an integer offset per face corner: corner
/// `i` of face `f` is at `(2π (u[faces[f][i]] + corner_offsets[3f + i]), v[faces[f][i]])`
/// in the unrolled plane. Interior vertices move in both coordinates, boundary vertices
/// (`mesh.boundary`) only in `u`: their `v` stays bit-exactly as given. After each step
/// `u` is wrapped into `[0, 1)` and the removed turns go to the vertex's corner offsets.
/// The energy is invariant under a common shift of `u`; the first boundary vertex's `u`
/// is held to fix it.
///
/// \param mesh its `points` and `boundary` labels are used
/// \param faces the vertex triples, indexed by face id like `corner_offsets` (the input's
///        faces, or the current ones of a level of the progressive mesh)
/// \param face_ids the faces of the energy (a tube: every face of a level); only their
///        vertices move
/// \param scale the factor of the surface, `surface_scale(area of the faces, height)`
/// \param u, v, corner_offsets the map, `3 * faces.size()` offsets; changed in place
/// \pre the start is valid: every face of `face_ids` positively oriented (exactly), the
///      surface triangles not degenerate. Otherwise nothing moves (`invalid_start`).
/// \return the energies, iterations and how it stopped; the energy never increases, and
///         every returned state passed the exact orientation test on every face.
inline Global_optimizer_result minimize_symmetric_stretch(const Tube_mesh& mesh, const std::vector<Triangle>& faces,
                                                          const std::vector<int>& face_ids, double scale,
                                                          std::vector<double>& u, std::vector<double>& v,
                                                          std::vector<int>& corner_offsets,
                                                          const Global_optimizer_options& options = Global_optimizer_options());

namespace global_stretch_impl {

/// The state of one call of `minimize_symmetric_stretch()`: the unknowns (x and y of
/// interior vertices, x of boundary vertices but one), the face frames, the matrix
/// pattern with each face entry's place in it, and the last verified map.
class Optimizer
{
public:
  using Matrix = Eigen::SparseMatrix<double>;
  using Vector = Eigen::VectorXd;

  Optimizer(const Tube_mesh& mesh, const std::vector<Triangle>& faces, const std::vector<int>& face_ids,
            double scale, std::vector<double>& u, std::vector<double>& v, std::vector<int>& offsets,
            const Global_optimizer_options& options)
    : m_mesh(mesh), m_faces(faces), m_ids(face_ids), m_scale(scale), m_u(u), m_v(v), m_offsets(offsets),
      m_options(options)
  {}

  Global_optimizer_result run()
  {
    const Clock::time_point start = Clock::now();
    Global_optimizer_result result = iterate(start);
    result.seconds = seconds_since(start);
    return result;
  }

private:
  Global_optimizer_result iterate(Clock::time_point start)
  {
    Global_optimizer_result result;
    if(m_ids.empty())
    {
      result.converged = true;
      result.energy_before = result.energy_after = 0;
      result.energies.push_back(0);
      return result;
    }
    if(!setup() || !verify())
    {
      result.invalid_start = true;
      return result;
    }
    result.seconds_setup = seconds_since(start);

    Clock::time_point t0 = Clock::now();
    m_matrix_kind = (m_options.matrix == Global_step_matrix::Slim ||
                     (m_options.matrix == Global_step_matrix::Adaptive && m_options.slim_steps > 0))
                      ? Global_step_matrix::Slim
                      : Global_step_matrix::Projected_newton;
    double energy = evaluate(true);
    result.seconds_evaluate += seconds_since(t0);
    result.energy_before = result.energy_after = energy;
    result.energies.push_back(energy);
    if(!std::isfinite(energy))
    {
      result.invalid_start = true;
      return result;
    }
    if(m_options.max_iterations <= 0)
      return result;
    t0 = Clock::now();
    // Simplicial in 2x2 blocks (a vertex's u and v) below 10^5 unknowns: see Sparse_cholesky::Method.
    m_solver.reset(new Sparse_cholesky(Sparse_cholesky::method_for_vertex_pairs(m_unknowns)));
    m_solver->analyze(m_matrix);
    result.seconds_analyze = seconds_since(t0);

    save_state();
    int factor_age = -1; // steps since the factor was computed; -1: no factor of this matrix kind
    Global_step_matrix factor_kind = m_matrix_kind;
    while(result.iterations < m_options.max_iterations)
    {
      // Newton direction, regularized until the factorization succeeds; or the last factor.
      t0 = Clock::now();
      const bool old_factor = reuses_factor(factor_age, factor_kind);
      if(!old_factor && !m_matrix_current)
      {
        evaluate(true); // the state's matrix, skipped when it was evaluated for an old factor
        result.seconds_evaluate += seconds_since(t0);
        t0 = Clock::now();
      }
      bool factorized = old_factor;
      for(int attempt = 0; attempt < 6 && !factorized; ++attempt)
      {
        set_regularization(attempt == 0 ? 1e-12 : std::pow(1e3, attempt) * 1e-12);
        factorized = m_solver->refactorize(m_matrix);
        ++result.factorizations;
      }
      result.seconds_factorize += seconds_since(t0);
      if(!factorized)
        break;
      factor_age = old_factor ? factor_age + 1 : 0;
      factor_kind = m_matrix_kind;
      t0 = Clock::now();
      const bool solved = m_solver->solve(-m_gradient, m_direction);
      result.seconds_solve += seconds_since(t0);
      if(!solved)
        break;
      const double slope = m_gradient.dot(m_direction);
      if(!(slope < 0) && old_factor)
      {
        factor_age = -1;
        continue;
      }
      if(!(slope < 0))
      {
        result.converged = true;
        break;
      }

      t0 = Clock::now();
      double t = std::min(1.0, m_options.flip_fraction * max_fold_free_step());
      bool accepted = false;
      double trial = energy;
      for(int k = 0; k < m_options.max_backtracking; ++k, t *= 0.5)
      {
        trial = trial_energy(t);
        if(trial <= energy + m_options.armijo * t * slope)
        {
          accepted = true;
          break;
        }
      }
      if(accepted)
      {
        // The state as stored must pass the exact test and be no worse; else halve again.
        accepted = false;
        for(int k = 0; k < 4 && !accepted; ++k, t *= 0.5)
        {
          apply_step(t);
          if(verify())
          {
            accepted = true;
            break;
          }
          result.restored = true;
          restore_state();
        }
      }
      result.seconds_line_search += seconds_since(t0);
      if(!accepted && old_factor)
      {
        factor_age = -1; // try again with a factor of the current matrix
        continue;
      }
      if(!accepted)
      {
        // at the noise level of the energy near the minimum no step passes Armijo
        result.converged = (-slope <= 1e-10 * energy);
        break;
      }
      t0 = Clock::now();
      if(m_options.matrix == Global_step_matrix::Adaptive && result.iterations + 1 >= m_options.slim_steps)
        m_matrix_kind = Global_step_matrix::Projected_newton;
      // a step that solves with the current factor needs only the gradient
      const double next = evaluate(!reuses_factor(factor_age, factor_kind));
      result.seconds_evaluate += seconds_since(t0);
      if(!(next < energy))
      {
        // the step is lost in the rounding of the energy: the minimum is reached
        restore_state();
        result.converged = true;
        break;
      }
      save_state();
      ++result.iterations;
      const double decrease = energy - next;
      energy = next;
      result.energy_after = energy;
      result.energies.push_back(energy);
      if(decrease < m_options.relative_tolerance * energy)
      {
        result.converged = true;
        break;
      }
    }
    return result;
  }

  // --- setup: unknowns, face frames, the pattern and where each face's entries go ---

  bool setup()
  {
    const int nv = m_mesh.number_of_vertices();
    m_dof_x.assign(nv, -1);
    m_dof_y.assign(nv, -1);
    std::vector<char> used(nv, 0);
    for(int f : m_ids)
      for(int i = 0; i < 3; ++i)
        used[m_faces[f][i]] = 1;
    int pinned = -1;
    for(int vertex = 0; vertex < nv && pinned < 0; ++vertex)
      if(used[vertex] && m_mesh.boundary[vertex] != INTERIOR)
        pinned = vertex;
    if(pinned < 0)
      for(int vertex = 0; vertex < nv && pinned < 0; ++vertex)
        if(used[vertex])
          pinned = vertex;
    int n = 0;
    m_vertices.clear();
    for(int vertex = 0; vertex < nv; ++vertex)
    {
      if(!used[vertex])
        continue;
      m_vertices.push_back(vertex);
      if(vertex != pinned)
        m_dof_x[vertex] = n++;
      if(m_mesh.boundary[vertex] == INTERIOR)
        m_dof_y[vertex] = n++;
    }
    m_unknowns = n;

    m_frames.resize(m_ids.size());
    for(std::size_t k = 0; k < m_ids.size(); ++k)
    {
      const Triangle& t = m_faces[m_ids[k]];
      if(!face_frame(m_mesh.points[t[0]], m_mesh.points[t[1]], m_mesh.points[t[2]], m_scale, m_frames[k]))
        return false;
    }

    // corners of each vertex, for the offsets a wrap changes
    m_corner_begin.assign(nv + 1, 0);
    for(int f : m_ids)
      for(int i = 0; i < 3; ++i)
        ++m_corner_begin[m_faces[f][i] + 1];
    for(int vertex = 0; vertex < nv; ++vertex)
      m_corner_begin[vertex + 1] += m_corner_begin[vertex];
    m_corners.resize(3 * m_ids.size());
    std::vector<int> fill(m_corner_begin.begin(), m_corner_begin.end() - 1);
    for(int f : m_ids)
      for(int i = 0; i < 3; ++i)
        m_corners[fill[m_faces[f][i]]++] = 3 * f + i;

    build_pattern();
    m_slots.assign(21 * m_ids.size(), -1);
    for(std::size_t k = 0; k < m_ids.size(); ++k)
    {
      int dofs[6];
      face_dofs(m_ids[k], dofs);
      int s = 0;
      for(int a = 0; a < 6; ++a)
        for(int b = 0; b <= a; ++b, ++s)
          if(dofs[a] >= 0 && dofs[b] >= 0)
            m_slots[21 * k + s] = slot(std::max(dofs[a], dofs[b]), std::min(dofs[a], dofs[b]));
    }
    m_diagonal_slots.resize(n);
    for(int k = 0; k < n; ++k)
      m_diagonal_slots[k] = slot(k, k);
    m_gradient.resize(n);
    m_direction.resize(n);
    m_dx.assign(nv, 0.0);
    m_dy.assign(nv, 0.0);
    return true;
  }

  /// The lower triangle of the matrix, all zeros, column by column: a vertex's unknowns
  /// couple with those of the vertices it shares a face with, itself included. Built
  /// from each vertex's neighbours directly, in place: with the 21 entries of each face
  /// sorted as triplets, 5 MB often on fresh pages, the setup at 8000 vertices took 7 to
  /// 13 ms (in the tool; 19 ms in a process of its own), 6 ms so.
  void build_pattern()
  {
    // each vertex's neighbours, itself included, in order
    std::vector<int> ring_begin(1, 0), rings;
    rings.reserve(8 * m_vertices.size());
    for(int vertex : m_vertices)
    {
      const std::size_t begin = rings.size();
      for(int c = m_corner_begin[vertex]; c < m_corner_begin[vertex + 1]; ++c)
        for(int w : m_faces[m_corners[c] / 3])
          rings.push_back(w);
      std::sort(rings.begin() + begin, rings.end());
      rings.erase(std::unique(rings.begin() + begin, rings.end()), rings.end());
      ring_begin.push_back(static_cast<int>(rings.size()));
    }
    // the unknowns are numbered in vertex order: the rows of column `column` of vertex
    // `k` of m_vertices are those of its neighbours in order, from its own on
    const auto for_each_row = [&](std::size_t k, int column, auto&& visit) {
      for(int i = ring_begin[k]; i < ring_begin[k + 1]; ++i)
        for(int row : {m_dof_x[rings[i]], m_dof_y[rings[i]]})
          if(row >= column)
            visit(row);
    };
    Eigen::Index nonzeros = 0;
    for(std::size_t k = 0; k < m_vertices.size(); ++k)
      for(int column : {m_dof_x[m_vertices[k]], m_dof_y[m_vertices[k]]})
        if(column >= 0)
          for_each_row(k, column, [&](int) { ++nonzeros; });
    m_matrix.resize(m_unknowns, m_unknowns);
    m_matrix.resizeNonZeros(nonzeros);
    std::fill(m_matrix.valuePtr(), m_matrix.valuePtr() + nonzeros, 0.0);
    int* outer = m_matrix.outerIndexPtr();
    int* inner = m_matrix.innerIndexPtr();
    int entry = 0, column_index = 0;
    outer[0] = 0;
    for(std::size_t k = 0; k < m_vertices.size(); ++k)
      for(int column : {m_dof_x[m_vertices[k]], m_dof_y[m_vertices[k]]})
        if(column >= 0)
        {
          for_each_row(k, column, [&](int row) { inner[entry++] = row; });
          outer[++column_index] = entry;
        }
  }

  void face_dofs(int f, int dofs[6]) const
  {
    const Triangle& t = m_faces[f];
    for(int i = 0; i < 3; ++i)
    {
      dofs[2 * i] = m_dof_x[t[i]];
      dofs[2 * i + 1] = m_dof_y[t[i]];
    }
  }

  int slot(int row, int col) const
  {
    const int* begin = m_matrix.innerIndexPtr() + m_matrix.outerIndexPtr()[col];
    const int* end = m_matrix.innerIndexPtr() + m_matrix.outerIndexPtr()[col + 1];
    return static_cast<int>(std::lower_bound(begin, end, row) - m_matrix.innerIndexPtr());
  }

  // --- the map ---

  /// Edges `p1 - p0`, `p2 - p0` of face `f` moved by `t` along the direction.
  void edges(int f, double t, double& e1x, double& e1y, double& e2x, double& e2y) const
  {
    const Triangle& tr = m_faces[f];
    const double period = Cylinder_domain_traits::unrolled_period();
    double x[3], y[3];
    for(int i = 0; i < 3; ++i)
    {
      const int vertex = tr[i];
      x[i] = period * (m_u[vertex] + m_offsets[3 * f + i]) + t * m_dx[vertex];
      y[i] = m_v[vertex] + t * m_dy[vertex];
    }
    e1x = x[1] - x[0]; e1y = y[1] - y[0];
    e2x = x[2] - x[0]; e2y = y[2] - y[0];
  }

  /// Whether the next step solves with the current factor, `age` steps old, of a matrix
  /// of kind `kind` (instead of factorizing the matrix of the state it starts from).
  bool reuses_factor(int age, Global_step_matrix kind) const
  {
    return age >= 0 && age < m_options.steps_per_factorization - 1 && kind == m_matrix_kind;
  }

  /// The energy and the gradient at the current state; `with_matrix`, also the matrix.
  double evaluate(bool with_matrix)
  {
    double energy = 0;
    m_gradient.setZero();
    if(with_matrix)
    {
      std::fill(m_matrix.valuePtr(), m_matrix.valuePtr() + m_matrix.nonZeros(), 0.0);
      m_regularization = 0;
    }
    m_matrix_current = false;
    double* values = m_matrix.valuePtr();
    for(std::size_t k = 0; k < m_ids.size(); ++k)
    {
      const int f = m_ids[k];
      double e1x, e1y, e2x, e2y;
      edges(f, 0.0, e1x, e1y, e2x, e2y);
      if(!safely_positive(e1x, e1y, e2x, e2y))
        return std::numeric_limits<double>::infinity();
      const Face_jacobian_terms terms = face_jacobian_terms(m_frames[k], e1x, e1y, e2x, e2y);
      energy += terms.energy;
      double g[4];
      face_energy_gradient(m_frames[k], terms, g);
      // to the corners: p1 -> e1, p2 -> e2, p0 -> -(e1 + e2)
      double g6[6] = {-(g[0] + g[2]), -(g[1] + g[3]), g[0], g[1], g[2], g[3]};
      int dofs[6];
      face_dofs(f, dofs);
      for(int a = 0; a < 6; ++a)
        if(dofs[a] >= 0)
          m_gradient[dofs[a]] += g6[a];
      if(!with_matrix)
        continue;
      double h[16];
      face_newton_matrix(m_frames[k], terms, m_matrix_kind, h);
      // H6 = S H S' with S the 6x4 map of the corners to the edges
      double h6[6][6];
      for(int r = 0; r < 2; ++r)
        for(int s = 0; s < 2; ++s)
        {
          const double b11 = h[4 * r + s], b12 = h[4 * r + 2 + s];
          const double b21 = h[4 * (2 + r) + s], b22 = h[4 * (2 + r) + 2 + s];
          h6[2 + r][2 + s] = b11;
          h6[2 + r][4 + s] = b12;
          h6[4 + r][2 + s] = b21;
          h6[4 + r][4 + s] = b22;
          h6[r][2 + s] = -(b11 + b21);
          h6[r][4 + s] = -(b12 + b22);
          h6[2 + r][s] = -(b11 + b12);
          h6[4 + r][s] = -(b21 + b22);
          h6[r][s] = b11 + b12 + b21 + b22;
        }
      const int* slots = &m_slots[21 * k];
      int s = 0;
      for(int a = 0; a < 6; ++a)
        for(int b = 0; b <= a; ++b, ++s)
          if(slots[s] >= 0)
            values[slots[s]] += h6[a][b];
    }
    m_matrix_current = with_matrix;
    return energy;
  }

  void set_regularization(double relative)
  {
    double* values = m_matrix.valuePtr();
    double trace = 0;
    for(int k = 0; k < m_unknowns; ++k)
      trace += values[m_diagonal_slots[k]];
    const double mu = relative * (trace - m_unknowns * m_regularization) / std::max(1, m_unknowns);
    for(int k = 0; k < m_unknowns; ++k)
      values[m_diagonal_slots[k]] += mu - m_regularization;
    m_regularization = mu;
  }

  // --- line search ---

  void scatter_direction()
  {
    for(int vertex : m_vertices)
    {
      m_dx[vertex] = (m_dof_x[vertex] >= 0) ? m_direction[m_dof_x[vertex]] : 0.0;
      m_dy[vertex] = (m_dof_y[vertex] >= 0) ? m_direction[m_dof_y[vertex]] : 0.0;
    }
  }

  /// The largest step before a face's signed area reaches 0 (a quadratic in the step).
  double max_fold_free_step()
  {
    scatter_direction();
    const double period = Cylinder_domain_traits::unrolled_period();
    double t_max = std::numeric_limits<double>::infinity();
    for(int f : m_ids)
    {
      const Triangle& tr = m_faces[f];
      double x[3], y[3], dx[3], dy[3];
      for(int i = 0; i < 3; ++i)
      {
        x[i] = period * (m_u[tr[i]] + m_offsets[3 * f + i]);
        y[i] = m_v[tr[i]];
        dx[i] = m_dx[tr[i]];
        dy[i] = m_dy[tr[i]];
      }
      const double ax = x[1] - x[0], ay = y[1] - y[0], cx = x[2] - x[0], cy = y[2] - y[0];
      const double bx = dx[1] - dx[0], by = dy[1] - dy[0], ex = dx[2] - dx[0], ey = dy[2] - dy[0];
      const double c0 = ax * cy - cx * ay;
      const double c1 = ax * ey - ex * ay + bx * cy - cx * by;
      const double c2 = bx * ey - ex * by;
      t_max = std::min(t_max, first_positive_root(c0, c1, c2));
    }
    return t_max;
  }

  double trial_energy(double t) const
  {
    double energy = 0;
    for(std::size_t k = 0; k < m_ids.size(); ++k)
    {
      double e1x, e1y, e2x, e2y;
      edges(m_ids[k], t, e1x, e1y, e2x, e2y);
      energy += face_energy(m_frames[k], e1x, e1y, e2x, e2y);
      if(!std::isfinite(energy))
        return energy;
    }
    return energy;
  }

  /// Moves every vertex by `t` times the direction, then wraps its u.
  void apply_step(double t)
  {
    const double period = Cylinder_domain_traits::unrolled_period();
    for(int vertex : m_vertices)
    {
      if(m_dof_y[vertex] >= 0)
        m_v[vertex] += t * m_dy[vertex];
      if(m_dof_x[vertex] < 0)
        continue;
      const double lifted = m_u[vertex] + t * m_dx[vertex] / period;
      const double wrapped = Cylinder_domain_traits::wrap(lifted);
      const int turns = static_cast<int>(std::lround(lifted - wrapped));
      m_u[vertex] = wrapped;
      if(turns != 0)
        for(int c = m_corner_begin[vertex]; c < m_corner_begin[vertex + 1]; ++c)
          m_offsets[m_corners[c]] += turns;
    }
  }

  // --- the verified state ---

  /// Every face positive with the exact predicate on the user's coordinates, as the public
  /// checker decides it.
  bool verify() const
  {
    for(int f : m_ids)
    {
      const Triangle& t = m_faces[f];
      const int o = m_offsets[3 * f];
      if(Cylinder_domain_traits::lifted_orientation({m_u[t[0]], m_u[t[1]], m_u[t[2]]},
                                                    {0, m_offsets[3 * f + 1] - o, m_offsets[3 * f + 2] - o},
                                                    {m_v[t[0]], m_v[t[1]], m_v[t[2]]}) != CGAL::POSITIVE)
        return false;
    }
    return true;
  }

  void save_state()
  {
    m_saved_u.resize(m_vertices.size());
    m_saved_v.resize(m_vertices.size());
    for(std::size_t k = 0; k < m_vertices.size(); ++k)
    {
      m_saved_u[k] = m_u[m_vertices[k]];
      m_saved_v[k] = m_v[m_vertices[k]];
    }
    m_saved_offsets.resize(m_corners.size());
    for(std::size_t k = 0; k < m_corners.size(); ++k)
      m_saved_offsets[k] = m_offsets[m_corners[k]];
  }

  void restore_state()
  {
    for(std::size_t k = 0; k < m_vertices.size(); ++k)
    {
      m_u[m_vertices[k]] = m_saved_u[k];
      m_v[m_vertices[k]] = m_saved_v[k];
    }
    for(std::size_t k = 0; k < m_corners.size(); ++k)
      m_offsets[m_corners[k]] = m_saved_offsets[k];
  }

  const Tube_mesh& m_mesh;
  const std::vector<Triangle>& m_faces;
  const std::vector<int>& m_ids;
  const double m_scale;
  std::vector<double>& m_u;
  std::vector<double>& m_v;
  std::vector<int>& m_offsets;
  Global_optimizer_options m_options;

  std::vector<int> m_vertices, m_dof_x, m_dof_y;
  int m_unknowns = 0;
  std::vector<Face_frame> m_frames;
  std::vector<int> m_corner_begin, m_corners;
  Matrix m_matrix;
  std::vector<int> m_slots, m_diagonal_slots;
  double m_regularization = 0;
  bool m_matrix_current = false; // m_matrix is the matrix of the current state
  Global_step_matrix m_matrix_kind = Global_step_matrix::Projected_newton;
  Vector m_gradient, m_direction;
  std::vector<double> m_dx, m_dy;
  std::vector<double> m_saved_u, m_saved_v;
  std::vector<int> m_saved_offsets;
  std::unique_ptr<Sparse_cholesky> m_solver;
};

} // namespace global_stretch_impl

inline Global_optimizer_result minimize_symmetric_stretch(const Tube_mesh& mesh, const std::vector<Triangle>& faces,
                                                          const std::vector<int>& face_ids, double scale,
                                                          std::vector<double>& u, std::vector<double>& v,
                                                          std::vector<int>& corner_offsets,
                                                          const Global_optimizer_options& options)
{
  global_stretch_impl::Optimizer optimizer(mesh, faces, face_ids, scale, u, v, corner_offsets, options);
  return optimizer.run();
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_GLOBAL_STRETCH_OPTIMIZER_H
