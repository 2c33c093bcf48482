#include <dec/Mesh.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 3 (notes §6.5). The area of this triangle, half the length of the cross product of
// two of its edge vectors. A virtual boundary face (isBoundary()) has area 0.
double Face::area() const
{
    // TODO(Coding 3)
    throw NotImplemented("Coding 3: Face::area");
}

// Coding 3 (notes §6.5). The barycentric dual area of this vertex: one third of the total area
// of the real faces around it (skip boundary faces).
double Vertex::dualArea() const
{
    // TODO(Coding 3)
    throw NotImplemented("Coding 3: Vertex::dualArea");
}

}  // namespace dec
