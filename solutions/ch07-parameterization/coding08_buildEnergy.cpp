#include <dec/ConformalParameterization.h>

#include <vector>

namespace dec {

void ConformalParameterization::buildEnergy(SparseMatrix<Complex>& E) const
{
    const Mesh& mesh = mesh_;
    std::vector<Triplet<Complex>> entries;
    entries.reserve(static_cast<std::size_t>(2 * mesh.nHalfEdges() + mesh.nVertices()));
    std::vector<double> diagonal(static_cast<std::size_t>(mesh.nVertices()), 0.0);

    // Dirichlet energy ½ zᴴ L z. An interior halfedge i→j adds w = ¼ cot(its opposite angle) to
    // the weight of edge ij (its two halfedges together: ¼ (cot α + cot β)): −w to E_ij and E_ji,
    // +w to E_ii and E_jj.
    for (HalfEdge h : mesh.halfedges()) {
        if (h.onBoundary()) continue;
        const int i = h.vertex().index(), j = h.tipVertex().index();
        const double w = 0.25 * h.cotan();
        diagonal[static_cast<std::size_t>(i)] += w;
        diagonal[static_cast<std::size_t>(j)] += w;
        entries.emplace_back(i, j, Complex(-w, 0.0));
        entries.emplace_back(j, i, Complex(-w, 0.0));
    }
    for (int i = 0; i < mesh.nVertices(); ++i)
        entries.emplace_back(i, i, Complex(diagonal[static_cast<std::size_t>(i)], 0.0));

    // Minus the signed area −(ı/4) Σ (z̄_a z_b − z̄_b z_a) over counter-clockwise boundary edges a→b.
    // A boundary-face halfedge runs clockwise, from b (its tail) to a (its tip).
    const Complex quarterI(0.0, 0.25);
    for (Face loop : mesh.boundaries()) {
        for (HalfEdge h : loop.halfedges()) {
            const int a = h.tipVertex().index(), b = h.vertex().index();
            entries.emplace_back(a, b, quarterI);
            entries.emplace_back(b, a, -quarterI);
        }
    }

    E.resize(mesh.nVertices(), mesh.nVertices());
    E.setFromTriplets(entries.begin(), entries.end());
}

}  // namespace dec
