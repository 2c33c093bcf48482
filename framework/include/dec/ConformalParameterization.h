#pragma once
// Chapter 7 (notes §7.4–7.5): spectral conformal parameterization of a topological disk. The
// flattening z: V → ℂ minimizes the conformal energy E_C(z) = E_D(z) − A(z) among maps with
// ‖z‖ = 1 and ⟨z, 1⟩ = 0, i.e. it is the eigenvector of the smallest nontrivial eigenvalue of the
// energy matrix (smallestEig in LinearAlgebra.h). Texture coordinates are (Re z, Im z).

#include <dec/LinearAlgebra.h>
#include <dec/Mesh.h>

#include <string>

namespace dec {

// Empty when `mesh` is a topological disk (connected, genus 0, exactly one boundary loop); else
// one sentence saying why not ("the mesh is closed (no boundary loop) ...").
std::string diskTopologyProblem(const Mesh& mesh);

class ConformalParameterization {
public:
    // Keeps a reference to `mesh`, whose texcoords update() writes. Throws std::invalid_argument
    // with diskTopologyProblem's reason when the mesh is not a topological disk.
    explicit ConformalParameterization(Mesh& mesh);

    // Coding 8: the Hermitian |V|×|V| matrix E with E_C(z) = zᴴ E z (row v.index() for vertex v):
    // half the cotan Laplacian minus the signed-area form of the boundary edges.
    void buildEnergy(SparseMatrix<Complex>& E) const;

    // Coding 12: the smallest nontrivial eigenvector z of E, copied to the texcoords as
    // (Re z_v, Im z_v); sets mesh.hasTexcoords. The result is a unit vector with zero mean.
    void update();

    // A fixed, non-constant complex vector of n entries (the same on every run and platform):
    // the starting guess of the inverse power iteration.
    static DenseMatrix<Complex> startingVector(int n);

    Mesh& mesh() const { return mesh_; }

private:
    Mesh& mesh_;
};

// Rescales a mesh's texcoords for output: translated so their (unweighted) mean is the origin,
// then scaled uniformly so that the farthest vertex lies at distance 1. A similarity, so angles
// and orientation are kept. Throws std::invalid_argument when all texcoords coincide.
void normalizeTexcoords(Mesh& mesh);

}  // namespace dec
