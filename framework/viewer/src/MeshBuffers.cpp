#include <dec/viewer/MeshBuffers.h>

#include <limits>

namespace dec::viewer {
namespace {

double valueOf(const SurfaceColoring& coloring, SurfaceColoring::Source source, int index)
{
    if (coloring.source != source || index >= static_cast<int>(coloring.values.size()))
        return std::numeric_limits<double>::quiet_NaN();
    return coloring.values[static_cast<std::size_t>(index)];
}

void appendVertex(std::vector<float>& out, const Vector3& p, const Vector3& n, double scalar, const Vector2& uv)
{
    out.insert(out.end(), {float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z()),
                           static_cast<float>(scalar), float(uv.x()), float(uv.y())});
}

template <class PositionOf, class NormalOf>
SurfaceGeometry geometry(const Mesh& mesh, const SurfaceColoring& coloring, PositionOf position, NormalOf normal)
{
    using Source = SurfaceColoring::Source;
    SurfaceGeometry g;
    auto uv = [&](Vertex v) { return mesh.hasTexcoords ? mesh.texcoord[v] : Vector2(0, 0); };
    if (coloring.source == Source::FaceScalar) {
        g.vertices.reserve(static_cast<std::size_t>(mesh.nFaces()) * 3 * kSurfaceVertexFloats);
        unsigned next = 0;
        for (Face f : mesh.faces()) {
            const double value = valueOf(coloring, Source::FaceScalar, f.index());
            for (Vertex v : f.vertices()) appendVertex(g.vertices, position(v), normal(v), value, uv(v));
            g.triangles.insert(g.triangles.end(), {next, next + 1, next + 2});
            g.edges.insert(g.edges.end(), {next, next + 1, next + 1, next + 2, next + 2, next});
            next += 3;
        }
        return g;
    }
    g.vertices.reserve(static_cast<std::size_t>(mesh.nVertices()) * kSurfaceVertexFloats);
    for (Vertex v : mesh.vertices())
        appendVertex(g.vertices, position(v), normal(v), valueOf(coloring, Source::VertexScalar, v.index()), uv(v));
    g.triangles.reserve(static_cast<std::size_t>(mesh.nFaces()) * 3);
    for (Face f : mesh.faces())
        for (Vertex v : f.vertices()) g.triangles.push_back(static_cast<unsigned>(v.index()));
    g.edges.reserve(static_cast<std::size_t>(mesh.nEdges()) * 2);
    for (Edge e : mesh.edges())
        g.edges.insert(g.edges.end(), {static_cast<unsigned>(e.halfedge().vertex().index()),
                                       static_cast<unsigned>(e.halfedge().tipVertex().index())});
    return g;
}

}  // namespace

SurfaceGeometry surfaceGeometry(const Mesh& mesh, const std::vector<Vector3>& normals, const SurfaceColoring& coloring)
{
    return geometry(
        mesh, coloring, [&](Vertex v) { return mesh.position[v]; },
        [&](Vertex v) {
            const std::size_t i = static_cast<std::size_t>(v.index());
            return i < normals.size() ? normals[i] : Vector3(0, 0, 1);
        });
}

SurfaceGeometry planeGeometry(const Mesh& mesh, const std::vector<Vector2>& plane, const SurfaceColoring& coloring)
{
    return geometry(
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
