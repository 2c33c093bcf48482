// gramOfColumns (Dᵀ diag(w) D) and gramOfRows (D diag(w) Dᵀ) against the same products formed
// densely and by Eigen: values, the stored pattern, sorted columns, uncompressed input, and the
// size check on the weights.

#include <dec/LinearAlgebra.h>

#include <catch2/catch.hpp>

#include <vector>

using namespace dec;

namespace {

// 9 x 6, row 4 and column 2 empty, an uneven number of entries per column, entries of both signs.
SparseMatrix<double> sampleMatrix(bool compressed)
{
    const std::vector<Triplet<double>> entries = {
        {0, 0, 1.0},  {3, 0, -2.0}, {8, 0, 0.5},  {1, 1, 3.0},  {5, 1, -1.5}, {0, 3, -0.25},
        {2, 3, 4.0},  {5, 3, 1.0},  {6, 3, 2.5},  {7, 4, -3.0}, {3, 5, 1.25}, {6, 5, -0.75},
    };
    SparseMatrix<double> D(9, 6);
    if (compressed) {
        D.setFromTriplets(entries.begin(), entries.end());
        return D;
    }
    D.reserve(Eigen::VectorXi::Constant(6, 5));  // room left in every column: not compressed
    for (const Triplet<double>& t : entries) D.insert(t.row(), t.col()) = t.value();
    return D;
}

DenseVector<double> weights(long n)
{
    DenseVector<double> w(n);
    for (long i = 0; i < n; ++i) w[i] = (i % 3 == 1 ? -1.0 : 1.0) * (0.5 + 0.3 * static_cast<double>(i));
    return w;
}

void requireSameMatrix(const SparseMatrix<double>& got, const SparseMatrix<double>& eigenProduct,
                       const Eigen::MatrixXd& dense)
{
    REQUIRE(got.rows() == dense.rows());
    REQUIRE(got.cols() == dense.cols());
    REQUIRE(got.isCompressed());
    REQUIRE(got.nonZeros() == eigenProduct.nonZeros());
    for (int j = 0; j < got.outerSize(); ++j) {
        REQUIRE(got.outerIndexPtr()[j + 1] - got.outerIndexPtr()[j] ==
                eigenProduct.outerIndexPtr()[j + 1] - eigenProduct.outerIndexPtr()[j]);
        for (int k = got.outerIndexPtr()[j] + 1; k < got.outerIndexPtr()[j + 1]; ++k)
            REQUIRE(got.innerIndexPtr()[k - 1] < got.innerIndexPtr()[k]);
    }
    REQUIRE((Eigen::MatrixXd(got) - dense).cwiseAbs().maxCoeff() < 1e-13);
}

}  // namespace

TEST_CASE("gramOfColumns is D^T diag(w) D with Eigen's pattern, columns sorted")
{
    for (bool compressed : {true, false}) {
        const SparseMatrix<double> D = sampleMatrix(compressed);
        REQUIRE(D.isCompressed() == compressed);
        const DenseVector<double> w = weights(D.rows());
        const Eigen::MatrixXd dense = Eigen::MatrixXd(D).transpose() * w.asDiagonal() * Eigen::MatrixXd(D);
        const SparseMatrix<double> eigenProduct = D.transpose() * (w.asDiagonal() * D);
        requireSameMatrix(gramOfColumns(D, w), eigenProduct, dense);
    }
}

TEST_CASE("gramOfRows is D diag(w) D^T with Eigen's pattern, columns sorted")
{
    for (bool compressed : {true, false}) {
        const SparseMatrix<double> D = sampleMatrix(compressed);
        const DenseVector<double> w = weights(D.cols());
        const Eigen::MatrixXd dense = Eigen::MatrixXd(D) * w.asDiagonal() * Eigen::MatrixXd(D).transpose();
        const SparseMatrix<double> Dt = D.transpose();
        const SparseMatrix<double> eigenProduct = D * SparseMatrix<double>(w.asDiagonal() * Dt);
        requireSameMatrix(gramOfRows(D, w), eigenProduct, dense);
    }
}

TEST_CASE("gram products refuse weights of the wrong size")
{
    const SparseMatrix<double> D = sampleMatrix(true);
    REQUIRE_THROWS_AS(gramOfColumns(D, weights(D.cols())), LinearAlgebraError);
    REQUIRE_THROWS_AS(gramOfRows(D, weights(D.rows())), LinearAlgebraError);
    REQUIRE_THROWS_WITH(gramOfColumns(D, weights(4)), Catch::Contains("4 weights") && Catch::Contains("9 rows"));
}
