#include <dec/LinearAlgebra.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 10 (notes §7.5). How far the unit vector x (an n×1 matrix) is from being an
// eigenvector of A: return r = A x − λ x, where λ = xᴴ A x is the Rayleigh quotient (the
// eigenvalue x would have). r is zero exactly when x is an eigenvector. Use x.adjoint() so the
// same code is right for real and complex T.
template <class T>
DenseMatrix<T> residual([[maybe_unused]] const SparseMatrix<T>& A, [[maybe_unused]] const DenseMatrix<T>& x)
{
    // TODO(Coding 10)
    throw NotImplemented("Coding 10: residual");
}

template DenseMatrix<double> residual<double>(const SparseMatrix<double>&, const DenseMatrix<double>&);
template DenseMatrix<Complex> residual<Complex>(const SparseMatrix<Complex>&, const DenseMatrix<Complex>&);

}  // namespace dec
