// Chapter 5: five ways to give a vertex of a triangle mesh a normal (notes §5.2-§5.4).
//
// Each method sums a vector over the faces (or the edges) around this vertex and returns it
// scaled to unit length. Loop over the corners of the vertex with
//     for (HalfEdge h : outgoing()) { if (h.onBoundary()) continue; ... }
// where h leaves this vertex and lies in the real face h.face(); the two edge vectors of that
// corner are h.vector() and -h.next().next().vector(), in counter-clockwise order.
// Skip virtual boundary faces (h.onBoundary()), so vertices on a boundary work too.
// Eigen's v.normalized() gives the unit vector (and leaves a zero vector zero).

#include <dec/Mesh.h>
#include <dec/NotImplemented.h>

namespace dec {

// Chapter 5 (notes §5.4.1). N_U: the sum of the unit normals of the incident faces, every face
// counting the same. Returns a unit vector.
Vector3 Vertex::normalEquallyWeighted() const
{
    // TODO(Chapter 5: normalEquallyWeighted)
    throw NotImplemented("Chapter 5: Vertex::normalEquallyWeighted");
}

// Chapter 5 (notes §5.3). N_V: the sum of the incident faces' unit normals weighted by their
// areas, the direction of the volume gradient. (A face's cross product of two edge vectors
// already has length 2·area.) Returns a unit vector.
Vector3 Vertex::normalAreaWeighted() const
{
    // TODO(Chapter 5: normalAreaWeighted)
    throw NotImplemented("Chapter 5: Vertex::normalAreaWeighted");
}

// Chapter 5 (notes §5.4.2). N_θ: the incident faces' unit normals weighted by their tip angle
// θ at this vertex (the angle between the corner's two edge vectors). Returns a unit vector.
Vector3 Vertex::normalAngleWeighted() const
{
    // TODO(Chapter 5: normalAngleWeighted)
    throw NotImplemented("Chapter 5: Vertex::normalAngleWeighted");
}

// Chapter 5 (notes §5.2). The mean curvature normal: the direction of the cotan formula
// Σ_j (cot α_j + cot β_j)(p_i − p_j) over the neighbours j (the area gradient; it points out of
// a convex surface). Use HalfEdge::cotan() for α and β. Where the sum vanishes (a flat
// neighbourhood) it has no direction: return normalAreaWeighted() instead. Returns a unit vector.
Vector3 Vertex::normalMeanCurvature() const
{
    // TODO(Chapter 5: normalMeanCurvature)
    throw NotImplemented("Chapter 5: Vertex::normalMeanCurvature");
}

// Chapter 5 (notes §5.4.3). N_S: the sum over incident faces of (e_a × e_b) / (|e_a|² |e_b|²),
// e_a and e_b the corner's edge vectors in counter-clockwise order; exactly radial when the
// vertices lie on a sphere. Returns a unit vector.
Vector3 Vertex::normalSphereInscribed() const
{
    // TODO(Chapter 5: normalSphereInscribed)
    throw NotImplemented("Chapter 5: Vertex::normalSphereInscribed");
}

}  // namespace dec
