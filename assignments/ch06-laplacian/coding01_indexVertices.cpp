#include <dec/Mesh.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 1 (notes §6.4). Give every vertex its own row/column number: afterwards
// vertexIndex[v] is a distinct integer in 0 .. |V|-1 for each vertex v. Matrices built later
// (the Laplacian, the flow operator) use vertexIndex to find a vertex's row.
void Mesh::indexVertices()
{
    // TODO(Coding 1)
    throw NotImplemented("Coding 1: Mesh::indexVertices");
}

}  // namespace dec
