#include <dec/LaplacianPattern.h>
#include <dec/Mesh.h>

namespace dec {

// Edge ij with opposite angles α, β has weight w = ½ (cot α + cot β); it adds w to L_ii and L_jj
// and −w to L_ij and L_ji. Each triangle holds one of those angles for each of its three edges,
// so each triangle gives its edges ½ cot of their opposite angles and the pattern sums the two
// halves of every edge. A boundary edge gets a single angle, which is the natural (Neumann)
// boundary condition.
//
// Two things make this much faster than triplets (bench/README.md):
//  - the three cotangents of a triangle share one cross product: for the corner opposite
//    edge uv, cot = (u−w)·(v−w) / |(u−w)×(v−w)|, and |cross| is twice the triangle's area for
//    all three corners (HalfEdge::cotan computes the same number one corner at a time);
//  - the mesh's LaplacianPattern, built once (it also checks that vertexIndex numbers the
//    vertices 0..|V|-1), walks the triangles in a flat array and writes each entry of L once,
//    in storage order: nothing is sorted or accumulated in place, and refilling L allocates
//    nothing.
void Mesh::buildLaplacian(SparseMatrix<double>& L) const
{
    laplacianPattern()->assemble(L, [this](int a, int b, int c) {
        const Vector3& pa = position[static_cast<std::size_t>(a)];
        const Vector3& pb = position[static_cast<std::size_t>(b)];
        const Vector3& pc = position[static_cast<std::size_t>(c)];
        const Vector3 ab = pb - pa, bc = pc - pb, ca = pa - pc;
        const double half = 0.5 / ab.cross(bc).norm();
        // ½ cot of the angle at c (opposite ab), at a (opposite bc) and at b (opposite ca)
        return LaplacianPattern::EdgeWeights{-ca.dot(bc) * half, -ab.dot(ca) * half, -bc.dot(ab) * half};
    });
}

}  // namespace dec
