#include <dec/HodgeDecomposition.h>
#include <dec/NotImplemented.h>
#include <dec/OneForms.h>

namespace dec {

// Coding 16 (notes §8.1.3). The 0-form potential alpha of the 1-form omega (one value per edge):
// the solution of  d0^T star1 d0 alpha = d0^T star1 omega,  one value per vertex. The matrix is
// the cotan Laplacian: symmetric and positive semidefinite, with the constants in its kernel. Make
// it definite with pinVertexConstants(mesh, A) (OneForms.h) and solve by Cholesky
// (solvePositiveDefinite). The operators d0, star1 ... are members, built for you. The products
// d0.transpose() * star1 * d0 are fine; gramOfColumns / gramOfRows (LinearAlgebra.h) form such
// matrices faster on large meshes.
DenseVector<double> HodgeDecomposition::computeZeroFormPotential(const DenseVector<double>& /*omega*/) const
{
    // TODO(Coding 16)
    throw NotImplemented("Coding 16: HodgeDecomposition::computeZeroFormPotential");
}

// Coding 16 (notes §8.1.3). The 2-form potential beta of omega (one value per real face): solve
//   d1 star1^-1 d1^T betaTilde = d1 omega   for betaTilde = star2 beta,  then  beta = star2^-1 betaTilde.
// star1 may have negative entries on obtuse meshes, so the matrix need not be definite: solve by LU
// (solveSquare). On a closed surface it has the constants in its kernel too: pinFaceConstants.
// The diagonal inverses are members as well: star1Inverse, star2Inverse.
DenseVector<double> HodgeDecomposition::computeTwoFormPotential(const DenseVector<double>& /*omega*/) const
{
    // TODO(Coding 16)
    throw NotImplemented("Coding 16: HodgeDecomposition::computeTwoFormPotential");
}

// Coding 16 (notes §8.1.3). What is neither exact nor coexact: gamma = omega - d alpha - delta beta,
// with d alpha = d0 alpha and delta beta = star1^-1 d1^T star2 beta (see exactPart, coexactPart).
DenseVector<double> HodgeDecomposition::extractHarmonicPart(const DenseVector<double>& /*omega*/,
                                                            const DenseVector<double>& /*alpha*/,
                                                            const DenseVector<double>& /*beta*/) const
{
    // TODO(Coding 16)
    throw NotImplemented("Coding 16: HodgeDecomposition::extractHarmonicPart");
}

}  // namespace dec
