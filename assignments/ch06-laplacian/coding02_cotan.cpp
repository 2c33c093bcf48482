#include <dec/Mesh.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 2 (notes §6.5). The cotangent of the angle opposite this halfedge, at the corner of
// its face that the halfedge does not touch. With u and v the two edge vectors leaving that
// corner, cot θ = (u · v) / |u × v|. A halfedge on a boundary loop (onBoundary()) has no
// opposite corner: return 0.
double HalfEdge::cotan() const
{
    // TODO(Coding 2)
    throw NotImplemented("Coding 2: HalfEdge::cotan");
}

}  // namespace dec
