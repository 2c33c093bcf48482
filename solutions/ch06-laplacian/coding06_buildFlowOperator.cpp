#include <dec/LaplacianPattern.h>
#include <dec/Mesh.h>

namespace dec {

// Backward Euler for ∂f/∂t = Δf = −M⁻¹L f: (f_h − f_0)/h = −M⁻¹L f_h, multiplied through by M,
// is (M + hL) f_h = M f_0, a symmetric positive definite system.
//
// A is built in place, like L in buildLaplacian: a flow calls this once per step with the same
// A, and then nothing is allocated. The dual areas go on the diagonal face by face (a third of
// each triangle to each of its corners, which is Vertex::dualArea summed without visiting every
// triangle three times).
void Mesh::buildFlowOperator(SparseMatrix<double>& A, double h) const
{
    buildLaplacian(A);
    A *= h;
    const std::shared_ptr<const LaplacianPattern> pattern = laplacianPattern();
    double* value = A.valuePtr();
    for (Face f : faces()) {
        const double third = f.area() / 3.0;
        for (Vertex v : f.vertices()) value[pattern->entry(v)] += third;
    }
}

}  // namespace dec
