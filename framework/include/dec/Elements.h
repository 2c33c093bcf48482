#pragma once
// Mesh elements as small value handles: a mesh pointer and an index. Handles stay valid as long
// as their mesh lives; they hold no data of their own, so nothing breaks when a container grows.
//
// Conventions used throughout the project:
//  - Every edge has exactly two halfedges, halfedge 2e and 2e+1. Edge e is oriented like its
//    halfedge 2e (Edge::halfedge()), from its tail vertex to its tip; that orientation is the
//    sign convention of primal 1-forms (values on edges) and of d0.
//  - Real faces are triangles listed counter-clockwise (their normal by the right-hand rule).
//    Each boundary loop is one virtual boundary face; its halfedges have onBoundary() == true.
//  - The dual edge of e crosses e from the face of halfedge(e).flip() to the face of
//    halfedge(e) (a quarter turn of e counter-clockwise), the sign convention of dual 1-forms.

#include <dec/Types.h>

#include <cstddef>
#include <iterator>

namespace dec {

class Mesh;
class HalfEdge;
class Vertex;
class Edge;
class Face;

class HalfEdge {
public:
    HalfEdge() = default;
    HalfEdge(const Mesh* mesh, int index) : mesh_(mesh), index_(index) {}

    int index() const { return index_; }
    const Mesh& mesh() const { return *mesh_; }
    bool isValid() const { return mesh_ != nullptr && index_ >= 0; }

    HalfEdge next() const;   // the next halfedge around the same face
    HalfEdge prev() const;   // the previous one (walks the face: O(degree))
    HalfEdge flip() const;   // the opposite halfedge of the same edge
    Vertex vertex() const;   // the tail: the vertex this halfedge leaves
    Vertex tipVertex() const;  // the vertex it points to
    Edge edge() const;
    Face face() const;       // a real face, or a virtual boundary face
    bool onBoundary() const; // true when face() is a virtual boundary face

    Vector3 vector() const;  // tip position minus tail position

    // Coding 2 (ch06): cotangent of the angle opposite this halfedge in its face; 0 when
    // onBoundary() (a boundary face contributes no angle).
    double cotan() const;

    bool operator==(const HalfEdge& o) const { return index_ == o.index_ && mesh_ == o.mesh_; }
    bool operator!=(const HalfEdge& o) const { return !(*this == o); }
    bool operator<(const HalfEdge& o) const { return index_ < o.index_; }

private:
    const Mesh* mesh_ = nullptr;
    int index_ = -1;
};

// Range over the halfedges of a cycle, e.g. those leaving a vertex or those of a face.
template <class Element, class Step>
class HalfEdgeCycle {
public:
    class iterator {
    public:
        using iterator_category = std::forward_iterator_tag;
        using value_type = Element;
        using difference_type = std::ptrdiff_t;
        using pointer = void;
        using reference = Element;

        iterator(HalfEdge current, bool started) : current_(current), started_(started) {}
        Element operator*() const { return Step::project(current_); }
        iterator& operator++() { current_ = Step::advance(current_); started_ = true; return *this; }
        bool operator==(const iterator& o) const { return started_ == o.started_ && current_ == o.current_; }
        bool operator!=(const iterator& o) const { return !(*this == o); }

    private:
        HalfEdge current_;
        bool started_;
    };

    explicit HalfEdgeCycle(HalfEdge start) : start_(start) {}
    iterator begin() const { return iterator(start_, !start_.isValid()); }
    iterator end() const { return iterator(start_, true); }

private:
    HalfEdge start_;
};

struct AroundVertexStep;  // outgoing halfedge -> next outgoing halfedge (clockwise)
struct AroundFaceStep;    // halfedge -> next halfedge in the face
struct NeighbourStep;     // outgoing halfedge, seen as its tip vertex
struct AdjacentFaceStep;  // outgoing halfedge, seen as its face (may be a boundary face)
struct FaceVertexStep;    // face halfedge, seen as its tail vertex

class Vertex {
public:
    Vertex() = default;
    Vertex(const Mesh* mesh, int index) : mesh_(mesh), index_(index) {}

    int index() const { return index_; }
    const Mesh& mesh() const { return *mesh_; }

    HalfEdge halfedge() const;       // one outgoing halfedge
    const Vector3& position() const;
    bool onBoundary() const;         // touches a boundary loop
    int degree() const;              // number of incident edges

    HalfEdgeCycle<HalfEdge, AroundVertexStep> outgoing() const;
    HalfEdgeCycle<Vertex, NeighbourStep> adjacentVertices() const;
    // Incident faces, virtual boundary faces included: test Face::isBoundary() to skip them.
    HalfEdgeCycle<Face, AdjacentFaceStep> adjacentFaces() const;

    // Chapter 5: unit vertex normals under five weightings.
    Vector3 normalEquallyWeighted() const;
    Vector3 normalAreaWeighted() const;
    Vector3 normalAngleWeighted() const;
    Vector3 normalMeanCurvature() const;
    Vector3 normalSphereInscribed() const;

    // Coding 3 (ch06): barycentric dual area, one third of the areas of the incident real faces.
    double dualArea() const;

    // Coding 20 (ch08): angle defect 2π − Σ (tip angles at this vertex) of an interior vertex;
    // π − Σ at a boundary vertex, so that the sum over all vertices is 2πχ.
    double totalGaussCurvature() const;

    bool operator==(const Vertex& o) const { return index_ == o.index_ && mesh_ == o.mesh_; }
    bool operator!=(const Vertex& o) const { return !(*this == o); }
    bool operator<(const Vertex& o) const { return index_ < o.index_; }

private:
    const Mesh* mesh_ = nullptr;
    int index_ = -1;
};

class Edge {
public:
    Edge() = default;
    Edge(const Mesh* mesh, int index) : mesh_(mesh), index_(index) {}

    int index() const { return index_; }
    const Mesh& mesh() const { return *mesh_; }

    HalfEdge halfedge() const;  // halfedge 2e: gives the edge its orientation
    bool onBoundary() const;    // one of its halfedges lies in a boundary face
    double length() const;

    bool operator==(const Edge& o) const { return index_ == o.index_ && mesh_ == o.mesh_; }
    bool operator!=(const Edge& o) const { return !(*this == o); }
    bool operator<(const Edge& o) const { return index_ < o.index_; }

private:
    const Mesh* mesh_ = nullptr;
    int index_ = -1;
};

class Face {
public:
    Face() = default;
    Face(const Mesh* mesh, int index) : mesh_(mesh), index_(index) {}

    int index() const { return index_; }
    const Mesh& mesh() const { return *mesh_; }

    HalfEdge halfedge() const;
    bool isBoundary() const;  // a virtual face standing for one boundary loop
    int degree() const;       // 3 for real faces, the loop length for boundary faces

    HalfEdgeCycle<HalfEdge, AroundFaceStep> halfedges() const;
    HalfEdgeCycle<Vertex, FaceVertexStep> vertices() const;

    Vector3 normal() const;    // unit normal of a real face (right-hand rule)
    Vector3 centroid() const;  // mean of its vertex positions

    // Coding 3 (ch06): area of a real triangle; 0 for a boundary face.
    double area() const;

    bool operator==(const Face& o) const { return index_ == o.index_ && mesh_ == o.mesh_; }
    bool operator!=(const Face& o) const { return !(*this == o); }
    bool operator<(const Face& o) const { return index_ < o.index_; }

private:
    const Mesh* mesh_ = nullptr;
    int index_ = -1;
};

struct AroundVertexStep {
    static HalfEdge advance(HalfEdge h) { return h.flip().next(); }
    static HalfEdge project(HalfEdge h) { return h; }
};
struct AroundFaceStep {
    static HalfEdge advance(HalfEdge h) { return h.next(); }
    static HalfEdge project(HalfEdge h) { return h; }
};
struct NeighbourStep {
    static HalfEdge advance(HalfEdge h) { return h.flip().next(); }
    static Vertex project(HalfEdge h) { return h.tipVertex(); }
};
struct AdjacentFaceStep {
    static HalfEdge advance(HalfEdge h) { return h.flip().next(); }
    static Face project(HalfEdge h) { return h.face(); }
};
struct FaceVertexStep {
    static HalfEdge advance(HalfEdge h) { return h.next(); }
    static Vertex project(HalfEdge h) { return h.vertex(); }
};

}  // namespace dec
