#include <dec/Mesh.h>

namespace dec {

double HalfEdge::cotan() const
{
    if (onBoundary()) return 0.0;
    // The opposite corner is where next() ends and next().next() starts.
    const Vector3 toTail = next().next().vector();  // corner -> tail of this halfedge
    const Vector3 toTip = -next().vector();         // corner -> tip of this halfedge
    return toTail.dot(toTip) / toTail.cross(toTip).norm();
}

}  // namespace dec
