#include <dec/LaplacianPattern.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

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
    entryWeights_.resize(inner_.size());
    diagonal_.resize(static_cast<std::size_t>(n));
    columnVertex_ = std::move(vertexOfColumn);

    // The triangles are stored in the order of their first column (counting sort), so that both
    // passes of assemble() sweep the vertices, and so the memory, in one direction: the weights
    // a column gathers were written by triangles stored close together. Weight 3t + k belongs to
    // the edge of halfedge k of the t-th triangle stored; a boundary halfedge has none.
    const int nf = mesh.nFaces();
    std::vector<int> firstColumn(static_cast<std::size_t>(nf));
    std::vector<int> start(static_cast<std::size_t>(n) + 1, 0);
    for (int f = 0; f < nf; ++f) {
        int h = mesh.faceHalfedge(f), column = n;
        for (int k = 0; k < 3; ++k, h = mesh.next(h)) column = std::min(column, vertexIndex_[static_cast<std::size_t>(mesh.tail(h))]);
        firstColumn[static_cast<std::size_t>(f)] = column;
        ++start[static_cast<std::size_t>(column) + 1];
    }
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) start[i + 1] += start[i];
    for (int column = 0; column < n; column += kColumnsPerBlock) blockTriangles_.push_back(start[static_cast<std::size_t>(column)]);
    blockTriangles_.push_back(nf);
    triangles_.resize(static_cast<std::size_t>(nf));
    std::vector<int> weightOfHalfedge(static_cast<std::size_t>(mesh.nHalfEdges()), -1);
    for (int f = 0; f < nf; ++f) {
        const int t = start[static_cast<std::size_t>(firstColumn[static_cast<std::size_t>(f)])]++;
        int h = mesh.faceHalfedge(f);
        for (int k = 0; k < 3; ++k, h = mesh.next(h)) {
            triangles_[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)] = mesh.tail(h);
            weightOfHalfedge[static_cast<std::size_t>(h)] = 3 * t + k;
        }
    }

    // Walk around each vertex and sort its column's rows (a handful: insertion sort), keeping
    // track of which halfedge (or the diagonal, −1) owns each row.
    std::vector<std::pair<int, int>> column;  // (row, arriving halfedge or −1)
    for (int i = 0; i < n; ++i) {
        const int w = columnVertex_[static_cast<std::size_t>(i)];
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
        std::size_t slot = static_cast<std::size_t>(outer_[static_cast<std::size_t>(i)]);
        for (const auto& [row, halfedge] : column) {
            inner_[slot] = row;
            if (halfedge < 0) {
                diagonal_[static_cast<std::size_t>(i)] = static_cast<int>(slot);
                entryWeights_[slot] = {3 * nf, 3 * nf};
            } else {
                int a = weightOfHalfedge[static_cast<std::size_t>(halfedge)];
                int b = weightOfHalfedge[static_cast<std::size_t>(Mesh::flip(halfedge))];
                if (a < 0) std::swap(a, b);  // the interior side first
                if (a < 0)
                    throw std::logic_error("edge " + std::to_string(halfedge / 2) + " has no triangle on either side");
                if (b < 0) b = 3 * nf;  // a boundary edge: the zero weight after the last one
                entryWeights_[slot] = {a, b};
            }
            ++slot;
        }
    }
}

void LaplacianPattern::prepare(SparseMatrix<double>& A) const
{
    const int n = size();
    if (A.rows() != n || A.cols() != n || !A.isCompressed()) A.resize(n, n);  // keeps A's value storage
    A.resizeNonZeros(static_cast<Eigen::Index>(inner_.size()));
    // A refilled matrix has the pattern already: comparing before writing saves writing it again.
    int* outer = A.outerIndexPtr();
    for (std::size_t i = 0; i < outer_.size(); ++i)
        if (outer[i] != outer_[i]) outer[i] = outer_[i];
}

void LaplacianPattern::writeColumns(SparseMatrix<double>& A, const double* weight, double scale, const double* diagonal,
                                    int begin, int end) const
{
    const std::size_t first = static_cast<std::size_t>(outer_[static_cast<std::size_t>(begin)]);
    const std::size_t count = static_cast<std::size_t>(outer_[static_cast<std::size_t>(end)]) - first;
    int* inner = A.innerIndexPtr() + first;
    if (std::memcmp(inner, inner_.data() + first, count * sizeof(int)) != 0)
        std::memcpy(inner, inner_.data() + first, count * sizeof(int));
    double* value = A.valuePtr();
    const auto offDiagonal = [&](std::size_t from, std::size_t to, double& sum) {
        for (std::size_t k = from; k < to; ++k) {
            const auto [a, b] = entryWeights_[k];  // b: the zero weight past the last one for a boundary edge
            const double w = scale * (weight[a] + weight[b]);
            value[k] = -w;
            sum += w;
        }
    };
    for (std::size_t i = static_cast<std::size_t>(begin); i < static_cast<std::size_t>(end); ++i) {
        const std::size_t d = static_cast<std::size_t>(diagonal_[i]);
        double sum = 0.0;
        offDiagonal(static_cast<std::size_t>(outer_[i]), d, sum);
        offDiagonal(d + 1, static_cast<std::size_t>(outer_[i + 1]), sum);
        value[d] = diagonal ? sum + diagonal[columnVertex_[i]] : sum;
    }
}

LaplacianPattern::BorrowedBuffers::BorrowedBuffers(const LaplacianPattern& pattern)
    : pattern_(pattern), buffers_(&own_), locked_(pattern.buffersMutex_.try_lock())
{
    if (locked_) buffers_ = &pattern.buffers_;
}

LaplacianPattern::BorrowedBuffers::~BorrowedBuffers()
{
    if (locked_) pattern_.buffersMutex_.unlock();
}

std::size_t LaplacianPattern::bytes() const
{
    std::size_t total = sizeof(int) * (outer_.capacity() + inner_.capacity() + diagonal_.capacity() +
                                       columnVertex_.capacity() + vertexIndex_.capacity() + blockTriangles_.capacity()) +
                        sizeof(entryWeights_[0]) * entryWeights_.capacity() + sizeof(triangles_[0]) * triangles_.capacity();
    const std::unique_lock<std::mutex> lock(buffersMutex_, std::try_to_lock);  // busy: being used, and counted later
    if (lock.owns_lock()) total += sizeof(double) * (buffers_.cornerWeight.capacity() + buffers_.diagonal.capacity());
    return total;
}

}  // namespace dec
