#include <dec/Mesh.h>

namespace dec {

void Mesh::indexVertices()
{
    vertexIndex = VertexData<int>(static_cast<std::size_t>(nVertices()));
    int next = 0;
    for (Vertex v : vertices()) vertexIndex[v] = next++;
}

}  // namespace dec
