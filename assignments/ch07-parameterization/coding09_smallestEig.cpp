#include <dec/LinearAlgebra.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 9, 11 and 13 (notes §7.5): the inverse power method, built up in three steps.
// A is Hermitian and positive semidefinite, and A·1 = 0 (the conformal energy, or a Laplacian);
// x is the starting vector (n×1). Return the unit eigenvector of the smallest eigenvalue of A
// among vectors orthogonal to the constant vector 1.
//
// Coding 9: starting from y = x / |x|, repeat "solve A y' = y, then y = y' / |y'|" (A is singular:
//   solve with A + εI, see Coding 13) until
//   ‖residual(A, y)‖ ≤ tolerance · maxAbs(A) (Coding 10; the tolerance is relative to the size
//   of A's entries). If that has not happened after maxIterations steps, throw
//   LinearAlgebraError saying so (with the residual reached): never return a vector that is not
//   an eigenvector.
// Coding 11: keep ⟨y, 1⟩ = 0 by subtracting the mean of y (y.mean()) after every solve, before
//   normalizing (and once from the start vector). Without this the iteration runs into the
//   constant vector, the "eigenvector" of eigenvalue 0.
// Coding 13: factor once, solve many times: build a SparseFactor<T> before the loop and use
//   backsolve(factor, y) inside it. A itself is singular (constants are in its kernel), so factor
//   A + εI with a tiny ε, e.g. 1e-12 times the mean of A's diagonal: it has the same
//   eigenvectors, and the mean removal keeps the constant direction out of the iterate. (Keep ε
//   far below the eigenvalues you are separating: each step shrinks the error by about
//   (λ₁ + ε)/(λ₂ + ε).)
template <class T>
DenseMatrix<T> smallestEig([[maybe_unused]] const SparseMatrix<T>& A, [[maybe_unused]] const DenseMatrix<T>& x,
                           [[maybe_unused]] double tolerance, [[maybe_unused]] int maxIterations)
{
    // TODO(Coding 9)
    // TODO(Coding 11)
    // TODO(Coding 13)
    throw NotImplemented("Coding 9: smallestEig");
}

template DenseMatrix<double> smallestEig<double>(const SparseMatrix<double>&, const DenseMatrix<double>&, double, int);
template DenseMatrix<Complex> smallestEig<Complex>(const SparseMatrix<Complex>&, const DenseMatrix<Complex>&, double,
                                                   int);

}  // namespace dec
