#include <dec/viewer/Picking.h>

#include <limits>

namespace dec::viewer {

SurfacePick pickSurface(const Mesh& mesh, const Ray& ray)
{
    SurfacePick best;
    best.distance = std::numeric_limits<double>::infinity();
    for (Face f : mesh.faces()) {
        const HalfEdge h = f.halfedge();
        const Vertex v0 = h.vertex(), v1 = h.next().vertex(), v2 = h.next().next().vertex();
        const Vector3& p0 = mesh.position[v0];
        const Vector3 e1 = mesh.position[v1] - p0, e2 = mesh.position[v2] - p0;
        // Möller–Trumbore: solve origin + t·direction = p0 + u·e1 + v·e2.
        const Vector3 q = ray.direction.cross(e2);
        const double det = e1.dot(q);
        if (std::abs(det) < 1e-300) continue;
        const Vector3 s = ray.origin - p0;
        const double u = s.dot(q) / det;
        if (u < 0.0 || u > 1.0) continue;
        const Vector3 r = s.cross(e1);
        const double v = ray.direction.dot(r) / det;
        if (v < 0.0 || u + v > 1.0) continue;
        const double t = e2.dot(r) / det;
        if (t <= 0.0 || t >= best.distance) continue;
        best.hit = true;
        best.face = f.index();
        best.distance = t;
        best.barycentric = Vector3(1.0 - u - v, u, v);
        best.point = ray.origin + t * ray.direction;
        int corner = 0;
        best.barycentric.maxCoeff(&corner);
        best.vertex = (corner == 0 ? v0 : corner == 1 ? v1 : v2).index();
    }
    if (!best.hit) best.distance = 0.0;
    return best;
}

}  // namespace dec::viewer
