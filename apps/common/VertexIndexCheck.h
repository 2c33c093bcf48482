#pragma once
// Programs that build matrices call Mesh::indexVertices() (an exercise) and then this, so a
// wrong numbering is reported in one line instead of corrupting a matrix.

#include <dec/Mesh.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace dec::cli {

// Throws std::runtime_error unless mesh.vertexIndex numbers the vertices 0 .. |V|-1, each once.
inline void requireVertexPermutation(const Mesh& mesh)
{
    const int n = mesh.nVertices();
    if (static_cast<int>(mesh.vertexIndex.size()) != n)
        throw std::runtime_error("indexVertices (Coding 1): vertexIndex has " + std::to_string(mesh.vertexIndex.size()) +
                                 " entries for " + std::to_string(n) + " vertices");
    std::vector<int> owner(static_cast<std::size_t>(n), -1);
    for (Vertex v : mesh.vertices()) {
        const int i = mesh.vertexIndex[v];
        if (i < 0 || i >= n)
            throw std::runtime_error("indexVertices (Coding 1): vertex " + std::to_string(v.index()) + " has index " +
                                     std::to_string(i) + ", outside 0.." + std::to_string(n - 1));
        if (owner[static_cast<std::size_t>(i)] >= 0)
            throw std::runtime_error("indexVertices (Coding 1): vertices " + std::to_string(owner[static_cast<std::size_t>(i)]) +
                                     " and " + std::to_string(v.index()) + " both have index " + std::to_string(i));
        owner[static_cast<std::size_t>(i)] = v.index();
    }
}

// The vertex of each row: the inverse of vertexIndex (call requireVertexPermutation first).
inline std::vector<int> vertexOfRow(const Mesh& mesh)
{
    std::vector<int> vertex(static_cast<std::size_t>(mesh.nVertices()));
    for (Vertex v : mesh.vertices()) vertex[static_cast<std::size_t>(mesh.vertexIndex[v])] = v.index();
    return vertex;
}

}  // namespace dec::cli
