// Tests of the package's sparse Cholesky (Sparse_cholesky.h), of its fill-reducing
// ordering (Block_amd_ordering.h) and of its factorization in 2x2 blocks (Block_ldlt.h), on
// matrices shaped like the global optimizer's Newton systems: two unknowns per interior
// vertex and one per boundary vertex, each face a dense positive semidefinite block over
// its unknowns, the vertices in a random order. The oracles are Eigen's dense Cholesky and
// the residual of the matrix itself. And of the two-level conjugate gradients
// (Two_level_cg.h) on the cotangent Laplacians of the conformal modulus.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Block_amd_ordering.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Block_ldlt.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Harmonic_cylindrical_solver.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Sparse_cholesky.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Tube_mesh_conversion.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Two_level_cg.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace {

namespace SMP = CGAL::Surface_mesh_parameterization;
namespace CI = SMP::internal::Cylindrical;
using Mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;
using Matrix = Eigen::SparseMatrix<double>;

struct Block_system
{
  Matrix lower;                      // the lower triangle
  std::vector<int> first_unknown;    // of each vertex, in the matrix's numbering
  std::vector<int> unknowns;         // of each vertex: 1 or 2
};

// Each face adds G^T G for a random 6x6 G over its unknowns, the diagonal adds 1e-3.
Block_system newton_like_system(SMP::Tube_shape shape, int faces, unsigned seed)
{
  Mesh mesh;
  SMP::make_tube(shape, faces, mesh);
  const int nv = static_cast<int>(num_vertices(mesh));
  std::vector<int> order(nv);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 random(seed);
  std::shuffle(order.begin(), order.end(), random);

  Block_system s;
  s.first_unknown.assign(nv, 0);
  s.unknowns.assign(nv, 0);
  for(Mesh::Vertex_index v : vertices(mesh))
    s.unknowns[v] = mesh.is_border(v) ? 1 : 2;
  int n = 0;
  for(int k = 0; k < nv; ++k)
  {
    s.first_unknown[order[k]] = n;
    n += s.unknowns[order[k]];
  }
  std::uniform_real_distribution<double> entry(-1, 1);
  std::vector<Eigen::Triplet<double>> triplets;
  for(Mesh::Face_index f : mesh.faces())
  {
    std::vector<int> dofs;
    for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, mesh), mesh))
      for(int d = 0; d < s.unknowns[v]; ++d)
        dofs.push_back(s.first_unknown[v] + d);
    Eigen::MatrixXd g(dofs.size(), dofs.size());
    for(Eigen::Index i = 0; i < g.size(); ++i)
      g.data()[i] = entry(random);
    const Eigen::MatrixXd block = g.transpose() * g;
    for(std::size_t a = 0; a < dofs.size(); ++a)
      for(std::size_t b = 0; b < dofs.size(); ++b)
        if(dofs[a] >= dofs[b])
          triplets.emplace_back(dofs[a], dofs[b], block(a, b));
  }
  for(int i = 0; i < n; ++i)
    triplets.emplace_back(i, i, 1e-3);
  s.lower.resize(n, n);
  s.lower.setFromTriplets(triplets.begin(), triplets.end());
  return s;
}

template <class Ordering>
Eigen::Index factor_nonzeros(const Matrix& lower)
{
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Ordering> factor(lower);
  EXPECT_EQ(factor.info(), Eigen::Success);
  return factor.matrixL().nestedExpression().nonZeros();
}

Matrix graph_laplacian(SMP::Tube_shape shape, int faces)
{
  Mesh mesh;
  SMP::make_tube(shape, faces, mesh);
  std::vector<Eigen::Triplet<double>> triplets;
  for(Mesh::Vertex_index v : vertices(mesh))
  {
    triplets.emplace_back(v, v, 8.0);
    for(Mesh::Vertex_index w : vertices_around_target(halfedge(v, mesh), mesh))
      if(w > v)
        triplets.emplace_back(w, v, -1.0);
  }
  Matrix lower(num_vertices(mesh), num_vertices(mesh));
  lower.setFromTriplets(triplets.begin(), triplets.end());
  return lower;
}

// The cotangent Laplacian on the interior vertices of a generated tube: the matrix of the
// conformal modulus, with the negative weights of obtuse triangles.
Matrix cotangent_laplacian(SMP::Tube_shape shape, int faces)
{
  Mesh mesh;
  SMP::make_tube(shape, faces, mesh);
  CI::Tube_mesh_view<Mesh> view(mesh, get(CGAL::vertex_point, mesh));
  view.label_boundaries(SMP::first_boundary_halfedge(mesh));
  const std::vector<double> w = CI::edge_weights(view.mesh(), SMP::Cylindrical_weights::Cotangent);
  return CI::assemble_laplacian(view.mesh(), w, CI::interior_vertices(view.mesh())).matrix;
}

} // namespace

// The ordering is a permutation that gives a vertex's unknowns consecutive pivots, in
// their order, and it reduces the fill as much as Eigen's AMD on all the unknowns does.
TEST(BlockAmdOrdering, KeepsEachVertexsUnknownsTogetherAndReducesTheFill)
{
  for(SMP::Tube_shape shape : {SMP::Tube_shape::Straight, SMP::Tube_shape::Knot})
  {
    const Block_system s = newton_like_system(shape, 1500, 7);
    const Matrix full = s.lower.selfadjointView<Eigen::Lower>();
    CI::Block_amd_ordering<int>::PermutationType pivots; // pivots[k]: the unknown eliminated k-th
    CI::Block_amd_ordering<int>()(full, pivots);
    const Eigen::Index n = full.cols();
    ASSERT_EQ(pivots.size(), n);
    std::vector<int> position(n, -1);
    for(Eigen::Index k = 0; k < n; ++k)
    {
      const int j = pivots.indices()[k];
      ASSERT_TRUE(j >= 0 && j < n);
      ASSERT_EQ(position[j], -1) << "unknown " << j << " twice";
      position[j] = static_cast<int>(k);
    }
    for(std::size_t v = 0; v < s.unknowns.size(); ++v)
      if(s.unknowns[v] == 2)
        EXPECT_EQ(position[s.first_unknown[v] + 1], position[s.first_unknown[v]] + 1) << "vertex " << v;

    const Eigen::Index block_fill = factor_nonzeros<CI::Block_amd_ordering<int>>(s.lower);
    const Eigen::Index amd_fill = factor_nonzeros<Eigen::AMDOrdering<int>>(s.lower);
    const Eigen::Index natural_fill = factor_nonzeros<Eigen::NaturalOrdering<int>>(s.lower);
    EXPECT_LE(block_fill, 1.05 * amd_fill);
    EXPECT_LT(block_fill, 0.25 * natural_fill); // the vertices are in a random order
  }
}

// A Laplacian has no two columns alike: the ordering is Eigen's AMD of the same pattern.
TEST(BlockAmdOrdering, OnAMatrixWithoutBlocksIsAmd)
{
  const Matrix lower = graph_laplacian(SMP::Tube_shape::Bent, 2000);
  const Matrix full = lower.selfadjointView<Eigen::Lower>();
  CI::Block_amd_ordering<int>::PermutationType block, amd;
  CI::Block_amd_ordering<int>()(full, block);
  Eigen::AMDOrdering<int>()(full, amd);
  EXPECT_TRUE(block.indices() == amd.indices());
}

// The simplicial path solves, refactorizes a new matrix of the same pattern, and reports a
// matrix that is not positive definite as the Cholesky factorization would: LDLT itself
// succeeds on any matrix without a zero pivot.
TEST(SparseCholesky, SimplicialSolvesAndRefusesIndefiniteMatrices)
{
  const Block_system s = newton_like_system(SMP::Tube_shape::Spring, 2000, 11);
  const Eigen::Index n = s.lower.rows();
  const Matrix full = s.lower.selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 1);
  CI::Sparse_cholesky factor(CI::Sparse_cholesky::Simplicial);
  factor.analyze(s.lower);
  ASSERT_TRUE(factor.refactorize(s.lower));
  Eigen::VectorXd x;
  ASSERT_TRUE(factor.solve(b, x));
  EXPECT_LT((full * x - b).norm(), 1e-9 * b.norm());

  Matrix shifted = s.lower; // the same pattern, another matrix
  for(Eigen::Index i = 0; i < n; ++i)
    shifted.coeffRef(i, i) += 2.0;
  ASSERT_TRUE(factor.refactorize(shifted));
  ASSERT_TRUE(factor.solve(b, x));
  const Matrix shifted_full = shifted.selfadjointView<Eigen::Lower>();
  EXPECT_LT((shifted_full * x - b).norm(), 1e-9 * b.norm());

  Matrix indefinite = s.lower; // one negative eigenvalue at least: a diagonal entry below 0
  indefinite.coeffRef(n / 2, n / 2) = -1.0;
  EXPECT_FALSE(factor.refactorize(indefinite));
  CI::Sparse_cholesky fresh(CI::Sparse_cholesky::Simplicial);
  EXPECT_FALSE(fresh.factorize(indefinite));
  Matrix two_by_two(2, 2); // [[1, 2], [2, 1]]: eigenvalues 3 and -1, pivots 1 and -3
  two_by_two.insert(0, 0) = 1;
  two_by_two.insert(1, 0) = 2;
  two_by_two.insert(1, 1) = 1;
  EXPECT_FALSE(fresh.factorize(two_by_two));
  EXPECT_TRUE(factor.refactorize(shifted)); // and the object works again after a refusal
}

// The factorization in blocks gives the solution of a dense Cholesky factorization, pairs
// each interior vertex's unknowns (one block per vertex), and stores what the scalar
// factor of the same ordering does.
TEST(BlockLdlt, SolvesAsADenseCholeskyAndPairsAVertexsUnknowns)
{
  for(SMP::Tube_shape shape : {SMP::Tube_shape::Straight, SMP::Tube_shape::Knot})
  {
    const Block_system s = newton_like_system(shape, 400, 5);
    const Eigen::Index n = s.lower.rows();
    const Eigen::MatrixXd dense = Eigen::MatrixXd(s.lower).selfadjointView<Eigen::Lower>();
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 2);
    const Eigen::VectorXd expected = dense.llt().solve(b);

    CI::Block_ldlt factor;
    factor.analyze(s.lower);
    EXPECT_EQ(factor.blocks(), static_cast<int>(s.unknowns.size()));
    ASSERT_TRUE(factor.factorize(s.lower));
    Eigen::VectorXd x;
    ASSERT_TRUE(factor.solve(b, x));
    EXPECT_LT((x - expected).norm(), 1e-9 * expected.norm());

    const Eigen::Index scalar_fill = factor_nonzeros<CI::Block_amd_ordering<int>>(s.lower);
    EXPECT_LE(static_cast<Eigen::Index>(factor.nonzeros()), 1.02 * scalar_fill);
    EXPECT_GE(static_cast<Eigen::Index>(factor.nonzeros()), 0.9 * scalar_fill);
  }
}

// Through Sparse_cholesky: refactorizations of one pattern, and the refusals of the scalar
// path, one of them a 2x2 pivot block with positive diagonal and a negative determinant.
TEST(BlockLdlt, RefactorizesAndRefusesIndefiniteMatrices)
{
  const Block_system s = newton_like_system(SMP::Tube_shape::Spring, 2000, 13);
  const Eigen::Index n = s.lower.rows();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 1);
  CI::Sparse_cholesky factor(CI::Sparse_cholesky::method_for_vertex_pairs(n));
  factor.analyze(s.lower);
  for(double shift : {0.0, 2.0, 1e-6})
  {
    Matrix shifted = s.lower; // the same pattern, another matrix
    for(Eigen::Index i = 0; i < n; ++i)
      shifted.coeffRef(i, i) += shift;
    ASSERT_TRUE(factor.refactorize(shifted)) << shift;
    Eigen::VectorXd x;
    ASSERT_TRUE(factor.solve(b, x));
    const Matrix full = shifted.selfadjointView<Eigen::Lower>();
    EXPECT_LT((full * x - b).norm(), 1e-9 * b.norm()) << shift;
  }

  Matrix indefinite = s.lower;
  indefinite.coeffRef(n / 2, n / 2) = -1.0;
  EXPECT_FALSE(factor.refactorize(indefinite));
  Eigen::VectorXd x;
  EXPECT_FALSE(factor.solve(b, x)); // no factor to solve with
  Matrix not_finite = s.lower;
  not_finite.coeffRef(n - 1, n - 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(factor.refactorize(not_finite));
  EXPECT_TRUE(factor.refactorize(s.lower)); // and the object works again after a refusal
  ASSERT_TRUE(factor.solve(b, x));

  CI::Block_ldlt block;
  Matrix two_by_two(2, 2); // [[1, 2], [2, 1]]: one block, its determinant -3
  two_by_two.insert(0, 0) = 1;
  two_by_two.insert(1, 0) = 2;
  two_by_two.insert(1, 1) = 1;
  block.analyze(two_by_two);
  EXPECT_EQ(block.blocks(), 1);
  EXPECT_FALSE(block.factorize(two_by_two));
  two_by_two.coeffRef(1, 0) = 0.5; // determinant 0.75
  ASSERT_TRUE(block.factorize(two_by_two));
  ASSERT_TRUE(block.solve(Eigen::Vector2d(1.5, 1.5), x));
  EXPECT_NEAR(x[0], 1.0, 1e-15);
  EXPECT_NEAR(x[1], 1.0, 1e-15);
}

// A matrix without pairs (a Laplacian) is all padded blocks, and still solved exactly;
// an uncompressed matrix is read as its compressed copy; so are the smallest systems.
TEST(BlockLdlt, SolvesAMatrixWithoutPairs)
{
  Matrix lower = graph_laplacian(SMP::Tube_shape::Bent, 600);
  const Eigen::Index n = lower.rows();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 0, 1);
  const Eigen::MatrixXd dense = Eigen::MatrixXd(lower).selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd expected = dense.llt().solve(b);
  lower.uncompress();
  CI::Block_ldlt factor;
  factor.analyze(lower);
  EXPECT_EQ(factor.blocks(), n);
  ASSERT_TRUE(factor.factorize(lower));
  Eigen::VectorXd x;
  ASSERT_TRUE(factor.solve(b, x));
  EXPECT_LT((x - expected).norm(), 1e-10 * expected.norm());

  for(int n_tiny : {0, 1})
  {
    Matrix tiny(n_tiny, n_tiny);
    if(n_tiny == 1)
      tiny.insert(0, 0) = 4.0;
    tiny.makeCompressed();
    CI::Block_ldlt tiny_factor;
    tiny_factor.analyze(tiny);
    ASSERT_TRUE(tiny_factor.factorize(tiny)) << n_tiny;
    ASSERT_TRUE(tiny_factor.solve(Eigen::VectorXd::Constant(n_tiny, 2.0), x)) << n_tiny;
    ASSERT_EQ(x.size(), n_tiny);
    if(n_tiny == 1)
      EXPECT_EQ(x[0], 0.5);
  }
}

// The flops of a factorization per solve, from the factor's structure: a scalar column
// with c entries (its diagonal included) costs c^2 to compute and 4c to solve with. A
// factor of B dense 2x2 blocks with nothing between them has columns of 2 and 1 entries:
// 5 / 12. A dense matrix of B blocks has columns of 2B, 2B - 1, ..., 1 entries, whatever
// the order: (4B + 1) / 12, the scalar factor's value too. On a Newton-like system the
// blocks count what the scalar factor of the same ordering stores, within its fill.
TEST(BlockLdlt, FactorizationPerSolveCountsTheFactorsFlops)
{
  const int b = 5, n = 2 * b;
  Matrix diagonal_blocks(n, n), dense(n, n);
  for(int j = 0; j < n; ++j)
  {
    diagonal_blocks.insert(j, j) = 4.0;
    if(j % 2 == 0)
      diagonal_blocks.insert(j + 1, j) = 1.0;
    for(int i = j; i < n; ++i)
      dense.insert(i, j) = (i == j) ? 2.0 * n : 1.0;
  }
  for(Matrix* m : {&diagonal_blocks, &dense})
    m->makeCompressed();
  CI::Block_ldlt factor;
  factor.analyze(diagonal_blocks);
  EXPECT_EQ(factor.blocks(), b);
  ASSERT_TRUE(factor.factorize(diagonal_blocks));
  EXPECT_DOUBLE_EQ(factor.factorization_per_solve(), 5.0 / 12);
  factor.analyze(dense);
  EXPECT_EQ(factor.blocks(), b);
  ASSERT_TRUE(factor.factorize(dense));
  EXPECT_DOUBLE_EQ(factor.factorization_per_solve(), (4.0 * b + 1) / 12);
  CI::Sparse_cholesky scalar(CI::Sparse_cholesky::Simplicial), blocks(CI::Sparse_cholesky::Vertex_blocks);
  ASSERT_TRUE(scalar.factorize(dense));
  ASSERT_TRUE(blocks.factorize(dense));
  EXPECT_DOUBLE_EQ(scalar.factorization_per_solve(), (2.0 * n + 1) / 12);
  EXPECT_DOUBLE_EQ(blocks.factorization_per_solve(), scalar.factorization_per_solve());

  const Block_system s = newton_like_system(SMP::Tube_shape::Knot, 2000, 3);
  CI::Sparse_cholesky newton_scalar(CI::Sparse_cholesky::Simplicial), newton_blocks(CI::Sparse_cholesky::Vertex_blocks);
  ASSERT_TRUE(newton_scalar.factorize(s.lower));
  ASSERT_TRUE(newton_blocks.factorize(s.lower));
  const double ratio = newton_blocks.factorization_per_solve() / newton_scalar.factorization_per_solve();
  EXPECT_GT(newton_blocks.factorization_per_solve(), 2.0); // a sparse factor's columns are longer than one entry
  EXPECT_GT(ratio, 0.9);
  EXPECT_LT(ratio, 1.1);
}

// Conjugate gradients with the two-level preconditioner solve to the tolerance they are
// given, checked on the residual of the matrix itself, and a mesh 16 times finer takes
// about as many iterations: the coarse level removes the smooth error that a smoother
// alone (the iterations then growing with the mesh's size) would leave.
TEST(TwoLevelCg, SolvesLaplaciansInIterationsThatDoNotGrowWithTheMesh)
{
  for(SMP::Tube_shape shape : SMP::all_tube_shapes)
  {
    int iterations[2] = {0, 0};
    for(int k : {0, 1})
    {
      const Matrix lower = cotangent_laplacian(shape, k == 0 ? 4000 : 64000);
      const Eigen::Index n = lower.rows();
      const Matrix full = lower.selfadjointView<Eigen::Lower>();
      std::mt19937 random(5);
      std::uniform_real_distribution<double> entry(-1, 1);
      Eigen::VectorXd b(n);
      for(Eigen::Index i = 0; i < n; ++i)
        b[i] = entry(random);
      CI::Two_level_cg cg;
      ASSERT_TRUE(cg.compute(lower)) << SMP::tube_shape_name(shape);
      EXPECT_GT(cg.coarse_unknowns(), n / 40) << SMP::tube_shape_name(shape);
      EXPECT_LT(cg.coarse_unknowns(), n / 4) << SMP::tube_shape_name(shape);
      Eigen::VectorXd x;
      ASSERT_TRUE(cg.solve(b, x, 1e-10, 500)) << SMP::tube_shape_name(shape);
      EXPECT_LT((full * x - b).norm(), 1.01e-10 * b.norm()) << SMP::tube_shape_name(shape);
      iterations[k] = cg.iterations();
    }
    EXPECT_LE(iterations[1], 1.5 * iterations[0] + 3)
      << SMP::tube_shape_name(shape) << ": " << iterations[0] << " then " << iterations[1];
  }
}

// A matrix whose diagonal is not positive is refused before any iteration, and so is a
// solve without a successful setup, of the wrong size or with a right-hand side that is
// not finite; a solve that needs more iterations than allowed reports it (the conformal
// modulus then factorizes); a zero right-hand side is solved by zero.
TEST(TwoLevelCg, RefusesWhatItCannotSolve)
{
  Matrix lower = cotangent_laplacian(SMP::Tube_shape::Knot, 4000);
  const Eigen::Index n = lower.rows();
  CI::Two_level_cg cg;
  Eigen::VectorXd x;
  EXPECT_FALSE(cg.solve(Eigen::VectorXd::Ones(n), x, 1e-10, 100)) << "before compute()";
  ASSERT_TRUE(cg.compute(lower));
  EXPECT_FALSE(cg.solve(Eigen::VectorXd::Ones(n), x, 1e-10, 2));
  EXPECT_FALSE(cg.solve(Eigen::VectorXd::Ones(n + 1), x, 1e-10, 100));
  Eigen::VectorXd not_finite = Eigen::VectorXd::Ones(n);
  not_finite[n / 2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(cg.solve(not_finite, x, 1e-10, 100));
  ASSERT_TRUE(cg.solve(Eigen::VectorXd::Ones(n), x, 1e-10, 100)) << "and it solves after a refusal";
  ASSERT_TRUE(cg.solve(Eigen::VectorXd::Zero(n), x, 1e-10, 2));
  EXPECT_EQ(cg.iterations(), 0);
  EXPECT_EQ(x, Eigen::VectorXd::Zero(n));

  for(double diagonal : {0.0, -1.0})
  {
    Matrix broken = lower;
    broken.coeffRef(n / 2, n / 2) = diagonal;
    EXPECT_FALSE(cg.compute(broken)) << diagonal;
    EXPECT_FALSE(cg.solve(Eigen::VectorXd::Ones(n), x, 1e-10, 100)) << "after a refused setup";
  }
  Matrix missing = lower; // no diagonal entry at all in one row
  missing.prune([n](Eigen::Index row, Eigen::Index column, double) { return !(row == column && row == n / 3); });
  EXPECT_FALSE(cg.compute(missing));
}
