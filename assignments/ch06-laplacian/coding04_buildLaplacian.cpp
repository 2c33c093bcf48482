#include <dec/Mesh.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 4 (notes §6.2-§6.4). Build the cotan-Laplace matrix L, |V|×|V|, with rows and columns
// numbered by vertexIndex (call indexVertices() before this). Edge ij with opposite angles
// α, β has weight w_ij = ½(cot α + cot β); then L_ij = −w_ij and L_ii = Σ_j w_ij, so
// (L u)_i = Σ_j w_ij (u_i − u_j): L is symmetric, positive semidefinite, constants in its
// kernel, and Δ ≈ −M⁻¹L. A boundary edge has one angle only (HalfEdge::cotan() is 0 on the
// boundary side). Weights may be negative on obtuse triangles: keep them as they are.
// Collect entries as Triplet<double> and call L.setFromTriplets (duplicates add up); do not
// insert into L entry by entry.
void Mesh::buildLaplacian(SparseMatrix<double>& L) const
{
    // TODO(Coding 4)
    throw NotImplemented("Coding 4: Mesh::buildLaplacian");
}

}  // namespace dec
