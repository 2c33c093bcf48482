#pragma once
// Reading and writing Wavefront OBJ files (positions, triangles, optional vt texture
// coordinates). Every problem with a file is reported as a MeshError whose message starts with
// "FILE:LINE:" (or "FILE:" when no line applies) and says what is wrong in one line. Messages
// number vertices and faces as the file does: vertex N is the N-th `v` statement, face N the
// N-th `f` statement, both from 1.
//
// Accepted: lines ending in \n, \r\n or \r; comments (# at the start of a word); corners written
// v, v/vt, v//vn or v/vt/vn, with negative indices counting back from the last element defined
// so far; faces in any number of o/g groups; a leading UTF-8 byte order mark. Normals, materials,
// lines and free-form geometry are ignored. Coordinates are read correctly rounded, so a file
// written by writeOBJ reads back bit for bit.
// Refused: a missing, unreadable or non-regular file; an empty file or one without faces; NUL
// bytes; anything that is not a decimal number where a coordinate belongs, and NaN or infinite
// coordinates; malformed, zero, out-of-range or repeated indices; non-triangular faces (unless
// ReadOptions::triangulate); and what MeshBuilder refuses (non-manifold edges and vertices,
// duplicate faces, inconsistent orientation, non-orientable surfaces).
// Warned about: zero-area faces, vertices no face uses (dropped), unknown statements, texture
// coordinates given for only some corners (ignored) and seams (each vertex keeps its first).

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

// Reads an OBJ file. Throws MeshError with a one-line message on any error; when MeshBuilder found
// the problem, problem() says which (its face is the 0-based index of the OBJ face).
ReadResult readOBJ(const std::string& path, const ReadOptions& options = {});
// The same for the contents of an OBJ file already in memory; `name` stands for the file in messages.
ReadResult readOBJText(const std::string& text, const std::string& name, const ReadOptions& options = {});
// Shorthand: the mesh only, warnings dropped.
Mesh loadMesh(const std::string& path, const ReadOptions& options = {});

// Writes positions, faces and, when mesh.hasTexcoords, one vt per vertex. Values are written
// with 17 significant digits, so reading back gives the same doubles. Throws MeshError when the
// file cannot be written.
void writeOBJ(const Mesh& mesh, const std::string& path);
std::string toOBJ(const Mesh& mesh);

}  // namespace dec
