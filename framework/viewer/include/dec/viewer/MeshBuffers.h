#pragma once
// The arrays the renderer uploads to the GPU, built on the CPU (and testable without a GL
// context): interleaved vertex data with triangle and edge index lists, and coloured points for
// lines and markers.

#include <dec/Mesh.h>
#include <dec/viewer/Scene.h>

#include <vector>

namespace dec::viewer {

// Floats per surface vertex: position (3), normal (3), scalar (1), texture coordinates (2).
constexpr int kSurfaceVertexFloats = 9;
// Floats per line or marker vertex: position (3), colour (3).
constexpr int kColoredPointFloats = 6;

struct SurfaceGeometry {
    std::vector<float> vertices;       // kSurfaceVertexFloats per vertex
    std::vector<unsigned> triangles;   // three vertex numbers per real face
    std::vector<unsigned> edges;       // two vertex numbers per edge, for the wireframe
    int vertexCount() const { return static_cast<int>(vertices.size()) / kSurfaceVertexFloats; }
};

// One GPU vertex per mesh vertex, so each is shaded once. When the coloring has one value per
// face, every face gets three vertices of its own instead (and its edges are listed per face).
// `normals` has one entry per mesh vertex; the scalar is the coloring's value (NaN where missing).
SurfaceGeometry surfaceGeometry(const Mesh& mesh, const std::vector<Vector3>& normals, const SurfaceColoring& coloring);
// The same at the 2D positions `plane` (z = 0, normal +z), for the flat view.
SurfaceGeometry planeGeometry(const Mesh& mesh, const std::vector<Vector2>& plane, const SurfaceColoring& coloring);

std::vector<float> lineVertices(const LineSet& lines);
std::vector<float> markerVertices(const MarkerSet& markers);

}  // namespace dec::viewer
