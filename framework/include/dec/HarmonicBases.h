#pragma once
// Coding 18-19 (notes §8.2.2): a basis of harmonic 1-forms on a closed surface, one per homology
// generator. For a generator, a closed primal 1-form that is not exact (Coding 18); its harmonic part
// is what remains after removing the exact part found by one Poisson solve (Coding 19).

#include <dec/DiscreteExteriorCalculus.h>
#include <dec/LinearAlgebra.h>
#include <dec/Mesh.h>
#include <dec/OneForms.h>

#include <vector>

namespace dec {

class HarmonicBases {
public:
    // Builds d0 and star1 with the Coding 14-15 builders.
    explicit HarmonicBases(const Mesh& mesh);

    // Coding 18. The closed primal 1-form of a generator: +1 on each edge the loop crosses along the
    // edge's dual edge (the edge then points from the loop's left to its right), -1 on each edge it
    // crosses the other way, 0 elsewhere; an edge crossed several times gets the sum. d1 of it is zero.
    DenseVector<double> buildClosedPrimalOneForm(const DualLoop& generator) const;

    // Coding 19. bases[i] = the harmonic part of generator i's closed 1-form, omega - d0 alpha with
    // d0^T star1 d0 alpha = d0^T star1 omega. Factors that (pinned, see pinVertexConstants) Laplacian
    // into `laplacian` once, unless it is already built, and backsolves once per generator.
    void build(const std::vector<DualLoop>& generators, std::vector<DenseVector<double>>& bases);

    const Mesh& mesh;
    SparseMatrix<double> d0, star1;
    SparseFactor<double> laplacian;
};

inline HarmonicBases::HarmonicBases(const Mesh& mesh_) : mesh(mesh_)
{
    ExteriorDerivative0Form<double>::build(mesh, d0);
    HodgeStar1Form<double>::build(mesh, star1);
}

}  // namespace dec
