#include "LoadMesh.h"

#include <iostream>

namespace dec::cli {

Mesh loadMeshVerbose(const std::string& path, bool triangulate)
{
    ReadOptions options;
    options.triangulate = triangulate;
    ReadResult result = readOBJ(path, options);
    for (const std::string& w : result.warnings) std::cerr << w << '\n';
    return std::move(result.mesh);
}

}  // namespace dec::cli
