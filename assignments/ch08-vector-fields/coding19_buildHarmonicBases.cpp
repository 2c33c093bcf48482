#include <dec/HarmonicBases.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 19 (notes §8.2.2, Algorithm 5). One harmonic 1-form per generator. For each generator,
// build its closed 1-form omega (Coding 18) and remove the exact part: solve
//   d0^T star1 d0 alpha = d0^T star1 omega   and keep   gamma = omega - d0 alpha.
// The matrix is the same for every generator, so factor it once: if the member `laplacian` is
// empty(), build A = d0^T star1 d0, pin it (pinVertexConstants) and laplacian.build(A) (Cholesky),
// even when there are no generators (Connection reuses the factor); then one
// backsolvePositiveDefinite(laplacian, rhs) per generator. Replace the contents of `bases`.
void HarmonicBases::build(const std::vector<DualLoop>& /*generators*/, std::vector<DenseVector<double>>& /*bases*/)
{
    // TODO(Coding 19)
    throw NotImplemented("Coding 19: HarmonicBases::build");
}

}  // namespace dec
