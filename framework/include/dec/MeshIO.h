#pragma once
// Reading and writing Wavefront OBJ files (positions, triangles, optional vt texture
// coordinates). Every problem with a file is reported as a MeshError whose message starts with
// "FILE:LINE:" (or "FILE:" when no line applies) and says what is wrong in one line.

#include <dec/Mesh.h>
#include <dec/MeshBuilder.h>

#include <string>
#include <vector>

namespace dec {

struct ReadOptions {
    // Split polygons with more than three vertices into triangles (a fan) instead of refusing.
    bool triangulate = false;
};

struct ReadResult {
    Mesh mesh;
    std::vector<std::string> warnings;  // "FILE:LINE: ..." lines, already formatted
};

// Reads an OBJ file. Throws MeshError with a one-line message on any error.
ReadResult readOBJ(const std::string& path, const ReadOptions& options = {});
// Shorthand: the mesh only, warnings dropped.
Mesh loadMesh(const std::string& path, const ReadOptions& options = {});

// Writes positions, faces and, when mesh.hasTexcoords, one vt per vertex. Values are written
// with 17 significant digits, so reading back gives the same doubles. Throws MeshError when the
// file cannot be written.
void writeOBJ(const Mesh& mesh, const std::string& path);
std::string toOBJ(const Mesh& mesh);

}  // namespace dec
