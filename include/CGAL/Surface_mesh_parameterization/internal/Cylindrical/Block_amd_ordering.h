// The fill-reducing ordering of the package's simplicial Cholesky factorizations: Eigen's
// approximate minimum degree, run on the graph of the matrix's blocks. The global
// optimizer's Newton matrix has the two unknowns of a vertex next to each other with the
// same column pattern; AMD on that graph, one node per vertex, orders a quarter of the
// nonzeros and gives each vertex's unknowns consecutive pivots (the fill is that of AMD on
// the mesh). Eigen's own AMD functor also symmetrizes its input, which the factorization
// passes symmetric already. Both skipped, the analysis at 16k unknowns (the 8000-vertex
// level of the 52k armadillo, in the method) takes 13.5 ms instead of 29 ms.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_BLOCK_AMD_ORDERING_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_BLOCK_AMD_ORDERING_H

#include <Eigen/OrderingMethods>
#include <Eigen/Sparse>

#include <algorithm>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

namespace block_amd_impl {

template <typename MatrixType, typename StorageIndex>
StorageIndex column_begin(const MatrixType& m, StorageIndex j) { return m.outerIndexPtr()[j]; }
template <typename MatrixType, typename StorageIndex>
StorageIndex column_end(const MatrixType& m, StorageIndex j)
{
  return m.isCompressed() ? m.outerIndexPtr()[j + 1] : m.outerIndexPtr()[j] + m.innerNonZeroPtr()[j];
}

} // namespace block_amd_impl

/// The blocks of `symmetric` (a symmetric pattern): runs of consecutive columns with the
/// same pattern, at most `max_length` columns long. Returns the first column of each
/// block, then the number of columns.
template <typename StorageIndex, typename MatrixType>
std::vector<StorageIndex> runs_of_equal_columns(const MatrixType& symmetric, StorageIndex max_length)
{
  using block_amd_impl::column_begin;
  using block_amd_impl::column_end;
  const StorageIndex n = static_cast<StorageIndex>(symmetric.cols());
  const StorageIndex* inner = symmetric.innerIndexPtr();
  const auto same_pattern = [&](StorageIndex a, StorageIndex b) {
    return column_end(symmetric, a) - column_begin(symmetric, a) == column_end(symmetric, b) - column_begin(symmetric, b) &&
           std::equal(inner + column_begin(symmetric, a), inner + column_end(symmetric, a), inner + column_begin(symmetric, b));
  };
  std::vector<StorageIndex> first_column;
  first_column.reserve(n + 1);
  for(StorageIndex j = 0; j < n; ++j)
    if(j == 0 || j - first_column.back() >= max_length || !same_pattern(j - 1, j))
      first_column.push_back(j);
  first_column.push_back(n);
  return first_column;
}

/// AMD on the quotient graph of the blocks `first_column` (from `runs_of_equal_columns`)
/// of `symmetric`: the blocks in the order of their pivots.
template <typename StorageIndex, typename MatrixType>
std::vector<StorageIndex> amd_order_of_blocks(const MatrixType& symmetric, const std::vector<StorageIndex>& first_column)
{
  using block_amd_impl::column_begin;
  using block_amd_impl::column_end;
  const StorageIndex n = static_cast<StorageIndex>(symmetric.cols());
  const StorageIndex* inner = symmetric.innerIndexPtr();
  const StorageIndex blocks = static_cast<StorageIndex>(first_column.size()) - 1;
  std::vector<StorageIndex> block_of(n);
  for(StorageIndex b = 0; b < blocks; ++b)
    std::fill(block_of.begin() + first_column[b], block_of.begin() + first_column[b + 1], b);

  // The blocks' graph: the rows of a block's first column, one per block. Rows are
  // sorted, and a block's columns are consecutive, so repeats are adjacent.
  Eigen::SparseMatrix<double, Eigen::ColMajor, StorageIndex> graph(blocks, blocks);
  graph.resizeNonZeros(static_cast<Eigen::Index>(symmetric.nonZeros()));
  StorageIndex* graph_outer = graph.outerIndexPtr();
  StorageIndex* graph_inner = graph.innerIndexPtr();
  StorageIndex entries = 0;
  graph_outer[0] = 0;
  for(StorageIndex b = 0; b < blocks; ++b)
  {
    const StorageIndex j = first_column[b];
    for(StorageIndex p = column_begin(symmetric, j); p < column_end(symmetric, j); ++p)
    {
      const StorageIndex row_block = block_of[inner[p]];
      if(entries == graph_outer[b] || graph_inner[entries - 1] != row_block)
        graph_inner[entries++] = row_block;
    }
    graph_outer[b + 1] = entries;
  }
  graph.resizeNonZeros(entries);
  std::fill(graph.valuePtr(), graph.valuePtr() + entries, 0.0);

  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, StorageIndex> order;
  Eigen::internal::minimum_degree_ordering(graph, order); // order[k]: the k-th pivot
  return std::vector<StorageIndex>(order.indices().data(), order.indices().data() + blocks);
}

/// An ordering functor for Eigen's simplicial Cholesky (its `_Ordering` parameter): AMD
/// on the quotient graph of runs of consecutive columns with the same pattern (a vertex's
/// unknowns), expanded back to columns. \pre the pattern given is symmetric, with its
/// diagonal (what `SimplicialCholeskyBase::ordering` passes).
template <typename StorageIndex>
class Block_amd_ordering
{
public:
  using PermutationType = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, StorageIndex>;

  template <typename MatrixType>
  void operator()(const MatrixType& symmetric, PermutationType& inverse_permutation) const
  {
    const StorageIndex n = static_cast<StorageIndex>(symmetric.cols());
    const std::vector<StorageIndex> first_column =
      runs_of_equal_columns<StorageIndex>(symmetric, (std::numeric_limits<StorageIndex>::max)());
    const std::vector<StorageIndex> block_order = amd_order_of_blocks<StorageIndex>(symmetric, first_column);
    inverse_permutation.resize(n);
    StorageIndex k = 0;
    for(const StorageIndex b : block_order)
      for(StorageIndex j = first_column[b]; j < first_column[b + 1]; ++j)
        inverse_permutation.indices()[k++] = j;
  }
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_BLOCK_AMD_ORDERING_H
