// Sparse Cholesky for the symmetric positive definite matrices of the package (the
// Laplacians of the linear map, the Newton systems of the global optimizer): CHOLMOD's
// supernodal factorization when the build found SuiteSparse (several times faster on
// large meshes), Eigen's SimplicialLDLT otherwise and on small systems, and on the
// global optimizer's small Newton systems an LDL^T in 2x2 blocks (Block_ldlt.h). A sequence of
// matrices of one pattern is analyzed once (the fill-reducing ordering is the costly
// part) and refactorized.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPARSE_CHOLESKY_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPARSE_CHOLESKY_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Block_amd_ordering.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Block_ldlt.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#ifdef CGAL_CYLINDRICAL_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

class Sparse_cholesky
{
public:
  using Matrix = Eigen::SparseMatrix<double>;
  using Vector = Eigen::VectorXd;

  /// Which factorization. `Default` is the package's choice for large Laplacians. On
  /// small systems Eigen's simplicial factorization is faster: at 16k unknowns (the global
  /// optimizer's Newton systems) it refactorizes two to four times faster than CHOLMOD's
  /// supernodal LLT, whose supernodes are too small there to pay for their dense kernels;
  /// at 50k, 1.4 times. It is the LDLT form, with the pivots checked positive: the same
  /// test of definiteness as LLT's, without a square root per column (12 % faster).
  /// `Vertex_blocks` is simplicial too, on 2x2 blocks of consecutive columns with the same
  /// pattern (a vertex's two unknowns): 3 times faster than `Simplicial` on such a
  /// matrix, but a matrix without such pairs is padded to twice its size.
  enum Method { Default, Simplicial, Vertex_blocks };

  explicit Sparse_cholesky(Method method = Default) : m_method(method) {}

  /// The faster method for `unknowns` unknowns on this kind of matrix: simplicial up to
  /// 10^5 (the harmonic map of a 50k-face tube factorizes 4 times faster so), else Default.
  static Method method_for(Eigen::Index unknowns) { return unknowns <= 100000 ? Simplicial : Default; }

  /// The same for a matrix whose unknowns come in pairs of the same pattern.
  static Method method_for_vertex_pairs(Eigen::Index unknowns)
  {
    return method_for(unknowns) == Simplicial ? Vertex_blocks : Default;
  }

  /// Factorizes the symmetric matrix `a` (only its lower triangle is read).
  bool factorize(const Matrix& a)
  {
    if(m_method == Vertex_blocks)
    {
      m_blocks.analyze(a);
      return m_blocks.factorize(a);
    }
    if(m_method == Simplicial)
    {
      m_simplicial.compute(a);
      return positive_definite(m_simplicial);
    }
    m_solver.compute(a);
    return positive_definite(m_solver);
  }

  /// Computes the ordering and the symbolic factorization of the pattern of `a` (its
  /// lower triangle), for `refactorize` with matrices of that pattern.
  void analyze(const Matrix& a)
  {
    if(m_method == Vertex_blocks)
    {
      m_blocks.analyze(a);
      return;
    }
    if(m_method == Simplicial)
    {
      m_simplicial.analyzePattern(a);
      return;
    }
#ifdef CGAL_CYLINDRICAL_USE_CHOLMOD
    m_solver.cholmod().print = 0; // a matrix that is not positive definite is reported by info()
#endif
    m_solver.analyzePattern(a);
  }

  /// Factorizes `a` numerically. \pre `analyze` was called with a matrix of the same pattern.
  bool refactorize(const Matrix& a)
  {
    if(m_method == Vertex_blocks)
      return m_blocks.factorize(a);
    if(m_method == Simplicial)
    {
      m_simplicial.factorize(a);
      return positive_definite(m_simplicial);
    }
    m_solver.factorize(a);
    return positive_definite(m_solver);
  }

  bool solve(const Vector& b, Vector& x) const
  {
    if(m_method == Vertex_blocks)
      return m_blocks.solve(b, x);
    if(m_method == Simplicial)
    {
      x = m_simplicial.solve(b);
      return m_simplicial.info() == Eigen::Success && x.allFinite();
    }
    x = m_solver.solve(b);
    return m_solver.info() == Eigen::Success && x.allFinite();
  }

  /// The flops of the last factorization over those of one solve with its factor (4 per
  /// nonzero of the factor), from the structure of the factor alone: the same on every
  /// run, unlike a ratio of measured times.
  double factorization_per_solve() const
  {
    if(m_method == Vertex_blocks)
      return m_blocks.factorization_per_solve();
#ifdef CGAL_CYLINDRICAL_USE_CHOLMOD
    if(m_method != Simplicial)
    {
      const cholmod_common& c = const_cast<Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower>&>(m_solver).cholmod();
      return c.fl / (std::max)(1.0, 4 * c.lnz);
    }
    return structure_ratio(m_simplicial);
#else
    return structure_ratio(m_method == Simplicial ? m_simplicial : m_solver);
#endif
  }

  static const char* name()
  {
#ifdef CGAL_CYLINDRICAL_USE_CHOLMOD
    return "CHOLMOD supernodal LLT above 100000 unknowns, Eigen SimplicialLDLT below, the Newton systems' LDLT in 2x2 blocks";
#else
    return "Eigen SimplicialLDLT, the Newton systems' LDLT in 2x2 blocks";
#endif
  }

private:
  using Simplicial_factor = Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Block_amd_ordering<int>>;

  // LDLT succeeds on any matrix without a zero pivot; positive pivots make it LLT's test
  static bool positive_definite(const Simplicial_factor& factor)
  {
    return factor.info() == Eigen::Success && (factor.vectorD().size() == 0 || factor.vectorD().minCoeff() > 0);
  }
#ifdef CGAL_CYLINDRICAL_USE_CHOLMOD
  static bool positive_definite(const Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower>& factor)
  {
    return factor.info() == Eigen::Success;
  }
#endif

  // sum of the squared column counts of the factor (its flops) over 4 nnz: L's strict
  // lower triangle is stored, each column counts its diagonal too
  static double structure_ratio(const Simplicial_factor& factor)
  {
    const Matrix& l = factor.matrixL().nestedExpression();
    double flops = 0, nonzeros = 0;
    for(Eigen::Index j = 0; j < l.outerSize(); ++j)
    {
      const double c = static_cast<double>(l.outerIndexPtr()[j + 1] - l.outerIndexPtr()[j]) + 1;
      flops += c * c;
      nonzeros += c;
    }
    return flops / (std::max)(1.0, 4 * nonzeros);
  }

  Method m_method;
#ifdef CGAL_CYLINDRICAL_USE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> m_solver;
#else
  Simplicial_factor m_solver;
#endif
  Simplicial_factor m_simplicial;
  Block_ldlt m_blocks;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPARSE_CHOLESKY_H
