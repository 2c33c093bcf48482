#pragma once
// Chapter 8 support: discrete 1-forms, dual loops, tangent vectors per face and parallel transport.
//
// Conventions (they spell out those at the top of Elements.h; every chapter 8 class uses them):
//  - A primal 1-form is one number per edge: its integral along the edge, oriented like the edge's
//    halfedge 2e (tail -> tip). It is stored as a DenseVector<double> of size |E|, entry e.index().
//  - d0 (|E|x|V|): (d0 f)_e = f(tip) - f(tail).
//  - d1 (|F|x|E|): (d1 w)_f = sum over the halfedges h of face f of s(h) w_edge(h), where s(h) = +1 when
//    h is its edge's halfedge 2e and -1 when h = 2e+1 (orientationSign). Only real faces are 2-cells:
//    on a mesh with boundary the virtual boundary faces get no row of d1 and no entry of star2.
//  - A dual 1-form is one number per dual edge, entry e.index(). The dual edge of e runs from the face
//    of halfedge 2e+1 to the face of halfedge 2e (e turned a quarter counter-clockwise); more generally
//    the dual of halfedge h runs from h.flip().face() into h.face(), with sign s(h) relative to e*.
//    The transpose d1^T is the dual d0 (head face minus tail face) and d0^T the dual d1:
//    (d0^T phi)_v is the sum of phi around the dual cell of v, each dual edge counted + when it turns
//    clockwise around v.
//  - A dual loop (DualLoop) is a closed walk through faces, stored as the halfedges it crosses:
//    step i goes from loop[i].flip().face() into loop[i].face(), and loop[i].face() is the face the
//    next step leaves. The integral of a dual 1-form along it is sum_i s(loop[i]) phi_edge(loop[i]).
//  - Tangent directions in a face are angles in the face's frame (faceFrame): x along the face's
//    first halfedge, y = normal x x, angles counter-clockwise about the normal.
//  - A connection is a dual 1-form phi of angles. Parallel transport along the dual edge of e (from
//    the face of 2e+1 into the face of 2e) maps the angle theta to theta + rho_e - phi_e, where rho_e
//    (transportAngle) is Levi-Civita: unfold the two faces, keep the angle to the shared edge. With
//    this sign, going once counter-clockwise around a vertex v turns a vector by K_v + (d0^T phi)_v,
//    so a trivial connection with index k_v at v satisfies d0^T phi = -K + 2 pi k; along a dual loop
//    the turn is levicivitaHolonomy(loop) - integrate(loop, phi).

#include <dec/LinearAlgebra.h>
#include <dec/Mesh.h>

#include <string>
#include <vector>

namespace dec {

using DualLoop = std::vector<HalfEdge>;

// +1 when h is its edge's halfedge 2e (it agrees with the edge's orientation), -1 for 2e+1.
inline double orientationSign(HalfEdge h) { return (h.index() & 1) ? -1.0 : 1.0; }

// The angle a reduced to (-pi, pi].
double wrapAngle(double a);

// --- dual loops -----------------------------------------------------------------------------------

// Empty when `loop` is a closed walk of real faces (each step enters the face the next one leaves,
// the last enters the face the first leaves); otherwise why not, naming the step.
std::string dualLoopProblem(const Mesh& mesh, const DualLoop& loop);
// The faces the loop visits, in order: loop[i].face() for each step.
std::vector<int> loopFaces(const DualLoop& loop);
// Integral of a dual 1-form (one value per edge) along the loop.
double integrate(const DualLoop& loop, const DenseVector<double>& dualForm);

// --- frames, transport and vectors per face -------------------------------------------------------

struct TangentFrame {
    Vector3 x, y, normal;
};
// The frame of a real face: x = its first halfedge's direction, y = normal x x.
TangentFrame faceFrame(Face f);
// Angle of the (tangent) vector w in the frame of face f: atan2(w.y, w.x).
double angleInFace(Face f, const Vector3& w);
// Unit vector at angle theta in the frame of face f.
Vector3 directionInFace(Face f, double theta);

// Levi-Civita transport angle rho_e along the dual edge of e, in (-pi, pi]: the angle of e in the
// frame of face(2e) minus its angle in the frame of face(2e+1). 0 for a boundary edge.
double transportAngle(Edge e);
// Levi-Civita holonomy along a dual loop, sum of s(h) rho_edge(h), reduced to (-pi, pi].
double levicivitaHolonomy(const DualLoop& loop);

// One tangent vector per real face from a primal 1-form: the Whitney interpolant at the barycentre.
// A form d0 f with f linear on a face gives that face the gradient of f exactly.
FaceData<Vector3> oneFormToFaceVectors(const Mesh& mesh, const DenseVector<double>& omega);

// One unit vector per real face from a connection (dual 1-form of angles): the vector at angle
// rootAngle in `root` (face 0 when invalid) transported face to face along a breadth-first tree of
// dual edges. Faces not reachable from the root get zero vectors.
FaceData<Vector3> connectionToFaceVectors(const Mesh& mesh, const DenseVector<double>& angles, Face root = Face(),
                                          double rootAngle = 0.0);
// The same directions as angles in each face's frame.
FaceData<double> connectionToFaceAngles(const Mesh& mesh, const DenseVector<double>& angles, Face root = Face(),
                                        double rootAngle = 0.0);

// --- solving with operators that have constants in their kernel -----------------------------------

// d0^T star1 d0 annihilates constants, so it is only semidefinite. These add a positive number to one
// diagonal entry per connected component, pinning that unknown to zero; for a right-hand side that
// sums to zero on every component the pinned system has the same solutions up to that constant,
// exactly (no regularization error), and it is definite, so Cholesky or LU can factor it.
// For a |V|x|V| operator (one vertex per component).
void pinVertexConstants(const Mesh& mesh, SparseMatrix<double>& A);
// For a |F|x|F| operator such as d1 star1^-1 d1^T: one face per closed component. A component with
// boundary has no constant kernel (its boundary edges have only one face) and is left untouched.
void pinFaceConstants(const Mesh& mesh, SparseMatrix<double>& B);

}  // namespace dec
