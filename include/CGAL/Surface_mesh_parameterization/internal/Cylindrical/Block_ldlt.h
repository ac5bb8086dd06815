// The simplicial LDL^T factorization of the global optimizer's Newton matrices, in 2x2
// blocks: a vertex's two unknowns are one block row and column, D is block diagonal. Eigen's
// scalar SimplicialLDLT spends its time on an index and a scattered update per nonzero;
// here one index carries a 2x2 block, eight multiply-adds two at a time (Double_pair.h),
// so the same factor takes 3 times less time at 16k unknowns (the 8000-vertex level of
// the 52k armadillo, one core: 4.3 ms instead of 13.4 ms) and a solve half the time. The
// ordering is AMD on the blocks' graph, the fill that of Block_amd_ordering.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_BLOCK_LDLT_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_BLOCK_LDLT_H

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Block_amd_ordering.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Double_pair.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// \brief LDL^T of a symmetric matrix in blocks of two consecutive columns with the same
/// pattern; a column without such a neighbour is a block of its own, padded with an
/// unknown of its own (a 1 on the diagonal) that the solve ignores.
///
/// Any pairing of columns factorizes the same matrix; pairs of equal patterns only avoid
/// storing zeros. A factorization succeeds when every pivot block is positive definite
/// (in floating point), which is the test of Cholesky's factorization: so a matrix that
/// is not positive definite is refused. Scratch space is kept between factorizations and
/// solves, so one object must not solve on two threads at once.
class Block_ldlt
{
public:
  using Matrix = Eigen::SparseMatrix<double>;
  using Vector = Eigen::VectorXd;

  /// The ordering and the symbolic factorization of the pattern of `lower` (the lower
  /// triangle of a symmetric matrix, with its diagonal).
  void analyze(const Matrix& lower)
  {
    m_columns = static_cast<int>(lower.cols());
    Matrix copy;
    const Matrix& a = compressed(lower, copy);
    const Matrix symmetric = symmetric_pattern(a);
    const std::vector<int> first_column = runs_of_equal_columns<int>(symmetric, 2);
    m_blocks = static_cast<int>(first_column.size()) - 1;
    m_pivot_of_column.assign(m_columns, 0);
    m_slot_of_column.assign(m_columns, 0);
    m_padded.assign(m_blocks, 0);
    {
      const std::vector<int> order = amd_order_of_blocks<int>(symmetric, first_column);
      for(int k = 0; k < m_blocks; ++k)
      {
        const int b = order[k];
        m_padded[k] = (first_column[b + 1] - first_column[b] == 1);
        for(int j = first_column[b]; j < first_column[b + 1]; ++j)
        {
          m_pivot_of_column[j] = k;
          m_slot_of_column[j] = j - first_column[b];
        }
      }
    }
    build_upper_pattern(symmetric, first_column);
    map_entries(a);
    symbolic();
    m_ready = false;
  }

  /// Factorizes `lower`, of the pattern given to `analyze`; false if a pivot block is not
  /// positive definite (or not finite).
  bool factorize(const Matrix& lower)
  {
    m_ready = false;
    Matrix copy;
    const Matrix& a = compressed(lower, copy);
    if(a.cols() != m_columns || static_cast<std::size_t>(a.nonZeros()) != m_target.size())
      return false;
    scatter(a.valuePtr());
    std::fill(m_l_count.begin(), m_l_count.end(), 0);
    const int n = m_blocks;
    for(int k = 0; k < n; ++k)
    {
      const int diagonal = m_upper_outer[k + 1] - 1;
      for(int p = m_upper_outer[k]; p < diagonal; ++p)
        add(m_y[m_upper_row[p]], m_upper_value[p]);
      const Block& a_kk = m_upper_value[diagonal];
      double d00 = a_kk[0], d10 = a_kk[1], d11 = a_kk[3];
      for(int q = m_row_outer[k]; q < m_row_outer[k + 1]; ++q)
      {
        const int i = m_row_pattern[q];
        const Block y = m_y[i]; // L(0:k-1,0:k-1) D solved for column k: block (i, k)
        m_y[i] = Block{};
        const int end = m_l_outer[i] + m_l_count[i];
        for(int p = m_l_outer[i]; p < end; ++p)
          subtract_product(m_y[m_l_row[p]], m_l_value[p], y);
        // L(k, i) = y^T D_i^-1, and D_k -= L(k, i) y
        const Block& e = m_d_inverse[i];
        const Block l{{y[0] * e[0] + y[1] * e[1], y[2] * e[0] + y[3] * e[1],
                       y[0] * e[2] + y[1] * e[3], y[2] * e[2] + y[3] * e[3]}};
        d00 -= l[0] * y[0] + l[2] * y[1];
        d10 -= l[1] * y[0] + l[3] * y[1];
        d11 -= l[1] * y[2] + l[3] * y[3];
        m_l_row[end] = k;
        m_l_value[end] = l;
        ++m_l_count[i];
      }
      const double determinant = d00 * d11 - d10 * d10;
      if(!(d00 > 0) || !(determinant > 0)) // m_y is zero again: row k is done
        return false;
      m_d_inverse[k] = Block{{d11 / determinant, -d10 / determinant, -d10 / determinant, d00 / determinant}};
    }
    m_ready = true;
    return true;
  }

  /// Solves with the last successful factorization; false without one or if the
  /// solution is not finite.
  bool solve(const Vector& b, Vector& x) const
  {
    if(!m_ready || b.size() != m_columns)
      return false;
    std::vector<std::array<double, 2>>& z = m_z;
    std::fill(z.begin(), z.end(), std::array<double, 2>{{0, 0}});
    for(int j = 0; j < m_columns; ++j)
      z[m_pivot_of_column[j]][m_slot_of_column[j]] = b[j];
    for(int i = 0; i < m_blocks; ++i) // L z = b
    {
      const std::array<double, 2> zi = z[i];
      for(int p = m_l_outer[i]; p < m_l_outer[i + 1]; ++p)
        subtract_product(z[m_l_row[p]], m_l_value[p], zi);
    }
    for(int i = 0; i < m_blocks; ++i) // D z = z
    {
      const Block& e = m_d_inverse[i];
      const double z0 = z[i][0], z1 = z[i][1];
      z[i] = {{e[0] * z0 + e[2] * z1, e[1] * z0 + e[3] * z1}};
    }
    for(int i = m_blocks - 1; i >= 0; --i) // L^T z = z
    {
      double z0 = z[i][0], z1 = z[i][1];
      for(int p = m_l_outer[i]; p < m_l_outer[i + 1]; ++p)
      {
        const Block& l = m_l_value[p];
        const std::array<double, 2>& t = z[m_l_row[p]];
        z0 -= l[0] * t[0] + l[1] * t[1];
        z1 -= l[2] * t[0] + l[3] * t[1];
      }
      z[i] = {{z0, z1}};
    }
    x.resize(m_columns);
    for(int j = 0; j < m_columns; ++j)
      x[j] = z[m_pivot_of_column[j]][m_slot_of_column[j]];
    return x.allFinite();
  }

  int blocks() const { return m_blocks; }
  /// The entries of the blocks of L below the diagonal that are not padding: what a
  /// scalar factor of the same order stores, but for the one entry below the diagonal of
  /// each pair.
  std::size_t nonzeros() const
  {
    std::size_t entries = 0;
    for(int i = 0; i < m_blocks; ++i)
      for(int p = m_l_outer[i]; p < m_l_outer[i + 1]; ++p)
        entries += (m_padded[i] ? 1 : 2) * (m_padded[m_l_row[p]] ? 1 : 2);
    return entries;
  }

  /// The flops of a factorization over those of a solve, counted on the scalar columns
  /// of the blocks (two per block, each with its diagonal), as for a scalar factor.
  double factorization_per_solve() const
  {
    double flops = 0, nonzeros = 0;
    for(int i = 0; i < m_blocks; ++i)
    {
      const double below = 2.0 * (m_l_outer[i + 1] - m_l_outer[i]);
      for(const double c : {below + 2, below + 1})
      {
        flops += c * c;
        nonzeros += c;
      }
    }
    return flops / (std::max)(1.0, 4 * nonzeros);
  }

private:
  using Block = std::array<double, 4>; // column-major 2x2: (0,0), (1,0), (0,1), (1,1)

  static void add(Block& a, const Block& b)
  {
    for(int i = 0; i < 4; ++i)
      a[i] += b[i];
  }
  // t -= l z, for a vector z of two
  static void subtract_product(std::array<double, 2>& t, const Block& l, const std::array<double, 2>& z)
  {
    using namespace double_pair;
    store(&t[0], load(&t[0]) - (load(&l[0]) * broadcast(z[0]) + load(&l[2]) * broadcast(z[1])));
  }
  // t -= l y
  static void subtract_product(Block& t, const Block& l, const Block& y)
  {
    using namespace double_pair;
    const Pair l01 = load(&l[0]), l23 = load(&l[2]);
    store(&t[0], load(&t[0]) - (l01 * broadcast(y[0]) + l23 * broadcast(y[1])));
    store(&t[2], load(&t[2]) - (l01 * broadcast(y[2]) + l23 * broadcast(y[3])));
  }

  // The blocks (i, k), i <= k, of the permuted matrix, column by column, rows sorted and
  // the diagonal block last.
  void build_upper_pattern(const Matrix& symmetric, const std::vector<int>& first_column)
  {
    const int* outer = symmetric.outerIndexPtr();
    const int* inner = symmetric.innerIndexPtr();
    m_upper_outer.assign(m_blocks + 1, 0);
    // a block's columns have one pattern: its first column's rows give its blocks
    auto for_each_row_block = [&](int b, auto&& f) {
      const int j = first_column[b];
      int last = -1;
      for(int p = outer[j]; p < outer[j + 1]; ++p)
      {
        const int i = m_pivot_of_column[inner[p]];
        if(i != last)
          f(i);
        last = i;
      }
    };
    for(int b = 0; b < m_blocks; ++b)
    {
      const int k = m_pivot_of_column[first_column[b]];
      for_each_row_block(b, [&](int i) { if(i < k) ++m_upper_outer[k + 1]; });
      ++m_upper_outer[k + 1]; // the diagonal block
    }
    for(int k = 0; k < m_blocks; ++k)
      m_upper_outer[k + 1] += m_upper_outer[k];
    m_upper_row.assign(m_upper_outer[m_blocks], 0);
    std::vector<int> next(m_upper_outer.begin(), m_upper_outer.end() - 1);
    for(int b = 0; b < m_blocks; ++b)
    {
      const int k = m_pivot_of_column[first_column[b]];
      for_each_row_block(b, [&](int i) { if(i < k) m_upper_row[next[k]++] = i; });
      m_upper_row[next[k]] = k;
      std::sort(m_upper_row.begin() + m_upper_outer[k], m_upper_row.begin() + next[k]);
    }
    m_upper_value.assign(m_upper_row.size(), Block{});
  }

  // The pattern of the symmetric matrix of lower triangle `lower`, rows sorted; the
  // values are left unset (only the ordering reads this). At 16k unknowns the analysis
  // takes 10.5 ms so, 11.5 ms with Eigen's selfadjointView, which copies the values too.
  static Matrix symmetric_pattern(const Matrix& lower)
  {
    const int n = static_cast<int>(lower.cols());
    const int* outer = lower.outerIndexPtr();
    const int* inner = lower.innerIndexPtr();
    Matrix pattern(n, n);
    std::vector<int> size(n, 0);
    for(int c = 0; c < n; ++c)
      for(int p = outer[c]; p < outer[c + 1]; ++p)
      {
        ++size[c];
        if(inner[p] != c)
          ++size[inner[p]];
      }
    int* pattern_outer = pattern.outerIndexPtr();
    pattern_outer[0] = 0;
    for(int c = 0; c < n; ++c)
      pattern_outer[c + 1] = pattern_outer[c] + size[c];
    pattern.resizeNonZeros(pattern_outer[n]);
    int* pattern_inner = pattern.innerIndexPtr();
    // in column order, a column's rows above the diagonal (from earlier columns) come
    // before its own, and both are sorted
    std::vector<int> next(pattern_outer, pattern_outer + n);
    for(int c = 0; c < n; ++c)
      for(int p = outer[c]; p < outer[c + 1]; ++p)
      {
        const int r = inner[p];
        pattern_inner[next[c]++] = r;
        if(r != c)
          pattern_inner[next[r]++] = c;
      }
    return pattern;
  }

  static const Matrix& compressed(const Matrix& a, Matrix& copy)
  {
    if(a.isCompressed())
      return a;
    copy = a;
    copy.makeCompressed();
    return copy;
  }

  // Where each stored entry of `lower` goes in the blocks (and its mirror, in a diagonal block).
  void map_entries(const Matrix& lower)
  {
    const int* outer = lower.outerIndexPtr();
    const int* inner = lower.innerIndexPtr();
    m_target.assign(static_cast<std::size_t>(lower.nonZeros()), 0);
    m_mirror.assign(m_target.size(), -1);
    for(int c = 0; c < m_columns; ++c)
      for(int p = outer[c]; p < outer[c + 1]; ++p)
      {
        const int r = inner[p];
        int i = m_pivot_of_column[r], k = m_pivot_of_column[c], row_slot = m_slot_of_column[r], column_slot = m_slot_of_column[c];
        if(i > k)
        {
          std::swap(i, k);
          std::swap(row_slot, column_slot);
        }
        const int* rows = m_upper_row.data();
        const int at = static_cast<int>(std::lower_bound(rows + m_upper_outer[k], rows + m_upper_outer[k + 1] - 1, i) - rows);
        m_target[p] = 4 * at + row_slot + 2 * column_slot;
        if(i == k && row_slot != column_slot)
          m_mirror[p] = 4 * at + column_slot + 2 * row_slot;
      }
  }

  // The elimination tree, the blocks per column of L (Liu's algorithm, as in Eigen's
  // SimplicialCholeskyBase::analyzePattern_preordered, on blocks), and the pattern of each
  // row of L in the order the factorization computes its entries: row k's are the paths
  // up the tree from the rows of column k of the matrix, each reversed, the last path
  // first. They depend on the pattern alone, so they are found once here rather than in
  // each factorization (52k-face armadillo, one core: the splits 1.4 % shorter).
  void symbolic()
  {
    const int n = m_blocks;
    m_parent.assign(n, -1);
    m_l_count.assign(n, 0);
    m_row_outer.assign(n + 1, 0);
    m_row_pattern.clear();
    std::vector<int> tag(n, -1), stack(n);
    for(int k = 0; k < n; ++k)
    {
      int top = n;
      tag[k] = k;
      for(int p = m_upper_outer[k]; p < m_upper_outer[k + 1] - 1; ++p)
      {
        int length = 0;
        for(int i = m_upper_row[p]; tag[i] != k; i = m_parent[i])
        {
          if(m_parent[i] == -1)
            m_parent[i] = k;
          ++m_l_count[i];
          tag[i] = k;
          stack[length++] = i;
        }
        while(length > 0)
          stack[--top] = stack[--length];
      }
      m_row_pattern.insert(m_row_pattern.end(), stack.begin() + top, stack.end());
      m_row_outer[k + 1] = static_cast<int>(m_row_pattern.size());
    }
    m_l_outer.assign(n + 1, 0);
    for(int k = 0; k < n; ++k)
      m_l_outer[k + 1] = m_l_outer[k] + m_l_count[k];
    m_l_row.assign(m_l_outer[n], 0);
    m_l_value.assign(m_l_outer[n], Block{});
    m_d_inverse.assign(n, Block{});
    m_y.assign(n, Block{});
    m_z.assign(n, std::array<double, 2>{{0, 0}});
  }

  void scatter(const double* values)
  {
    std::fill(m_upper_value.begin(), m_upper_value.end(), Block{});
    // a target is 4 * block + entry in it
    for(std::size_t p = 0; p < m_target.size(); ++p)
    {
      m_upper_value[m_target[p] >> 2][m_target[p] & 3] += values[p];
      if(m_mirror[p] >= 0)
        m_upper_value[m_mirror[p] >> 2][m_mirror[p] & 3] += values[p];
    }
    for(int k = 0; k < m_blocks; ++k)
      if(m_padded[k])
        m_upper_value[m_upper_outer[k + 1] - 1][3] = 1.0;
  }

  int m_columns = 0, m_blocks = 0;
  bool m_ready = false;
  std::vector<int> m_pivot_of_column, m_slot_of_column; // column -> block pivot, 0 or 1 in it
  std::vector<char> m_padded;                           // per pivot: one column, padded
  std::vector<int> m_upper_outer, m_upper_row;          // the permuted upper block pattern
  std::vector<Block> m_upper_value;
  std::vector<int> m_target, m_mirror;                  // per entry of the input: where it goes
  std::vector<int> m_parent, m_l_outer, m_l_count, m_l_row;
  std::vector<int> m_row_outer, m_row_pattern;          // each row's pattern of L, in order
  std::vector<Block> m_l_value, m_d_inverse;
  std::vector<Block> m_y;                               // scratch of a factorization
  mutable std::vector<std::array<double, 2>> m_z;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_BLOCK_LDLT_H
