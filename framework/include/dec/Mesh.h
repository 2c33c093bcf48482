#pragma once
// The halfedge mesh shared by every chapter.
//
// Storage is a handful of flat index arrays (no pointers), so copying a mesh copies everything
// and nothing can dangle. Halfedges 2e and 2e+1 are the two sides of edge e, which makes flip()
// free and leaves three integers per halfedge: next, tail vertex and face. Faces
// 0 .. nFaces()-1 are the real triangles; faces nFaces() .. are the virtual boundary faces, one
// per boundary loop (Mesh::boundaries()).

#include <dec/Elements.h>
#include <dec/LinearAlgebra.h>
#include <dec/MeshData.h>
#include <dec/Types.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace dec {

class LaplacianPattern;

// Range over the elements with indices [first, last).
template <class Element>
class ElementRange {
public:
    class iterator {
    public:
        using iterator_category = std::forward_iterator_tag;
        using value_type = Element;
        using difference_type = std::ptrdiff_t;
        using pointer = void;
        using reference = Element;

        iterator(const Mesh* mesh, int i) : mesh_(mesh), i_(i) {}
        Element operator*() const { return Element(mesh_, i_); }
        iterator& operator++() { ++i_; return *this; }
        bool operator==(const iterator& o) const { return i_ == o.i_; }
        bool operator!=(const iterator& o) const { return i_ != o.i_; }

    private:
        const Mesh* mesh_;
        int i_;
    };

    ElementRange(const Mesh* mesh, int first, int last) : mesh_(mesh), first_(first), last_(last) {}
    iterator begin() const { return iterator(mesh_, first_); }
    iterator end() const { return iterator(mesh_, last_); }
    int size() const { return last_ - first_; }
    Element operator[](int i) const { return Element(mesh_, first_ + i); }

private:
    const Mesh* mesh_;
    int first_, last_;
};

class Mesh {
public:
    Mesh() = default;

    // Builds the mesh from positions and counter-clockwise triangles. Throws MeshError (see
    // MeshBuilder.h) when the triangles do not form an oriented manifold surface.
    Mesh(std::vector<Vector3> positions, const std::vector<std::array<int, 3>>& triangles);

    int nVertices() const { return static_cast<int>(vertexHalfedge_.size()); }
    int nEdges() const { return static_cast<int>(halfedgeNext_.size() / 2); }
    int nFaces() const { return nRealFaces_; }  // real faces only
    int nHalfEdges() const { return static_cast<int>(halfedgeNext_.size()); }
    int nBoundaryLoops() const { return static_cast<int>(faceHalfedge_.size()) - nRealFaces_; }

    ElementRange<Vertex> vertices() const { return {this, 0, nVertices()}; }
    ElementRange<Edge> edges() const { return {this, 0, nEdges()}; }
    ElementRange<Face> faces() const { return {this, 0, nRealFaces_}; }
    ElementRange<HalfEdge> halfedges() const { return {this, 0, nHalfEdges()}; }
    // The virtual boundary faces, one per boundary loop.
    ElementRange<Face> boundaries() const { return {this, nRealFaces_, static_cast<int>(faceHalfedge_.size())}; }

    Vertex vertex(int i) const { return {this, i}; }
    Edge edge(int i) const { return {this, i}; }
    Face face(int i) const { return {this, i}; }
    HalfEdge halfedge(int i) const { return {this, i}; }

    // Topology.
    int eulerCharacteristic() const { return nVertices() - nEdges() + nFaces(); }
    int connectedComponents() const;
    // The connected component of every vertex (by vertex index), numbered 0, 1, ... in the order
    // of each component's first vertex; `count` receives how many there are.
    std::vector<int> vertexComponents(int& count) const;
    // Genus of a connected surface, from χ = 2 − 2g − b. For several components, the sum of
    // their genera.
    int genus() const;
    bool isClosed() const { return nBoundaryLoops() == 0; }

    // Geometry. Positions are kept exactly as read.
    VertexData<Vector3> position;
    // Texture coordinates (from an OBJ file's vt, or written by a parameterization).
    VertexData<Vector2> texcoord;
    bool hasTexcoords = false;

    double totalArea() const;        // sum of real face areas (computed by the framework)
    double meanEdgeLength() const;
    Vector3 boundingBoxMin() const;
    Vector3 boundingBoxMax() const;

    // Coding 1 (ch06): give each vertex a distinct row/column index 0 .. |V|-1 in vertexIndex.
    void indexVertices();
    VertexData<int> vertexIndex;

    // Coding 4 (ch06): the cotan-Laplace matrix L, |V|×|V|, positive semidefinite:
    // (L u)_i = ½ Σ_j (cot α_ij + cot β_ij)(u_i − u_j). The Laplace–Beltrami operator is
    // Δ ≈ −M⁻¹ L with M the diagonal matrix of dual areas.
    void buildLaplacian(SparseMatrix<double>& L) const;

    // Coding 5 (ch06): solve Δφ = ρ, i.e. L φ = −M (ρ − ρ̄), where ρ̄ is the area-weighted mean
    // of ρ (a closed surface admits no constant source). Returns φ with area-weighted mean 0.
    void solveScalarPoissonProblem(const VertexData<double>& rho, VertexData<double>& phi) const;

    // Coding 6 (ch06): the backward Euler operator A = M + h L for a step of size h.
    void buildFlowOperator(SparseMatrix<double>& A, double h) const;

    // Coding 7 (ch06): `steps` backward Euler steps of mean curvature flow,
    // (M + hL) f_next = M f, rebuilding the operator from the current positions every step and
    // factoring it once for the three coordinates.
    void computeImplicitMeanCurvatureFlow(double h, int steps = 1);

    // Raw connectivity, for code that needs speed or index arithmetic.
    int next(int h) const { return halfedgeNext_[static_cast<std::size_t>(h)]; }
    int tail(int h) const { return halfedgeVertex_[static_cast<std::size_t>(h)]; }
    int faceOf(int h) const { return halfedgeFace_[static_cast<std::size_t>(h)]; }
    int vertexHalfedge(int v) const { return vertexHalfedge_[static_cast<std::size_t>(v)]; }
    int faceHalfedge(int f) const { return faceHalfedge_[static_cast<std::size_t>(f)]; }
    static int flip(int h) { return h ^ 1; }

    // Bytes held by the connectivity arrays (not positions or attached data).
    std::size_t connectivityBytes() const;

    // The sparsity pattern of the vertex operators (LaplacianPattern.h) for the current
    // vertexIndex: built on first use, then kept (and shared by copies of the mesh) until
    // vertexIndex changes. Throws std::logic_error when vertexIndex is not a permutation.
    std::shared_ptr<const LaplacianPattern> laplacianPattern() const;

private:
    friend class MeshBuilder;

    mutable std::shared_ptr<const LaplacianPattern> laplacianPattern_;  // a cache: see laplacianPattern()

    std::vector<int> halfedgeNext_, halfedgeVertex_, halfedgeFace_;
    std::vector<int> vertexHalfedge_, faceHalfedge_;
    int nRealFaces_ = 0;
};

// ---- inline navigation ------------------------------------------------------------------

inline HalfEdge HalfEdge::next() const { return {mesh_, mesh_->next(index_)}; }
inline HalfEdge HalfEdge::flip() const { return {mesh_, index_ ^ 1}; }
inline Vertex HalfEdge::vertex() const { return {mesh_, mesh_->tail(index_)}; }
inline Vertex HalfEdge::tipVertex() const { return {mesh_, mesh_->tail(index_ ^ 1)}; }
inline Edge HalfEdge::edge() const { return {mesh_, index_ >> 1}; }
inline Face HalfEdge::face() const { return {mesh_, mesh_->faceOf(index_)}; }
inline bool HalfEdge::onBoundary() const { return mesh_->faceOf(index_) >= mesh_->nFaces(); }
inline Vector3 HalfEdge::vector() const
{
    return mesh_->position[tipVertex()] - mesh_->position[vertex()];
}
inline HalfEdge HalfEdge::prev() const
{
    HalfEdge h = *this;
    while (h.next() != *this) h = h.next();
    return h;
}

inline HalfEdge Vertex::halfedge() const { return {mesh_, mesh_->vertexHalfedge(index_)}; }
inline const Vector3& Vertex::position() const { return mesh_->position[*this]; }
inline HalfEdgeCycle<HalfEdge, AroundVertexStep> Vertex::outgoing() const
{
    return HalfEdgeCycle<HalfEdge, AroundVertexStep>(halfedge());
}
inline HalfEdgeCycle<Vertex, NeighbourStep> Vertex::adjacentVertices() const
{
    return HalfEdgeCycle<Vertex, NeighbourStep>(halfedge());
}
inline HalfEdgeCycle<Face, AdjacentFaceStep> Vertex::adjacentFaces() const
{
    return HalfEdgeCycle<Face, AdjacentFaceStep>(halfedge());
}

inline HalfEdge Edge::halfedge() const { return {mesh_, 2 * index_}; }
inline bool Edge::onBoundary() const
{
    return halfedge().onBoundary() || halfedge().flip().onBoundary();
}
inline double Edge::length() const { return halfedge().vector().norm(); }

inline HalfEdge Face::halfedge() const { return {mesh_, mesh_->faceHalfedge(index_)}; }
inline bool Face::isBoundary() const { return index_ >= mesh_->nFaces(); }
inline HalfEdgeCycle<HalfEdge, AroundFaceStep> Face::halfedges() const
{
    return HalfEdgeCycle<HalfEdge, AroundFaceStep>(halfedge());
}
inline HalfEdgeCycle<Vertex, FaceVertexStep> Face::vertices() const
{
    return HalfEdgeCycle<Vertex, FaceVertexStep>(halfedge());
}

}  // namespace dec
