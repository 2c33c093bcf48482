#pragma once
// The sparsity pattern shared by the vertex operators of chapters 6-8 (the cotan Laplacian, the
// flow operator M + hL, the conformal energy): a |V|×|V| matrix with an entry on the diagonal
// and one at (i, j) and (j, i) for every edge ij, rows and columns numbered by mesh.vertexIndex.
//
// Assembling such a matrix from triplets sorts every entry and allocates fresh memory on each
// call, which costs far more than computing the cotangents. With the pattern built once, an
// operator is filled in place: every halfedge and every vertex knows the position of its entry
// in the matrix's value array (Eigen's compressed column storage), so refilling after the
// positions moved is one pass over the mesh. Mesh::laplacianPattern() keeps one per mesh.

#include <dec/LinearAlgebra.h>
#include <dec/Mesh.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace dec {

class LaplacianPattern {
public:
    // Builds the pattern of `mesh` for its current vertexIndex. Throws std::logic_error naming the
    // vertex when vertexIndex is not a permutation of 0 .. |V|-1.
    explicit LaplacianPattern(const Mesh& mesh);

    int size() const { return static_cast<int>(outer_.size()) - 1; }  // |V|
    long nonZeros() const { return static_cast<long>(inner_.size()); }  // |V| + 2|E|

    // Position in valuePtr() of the entry (row of h's tail, column of h's tip).
    int entry(HalfEdge h) const { return halfedgeEntry_[static_cast<std::size_t>(h.index())]; }
    // Position in valuePtr() of the diagonal entry of vertex v.
    int entry(Vertex v) const { return vertexEntry_[static_cast<std::size_t>(v.index())]; }

    // True when the pattern was built for this vertexIndex (and a mesh of this size).
    bool matches(const VertexData<int>& vertexIndex) const { return vertexIndex.raw() == vertexIndex_; }

    // Gives A this pattern with every value 0. A's memory is reused when it already has room,
    // so refilling the same matrix allocates nothing.
    template <class T> void shape(SparseMatrix<T>& A) const;

    // Bytes held by the pattern.
    std::size_t bytes() const;

private:
    std::vector<int> outer_, inner_;       // Eigen's outer and inner index arrays
    std::vector<int> halfedgeEntry_, vertexEntry_;
    std::vector<int> vertexIndex_;         // the numbering it was built for
};

template <class T> void LaplacianPattern::shape(SparseMatrix<T>& A) const
{
    const int n = size();
    if (A.rows() != n || A.cols() != n || !A.isCompressed()) A.resize(n, n);  // keeps A's value storage
    A.resizeNonZeros(static_cast<Eigen::Index>(inner_.size()));
    std::memcpy(A.outerIndexPtr(), outer_.data(), outer_.size() * sizeof(int));
    std::memcpy(A.innerIndexPtr(), inner_.data(), inner_.size() * sizeof(int));
    std::fill_n(A.valuePtr(), inner_.size(), T(0));
}

}  // namespace dec
