#include <dec/LinearAlgebra.h>

namespace dec {

template <class T>
DenseMatrix<T> residual(const SparseMatrix<T>& A, const DenseMatrix<T>& x)
{
    DenseMatrix<T> r = A * x;
    // Rayleigh quotient xᴴAx / xᴴx: for the unit vectors of the notes the division changes
    // nothing, and it keeps the residual meaningful for a vector that is not normalized.
    const T lambda = (x.adjoint() * r)(0, 0) / x.squaredNorm();
    r -= lambda * x;  // in place: at 1M vertices a second vector is 16 MB of fresh memory
    return r;
}

template DenseMatrix<double> residual<double>(const SparseMatrix<double>&, const DenseMatrix<double>&);
template DenseMatrix<Complex> residual<Complex>(const SparseMatrix<Complex>&, const DenseMatrix<Complex>&);

}  // namespace dec
