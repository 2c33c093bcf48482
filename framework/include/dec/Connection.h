#pragma once
// Coding 20-22 (notes §8.3-8.4): trivial connections with prescribed singularities
// (Trivial-Connection++). A connection is a dual 1-form phi of angles (conventions in OneForms.h);
// it is trivial with singularity index k_v at each vertex when
//   d0^T phi = -K + 2 pi k            around every dual cell (K: angle defects, sum k = chi), and
//   integral of phi along generator i = generatorTargets[i]  (by default the Levi-Civita holonomy
//                                       of the generator, which the connection then cancels).
// The smoothest such phi has no exact part: phi = star1 d0 betaTilde + sum_j z_j xi_j, with
// d0^T star1 d0 betaTilde = -K + 2 pi k (one Poisson solve) and P z = targets - (integrals of the
// first term), P the period matrix of the harmonic dual 1-forms xi_j.
//
// Construction does everything that does not depend on the singularities (generators, harmonic
// bases, the factored Laplacian, K, the period matrix), once; compute() then costs one backsolve,
// so moving a singularity is cheap.

#include <dec/DiscreteExteriorCalculus.h>
#include <dec/HarmonicBases.h>
#include <dec/LinearAlgebra.h>
#include <dec/Mesh.h>
#include <dec/OneForms.h>
#include <dec/TreeCotree.h>

#include <Eigen/LU>  // for the small dense period-matrix system

#include <stdexcept>
#include <string>
#include <vector>

namespace dec {

class Connection {
public:
    // Setup for a closed surface: tree-cotree (Coding 17), harmonic bases (Coding 18-19) with their
    // factored Laplacian, K (Coding 20), generator targets and the period matrix (Coding 21).
    explicit Connection(const Mesh& mesh);

    // Coding 21. periodMatrix(i, j) = integral of dualBases[j] along generators()[i].
    void buildPeriodMatrix();

    // Coding 22. The smoothest trivial connection with singularity index singularity[v] at each
    // vertex (the indices must sum to the Euler characteristic; see requireValidSingularities) and
    // integral generatorTargets[i] along each generator: one value per edge (its dual edge's angle).
    // Reuses harmonicBases.laplacian: no factorization.
    void compute(const VertexData<int>& singularity, DenseVector<double>& angles) const;

    const std::vector<DualLoop>& generators() const { return treeCotree.generators; }

    const Mesh& mesh;
    TreeCotree treeCotree;
    HarmonicBases harmonicBases;                 // also holds d0, star1 and the factored Laplacian
    std::vector<DenseVector<double>> bases;      // primal harmonic 1-forms gamma_j, one per generator
    std::vector<DenseVector<double>> dualBases;  // xi_j = star1 gamma_j, harmonic dual 1-forms
    VertexData<double> gaussCurvature;           // K_v = v.totalGaussCurvature()
    std::vector<double> generatorTargets;        // may be changed before compute()
    DenseMatrix<double> periodMatrix;            // 2g x 2g
};

// Throws std::invalid_argument unless `singularity` has one entry per vertex and its entries sum to
// the Euler characteristic; the message gives both numbers.
void requireValidSingularities(const Mesh& mesh, const VertexData<int>& singularity);

inline void requireValidSingularities(const Mesh& mesh, const VertexData<int>& singularity)
{
    if (static_cast<int>(singularity.size()) != mesh.nVertices())
        throw std::invalid_argument("singularity indices: " + std::to_string(singularity.size()) + " values for " +
                                    std::to_string(mesh.nVertices()) + " vertices");
    long sum = 0;
    for (int k : singularity) sum += k;
    if (sum != mesh.eulerCharacteristic())
        throw std::invalid_argument("singularity indices sum to " + std::to_string(sum) +
                                    ", but on this surface (Euler characteristic " +
                                    std::to_string(mesh.eulerCharacteristic()) + ") they must sum to " +
                                    std::to_string(mesh.eulerCharacteristic()) + " (Poincare-Hopf)");
}

inline Connection::Connection(const Mesh& mesh_)
    : mesh(mesh_), treeCotree(mesh_), harmonicBases(mesh_),
      gaussCurvature(static_cast<std::size_t>(mesh_.nVertices()), 0.0)
{
    treeCotree.build();
    harmonicBases.build(treeCotree.generators, bases);
    for (const DenseVector<double>& gamma : bases) dualBases.push_back(harmonicBases.star1 * gamma);
    for (Vertex v : mesh.vertices()) gaussCurvature[v] = v.totalGaussCurvature();
    for (const DualLoop& loop : treeCotree.generators) generatorTargets.push_back(levicivitaHolonomy(loop));
    buildPeriodMatrix();
}

}  // namespace dec
