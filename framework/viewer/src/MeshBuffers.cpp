#include <dec/viewer/MeshBuffers.h>

#include <limits>

namespace dec::viewer {
namespace {

float scalarAt(const SurfaceColoring& coloring, int vertex, int face)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double value = nan;
    if (coloring.source == SurfaceColoring::Source::VertexScalar && vertex < static_cast<int>(coloring.values.size()))
        value = coloring.values[static_cast<std::size_t>(vertex)];
    if (coloring.source == SurfaceColoring::Source::FaceScalar && face < static_cast<int>(coloring.values.size()))
        value = coloring.values[static_cast<std::size_t>(face)];
    return static_cast<float>(value);
}

template <class PositionOf, class NormalOf>
std::vector<float> corners(const Mesh& mesh, const SurfaceColoring& coloring, PositionOf position, NormalOf normal)
{
    std::vector<float> out;
    out.reserve(static_cast<std::size_t>(mesh.nFaces()) * 3 * kSurfaceCornerFloats);
    for (Face f : mesh.faces()) {
        for (Vertex v : f.vertices()) {
            const Vector3 p = position(v);
            const Vector3 n = normal(v);
            const Vector2 uv = mesh.hasTexcoords ? mesh.texcoord[v] : Vector2(0, 0);
            out.insert(out.end(), {float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z()),
                                   scalarAt(coloring, v.index(), f.index()), float(uv.x()), float(uv.y())});
        }
    }
    return out;
}

}  // namespace

std::vector<float> surfaceCorners(const Mesh& mesh, const std::vector<Vector3>& normals, const SurfaceColoring& coloring)
{
    return corners(
        mesh, coloring, [&](Vertex v) { return mesh.position[v]; },
        [&](Vertex v) {
            const std::size_t i = static_cast<std::size_t>(v.index());
            return i < normals.size() ? normals[i] : Vector3(0, 0, 1);
        });
}

std::vector<float> planeCorners(const Mesh& mesh, const std::vector<Vector2>& plane, const SurfaceColoring& coloring)
{
    return corners(
        mesh, coloring,
        [&](Vertex v) {
            const std::size_t i = static_cast<std::size_t>(v.index());
            return i < plane.size() ? Vector3(plane[i].x(), plane[i].y(), 0.0) : Vector3::Zero();
        },
        [](Vertex) { return Vector3(0, 0, 1); });
}

namespace {

std::vector<float> coloredPoints(const std::vector<Vector3>& points, const std::vector<glm::vec3>& colors)
{
    std::vector<float> out;
    out.reserve(points.size() * kColoredPointFloats);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const glm::vec3 c = i < colors.size() ? colors[i] : glm::vec3(0.0f);
        out.insert(out.end(), {float(points[i].x()), float(points[i].y()), float(points[i].z()), c.r, c.g, c.b});
    }
    return out;
}

}  // namespace

std::vector<float> lineVertices(const LineSet& lines) { return coloredPoints(lines.points, lines.colors); }
std::vector<float> markerVertices(const MarkerSet& markers) { return coloredPoints(markers.positions, markers.colors); }

}  // namespace dec::viewer
