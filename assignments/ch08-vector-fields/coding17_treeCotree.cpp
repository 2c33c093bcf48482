#include <dec/NotImplemented.h>
#include <dec/TreeCotree.h>

namespace dec {

// Coding 17 (notes §8.2.1, Algorithm 3). A spanning tree of the primal graph (vertices and edges)
// by any-first search from vertex 0: put the root in a bag (std::queue or std::stack); until the bag
// is empty take a vertex out and, for each outgoing halfedge h whose tip has not been reached yet,
// record primalParent[h.tipVertex()] = h and put the tip in the bag. The root keeps an invalid
// HalfEdge(). Start by clearing primalParent (fill(HalfEdge())).
void TreeCotree::buildPrimalSpanningTree()
{
    // TODO(Coding 17)
    throw NotImplemented("Coding 17: TreeCotree::buildPrimalSpanningTree");
}

// Coding 17 (notes §8.2.1, Algorithm 4). A spanning tree of the dual graph (faces, and the dual
// edges between them) from face 0 that never crosses an edge of the primal tree (inPrimalTree).
// Leaving face f through its halfedge h enters g = h.flip().face(); record dualParent[g] = h.flip(),
// the halfedge of g whose dual edge runs from f into g.
void TreeCotree::buildDualSpanningCoTree()
{
    // TODO(Coding 17)
    throw NotImplemented("Coding 17: TreeCotree::buildDualSpanningCoTree");
}

// Coding 17 (notes §8.2.1, Algorithm 4). One generator per edge e that is in neither tree: a dual
// loop (OneForms.h) that crosses e along its dual edge (the step e.halfedge(), from the face of
// e.halfedge().flip() into the face of e.halfedge()), climbs the cotree from there towards the root
// and comes back down to the face it started from. Stopping at the two paths' first common face
// makes the loop simple. Going from a face g up to its parent is the step dualParent[g].flip();
// coming down into g is the step dualParent[g]. Clear generators first.
void TreeCotree::buildCycles()
{
    // TODO(Coding 17)
    throw NotImplemented("Coding 17: TreeCotree::buildCycles");
}

}  // namespace dec
