// Coding 9, 10, 11, 13: residual and the inverse power method, on matrices with a known spectrum.

#include "TestSupport.h"
#include "test_ch07_support.h"

#include <Eigen/QR>

#include <catch2/catch.hpp>

using namespace dec;

namespace {

template <class T>
SparseMatrix<T> sparseFrom(const DenseMatrix<T>& A)
{
    return A.sparseView();
}

// Laplacian of the path graph 0 − 1 − ... − (n−1): eigenvalues 2 − 2 cos(kπ/n) with
// eigenvectors cos(kπ (j + ½) / n), k = 0 .. n−1 (k = 0: the constants).
SparseMatrix<double> pathLaplacian(int n)
{
    std::vector<Triplet<double>> t;
    for (int j = 0; j + 1 < n; ++j) {
        t.emplace_back(j, j, 1.0);
        t.emplace_back(j + 1, j + 1, 1.0);
        t.emplace_back(j, j + 1, -1.0);
        t.emplace_back(j + 1, j, -1.0);
    }
    return fromTriplets<double>(n, n, t);
}
DenseMatrix<double> pathEigenvector(int n, int k)
{
    DenseMatrix<double> v(n, 1);
    for (int j = 0; j < n; ++j) v(j, 0) = std::cos(k * PI * (j + 0.5) / n);
    return v / v.norm();
}

// A unitary n×n matrix whose first column is the normalized constant vector.
DenseMatrix<Complex> unitaryWithConstantFirstColumn(int n)
{
    DenseMatrix<Complex> M(n, n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            M(r, c) = c == 0 ? Complex(1.0, 0.0) : Complex(std::sin(1.3 * r + 2.1 * c * c), std::cos(0.7 * r * c + c));
    Eigen::HouseholderQR<DenseMatrix<Complex>> qr(M);
    DenseMatrix<Complex> Q = qr.householderQ();
    Q.col(0) *= std::conj(Q(0, 0)) / std::abs(Q(0, 0));  // exactly 1/√n, phase removed
    return Q;
}

// Q diag(spectrum) Qᴴ: Hermitian, with the constants an eigenvector of eigenvalue spectrum[0].
SparseMatrix<Complex> hermitianWithSpectrum(const std::vector<double>& spectrum, DenseMatrix<Complex>& Q)
{
    const int n = static_cast<int>(spectrum.size());
    Q = unitaryWithConstantFirstColumn(n);
    DenseVector<Complex> d(n);
    for (int k = 0; k < n; ++k) d[k] = spectrum[static_cast<std::size_t>(k)];
    return sparseFrom<Complex>(Q * d.asDiagonal() * Q.adjoint());
}

DenseMatrix<double> fixedStart(int n)
{
    DenseMatrix<double> x(n, 1);
    for (int j = 0; j < n; ++j) x(j, 0) = std::sin(3.7 * j + 0.4) + 0.25;
    return x;
}

}  // namespace

TEST_CASE("residual of an exact eigenvector is zero, of other unit vectors A y − (yᴴAy) y", "[ch07][residual]")
{
    SparseMatrix<double> D = diagonal<double>((DenseVector<double>(3) << 1.0, 2.0, 3.0).finished());
    DenseMatrix<double> e2 = DenseMatrix<double>::Zero(3, 1);
    e2(1, 0) = 1.0;
    CHECK(residual(D, e2).norm() <= 1e-15);
    DenseMatrix<double> mixed(3, 1);
    mixed << 1.0, 1.0, 0.0;
    mixed /= std::sqrt(2.0);
    // A y = (1, 2, 0)/√2, yᵀAy = 3/2, so r = (−½, ½, 0)/√2.
    const DenseMatrix<double> r = residual(D, mixed);
    CHECK(r(0, 0) == Approx(-0.5 / std::sqrt(2.0)));
    CHECK(r(1, 0) == Approx(0.5 / std::sqrt(2.0)));
    CHECK(std::abs(r(2, 0)) <= 1e-15);

    // Complex Hermitian [[2, ı], [−ı, 2]]: eigenvalues 1, 3 with eigenvectors (1, ı), (1, −ı).
    DenseMatrix<Complex> H(2, 2);
    H << 2.0, Complex(0, 1), Complex(0, -1), 2.0;
    const SparseMatrix<Complex> Hs = sparseFrom<Complex>(H);
    for (const Complex second : {Complex(0, 1), Complex(0, -1)}) {
        DenseMatrix<Complex> v(2, 1);
        v << 1.0, second;
        v /= v.norm();
        CHECK(residual(Hs, v).norm() <= 1e-15);  // needs yᴴ, not yᵀ, in the Rayleigh quotient
        CHECK(residual(Hs, DenseMatrix<Complex>(Complex(0.6, -0.8) * v)).norm() <= 1e-15);  // any phase
    }
    DenseMatrix<Complex> e1 = DenseMatrix<Complex>::Zero(2, 1);
    e1(0, 0) = 1.0;
    // H e1 = (2, −ı), e1ᴴ H e1 = 2, r = (0, −ı).
    const DenseMatrix<Complex> r1 = residual(Hs, e1);
    CHECK(std::abs(r1(0, 0)) <= 1e-15);
    CHECK(std::abs(r1(1, 0) - Complex(0, -1)) <= 1e-15);
}

TEST_CASE("residual of the energy's eigenvectors is ~0, and not of their sums", "[ch07][residual]")
{
    Mesh mesh = generate::curvedPatch(3, 1.0);
    SparseMatrix<Complex> E;
    ConformalParameterization(mesh).buildEnergy(E);
    const auto eig = test::denseEigen(E);
    for (int k : {1, 2, 7}) {
        const DenseMatrix<Complex> v = eig.eigenvectors().col(k);
        CHECK(residual(E, v).norm() <= 1e-12);
    }
    const DenseMatrix<Complex> sum = (eig.eigenvectors().col(1) + eig.eigenvectors().col(7)) / std::sqrt(2.0);
    // Half the gap between the two eigenvalues, exactly.
    const double gap = eig.eigenvalues()[7] - eig.eigenvalues()[1];
    CHECK(residual(E, sum).norm() == Approx(0.5 * gap).epsilon(1e-9));
}

TEST_CASE("smallestEig finds the first nontrivial eigenpair of the path Laplacian", "[ch07][smallestEig]")
{
    for (int n : {5, 12, 40}) {
        INFO("n = " << n);
        const SparseMatrix<double> L = pathLaplacian(n);
        const DenseMatrix<double> y = smallestEig(L, fixedStart(n), 1e-10, 5000);
        CHECK(y.norm() == Approx(1.0).epsilon(1e-12));
        CHECK(std::abs(y.sum()) <= 1e-10);
        CHECK(test::alignment<double>(y, pathEigenvector(n, 1)) >= 1.0 - 1e-9);
        CHECK((y.transpose() * L * y)(0, 0) == Approx(2.0 - 2.0 * std::cos(PI / n)).epsilon(1e-9));
        CHECK(residual(L, y).norm() <= 1e-10 * maxAbs(L));
    }
}

TEST_CASE("smallestEig's tolerance is relative: scaling the matrix changes nothing", "[ch07][smallestEig]")
{
    const SparseMatrix<double> L = pathLaplacian(20);
    const DenseMatrix<double> y = smallestEig(L, fixedStart(20));
    for (double scale : {1e-6, 1e6}) {
        const SparseMatrix<double> scaled = scale * L;
        const DenseMatrix<double> ys = smallestEig(scaled, fixedStart(20));
        CHECK(test::alignment<double>(y, ys) >= 1.0 - 1e-12);
    }
}

TEST_CASE("smallestEig on complex Hermitian matrices of known spectrum, from any start", "[ch07][smallestEig]")
{
    DenseMatrix<Complex> Q;
    const SparseMatrix<Complex> A = hermitianWithSpectrum({0.0, 0.5, 0.8, 1.3, 2.0, 3.5, 7.0}, Q);
    // A start far from the answer: mostly the constant and the second eigenvector.
    const DenseMatrix<Complex> start = 5.0 * Q.col(0) + Q.col(2) + 1e-3 * Q.col(1) + 0.5 * Q.col(6);
    const DenseMatrix<Complex> y = smallestEig<Complex>(A, start, 1e-12, 1000);
    CHECK(y.norm() == Approx(1.0).epsilon(1e-12));
    CHECK(std::abs(y.sum()) <= 1e-10);
    CHECK(test::alignment<Complex>(y, DenseMatrix<Complex>(Q.col(1))) >= 1.0 - 1e-10);
    CHECK((y.adjoint() * A * y)(0, 0).real() == Approx(0.5).epsilon(1e-10));

    // The constants need not have eigenvalue 0: the search is over 1⊥ whatever they have.
    const SparseMatrix<Complex> B = hermitianWithSpectrum({0.3, 1.0, 4.0, 5.0}, Q);
    const DenseMatrix<Complex> yb =
        smallestEig<Complex>(B, DenseMatrix<Complex>(Q.col(3) + Q.col(1) * 0.1), 1e-12, 1000);
    CHECK(test::alignment<Complex>(yb, DenseMatrix<Complex>(Q.col(1))) >= 1.0 - 1e-10);
}

TEST_CASE("smallestEig gives up with an error instead of a wrong vector", "[ch07][smallestEig]")
{
    DenseMatrix<Complex> Q;
    // λ₁/λ₂ = 0.9999: three steps cannot separate them.
    const SparseMatrix<Complex> A = hermitianWithSpectrum({0.0, 1.0, 1.0001, 2.0}, Q);
    const DenseMatrix<Complex> start = Q.col(1) + Q.col(2);
    CHECK_THROWS_AS(smallestEig<Complex>(A, start, 1e-12, 3), LinearAlgebraError);
    // A constant start has nothing left after the mean is removed.
    CHECK_THROWS_AS(smallestEig<double>(pathLaplacian(6), DenseMatrix<double>::Ones(6, 1), 1e-10, 100),
                    LinearAlgebraError);
}

TEST_CASE("smallestEig factors its matrix exactly once, for real and complex matrices", "[ch07][smallestEig]")
{
    const long realBefore = SparseFactor<double>::factorizationCount();
    const DenseMatrix<double> y = smallestEig(pathLaplacian(30), fixedStart(30), 1e-12, 5000);
    CHECK(SparseFactor<double>::factorizationCount() - realBefore == 1);

    Mesh mesh = generate::hemisphere(6);
    SparseMatrix<Complex> E;
    ConformalParameterization(mesh).buildEnergy(E);
    const long complexBefore = SparseFactor<Complex>::factorizationCount();
    const DenseMatrix<Complex> z = smallestEig<Complex>(E, ConformalParameterization::startingVector(mesh.nVertices()));
    CHECK(SparseFactor<Complex>::factorizationCount() - complexBefore == 1);
    CHECK(residual(E, z).norm() <= 1e-12 * maxAbs(E));
    (void)y;
}

TEST_CASE("the prefactored iteration returns the same eigenvector as solving anew every step", "[ch07][smallestEig]")
{
    Mesh mesh = generate::curvedPatch(6, 1.0);
    SparseMatrix<Complex> E;
    ConformalParameterization(mesh).buildEnergy(E);
    const DenseMatrix<Complex> start = ConformalParameterization::startingVector(mesh.nVertices());
    const DenseMatrix<Complex> fast = smallestEig<Complex>(E, start, 1e-12, 1000);

    // The notes' Algorithm 1 with the mean removed, one fresh sparse LU solve per step.
    const SparseMatrix<Complex> shifted = E + Complex(1e-10) * identity<Complex>(E.rows());
    DenseMatrix<Complex> y = start;
    y.array() -= y.mean();
    y /= y.norm();
    int steps = 0;
    while (residual(E, y).norm() > 1e-12 * maxAbs(E) && steps++ < 1000) {
        y = solveSquare<Complex>(shifted, y);
        y.array() -= y.mean();
        y /= y.norm();
    }
    REQUIRE(steps < 1000);
    // Equal up to the phase an eigenvector is free to have.
    const Complex phase = (y.adjoint() * fast)(0, 0) / std::abs((y.adjoint() * fast)(0, 0));
    CHECK((fast - phase * y).cwiseAbs().maxCoeff() <= 1e-9);
}
