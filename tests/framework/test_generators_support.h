#pragma once
// Measurements shared by the generator tests: angles, signed volume, planar orientation.

#include <dec/Mesh.h>

#include <algorithm>
#include <cmath>

namespace dec::test {

// Smallest and largest interior angle over all real faces, in degrees.
struct AngleRange {
    double smallest = 180.0, largest = 0.0;
};

inline AngleRange angleRange(const Mesh& m)
{
    AngleRange r;
    for (Face f : m.faces()) {
        for (HalfEdge h : f.halfedges()) {
            const Vector3 u = h.vector(), v = -h.prev().vector();
            const double degrees = std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / PI;
            r.smallest = std::min(r.smallest, degrees);
            r.largest = std::max(r.largest, degrees);
        }
    }
    return r;
}

// Volume enclosed by a closed surface, positive when its faces are oriented outwards.
inline double signedVolume(const Mesh& m)
{
    double volume = 0.0;
    for (Face f : m.faces()) {
        const HalfEdge h = f.halfedge();
        const Vector3& a = h.vertex().position();
        const Vector3& b = h.next().vertex().position();
        const Vector3& c = h.next().next().vertex().position();
        volume += a.dot(b.cross(c)) / 6.0;
    }
    return volume;
}

// Smallest z component of (b − a) × (c − a) over all faces: positive when a flat mesh in z = 0
// has every triangle counter-clockwise (none folded over).
inline double smallestPlanarCross(const Mesh& m)
{
    double smallest = INFINITY;
    for (Face f : m.faces()) {
        const HalfEdge h = f.halfedge();
        smallest = std::min(smallest, h.vector().cross(h.next().vector()).z());
    }
    return smallest;
}

// Largest |z| over all vertices.
inline double largestHeight(const Mesh& m)
{
    double largest = 0.0;
    for (const Vector3& p : m.position) largest = std::max(largest, std::abs(p.z()));
    return largest;
}

}  // namespace dec::test
