// Sparse Cholesky for the symmetric positive definite Laplacians of the package:
// CHOLMOD's supernodal factorization when the build found SuiteSparse (several times
// faster on large meshes), Eigen's SimplicialLDLT otherwise.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPARSE_CHOLESKY_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPARSE_CHOLESKY_H

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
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

  /// Factorizes the symmetric matrix `a` (only its lower triangle is read).
  bool factorize(const Matrix& a)
  {
    m_solver.compute(a);
    return m_solver.info() == Eigen::Success;
  }

  bool solve(const Vector& b, Vector& x) const
  {
    x = m_solver.solve(b);
    return m_solver.info() == Eigen::Success && x.allFinite();
  }

  static const char* name()
  {
#ifdef CGAL_CYLINDRICAL_USE_CHOLMOD
    return "CHOLMOD supernodal LLT";
#else
    return "Eigen SimplicialLDLT";
#endif
  }

private:
#ifdef CGAL_CYLINDRICAL_USE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> m_solver;
#else
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower> m_solver;
#endif
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_SPARSE_CHOLESKY_H
