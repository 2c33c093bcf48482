#pragma once
// Coding 17 (notes §8.2.1): homology generators of a closed surface by tree-cotree decomposition.
// A spanning tree T of primal edges, a spanning tree T* of dual edges that cross no edge of T, and
// one dual loop for every edge that is neither in T nor crossed by T*: on a closed surface of genus
// g exactly 2g of them, each a generator of the first homology group. Loops follow the conventions
// of OneForms.h (DualLoop).

#include <dec/Mesh.h>
#include <dec/OneForms.h>

#include <stdexcept>
#include <vector>

namespace dec {

class TreeCotree {
public:
    // Sizes the containers. Throws std::invalid_argument unless the mesh is closed.
    explicit TreeCotree(const Mesh& mesh);

    // The three steps in order.
    void build();

    // Coding 17. Fills primalParent: a breadth- or depth-first spanning tree of the vertices rooted at
    // vertex 0; primalParent[v] is the halfedge from v's parent to v (invalid at the root).
    void buildPrimalSpanningTree();
    // Coding 17. Fills dualParent: a spanning tree of the faces rooted at face 0 whose dual edges cross
    // no edge of the primal tree; dualParent[f] is the halfedge h with h.face() == f whose dual runs
    // from the parent face h.flip().face() into f (invalid at the root).
    void buildDualSpanningCoTree();
    // Coding 17. Fills generators: for each edge in neither tree, the dual loop that crosses it along
    // its dual edge and returns through the cotree.
    void buildCycles();

    // Whether e is an edge of the primal tree, and whether its dual edge is in the cotree.
    bool inPrimalTree(Edge e) const;
    bool inDualTree(Edge e) const;

    const Mesh& mesh;
    VertexData<HalfEdge> primalParent;
    FaceData<HalfEdge> dualParent;
    std::vector<DualLoop> generators;
};

inline TreeCotree::TreeCotree(const Mesh& mesh_)
    : mesh(mesh_), primalParent(static_cast<std::size_t>(mesh_.nVertices())),
      dualParent(static_cast<std::size_t>(mesh_.nFaces()))
{
    if (!mesh.isClosed())
        throw std::invalid_argument("tree-cotree needs a closed surface; this mesh has " +
                                    std::to_string(mesh.nBoundaryLoops()) + " boundary loop(s)");
}

inline void TreeCotree::build()
{
    buildPrimalSpanningTree();
    buildDualSpanningCoTree();
    buildCycles();
}

inline bool TreeCotree::inPrimalTree(Edge e) const
{
    const HalfEdge h = e.halfedge();
    return primalParent[h.tipVertex()] == h || primalParent[h.vertex()] == h.flip();
}

inline bool TreeCotree::inDualTree(Edge e) const
{
    const HalfEdge h = e.halfedge();
    return dualParent[h.face()] == h || dualParent[h.flip().face()] == h.flip();
}

}  // namespace dec
