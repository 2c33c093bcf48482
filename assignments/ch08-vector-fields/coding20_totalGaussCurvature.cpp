#include <dec/Mesh.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 20 (notes §4.3, §8.4). The total Gaussian curvature of this vertex's dual cell, its angle
// defect: 2 pi minus the sum of the tip angles of the real faces around it. A boundary vertex has
// no full turn around it: return pi minus the sum of its angles (the turning of the boundary), so
// that the sum over all vertices is 2 pi chi on every mesh (Gauss-Bonnet). For the angle between two
// edge vectors u, w, atan2(|u x w|, u . w) is accurate for every angle.
double Vertex::totalGaussCurvature() const
{
    // TODO(Coding 20)
    throw NotImplemented("Coding 20: Vertex::totalGaussCurvature");
}

}  // namespace dec
