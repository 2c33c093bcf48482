#include <dec/LinearAlgebra.h>

#include <cmath>
#include <sstream>
#include <string>

namespace dec {

namespace {

// Projects y onto the complement of the constant vector and scales it to unit length.
template <class T>
void removeMeanAndNormalize(DenseMatrix<T>& y, const char* when)
{
    y.array() -= y.mean();
    const double length = y.norm();
    if (!(length > 0.0) || !std::isfinite(length))
        throw LinearAlgebraError(std::string("smallestEig: the iterate became ") +
                                 (length > 0.0 ? "non-finite" : "zero") + " " + when +
                                 " (a constant or non-finite start vector, or a singular matrix?)");
    y /= length;
}

// A tiny multiple of the mean diagonal entry, the size of A's eigenvalues.
template <class T>
double shiftFor(const SparseMatrix<T>& A)
{
    double trace = 0.0;
    for (int k = 0; k < A.outerSize(); ++k) trace += std::abs(A.coeff(k, k));
    const double meanDiagonal = A.rows() > 0 ? trace / static_cast<double>(A.rows()) : 0.0;
    return 1e-12 * (meanDiagonal > 0.0 ? meanDiagonal : 1.0);
}

}  // namespace

// Inverse power iteration restricted to the vectors orthogonal to 1.
//  - Kernel: A is only semidefinite (A·1 = 0, and on a flat disk even the identity map has zero
//    energy), so A itself may not factor. A + εI, with ε = 1e-12 × mean diagonal, has the same
//    eigenvectors and is positive definite. Its inverse magnifies the constant direction by 1/ε,
//    but removing the mean after every solve (Coding 11) takes that component out again, and A
//    maps 1⊥ into itself because A is Hermitian with 1 as an eigenvector. (Solving with a nearly
//    singular matrix is harmless here: its error points along the eigenvector we are after.)
//  - Why so small a shift: the error shrinks by (λ₁ + ε)/(λ₂ + ε) per step, and for the conformal
//    energy the lowest eigenvalues, those of nearly holomorphic maps, are tiny and close together
//    (about 10/|V|²). ε = 1e-8 would make 100k-vertex meshes converge at a crawl; with 1e-12 the
//    rate stays near λ₁/λ₂ (≈ 0.04 on the curved patch and the hemisphere, at any resolution).
//  - Cost: the shifted matrix is factored once (Coding 13), without being formed (a copy of A
//    is fresh memory, which costs more than an iteration); each step is one backsolve plus one
//    product with A for the residual.
//  - Stopping: once ‖A y − (yᴴAy) y‖ ≤ tolerance · maxAbs(A). Relative, because rounding keeps
//    the residual above ~1e-16 ‖A‖ (a mesh with a sliver triangle has huge cotangents); 1e-12
//    leaves a wide margin. The residual is about (λ₂ − λ₁) times the error of y, and that gap is
//    small here, hence no looser default. After maxIterations steps without convergence, throw
//    rather than return a vector that is no eigenvector.
template <class T>
DenseMatrix<T> smallestEig(const SparseMatrix<T>& A, const DenseMatrix<T>& x, double tolerance, int maxIterations)
{
    if (A.rows() != A.cols() || x.rows() != A.rows() || x.cols() != 1 || A.rows() < 2)
        throw LinearAlgebraError("smallestEig: needs an n×n matrix (n ≥ 2) and an n×1 start vector, got " +
                                 std::to_string(A.rows()) + "x" + std::to_string(A.cols()) + " and " +
                                 std::to_string(x.rows()) + "x" + std::to_string(x.cols()));
    SparseFactor<T> factor;
    factor.buildShifted(A, shiftFor(A));  // A + εI, factored without forming it

    const double threshold = tolerance * maxAbs(A);
    DenseMatrix<T> y = x;
    removeMeanAndNormalize(y, "at the start");
    double r = norm(residual(A, y));
    for (int iteration = 0; iteration < maxIterations && !(r <= threshold); ++iteration) {
        y = backsolve(factor, y);
        removeMeanAndNormalize(y, "after a solve");
        r = norm(residual(A, y));
    }
    if (!(r <= threshold)) {
        std::ostringstream message;
        message << "smallestEig: no eigenvector after " << maxIterations << " iterations: the residual is " << r
                << ", the tolerance " << threshold << " (" << tolerance << " times the largest entry)";
        throw LinearAlgebraError(message.str());
    }
    return y;
}

template DenseMatrix<double> smallestEig<double>(const SparseMatrix<double>&, const DenseMatrix<double>&, double, int);
template DenseMatrix<Complex> smallestEig<Complex>(const SparseMatrix<Complex>&, const DenseMatrix<Complex>&, double,
                                                   int);

}  // namespace dec
