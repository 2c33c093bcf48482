#include <dec/Mesh.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 5 (notes §6.5). Solve the Poisson equation Δφ = ρ for a density rho given on the
// vertices, writing the potential into phi (one value per vertex). With Δ ≈ −M⁻¹L this is
//     L φ = −M (ρ − ρ̄),   M = diag(dual areas),   ρ̄ = Σ_i A_i ρ_i / Σ_i A_i,
// the constant part ρ̄ removed first because no φ has Δφ = constant on a closed surface.
// L is singular (constants are in its kernel): make the system solvable, e.g. by adding a
// positive amount to one diagonal entry, then shift φ so that its area-weighted mean is 0.
// rho and phi are indexed by vertex; rows of L by vertexIndex (call indexVertices() first).
void Mesh::solveScalarPoissonProblem(const VertexData<double>& rho, VertexData<double>& phi) const
{
    // TODO(Coding 5)
    throw NotImplemented("Coding 5: Mesh::solveScalarPoissonProblem");
}

}  // namespace dec
