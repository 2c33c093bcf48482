#pragma once
// Loading a mesh named on a command line: warnings go to stderr, errors propagate as MeshError.

#include <dec/MeshIO.h>

#include <string>

namespace dec::cli {

Mesh loadMeshVerbose(const std::string& path, bool triangulate = false);

// Throws, naming the file and the component count, unless the mesh is one connected surface;
// `computed` says what needs that ("harmonic bases are computed").
void requireConnected(const Mesh& mesh, const std::string& path, const std::string& computed);

}  // namespace dec::cli
