#include <dec/Mesh.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 6 (notes §6.6). Build the backward Euler operator A = M + h L of mean curvature
// flow for a time step h > 0: M the diagonal matrix of dual areas, L the cotan-Laplace matrix
// of buildLaplacian, both from the current positions and numbered by vertexIndex. (It comes
// from (I − hΔ) f_h = f_0 multiplied by M.) A is symmetric positive definite.
void Mesh::buildFlowOperator(SparseMatrix<double>& A, double h) const
{
    // TODO(Coding 6)
    throw NotImplemented("Coding 6: Mesh::buildFlowOperator");
}

}  // namespace dec
