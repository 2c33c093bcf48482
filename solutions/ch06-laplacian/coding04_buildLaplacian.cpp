#include <dec/Mesh.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace dec {

void Mesh::buildLaplacian(SparseMatrix<double>& L) const
{
    const int n = nVertices();
    // Rows come from vertexIndex: it must number the vertices 0..n-1, each once.
    std::vector<int> owner(static_cast<std::size_t>(n), -1);
    for (Vertex v : vertices()) {
        const int i = vertexIndex[v];
        if (i < 0 || i >= n)
            throw std::logic_error("Mesh::buildLaplacian: vertex " + std::to_string(v.index()) + " has index " + std::to_string(i) +
                                   ", outside 0.." + std::to_string(n - 1) + "; call indexVertices() first");
        if (owner[static_cast<std::size_t>(i)] >= 0)
            throw std::logic_error("Mesh::buildLaplacian: vertices " + std::to_string(owner[static_cast<std::size_t>(i)]) + " and " +
                                   std::to_string(v.index()) + " share the index " + std::to_string(i) + " (indexVertices)");
        owner[static_cast<std::size_t>(i)] = v.index();
    }

    // Each edge ij adds its weight w to L_ii and L_jj and −w to L_ij and L_ji. The diagonal is
    // summed in a vector first, so setFromTriplets sorts 2|E| + |V| entries instead of 4|E|.
    // On a boundary edge one of the two cotangents is 0 (HalfEdge::cotan of a boundary
    // halfedge), which is the natural (Neumann) boundary condition of the finite element view.
    std::vector<Triplet<double>> entries;
    entries.reserve(2 * static_cast<std::size_t>(nEdges()) + static_cast<std::size_t>(n));
    std::vector<double> diagonal(static_cast<std::size_t>(n), 0.0);
    for (Edge e : edges()) {
        const HalfEdge h = e.halfedge();
        const int i = vertexIndex[h.vertex()];
        const int j = vertexIndex[h.tipVertex()];
        const double w = 0.5 * (h.cotan() + h.flip().cotan());
        entries.emplace_back(i, j, -w);
        entries.emplace_back(j, i, -w);
        diagonal[static_cast<std::size_t>(i)] += w;
        diagonal[static_cast<std::size_t>(j)] += w;
    }
    for (int i = 0; i < n; ++i) entries.emplace_back(i, i, diagonal[static_cast<std::size_t>(i)]);
    L = SparseMatrix<double>(n, n);
    L.setFromTriplets(entries.begin(), entries.end());
}

}  // namespace dec
