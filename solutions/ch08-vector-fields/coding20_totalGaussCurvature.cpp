#include <dec/Mesh.h>

#include <cmath>

namespace dec {

double Vertex::totalGaussCurvature() const
{
    double angles = 0.0;
    for (HalfEdge h : outgoing()) {
        if (h.onBoundary()) continue;
        const Vector3 u = h.vector();
        const Vector3 w = -h.next().next().vector();  // from this vertex to the face's third corner
        angles += std::atan2(u.cross(w).norm(), u.dot(w));
    }
    return (onBoundary() ? PI : 2.0 * PI) - angles;
}

}  // namespace dec
