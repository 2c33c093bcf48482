#include <dec/Mesh.h>

namespace dec {

void Mesh::buildFlowOperator(SparseMatrix<double>& A, double h) const
{
    // Backward Euler for ∂f/∂t = Δf = −M⁻¹L f: (f_h − f_0)/h = −M⁻¹L f_h, multiplied through
    // by M, is (M + hL) f_h = M f_0, a symmetric positive definite system.
    SparseMatrix<double> L;
    buildLaplacian(L);
    DenseVector<double> area(nVertices());
    for (Vertex v : vertices()) area[vertexIndex[v]] = v.dualArea();
    A = diagonal<double>(area) + h * L;
}

}  // namespace dec
