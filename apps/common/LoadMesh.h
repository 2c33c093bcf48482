#pragma once
// Loading a mesh named on a command line: warnings go to stderr, errors propagate as MeshError.

#include <dec/MeshIO.h>

#include <string>

namespace dec::cli {

Mesh loadMeshVerbose(const std::string& path, bool triangulate = false);

}  // namespace dec::cli
