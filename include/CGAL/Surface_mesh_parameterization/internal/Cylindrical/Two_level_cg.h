// Conjugate gradients for one solve with a large Laplacian, preconditioned with two
// levels: a Gauss-Seidel sweep before and after an exact solve on aggregates of
// neighbouring unknowns (a vertex with its 1-ring; the rest joined to the aggregate they
// are most strongly coupled to), whose Galerkin matrix is about 10 times smaller. The
// conformal modulus of a large tube needs just one solve, and a factorization of the whole
// Laplacian costs far more than that solve: the ordering, the fill, hundreds of megabytes.
// Here the setup is a few passes over the matrix, the iterations do not grow with the mesh
// (20 to 24 on the generated tubes at 2k and 32k unknowns, 28 on the armadillo at 416k),
// and the memory is a copy of the matrix and a small factor.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TWO_LEVEL_CG_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TWO_LEVEL_CG_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Sparse_cholesky.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

class Two_level_cg
{
public:
  using Matrix = Eigen::SparseMatrix<double>;
  using Vector = Eigen::VectorXd;

  Two_level_cg() = default;
  Two_level_cg(const Two_level_cg&) = delete;
  Two_level_cg& operator=(const Two_level_cg&) = delete;

  /// Sets up both levels for the symmetric positive definite `lower` (its lower triangle
  /// is read, as `Sparse_cholesky` reads it). False if the coarse matrix does not
  /// factorize or a diagonal entry is not positive.
  bool compute(const Matrix& lower)
  {
    m_solved_iterations = 0;
    m_coarse.reset();
    if(!copy_rows(lower))
      return false;
    aggregate();
    m_coarse = std::make_unique<Sparse_cholesky>(Sparse_cholesky::method_for(m_aggregates));
    return m_coarse->factorize(coarse_matrix());
  }

  /// Solves A x = b from x = 0 until the residual is at most `tolerance` times |b|. False
  /// if that takes more than `max_iterations`, the numbers are not finite, or `compute()`
  /// did not succeed.
  bool solve(const Vector& b, Vector& x, double tolerance, int max_iterations)
  {
    const Eigen::Index n = b.size();
    x = Vector::Zero(n);
    const double goal = tolerance * b.norm();
    if(!m_coarse || n != static_cast<Eigen::Index>(m_inverse_diagonal.size()) || !std::isfinite(goal))
      return false;
    Vector r = b, z(n), p(n), q(n);
    if(!precondition(r, z))
      return false;
    p = z;
    double rz = r.dot(z);
    for(m_solved_iterations = 0; r.norm() > goal; ++m_solved_iterations)
    {
      if(m_solved_iterations == max_iterations || !(rz > 0) || !std::isfinite(rz))
        return false;
      multiply(p, q);
      const double alpha = rz / p.dot(q);
      x += alpha * p;
      r -= alpha * q;
      if(!precondition(r, z))
        return false;
      const double next_rz = r.dot(z);
      p = z + (next_rz / rz) * p;
      rz = next_rz;
    }
    return x.allFinite();
  }

  /// The iterations of the last solve.
  int iterations() const { return m_solved_iterations; }
  /// The unknowns of the coarse level.
  int coarse_unknowns() const { return m_aggregates; }

private:
  // The matrix by rows, both triangles (Eigen's row-major copy of the symmetric matrix:
  // each row's entries by column), and where each row's diagonal is.
  bool copy_rows(const Matrix& lower)
  {
    m_rows = lower.selfadjointView<Eigen::Lower>();
    m_rows.makeCompressed();
    const int n = static_cast<int>(m_rows.rows());
    m_start = m_rows.outerIndexPtr();
    m_column = m_rows.innerIndexPtr();
    m_value = m_rows.valuePtr();
    m_diagonal.resize(n);
    m_inverse_diagonal.resize(n);
    for(int i = 0; i < n; ++i)
    {
      m_diagonal[i] = static_cast<int>(std::lower_bound(m_column + m_start[i], m_column + m_start[i + 1], i) - m_column);
      if(m_diagonal[i] == m_start[i + 1] || m_column[m_diagonal[i]] != i || !(m_value[m_diagonal[i]] > 0))
        return false;
      m_inverse_diagonal[i] = 1.0 / m_value[m_diagonal[i]];
    }
    return true;
  }

  // A vertex all of whose strongly coupled neighbours are free takes them into its
  // aggregate; each vertex left then joins the aggregate (of that first pass) of its most
  // strongly coupled neighbour, or, with none, makes an aggregate of its own. In row
  // order: deterministic.
  void aggregate()
  {
    const int n = static_cast<int>(m_inverse_diagonal.size());
    // |a_ij| >= 0.05 sqrt(a_ii a_jj): on thin triangles the aggregates then follow the
    // strong couplings (the camel subdivided twice: 69 iterations instead of 131)
    const auto strong = [this](int i, int k) {
      const int j = m_column[k];
      return j == i || std::abs(m_value[k]) * std::sqrt(m_inverse_diagonal[i] * m_inverse_diagonal[j]) >= 0.05;
    };
    std::vector<int> first(n, -1);
    m_aggregates = 0;
    for(int i = 0; i < n; ++i)
    {
      bool free = first[i] == -1;
      for(int k = m_start[i]; free && k < m_start[i + 1]; ++k)
        free = !strong(i, k) || first[m_column[k]] == -1;
      if(!free)
        continue;
      for(int k = m_start[i]; k < m_start[i + 1]; ++k)
        if(strong(i, k))
          first[m_column[k]] = m_aggregates;
      ++m_aggregates;
    }
    m_aggregate_of = first;
    for(int i = 0; i < n; ++i)
    {
      if(first[i] != -1)
        continue;
      double strongest = -1;
      for(int k = m_start[i]; k < m_start[i + 1]; ++k)
        if(strong(i, k) && first[m_column[k]] != -1 && std::abs(m_value[k]) > strongest)
        {
          strongest = std::abs(m_value[k]);
          m_aggregate_of[i] = first[m_column[k]];
        }
      if(m_aggregate_of[i] == -1)
        m_aggregate_of[i] = m_aggregates++;
    }
  }

  // P^T A P for the prolongation P that copies each aggregate's value to its members:
  // the lower triangle, by column, each column's entries summed in a dense row buffer.
  Matrix coarse_matrix() const
  {
    const int n = static_cast<int>(m_aggregate_of.size());
    std::vector<int> member_start(m_aggregates + 1, 0), members(n);
    for(int i = 0; i < n; ++i)
      ++member_start[m_aggregate_of[i] + 1];
    for(int a = 0; a < m_aggregates; ++a)
      member_start[a + 1] += member_start[a];
    std::vector<int> next(member_start.begin(), member_start.end() - 1);
    for(int i = 0; i < n; ++i)
      members[next[m_aggregate_of[i]]++] = i;

    std::vector<Eigen::Triplet<double>> entries;
    std::vector<double> sum(m_aggregates, 0.0);
    std::vector<int> seen_in(m_aggregates, -1), rows;
    for(int column = 0; column < m_aggregates; ++column)
    {
      for(int m = member_start[column]; m < member_start[column + 1]; ++m)
        for(int k = m_start[members[m]]; k < m_start[members[m] + 1]; ++k)
        {
          const int row = m_aggregate_of[m_column[k]];
          if(row < column)
            continue;
          if(seen_in[row] != column)
          {
            seen_in[row] = column;
            rows.push_back(row);
          }
          sum[row] += m_value[k];
        }
      for(int row : rows)
      {
        entries.emplace_back(row, column, sum[row]);
        sum[row] = 0;
      }
      rows.clear();
    }
    Matrix coarse(m_aggregates, m_aggregates);
    coarse.setFromTriplets(entries.begin(), entries.end());
    return coarse;
  }

  void multiply(const Vector& x, Vector& y) const
  {
    const int n = static_cast<int>(x.size());
    for(int i = 0; i < n; ++i)
    {
      double sum = 0;
      for(int k = m_start[i]; k < m_start[i + 1]; ++k)
        sum += m_value[k] * x[m_column[k]];
      y[i] = sum;
    }
  }

  // z = M^-1 r for the symmetric V-cycle: a forward sweep from z = 0 (which leaves the
  // residual r - A z to the entries right of the diagonal: it is gathered on the way, by
  // columns), the coarse correction, a backward sweep.
  bool precondition(const Vector& r, Vector& z)
  {
    const int n = static_cast<int>(r.size());
    m_residual.assign(n, 0.0);
    for(int i = 0; i < n; ++i)
    {
      double sum = r[i];
      for(int k = m_start[i]; k < m_diagonal[i]; ++k)
        sum -= m_value[k] * z[m_column[k]];
      z[i] = sum * m_inverse_diagonal[i];
      for(int k = m_start[i]; k < m_diagonal[i]; ++k)
        m_residual[m_column[k]] -= m_value[k] * z[i];
    }
    Vector coarse_residual = Vector::Zero(m_aggregates), correction;
    for(int i = 0; i < n; ++i)
      coarse_residual[m_aggregate_of[i]] += m_residual[i];
    if(!m_coarse->solve(coarse_residual, correction))
      return false;
    for(int i = 0; i < n; ++i)
      z[i] += correction[m_aggregate_of[i]];
    for(int i = n - 1; i >= 0; --i)
    {
      double sum = r[i];
      for(int k = m_start[i]; k < m_diagonal[i]; ++k)
        sum -= m_value[k] * z[m_column[k]];
      for(int k = m_diagonal[i] + 1; k < m_start[i + 1]; ++k)
        sum -= m_value[k] * z[m_column[k]];
      z[i] = sum * m_inverse_diagonal[i];
    }
    return true;
  }

  Eigen::SparseMatrix<double, Eigen::RowMajor> m_rows;
  // m_rows's arrays, set by copy_rows (the object is neither copied nor moved)
  const int* m_start = nullptr;
  const int* m_column = nullptr;
  const double* m_value = nullptr;
  std::vector<int> m_diagonal;
  std::vector<double> m_inverse_diagonal, m_residual;
  std::vector<int> m_aggregate_of;
  int m_aggregates = 0;
  std::unique_ptr<Sparse_cholesky> m_coarse;
  int m_solved_iterations = 0;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_TWO_LEVEL_CG_H
