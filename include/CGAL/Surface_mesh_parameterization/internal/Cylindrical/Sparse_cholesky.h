// Sparse Cholesky for the symmetric positive definite matrices of the package (the
// Laplacians of the linear map, the Newton systems of the global optimizer): CHOLMOD's
// supernodal factorization when the build found SuiteSparse (several times faster on
// large meshes), Eigen's SimplicialLDLT otherwise. A sequence of matrices of one pattern
// is analyzed once (the fill-reducing ordering is the costly part) and refactorized.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPARSE_CHOLESKY_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPARSE_CHOLESKY_H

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
  /// small systems Eigen's simplicial LLT is faster: at 16k unknowns (the global
  /// optimizer's Newton systems) it refactorizes four times faster than CHOLMOD's
  /// supernodal LLT, whose supernodes are too small there to pay for their dense kernels;
  /// at 50k, 1.4 times.
  enum Method { Default, Simplicial };

  explicit Sparse_cholesky(Method method = Default) : m_method(method) {}

  /// The faster method for `unknowns` unknowns on this kind of matrix: simplicial up to
  /// 10^5 (the harmonic map of a 50k-face tube factorizes 4 times faster so), else Default.
  static Method method_for(Eigen::Index unknowns) { return unknowns <= 100000 ? Simplicial : Default; }

  /// Factorizes the symmetric matrix `a` (only its lower triangle is read).
  bool factorize(const Matrix& a)
  {
    if(m_method == Simplicial)
    {
      m_simplicial.compute(a);
      return m_simplicial.info() == Eigen::Success;
    }
    m_solver.compute(a);
    return m_solver.info() == Eigen::Success;
  }

  /// Computes the ordering and the symbolic factorization of the pattern of `a` (its
  /// lower triangle), for `refactorize` with matrices of that pattern.
  void analyze(const Matrix& a)
  {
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
    if(m_method == Simplicial)
    {
      m_simplicial.factorize(a);
      return m_simplicial.info() == Eigen::Success;
    }
    m_solver.factorize(a);
    return m_solver.info() == Eigen::Success;
  }

  bool solve(const Vector& b, Vector& x) const
  {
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
#ifdef CGAL_CYLINDRICAL_USE_CHOLMOD
    if(m_method != Simplicial)
    {
      const cholmod_common& c = const_cast<Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower>&>(m_solver).cholmod();
      return c.fl / (std::max)(1.0, 4 * c.lnz);
    }
    return structure_ratio(m_simplicial.matrixL().nestedExpression());
#else
    return m_method == Simplicial ? structure_ratio(m_simplicial.matrixL().nestedExpression())
                                  : structure_ratio(m_solver.matrixL().nestedExpression());
#endif
  }

  static const char* name()
  {
#ifdef CGAL_CYLINDRICAL_USE_CHOLMOD
    return "CHOLMOD supernodal LLT above 100000 unknowns, Eigen SimplicialLLT below";
#else
    return "Eigen SimplicialLDLT";
#endif
  }

private:
  // sum of the squared column counts of the factor `l` (its flops) over 4 nnz(l)
  static double structure_ratio(const Matrix& l)
  {
    double flops = 0, nonzeros = 0;
    for(Eigen::Index j = 0; j < l.outerSize(); ++j)
    {
      const double c = static_cast<double>(l.outerIndexPtr()[j + 1] - l.outerIndexPtr()[j]);
      flops += c * c;
      nonzeros += c;
    }
    return flops / (std::max)(1.0, 4 * nonzeros);
  }

  Method m_method;
#ifdef CGAL_CYLINDRICAL_USE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> m_solver;
#else
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower> m_solver;
#endif
  Eigen::SimplicialLLT<Matrix, Eigen::Lower> m_simplicial;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPARSE_CHOLESKY_H
