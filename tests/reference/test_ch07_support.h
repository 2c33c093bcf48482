#pragma once
// Helpers of the chapter 7 tests: meshes built for the purpose and quantities computed here,
// independently of the exercise code, to compare against.

#include <dec/ConformalParameterization.h>
#include <dec/Distortion.h>
#include <dec/MeshGenerators.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <vector>

namespace dec::test {

// Cotangent of the angle at `corner` between the edges to a and b, from positions.
inline double cotangentAt(const Vector3& corner, const Vector3& a, const Vector3& b)
{
    const Vector3 u = a - corner, v = b - corner;
    const double angle = std::atan2(u.cross(v).norm(), u.dot(v));
    return 1.0 / std::tan(angle);
}

// Sum of the cotangents of the (one or two) angles opposite edge e.
inline double cotanSum(const Mesh& mesh, Edge e)
{
    double sum = 0.0;
    for (HalfEdge h : {e.halfedge(), e.halfedge().flip()}) {
        if (h.onBoundary()) continue;
        const Vertex opposite = h.next().tipVertex();
        sum += cotangentAt(mesh.position[opposite], mesh.position[h.vertex()], mesh.position[h.tipVertex()]);
    }
    return sum;
}

// The map z = x + iy of the vertex positions, as a column.
inline DenseMatrix<Complex> planarCoordinates(const Mesh& mesh)
{
    DenseMatrix<Complex> z(mesh.nVertices(), 1);
    for (Vertex v : mesh.vertices()) z(v.index(), 0) = Complex(mesh.position[v].x(), mesh.position[v].y());
    return z;
}

// zᴴ E z (real for Hermitian E).
inline double quadraticForm(const SparseMatrix<Complex>& E, const DenseMatrix<Complex>& z)
{
    return (z.adjoint() * (E * z))(0, 0).real();
}

// Dirichlet energy ½ Σ_edges ½ (cot α + cot β) |z_i − z_j|² and the signed area of the image
// of the boundary loop (shoelace), both computed from scratch.
inline double dirichletEnergy(const Mesh& mesh, const DenseMatrix<Complex>& z)
{
    double energy = 0.0;
    for (Edge e : mesh.edges()) {
        const int i = e.halfedge().vertex().index(), j = e.halfedge().tipVertex().index();
        energy += 0.25 * cotanSum(mesh, e) * std::norm(z(i, 0) - z(j, 0));
    }
    return energy;
}
inline double signedImageArea(const Mesh& mesh, const DenseMatrix<Complex>& z)
{
    double area = 0.0;
    for (Face loop : mesh.boundaries())
        for (HalfEdge h : loop.halfedges()) {
            // The interior halfedge runs counter-clockwise, from h's tip to h's tail.
            const Complex a = z(h.tipVertex().index(), 0), b = z(h.vertex().index(), 0);
            area += 0.5 * (std::conj(a) * b).imag();
        }
    return area;
}

// An annulus 0.5 ≤ r ≤ 1 (two boundary loops), triangulated as a ring of quads.
inline Mesh annulus(int around = 24)
{
    std::vector<Vector3> p;
    std::vector<std::array<int, 3>> t;
    for (int k = 0; k < around; ++k) {
        const double a = 2.0 * PI * k / around;
        p.emplace_back(0.5 * std::cos(a), 0.5 * std::sin(a), 0.0);
        p.emplace_back(std::cos(a), std::sin(a), 0.0);
    }
    for (int k = 0; k < around; ++k) {
        const int i0 = 2 * k, o0 = 2 * k + 1, i1 = 2 * ((k + 1) % around), o1 = i1 + 1;
        t.push_back({i0, o0, o1});
        t.push_back({i0, o1, i1});
    }
    return Mesh(std::move(p), t);
}

// A flat disk with uneven triangles: the ring disk pushed through a smooth non-conformal warp
// of the plane (still in z = 0).
inline Mesh warpedFlatDisk(int rings)
{
    Mesh m = generate::disk(rings);
    for (Vector3& p : m.position)
        p = Vector3(1.6 * p.x() + 0.3 * p.y() * p.y(), 0.8 * p.y() + 0.2 * p.x() * p.y(), 0.0);
    return m;
}

// The (x, y) coordinates of the vertex positions.
inline std::vector<Vector2> planarPoints(const Mesh& mesh)
{
    std::vector<Vector2> out;
    for (const Vector3& p : mesh.position) out.emplace_back(p.x(), p.y());
    return out;
}

// The eigen-decomposition of a small sparse Hermitian matrix, ascending eigenvalues.
inline Eigen::SelfAdjointEigenSolver<DenseMatrix<Complex>> denseEigen(const SparseMatrix<Complex>& E)
{
    return Eigen::SelfAdjointEigenSolver<DenseMatrix<Complex>>(DenseMatrix<Complex>(E));
}

// |⟨u, v⟩| / (|u| |v|): 1 when u and v span the same complex line.
template <class T>
double alignment(const DenseMatrix<T>& u, const DenseMatrix<T>& v)
{
    return std::abs((u.adjoint() * v)(0, 0)) / (u.norm() * v.norm());
}

}  // namespace dec::test
