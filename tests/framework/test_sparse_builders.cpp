// fromColumns and diagonal, which write a matrix's compressed arrays directly, against the same
// matrices from triplets: unsorted and empty columns, complex entries, and the compressed form
// Eigen's own algorithms expect (sorted rows, every entry stored once).

#include <dec/LinearAlgebra.h>

#include <catch2/catch.hpp>

#include <functional>
#include <vector>

using namespace dec;

namespace {

// Column j holds rows (j * 7 + 3 k) mod rows for k < j mod 4, emitted in decreasing order, with
// values that differ from entry to entry; columns j = 0 mod 4 are empty.
template <class T>
T entryValue(long row, long col)
{
    return T(1.0 + 0.5 * static_cast<double>(row) - 0.25 * static_cast<double>(col));
}

template <class T>
void emitColumn(long rows, long j, const std::function<void(long, const T&)>& add)
{
    for (long k = j % 4 - 1; k >= 0; --k) {
        const long row = (j * 7 + 3 * k) % rows;
        add(row, entryValue<T>(row, j));
    }
}

template <class T>
void checkAgainstTriplets(long rows, long cols)
{
    std::vector<Triplet<T>> t;
    for (long j = 0; j < cols; ++j)
        emitColumn<T>(rows, j, [&](long row, const T& v) { t.emplace_back(static_cast<int>(row), static_cast<int>(j), v); });
    const SparseMatrix<T> expected = fromTriplets<T>(rows, cols, t);
    const SparseMatrix<T> built = fromColumns<T>(rows, cols, [rows](long j, auto&& add) {
        emitColumn<T>(rows, j, [&add](long row, const T& v) { add(row, v); });
    });
    REQUIRE(built.rows() == rows);
    REQUIRE(built.cols() == cols);
    REQUIRE(built.isCompressed());
    REQUIRE(built.nonZeros() == static_cast<Eigen::Index>(t.size()));
    for (long j = 0; j < cols; ++j) {
        const int begin = built.outerIndexPtr()[j], end = built.outerIndexPtr()[j + 1];
        CHECK(end - begin == static_cast<int>(j % 4 == 0 ? 0 : j % 4));
        for (int k = begin + 1; k < end; ++k) CHECK(built.innerIndexPtr()[k - 1] < built.innerIndexPtr()[k]);
    }
    CHECK(frobeniusNorm<T>(SparseMatrix<T>(built - expected)) == 0.0);
    // A product relies on the compressed arrays being consistent.
    const DenseVector<T> x = DenseVector<T>::LinSpaced(cols, T(1.0), T(2.0));
    CHECK((built * x - expected * x).norm() == 0.0);
}

}  // namespace

TEST_CASE("fromColumns builds the matrix triplets build, with each column sorted by row")
{
    checkAgainstTriplets<double>(11, 9);
    checkAgainstTriplets<double>(50, 200);
    checkAgainstTriplets<Complex>(13, 40);
}

TEST_CASE("fromColumns with no entries at all is an empty matrix of the right shape")
{
    const SparseMatrix<double> empty = fromColumns<double>(4, 3, [](long, auto&&) {});
    CHECK(empty.rows() == 4);
    CHECK(empty.cols() == 3);
    CHECK(empty.nonZeros() == 0);
    CHECK((empty * DenseVector<double>::Ones(3)).isZero());
}

TEST_CASE("diagonal stores exactly one entry per column, the given value")
{
    const DenseVector<double> d = (DenseVector<double>(5) << 2.0, -1.0, 0.0, 4.5, 3.0).finished();
    const SparseMatrix<double> D = diagonal<double>(d);
    REQUIRE(D.isCompressed());
    CHECK(D.nonZeros() == 5);  // the zero is stored too: the pattern is the diagonal
    for (int i = 0; i < 5; ++i) {
        CHECK(D.outerIndexPtr()[i + 1] - D.outerIndexPtr()[i] == 1);
        CHECK(D.innerIndexPtr()[i] == i);
        CHECK(D.coeff(i, i) == d[i]);
    }
    const DenseVector<double> x = DenseVector<double>::LinSpaced(5, 1.0, 5.0);
    CHECK((D * x - d.cwiseProduct(x)).norm() == 0.0);
    CHECK(diagonal<double>(DenseVector<double>()).nonZeros() == 0);
}
