#include <dec/HodgeDecomposition.h>
#include <dec/OneForms.h>

namespace dec {

// The Hodge stars are diagonal, so ⋆1 d0 and ⋆1⁻¹ d1ᵀ are d0 and d1ᵀ with scaled rows: one
// sparse product per system instead of two (at 1M faces each product builds a matrix of
// millions of entries in fresh memory).
DenseVector<double> HodgeDecomposition::computeZeroFormPotential(const DenseVector<double>& omega) const
{
    const SparseMatrix<double> star1d0 = star1.diagonal().asDiagonal() * d0;
    SparseMatrix<double> A = d0.transpose() * star1d0;
    pinVertexConstants(mesh, A);
    const DenseVector<double> rhs = d0.transpose() * (star1 * omega);
    return solvePositiveDefinite<double>(A, rhs);
}

DenseVector<double> HodgeDecomposition::computeTwoFormPotential(const DenseVector<double>& omega) const
{
    const SparseMatrix<double> star1InverseD1t = star1Inverse.diagonal().asDiagonal() * d1.transpose();
    SparseMatrix<double> B = d1 * star1InverseD1t;
    pinFaceConstants(mesh, B);
    const DenseVector<double> rhs = d1 * omega;
    const DenseVector<double> betaTilde = solveSquare<double>(B, rhs);
    return star2Inverse * betaTilde;
}

DenseVector<double> HodgeDecomposition::extractHarmonicPart(const DenseVector<double>& omega,
                                                            const DenseVector<double>& alpha,
                                                            const DenseVector<double>& beta) const
{
    return omega - exactPart(alpha) - coexactPart(beta);
}

}  // namespace dec
