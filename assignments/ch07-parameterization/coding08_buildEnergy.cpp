#include <dec/ConformalParameterization.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 8 (notes §7.4). Build the |V|×|V| complex matrix E of the conformal energy, so that
// E_C(z) = zᴴ E z = E_D(z) − A(z) for a map z with one complex value per vertex (row and column
// v.index() for vertex v).
//  - Dirichlet part E_D(z) = ½ zᴴ L z, with L the cotan-Laplacian of chapter 6: for every edge
//    ij with opposite angles α, β, add w = ¼ (cot α + cot β) to E_ii and E_jj and subtract it
//    from E_ij and E_ji (HalfEdge::cotan gives one angle per halfedge, 0 on the boundary).
//  - Area part: A(z) = −(ı/4) Σ (z̄_i z_j − z̄_j z_i) over the boundary edges i→j traversed
//    counter-clockwise (interior on the left), ı the imaginary unit. Subtract its matrix: add
//    ı/4 to E_ij and −ı/4 to E_ji for each such edge. The halfedges of a virtual boundary face
//    (mesh.boundaries()) run the other way round (clockwise).
// E must come out Hermitian, positive semidefinite, with E·1 = 0. Assemble from triplets.
void ConformalParameterization::buildEnergy([[maybe_unused]] SparseMatrix<Complex>& E) const
{
    // TODO(Coding 8)
    throw NotImplemented("Coding 8: ConformalParameterization::buildEnergy");
}

}  // namespace dec
