#pragma once
// Independent computations for the chapter 6 tests: cotangent weights from angles measured with
// atan2 and assembled face by face (not edge by edge like the reference), the lumped mass, and
// small mesh helpers.

#include <dec/Mesh.h>

#include <array>
#include <cmath>
#include <vector>

namespace dec::test {

// The angle at `corner` of the triangle (corner, a, b), by atan2(|u × v|, u · v).
inline double cornerAngle(const Vector3& corner, const Vector3& a, const Vector3& b)
{
    const Vector3 u = a - corner, v = b - corner;
    return std::atan2(u.cross(v).norm(), u.dot(v));
}

// The three vertex indices of a real face, in order.
inline std::array<int, 3> faceVertices(Face f)
{
    std::array<int, 3> v{};
    int k = 0;
    for (Vertex w : f.vertices()) v[static_cast<std::size_t>(k++)] = w.index();
    return v;
}

// The cotan-Laplace matrix in vertex order: every face adds ½ cot(angle at corner k) to the
// weight of the edge opposite k.
inline SparseMatrix<double> cotanLaplacianByAngles(const Mesh& mesh)
{
    std::vector<Triplet<double>> t;
    for (Face f : mesh.faces()) {
        const std::array<int, 3> v = faceVertices(f);
        for (int k = 0; k < 3; ++k) {
            const int c = v[static_cast<std::size_t>(k)];
            const int i = v[static_cast<std::size_t>((k + 1) % 3)], j = v[static_cast<std::size_t>((k + 2) % 3)];
            const double w = 0.5 / std::tan(cornerAngle(mesh.vertex(c).position(), mesh.vertex(i).position(),
                                                        mesh.vertex(j).position()));
            t.emplace_back(i, j, -w);
            t.emplace_back(j, i, -w);
            t.emplace_back(i, i, w);
            t.emplace_back(j, j, w);
        }
    }
    SparseMatrix<double> L(mesh.nVertices(), mesh.nVertices());
    L.setFromTriplets(t.begin(), t.end());
    return L;
}

// Dual areas in vertex order: a third of each face's area (|u × v| / 2) to each of its corners.
inline DenseVector<double> barycentricAreas(const Mesh& mesh)
{
    DenseVector<double> a = DenseVector<double>::Zero(mesh.nVertices());
    for (Face f : mesh.faces()) {
        const HalfEdge h = f.halfedge();
        const double area = 0.5 * h.vector().cross(h.next().vector()).norm();
        for (int v : faceVertices(f)) a[v] += area / 3.0;
    }
    return a;
}

// Positions as a |V|×3 matrix, row i for vertex i.
inline DenseMatrix<double> positionMatrix(const Mesh& mesh)
{
    DenseMatrix<double> f(mesh.nVertices(), 3);
    for (Vertex v : mesh.vertices()) f.row(v.index()) = v.position().transpose();
    return f;
}

// Two meshes as one mesh with two components, the second moved by `shift`.
inline Mesh disjointUnion(const Mesh& a, const Mesh& b, const Vector3& shift)
{
    std::vector<Vector3> positions;
    std::vector<std::array<int, 3>> triangles;
    for (const Mesh* m : {&a, &b}) {
        const int offset = static_cast<int>(positions.size());
        for (Vertex v : m->vertices()) positions.push_back(v.position() + (m == &b ? shift : Vector3::Zero()));
        for (Face f : m->faces()) {
            std::array<int, 3> t = faceVertices(f);
            for (int& i : t) i += offset;
            triangles.push_back(t);
        }
    }
    return Mesh(positions, triangles);
}

// The exercise code's Laplacian brought to vertex order, whatever numbering indexVertices chose.
inline SparseMatrix<double> laplacianInVertexOrder(Mesh& mesh)
{
    mesh.indexVertices();
    SparseMatrix<double> L;
    mesh.buildLaplacian(L);
    std::vector<Triplet<double>> t;
    std::vector<int> vertexOfRow(static_cast<std::size_t>(mesh.nVertices()));
    for (Vertex v : mesh.vertices()) vertexOfRow[static_cast<std::size_t>(mesh.vertexIndex[v])] = v.index();
    for (int k = 0; k < L.outerSize(); ++k)
        for (SparseMatrix<double>::InnerIterator it(L, k); it; ++it)
            t.emplace_back(vertexOfRow[static_cast<std::size_t>(it.row())], vertexOfRow[static_cast<std::size_t>(it.col())], it.value());
    SparseMatrix<double> inVertexOrder(L.rows(), L.cols());
    inVertexOrder.setFromTriplets(t.begin(), t.end());
    return inVertexOrder;
}

}  // namespace dec::test
