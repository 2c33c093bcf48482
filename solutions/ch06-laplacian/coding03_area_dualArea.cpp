#include <dec/Mesh.h>

namespace dec {

double Face::area() const
{
    if (isBoundary()) return 0.0;
    const HalfEdge h = halfedge();
    return 0.5 * h.vector().cross(h.next().vector()).norm();
}

double Vertex::dualArea() const
{
    double sum = 0.0;
    for (Face f : adjacentFaces())
        if (!f.isBoundary()) sum += f.area();
    return sum / 3.0;
}

}  // namespace dec
