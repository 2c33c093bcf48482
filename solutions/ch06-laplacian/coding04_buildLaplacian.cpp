#include <dec/LaplacianPattern.h>
#include <dec/Mesh.h>

namespace dec {

// Edge ij with opposite angles α, β has weight w = ½ (cot α + cot β); it adds w to L_ii and L_jj
// and −w to L_ij and L_ji. Each triangle holds one of those angles for each of its three edges,
// so the loop runs over triangles and adds ½ cot of the angle opposite each halfedge. A boundary
// edge gets a single angle, which is the natural (Neumann) boundary condition.
//
// Two things make this much faster than triplets (bench/README.md):
//  - the entries go straight into L's value array: the mesh's LaplacianPattern, built once
//    (it also checks that vertexIndex numbers the vertices 0..|V|-1), knows where the entry of
//    every halfedge and every vertex sits, so nothing is sorted and, when L already has the
//    pattern, nothing is allocated;
//  - the three cotangents of a triangle share one cross product: for the corner opposite
//    halfedge u→v, cot = (u−w)·(v−w) / |(u−w)×(v−w)|, and |cross| is twice the triangle's area
//    for all three corners (HalfEdge::cotan computes the same number one corner at a time).
void Mesh::buildLaplacian(SparseMatrix<double>& L) const
{
    const std::shared_ptr<const LaplacianPattern> pattern = laplacianPattern();
    pattern->shape(L);  // the pattern with all values 0; rows and columns follow vertexIndex
    double* value = L.valuePtr();
    for (Face f : faces()) {
        const HalfEdge h0 = f.halfedge(), h1 = h0.next(), h2 = h1.next();
        const Vertex a = h0.vertex(), b = h1.vertex(), c = h2.vertex();
        const Vector3 ab = position[b] - position[a], bc = position[c] - position[b], ca = position[a] - position[c];
        const double half = 0.5 / ab.cross(bc).norm();
        const double w0 = -ca.dot(bc) * half;  // ½ cot of the angle at c, opposite h0 = a→b
        const double w1 = -ab.dot(ca) * half;  // at a, opposite h1 = b→c
        const double w2 = -bc.dot(ab) * half;  // at b, opposite h2 = c→a
        value[pattern->entry(h0)] -= w0;
        value[pattern->entry(h0.flip())] -= w0;
        value[pattern->entry(h1)] -= w1;
        value[pattern->entry(h1.flip())] -= w1;
        value[pattern->entry(h2)] -= w2;
        value[pattern->entry(h2.flip())] -= w2;
        value[pattern->entry(a)] += w0 + w2;  // the two edges of the triangle at a
        value[pattern->entry(b)] += w1 + w0;
        value[pattern->entry(c)] += w2 + w1;
    }
}

}  // namespace dec
