#pragma once
// The sparsity pattern shared by the vertex operators of chapters 6-8 (the cotan Laplacian, the
// flow operator M + hL): a |V|×|V| matrix with an entry on the diagonal and one at (i, j) and
// (j, i) for every edge ij, rows and columns numbered by mesh.vertexIndex.
//
// Assembling such a matrix from triplets sorts every entry and allocates fresh memory on each
// call, which costs far more than computing the cotangents. With the pattern built once, an
// operator is written in two streaming passes: one over the triangles, in which the caller's
// function gives each triangle's three edge weights, and one over the matrix, column by
// column, writing each entry once from the weights its edge got from its two triangles. No
// entry is accumulated in place, nothing is sorted and, when the matrix already has room,
// nothing is allocated (bench/README.md measures it). Mesh::laplacianPattern() keeps one per mesh.

#include <dec/LinearAlgebra.h>
#include <dec/Mesh.h>

#include <algorithm>
#include <array>
#include <mutex>
#include <type_traits>
#include <vector>

namespace dec {

class LaplacianPattern {
public:
    // Builds the pattern of `mesh` for its current vertexIndex. Throws std::logic_error naming the
    // vertex when vertexIndex is not a permutation of 0 .. |V|-1.
    explicit LaplacianPattern(const Mesh& mesh);

    int size() const { return static_cast<int>(outer_.size()) - 1; }  // |V|
    long nonZeros() const { return static_cast<long>(inner_.size()); }  // |V| + 2|E|

    // The vertices of every real face, in the order of its halfedges from f.halfedge() (corner
    // k is the tail of halfedge k), the faces sorted by their smallest vertexIndex.
    const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }

    // What one triangle with corners a, b, c adds to an operator: a weight for each of its edges
    // ab, bc, ca (for the Laplacian, ½ cot of the angle opposite the edge), and optionally one
    // value added to the diagonal at each of its three corners (a lumped mass matrix).
    using EdgeWeights = std::array<double, 3>;
    struct TriangleTerms {
        EdgeWeights weight;
        double cornerTerm = 0.0;
    };

    // Writes A = scale · W + D with this pattern. W is the weighted graph Laplacian of the edge
    // weights w_ij, each the sum of what its (one or two) triangles give it: W_ij = −w_ij and
    // W_ii = Σ_j w_ij. D is diagonal, the sum of the corner terms at each vertex, or 0 when
    // `terms` returns EdgeWeights. terms(a, b, c) is called once per face, with the vertex
    // indices of triangles(), in that order. A's memory is reused when it has room.
    template <class Terms> void assemble(SparseMatrix<double>& A, Terms&& terms, double scale = 1.0) const;

    // True when the pattern was built for this vertexIndex (and a mesh of this size).
    bool matches(const VertexData<int>& vertexIndex) const { return vertexIndex.raw() == vertexIndex_; }

    // Bytes held by the pattern and its buffers.
    std::size_t bytes() const;

private:
    // assemble() works through the columns in blocks: the triangles whose first column is in a
    // block, then the block's columns, which no later triangle touches. The weights a column
    // gathers were then written moments before and are still in cache.
    static constexpr int kColumnsPerBlock = 512;
    int nBlocks() const { return static_cast<int>(blockTriangles_.size()) - 1; }

    // Gives A this pattern's size and outer index array (compared first, written where different).
    void prepare(SparseMatrix<double>& A) const;
    // Writes columns [begin, end) of A from the edge weights (weight 3t + k: the edge of halfedge
    // k of triangle t; one more, 0, at the end) and the diagonal additions per vertex (nullptr: none).
    void writeColumns(SparseMatrix<double>& A, const double* weight, double scale, const double* diagonal, int begin,
                      int end) const;

    // The per-call buffers live with the pattern, so refilling allocates nothing (fresh memory
    // costs a page fault per 4 KiB). A second thread, or a nested call, gets buffers of its own.
    struct Buffers {
        std::vector<double> cornerWeight, diagonal;
    };
    class BorrowedBuffers {
    public:
        explicit BorrowedBuffers(const LaplacianPattern& pattern);
        ~BorrowedBuffers();
        BorrowedBuffers(const BorrowedBuffers&) = delete;
        BorrowedBuffers& operator=(const BorrowedBuffers&) = delete;
        Buffers& operator*() { return *buffers_; }

    private:
        const LaplacianPattern& pattern_;
        Buffers own_;
        Buffers* buffers_;
        bool locked_;
    };
    mutable std::mutex buffersMutex_;
    mutable Buffers buffers_;

    std::vector<int> outer_, inner_;              // Eigen's outer and inner index arrays
    std::vector<int> diagonal_;                   // position of column i's diagonal entry
    std::vector<int> columnVertex_;               // the vertex of column i
    std::vector<std::array<int, 2>> entryWeights_;  // per off-diagonal entry: its edge's two weights 3t + k
    std::vector<std::array<int, 3>> triangles_;
    std::vector<int> blockTriangles_;             // the triangles of block b: blockTriangles_[b] ..[b + 1]
    std::vector<int> vertexIndex_;                // the numbering it was built for
};

template <class Terms> void LaplacianPattern::assemble(SparseMatrix<double>& A, Terms&& terms, double scale) const
{
    using Result = decltype(terms(0, 0, 0));
    constexpr bool withDiagonal = std::is_same_v<Result, TriangleTerms>;
    static_assert(withDiagonal || std::is_same_v<Result, EdgeWeights>,
                  "terms(a, b, c) returns LaplacianPattern::EdgeWeights or LaplacianPattern::TriangleTerms");
    BorrowedBuffers borrowed(*this);
    Buffers& buffers = *borrowed;
    buffers.cornerWeight.resize(3 * triangles_.size() + 1);
    double* w = buffers.cornerWeight.data();
    w[3 * triangles_.size()] = 0.0;  // what a boundary edge gets from its missing triangle
    double* d = nullptr;
    if constexpr (withDiagonal) {
        buffers.diagonal.assign(columnVertex_.size(), 0.0);
        d = buffers.diagonal.data();
    }
    prepare(A);
    const int n = size();
    for (int block = 0; block < nBlocks(); ++block) {
        const std::size_t last = static_cast<std::size_t>(blockTriangles_[static_cast<std::size_t>(block) + 1]);
        for (std::size_t f = static_cast<std::size_t>(blockTriangles_[static_cast<std::size_t>(block)]); f < last; ++f) {
            const auto [a, b, c] = triangles_[f];
            const Result t = terms(a, b, c);
            if constexpr (withDiagonal) {
                w[3 * f] = t.weight[0];
                w[3 * f + 1] = t.weight[1];
                w[3 * f + 2] = t.weight[2];
                d[a] += t.cornerTerm;
                d[b] += t.cornerTerm;
                d[c] += t.cornerTerm;
            } else {
                w[3 * f] = t[0];
                w[3 * f + 1] = t[1];
                w[3 * f + 2] = t[2];
            }
        }
        writeColumns(A, w, scale, d, block * kColumnsPerBlock, std::min(n, (block + 1) * kColumnsPerBlock));
    }
}

}  // namespace dec
