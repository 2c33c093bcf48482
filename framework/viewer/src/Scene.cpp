#include <dec/viewer/Scene.h>

#include <dec/Mesh.h>

#include <cmath>

namespace dec::viewer {

void LineSet::add(const Vector3& a, const Vector3& b, const glm::vec3& color)
{
    points.push_back(a);
    points.push_back(b);
    colors.push_back(color);
    colors.push_back(color);
}

void LineSet::addArrow(const Vector3& base, const Vector3& vector, const Vector3& normal, const glm::vec3& color)
{
    const double length = vector.norm();
    if (!(length > 0.0) || !std::isfinite(length)) return;
    const Vector3 tip = base + vector;
    const Vector3 along = vector / length;
    Vector3 side = normal.cross(along);
    if (side.norm() < 1e-12) side = along.unitOrthogonal();
    side.normalize();
    add(base, tip, color);
    add(tip, tip - 0.3 * length * along + 0.15 * length * side, color);
    add(tip, tip - 0.3 * length * along - 0.15 * length * side, color);
}

void LineSet::addPolyline(const std::vector<Vector3>& path, bool closed, const glm::vec3& color)
{
    for (std::size_t i = 0; i + 1 < path.size(); ++i) add(path[i], path[i + 1], color);
    if (closed && path.size() > 2) add(path.back(), path.front(), color);
}

void MarkerSet::add(const Vector3& p, const glm::vec3& color)
{
    positions.push_back(p);
    colors.push_back(color);
}

std::vector<Vector3> shadingNormals(const Mesh& mesh)
{
    std::vector<Vector3> normals(static_cast<std::size_t>(mesh.nVertices()), Vector3::Zero());
    for (Face f : mesh.faces()) {
        const HalfEdge h0 = f.halfedge();
        const Vector3 n = h0.vector().cross(h0.next().vector());
        if (!(n.norm() > 0.0)) continue;
        const Vector3 unit = n.normalized();
        HalfEdge h = h0;
        for (int corner = 0; corner < 3; ++corner, h = h.next()) {
            // Angle at the tail of h, between h and the reversed previous halfedge.
            const Vector3 a = h.vector(), b = -h.next().next().vector();
            const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
            normals[static_cast<std::size_t>(h.vertex().index())] += angle * unit;
        }
    }
    for (Vector3& n : normals) {
        const double length = n.norm();
        n = length > 0.0 ? Vector3(n / length) : Vector3(0, 0, 1);
    }
    return normals;
}

}  // namespace dec::viewer
