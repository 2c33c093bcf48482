// Sparse LU on each backend the build has: indefinite and nonsymmetric systems that need pivoting,
// real and complex, singular matrices refused, and each build() counted once as an LU.

#include <dec/LinearAlgebra.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace dec;

namespace {

std::vector<LUBackend> luBackends()
{
    std::vector<LUBackend> backends{LUBackend::EigenSparseLU};
    if (umfpackAvailable()) backends.push_back(LUBackend::Umfpack);
    return backends;
}

// A symmetric indefinite n×n matrix (n even) whose diagonal is zero in every other row, so no
// factorization without pivoting gets past the first such row: a path graph with alternating signs.
template <class T> SparseMatrix<T> indefiniteMatrix(int n, T offDiagonal)
{
    std::vector<Triplet<T>> t;
    for (int i = 0; i < n; ++i) {
        if (i % 2 == 1) t.emplace_back(i, i, T(i % 4 == 1 ? -3.0 : 2.5));
        if (i + 1 < n) {
            t.emplace_back(i, i + 1, offDiagonal);
            t.emplace_back(i + 1, i, Eigen::numext::conj(offDiagonal));
        }
    }
    return fromTriplets<T>(n, n, t);
}

// The n×n path-graph matrix with `diagonal` on the diagonal and `offDiagonal` beside it: positive
// definite for diagonal > 2|offDiagonal|, indefinite (with a positive diagonal) for diagonal < 2|offDiagonal|.
template <class T> SparseMatrix<T> pathMatrix(int n, double diagonal, T offDiagonal)
{
    std::vector<Triplet<T>> t;
    for (int i = 0; i < n; ++i) {
        t.emplace_back(i, i, T(diagonal));
        if (i + 1 < n) {
            t.emplace_back(i, i + 1, offDiagonal);
            t.emplace_back(i + 1, i, Eigen::numext::conj(offDiagonal));
        }
    }
    return fromTriplets<T>(n, n, t);
}

template <class T> DenseMatrix<T> knownSolution(int n)
{
    DenseMatrix<T> x(n, 1);
    for (int i = 0; i < n; ++i) x(i, 0) = T(std::sin(1.0 + i)) + T(0.1 * i);
    return x;
}

}  // namespace

TEST_CASE("sparse LU solves a symmetric indefinite system with zero diagonal entries on every backend", "[linalg][lu]")
{
    const int n = 200;
    const SparseMatrix<double> A = indefiniteMatrix<double>(n, 1.5);
    const DenseMatrix<double> x = knownSolution<double>(n), b = A * x;
    for (LUBackend backend : luBackends()) {
        SparseFactor<double> factor;
        factor.buildLU(A, backend);
        CHECK(factor.luBackend() == backend);
        CHECK(factor.kind() == SparseFactor<double>::Kind::LU);
        CHECK((factor.solve(b) - x).norm() <= 1e-12 * x.norm());
        CHECK(factor.factorBytes() > 0);
    }
}

TEST_CASE("sparse LU solves a complex non-Hermitian system on every backend", "[linalg][lu]")
{
    const int n = 120;
    SparseMatrix<Complex> A = indefiniteMatrix<Complex>(n, Complex(0.5, 2.0));
    A.coeffRef(3, 0) += Complex(0.0, 4.0);  // breaks the symmetry
    const DenseMatrix<Complex> x = knownSolution<Complex>(n), b = A * x;
    for (LUBackend backend : luBackends()) {
        SparseFactor<Complex> factor;
        factor.buildLU(A, backend);
        CHECK((factor.solve(b) - x).norm() <= 1e-12 * x.norm());
    }
}

TEST_CASE("an LU factor does not depend on the matrix it was built from", "[linalg][lu]")
{
    const int n = 60;
    SparseMatrix<double> A = indefiniteMatrix<double>(n, -0.75);
    const DenseMatrix<double> x = knownSolution<double>(n), b = A * x;
    for (LUBackend backend : luBackends()) {
        SparseMatrix<double> changing = A;
        SparseFactor<double> factor;
        factor.buildLU(changing, backend);
        changing *= 1.5;  // a backend that kept pointers into the matrix would now refine towards (1.5 A)⁻¹ b
        CHECK((factor.solve(b) - x).norm() <= 1e-12 * x.norm());
    }
}

TEST_CASE("sparse LU refuses a singular matrix on every backend", "[linalg][lu]")
{
    SparseMatrix<double> A = indefiniteMatrix<double>(40, 1.0);
    A.prune([](int row, int col, double) { return row != 7 && col != 7; });  // row and column 7 empty
    for (LUBackend backend : luBackends()) {
        SparseFactor<double> factor;
        CHECK_THROWS_AS(factor.buildLU(A, backend), LinearAlgebraError);
    }
}

TEST_CASE("every LU build counts one LU factorization and no Cholesky, whatever the backend", "[linalg][lu][factor]")
{
    using Kind = SparseFactor<double>::Kind;
    const SparseMatrix<double> A = indefiniteMatrix<double>(30, 1.0);
    const DenseMatrix<double> b = DenseMatrix<double>::Ones(30, 1);
    for (LUBackend backend : luBackends()) {
        const long lu = SparseFactor<double>::factorizationCount(Kind::LU);
        const long cholesky = SparseFactor<double>::factorizationCount(Kind::Cholesky);
        const long all = SparseFactor<double>::factorizationCount();
        SparseFactor<double> factor;
        factor.buildLU(A, backend);
        CHECK(SparseFactor<double>::factorizationCount(Kind::LU) - lu == 1);
        CHECK(SparseFactor<double>::factorizationCount(Kind::Cholesky) == cholesky);
        CHECK(SparseFactor<double>::factorizationCount() - all == 1);
    }
    const long lu = SparseFactor<double>::factorizationCount(Kind::LU);
    const DenseMatrix<double> x = solveSquare<double>(A, b);
    CHECK(SparseFactor<double>::factorizationCount(Kind::LU) - lu == 1);
    CHECK((A * x - b).norm() <= 1e-12 * b.norm());
}

TEST_CASE("automatic LU factors a Hermitian positive definite matrix by Cholesky, counted as an LU", "[linalg][lu][factor]")
{
    using Kind = SparseFactor<Complex>::Kind;
    for (int n : {300, 80000}) {  // below and above the CHOLMOD threshold
        const SparseMatrix<Complex> A = pathMatrix<Complex>(n, 4.0, Complex(1.0, -1.2));
        const DenseMatrix<Complex> x = knownSolution<Complex>(n), b = A * x;
        const long lu = SparseFactor<Complex>::factorizationCount(Kind::LU);
        const long cholesky = SparseFactor<Complex>::factorizationCount(Kind::Cholesky);
        SparseFactor<Complex> factor;
        factor.build(A, Kind::LU);
        CHECK(factor.kind() == Kind::LU);
        CHECK(factor.luBackend() == LUBackend::CholeskyOfPositiveDefinite);
        CHECK(factor.backend() == chooseCholeskyBackend(n));
        CHECK(SparseFactor<Complex>::factorizationCount(Kind::LU) - lu == 1);
        CHECK(SparseFactor<Complex>::factorizationCount(Kind::Cholesky) == cholesky);
        CHECK((factor.solve(b) - x).norm() <= 1e-12 * x.norm());
    }
}

namespace {

// The automatic LU of A must not keep a Cholesky attempt: it pivots (chooseLUBackend), and solves
// A x = b for a known x to the relative tolerance.
void checkPivotingLU(const SparseMatrix<double>& A, double tolerance)
{
    const long n = A.rows();
    const DenseMatrix<double> x = knownSolution<double>(static_cast<int>(n)), b = A * x;
    SparseFactor<double> factor;
    factor.build(A, SparseFactor<double>::Kind::LU);
    CHECK(factor.luBackend() == chooseLUBackend(n));
    CHECK((factor.solve(b) - x).norm() <= tolerance * x.norm());
}

}  // namespace

TEST_CASE("automatic LU pivots on a symmetric indefinite matrix whose diagonal is positive", "[linalg][lu]")
{
    for (int n : {300, 80000})  // the Cholesky attempt fails on Eigen's LDLT and on CHOLMOD
        checkPivotingLU(pathMatrix<double>(n, 1.0, 0.9), 1e-10);  // eigenvalues 1 + 1.8 cos(kπ/(n+1))
}

TEST_CASE("automatic LU does not take a nearly symmetric matrix for a symmetric one", "[linalg][lu]")
{
    SparseMatrix<double> A = pathMatrix<double>(100, 4.0, 1.0);
    A.coeffRef(40, 41) += 1e-9;  // Cholesky reads one triangle only and would solve another system
    checkPivotingLU(A, 1e-13);
}

TEST_CASE("the automatic LU backend is one the build has", "[linalg][lu]")
{
    for (long n : {10L, 1000L, 100000L, 10000000L}) {
        const LUBackend chosen = chooseLUBackend(n);
        CHECK((chosen == LUBackend::EigenSparseLU || chosen == LUBackend::Umfpack));
        if (!umfpackAvailable()) CHECK(chosen == LUBackend::EigenSparseLU);
    }
    SparseFactor<double> factor;
    factor.build(indefiniteMatrix<double>(20, 1.0), SparseFactor<double>::Kind::LU);
    CHECK(factor.luBackend() == chooseLUBackend(20));
}
