#include <dec/HodgeDecomposition.h>
#include <dec/OneForms.h>

namespace dec {

DenseVector<double> HodgeDecomposition::computeZeroFormPotential(const DenseVector<double>& omega) const
{
    SparseMatrix<double> A = d0.transpose() * star1 * d0;
    pinVertexConstants(mesh, A);
    const DenseVector<double> rhs = d0.transpose() * (star1 * omega);
    return solvePositiveDefinite<double>(A, rhs);
}

DenseVector<double> HodgeDecomposition::computeTwoFormPotential(const DenseVector<double>& omega) const
{
    SparseMatrix<double> B = d1 * star1Inverse * d1.transpose();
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
