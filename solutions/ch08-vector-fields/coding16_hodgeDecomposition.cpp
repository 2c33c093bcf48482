#include <dec/HodgeDecomposition.h>
#include <dec/OneForms.h>

namespace dec {

// The Hodge stars are diagonal, so d0ᵀ ⋆1 d0 and d1 ⋆1⁻¹ d1ᵀ are weighted Gram matrices of d0's
// columns and d1's rows: formed in one pass each, without a scaled copy of d0 or d1ᵀ (at 1M faces
// two sparse products cost 0.4-0.5 s per system, most of it in fresh memory).
DenseVector<double> HodgeDecomposition::computeZeroFormPotential(const DenseVector<double>& omega) const
{
    SparseMatrix<double> A = gramOfColumns(d0, star1.diagonal());
    pinVertexConstants(mesh, A);
    const DenseVector<double> rhs = d0.transpose() * (star1 * omega);
    return solvePositiveDefinite<double>(A, rhs);
}

DenseVector<double> HodgeDecomposition::computeTwoFormPotential(const DenseVector<double>& omega) const
{
    SparseMatrix<double> B = gramOfRows(d1, star1Inverse.diagonal());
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
