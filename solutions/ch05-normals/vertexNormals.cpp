// Chapter 5: vertex normals. Every method walks the corners of this vertex: an outgoing
// halfedge h in a real face (v, a, b) gives the corner's edge vectors ea = a − v and
// eb = b − v, in counter-clockwise order, so ea × eb points out of the face with length 2·area.

#include <dec/Mesh.h>

#include <cmath>

namespace dec {
namespace {

struct Corner {
    Vector3 ea, eb;  // edge vectors leaving the vertex, counter-clockwise
};

// Calls visit(corner) for every real face around v.
template <class Visit>
void forEachCorner(const Vertex& v, Visit visit)
{
    for (HalfEdge h : v.outgoing()) {
        if (h.onBoundary()) continue;
        visit(Corner{h.vector(), -h.next().next().vector()});
    }
}

}  // namespace

Vector3 Vertex::normalEquallyWeighted() const
{
    Vector3 sum = Vector3::Zero();
    forEachCorner(*this, [&](const Corner& c) { sum += c.ea.cross(c.eb).normalized(); });
    return sum.normalized();
}

Vector3 Vertex::normalAreaWeighted() const
{
    // ea × eb = 2·area·N: summing the raw cross products weights each normal by its area.
    Vector3 sum = Vector3::Zero();
    forEachCorner(*this, [&](const Corner& c) { sum += c.ea.cross(c.eb); });
    return sum.normalized();
}

Vector3 Vertex::normalAngleWeighted() const
{
    Vector3 sum = Vector3::Zero();
    forEachCorner(*this, [&](const Corner& c) {
        const Vector3 n = c.ea.cross(c.eb);
        // atan2(|ea × eb|, ea · eb) is accurate for every angle, unlike acos of a dot product.
        const double theta = std::atan2(n.norm(), c.ea.dot(c.eb));
        sum += theta * n.normalized();
    });
    return sum.normalized();
}

Vector3 Vertex::normalMeanCurvature() const
{
    // The cotan formula: each outgoing halfedge h = (i → j) sees the angle opposite it in its
    // own face (h.cotan()) and the one on the other side (h.flip().cotan()).
    Vector3 sum = Vector3::Zero();
    double scale = 0.0;  // Σ |w_ij| |p_i − p_j|: the size the sum would have without cancellation
    for (HalfEdge h : outgoing()) {
        const double w = h.cotan() + h.flip().cotan();
        sum -= w * h.vector();  // h.vector() = p_j − p_i
        scale += std::abs(w) * h.vector().norm();
    }
    // On a flat neighbourhood the terms cancel to rounding noise, whose direction means nothing.
    if (sum.norm() <= 1e-10 * scale) return normalAreaWeighted();
    return sum.normalized();
}

Vector3 Vertex::normalSphereInscribed() const
{
    Vector3 sum = Vector3::Zero();
    forEachCorner(*this, [&](const Corner& c) {
        sum += c.ea.cross(c.eb) / (c.ea.squaredNorm() * c.eb.squaredNorm());
    });
    return sum.normalized();
}

}  // namespace dec
