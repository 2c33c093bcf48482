#include <dec/LaplacianPattern.h>

#include <stdexcept>
#include <string>

namespace dec {

LaplacianPattern::LaplacianPattern(const Mesh& mesh) : vertexIndex_(mesh.vertexIndex.raw())
{
    const int n = mesh.nVertices();
    if (static_cast<int>(vertexIndex_.size()) != n)
        throw std::logic_error("vertexIndex has " + std::to_string(vertexIndex_.size()) + " entries for " +
                               std::to_string(n) + " vertices; call indexVertices() first");
    // vertexOfColumn inverts vertexIndex, checking that it is a permutation.
    std::vector<int> vertexOfColumn(static_cast<std::size_t>(n), -1);
    for (int v = 0; v < n; ++v) {
        const int i = vertexIndex_[static_cast<std::size_t>(v)];
        if (i < 0 || i >= n)
            throw std::logic_error("vertex " + std::to_string(v) + " has index " + std::to_string(i) + ", outside 0.." +
                                   std::to_string(n - 1) + "; call indexVertices() first");
        int& owner = vertexOfColumn[static_cast<std::size_t>(i)];
        if (owner >= 0)
            throw std::logic_error("vertices " + std::to_string(owner) + " and " + std::to_string(v) +
                                   " share the index " + std::to_string(i) + " (indexVertices)");
        owner = v;
    }

    // Column i (vertex w) holds the diagonal and one entry per halfedge arriving at w, in the row
    // of that halfedge's tail. Its length is 1 + degree(w).
    std::vector<int> degree(static_cast<std::size_t>(n), 0);
    for (int h = 0; h < mesh.nHalfEdges(); ++h) ++degree[static_cast<std::size_t>(mesh.tail(h))];
    outer_.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int i = 0; i < n; ++i)
        outer_[static_cast<std::size_t>(i) + 1] =
            outer_[static_cast<std::size_t>(i)] + 1 + degree[static_cast<std::size_t>(vertexOfColumn[static_cast<std::size_t>(i)])];
    inner_.resize(static_cast<std::size_t>(outer_.back()));
    halfedgeEntry_.resize(static_cast<std::size_t>(mesh.nHalfEdges()));
    vertexEntry_.resize(static_cast<std::size_t>(n));

    // Walk around each vertex and sort its column's rows (a handful: insertion sort), keeping
    // track of which halfedge (or the diagonal, −1) owns each row.
    std::vector<std::pair<int, int>> column;  // (row, arriving halfedge or −1)
    for (int i = 0; i < n; ++i) {
        const int w = vertexOfColumn[static_cast<std::size_t>(i)];
        column.clear();
        column.emplace_back(i, -1);
        const int start = mesh.vertexHalfedge(w);
        int out = start;
        do {
            const int in = Mesh::flip(out);  // arrives at w from out's tip
            column.emplace_back(vertexIndex_[static_cast<std::size_t>(mesh.tail(in))], in);
            out = mesh.next(in);
        } while (out != start);
        for (std::size_t a = 1; a < column.size(); ++a)
            for (std::size_t b = a; b > 0 && column[b].first < column[b - 1].first; --b) std::swap(column[b], column[b - 1]);
        int slot = outer_[static_cast<std::size_t>(i)];
        for (const auto& [row, halfedge] : column) {
            inner_[static_cast<std::size_t>(slot)] = row;
            if (halfedge >= 0) halfedgeEntry_[static_cast<std::size_t>(halfedge)] = slot;
            else vertexEntry_[static_cast<std::size_t>(w)] = slot;
            ++slot;
        }
    }
}

std::size_t LaplacianPattern::bytes() const
{
    return sizeof(int) * (outer_.capacity() + inner_.capacity() + halfedgeEntry_.capacity() + vertexEntry_.capacity() +
                          vertexIndex_.capacity());
}

}  // namespace dec
