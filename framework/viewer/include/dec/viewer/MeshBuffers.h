#pragma once
// The interleaved float arrays the renderer uploads to the GPU, built on the CPU (and testable
// without a GL context). Triangles are sent as separate corners so a corner can carry per-face
// data (face values, flat positions) and the shader can derive barycentric coordinates.

#include <dec/Mesh.h>
#include <dec/viewer/Scene.h>

#include <vector>

namespace dec::viewer {

// Floats per surface corner: position (3), normal (3), scalar (1), texture coordinates (2).
constexpr int kSurfaceCornerFloats = 9;
// Floats per line or marker vertex: position (3), colour (3).
constexpr int kColoredPointFloats = 6;

// Corners of every real face in Face::vertices() order. `normals` has one entry per vertex; the
// scalar is the coloring's vertex or face value (NaN where it has none).
std::vector<float> surfaceCorners(const Mesh& mesh, const std::vector<Vector3>& normals, const SurfaceColoring& coloring);
// The same corners at the 2D positions `plane` (z = 0, normal +z), for the flat view.
std::vector<float> planeCorners(const Mesh& mesh, const std::vector<Vector2>& plane, const SurfaceColoring& coloring);

std::vector<float> lineVertices(const LineSet& lines);
std::vector<float> markerVertices(const MarkerSet& markers);

}  // namespace dec::viewer
