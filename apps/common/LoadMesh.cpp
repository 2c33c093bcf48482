#include "LoadMesh.h"

#include <iostream>
#include <stdexcept>

namespace dec::cli {

Mesh loadMeshVerbose(const std::string& path, bool triangulate)
{
    ReadOptions options;
    options.triangulate = triangulate;
    ReadResult result = readOBJ(path, options);
    for (const std::string& w : result.warnings) std::cerr << w << '\n';
    return std::move(result.mesh);
}

void requireConnected(const Mesh& mesh, const std::string& path, const std::string& computed)
{
    if (mesh.connectedComponents() != 1)
        throw std::runtime_error(path + ": has " + std::to_string(mesh.connectedComponents()) + " connected components; " +
                                 computed + " for one connected surface");
}

}  // namespace dec::cli
