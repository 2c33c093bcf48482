#include <dec/LaplacianPattern.h>
#include <dec/Mesh.h>

namespace dec {

// Backward Euler for ∂f/∂t = Δf = −M⁻¹L f: (f_h − f_0)/h = −M⁻¹L f_h, multiplied through by M,
// is (M + hL) f_h = M f_0, a symmetric positive definite system.
//
// A is written like L in buildLaplacian, by the mesh's LaplacianPattern, with h as the scale
// of the cotan weights and each triangle giving a third of its area to each of its corners'
// diagonal entries (Vertex::dualArea summed without visiting every triangle three times;
// |ab × bc| is twice the area). A flow calls this once per step with the same A, and then
// nothing is allocated.
void Mesh::buildFlowOperator(SparseMatrix<double>& A, double h) const
{
    laplacianPattern()->assemble(A, [this](int a, int b, int c) {
        const Vector3& pa = position[static_cast<std::size_t>(a)];
        const Vector3& pb = position[static_cast<std::size_t>(b)];
        const Vector3& pc = position[static_cast<std::size_t>(c)];
        const Vector3 ab = pb - pa, bc = pc - pb, ca = pa - pc;
        const double twiceArea = ab.cross(bc).norm();
        const double half = 0.5 / twiceArea;
        return LaplacianPattern::TriangleTerms{{-ca.dot(bc) * half, -ab.dot(ca) * half, -bc.dot(ab) * half}, twiceArea / 6.0};
    }, h);
}

}  // namespace dec
