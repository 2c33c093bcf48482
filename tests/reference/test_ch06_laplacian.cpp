// Chapter 6, Coding 4: the cotan-Laplace matrix.

#include "TestSupport.h"
#include "test_ch06_support.h"

#include <dec/MeshGenerators.h>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace dec;

namespace {

// A flat disk squashed to a fifth of its height: many obtuse triangles, hence edges whose
// opposite angles sum to more than π and weights ½(cot α + cot β) < 0.
Mesh squashedDisk()
{
    Mesh m = generate::disk(5);
    for (Vector3& p : m.position) p.y() *= 0.2;
    return m;
}

// Two triangles sharing the long diagonal of a flat rhombus: both angles across the shared
// edge are about 157°, so its weight is strongly negative.
Mesh flatRhombus()
{
    return Mesh({Vector3(-1, 0, 0), Vector3(1, 0, 0), Vector3(0, 0.2, 0), Vector3(0, -0.2, 0)}, {{0, 1, 2}, {1, 0, 3}});
}

struct NamedMesh {
    std::string name;
    Mesh mesh;
};

std::vector<NamedMesh> testMeshes()
{
    return {{"octahedron", test::octahedron()},
            {"icosphere(4)", generate::icosphere(4)},
            {"disk(5)", generate::disk(5)},
            {"hemisphere(4)", generate::hemisphere(4)},
            {"torus", generate::torus(2.0, 0.6, 12, 8, true)},  // staggered: no edge with cot α + cot β = 0
            {"noisy sphere", generate::noisySphere(4, 0.15, 7)},
            {"squashed disk", squashedDisk()},
            {"rhombus", flatRhombus()}};
}

}  // namespace

TEST_CASE("Coding 4: L is |V|x|V|, symmetric, rows sum to 0, entries are the cotan weights", "[ch06][coding4]")
{
    for (NamedMesh& t : testMeshes()) {
        INFO(t.name);
        Mesh& m = t.mesh;
        const SparseMatrix<double> L = test::laplacianInVertexOrder(m);
        REQUIRE(L.rows() == m.nVertices());
        REQUIRE(L.cols() == m.nVertices());
        const SparseMatrix<double> expected = test::cotanLaplacianByAngles(m);
        const double scale = maxAbs(expected);
        CHECK(maxAbs(SparseMatrix<double>(L - SparseMatrix<double>(L.transpose()))) <= 1e-13 * scale);
        const DenseVector<double> rowSums = L * DenseVector<double>::Ones(m.nVertices());
        CHECK(rowSums.cwiseAbs().maxCoeff() <= 1e-12 * scale);
        CHECK(maxAbs(SparseMatrix<double>(L - expected)) <= 1e-12 * scale);
    }
}

TEST_CASE("Coding 4: nonzeros only on edges and the diagonal, every diagonal entry positive", "[ch06][coding4]")
{
    for (NamedMesh& t : testMeshes()) {
        INFO(t.name);
        Mesh& m = t.mesh;
        const SparseMatrix<double> L = test::laplacianInVertexOrder(m);
        std::set<std::pair<int, int>> edges;
        // Edges whose weight is not zero in exact arithmetic: where cot α = −cot β (the diagonal of
        // a planar isosceles trapezoid, as in the unstaggered generated torus) rounding decides
        // whether an entry shows up. None of these meshes has such an edge (checked below).
        std::vector<double> weights;
        for (Edge e : m.edges()) {
            edges.insert({e.halfedge().vertex().index(), e.halfedge().tipVertex().index()});
            edges.insert({e.halfedge().tipVertex().index(), e.halfedge().vertex().index()});
            weights.push_back(std::abs(0.5 * (e.halfedge().cotan() + e.halfedge().flip().cotan())));
        }
        const double largestWeight = *std::max_element(weights.begin(), weights.end());
        const long nonzeroWeights =
            std::count_if(weights.begin(), weights.end(), [&](double w) { return w > 1e-9 * largestWeight; });
        int offDiagonal = 0;
        for (int k = 0; k < L.outerSize(); ++k)
            for (SparseMatrix<double>::InnerIterator it(L, k); it; ++it) {
                if (it.row() == it.col()) {
                    CHECK(it.value() > 0.0);
                } else if (it.value() != 0.0) {
                    INFO("entry (" << it.row() << ", " << it.col() << ") = " << it.value());
                    CHECK(edges.count({static_cast<int>(it.row()), static_cast<int>(it.col())}) == 1);
                    ++offDiagonal;
                }
            }
        CHECK(nonzeroWeights == m.nEdges());
        CHECK(offDiagonal == 2 * m.nEdges());
    }
}

TEST_CASE("Coding 4: obtuse meshes keep their negative weights and L stays semidefinite", "[ch06][coding4]")
{
    Mesh rhombus = flatRhombus();
    const SparseMatrix<double> L = test::laplacianInVertexOrder(rhombus);
    // The shared edge 0-1: each opposite angle is π − 2·atan(1/0.2), cot = (0.2² − 1)/(2·0.2).
    const double cotOpposite = (0.04 - 1.0) / 0.4;
    CHECK(L.coeff(0, 1) == Approx(-cotOpposite).epsilon(1e-12));  // −½(cot α + cot β) > 0
    CHECK(L.coeff(0, 1) > 0.0);

    for (Mesh m : {squashedDisk(), flatRhombus()}) {
        const SparseMatrix<double> Lm = test::laplacianInVertexOrder(m);
        int positiveOffDiagonal = 0;
        for (int k = 0; k < Lm.outerSize(); ++k)
            for (SparseMatrix<double>::InnerIterator it(Lm, k); it; ++it)
                if (it.row() != it.col() && it.value() > 0.0) ++positiveOffDiagonal;
        CHECK(positiveOffDiagonal > 0);
        const Eigen::SelfAdjointEigenSolver<DenseMatrix<double>> eig{DenseMatrix<double>(Lm)};
        const double largest = eig.eigenvalues().maxCoeff();
        CHECK(eig.eigenvalues().minCoeff() >= -1e-12 * largest);
        CHECK(eig.eigenvalues()[1] > 1e-8 * largest);  // connected: one zero eigenvalue only
    }
}

TEST_CASE("Coding 4: L is positive semidefinite with exactly the constants in its kernel", "[ch06][coding4]")
{
    for (NamedMesh& t : testMeshes()) {
        INFO(t.name);
        const SparseMatrix<double> L = test::laplacianInVertexOrder(t.mesh);
        const Eigen::SelfAdjointEigenSolver<DenseMatrix<double>> eig{DenseMatrix<double>(L)};
        const double largest = eig.eigenvalues().maxCoeff();
        CHECK(largest > 0.0);
        CHECK(std::abs(eig.eigenvalues()[0]) <= 1e-12 * largest);
        CHECK(eig.eigenvalues()[1] > 1e-8 * largest);
    }
}

TEST_CASE("Coding 4: uᵀLu is the Dirichlet energy Σ_edges w_ij (u_i − u_j)²", "[ch06][coding4]")
{
    Mesh m = generate::noisySphere(6, 0.1, 11);
    const SparseMatrix<double> L = test::laplacianInVertexOrder(m);
    const SparseMatrix<double> reference = test::cotanLaplacianByAngles(m);
    DenseVector<double> u(m.nVertices());
    for (Vertex v : m.vertices()) u[v.index()] = std::sin(3.0 * v.position().x()) + v.position().y() * v.position().z();
    double energy = 0.0;
    for (Edge e : m.edges()) {
        const int i = e.halfedge().vertex().index(), j = e.halfedge().tipVertex().index();
        energy += -reference.coeff(i, j) * (u[i] - u[j]) * (u[i] - u[j]);
    }
    CHECK(energy > 0.0);
    CHECK(u.dot(L * u) == Approx(energy).epsilon(1e-12));
}

TEST_CASE("Coding 4: linear functions are harmonic at interior vertices of a flat mesh", "[ch06][coding4]")
{
    for (Mesh m : {generate::disk(6), squashedDisk()}) {
        const SparseMatrix<double> L = test::laplacianInVertexOrder(m);
        DenseVector<double> u(m.nVertices());
        for (Vertex v : m.vertices()) u[v.index()] = 0.7 * v.position().x() - 1.3 * v.position().y() + 2.0;
        const DenseVector<double> Lu = L * u;
        for (Vertex v : m.vertices())
            if (!v.onBoundary()) CHECK(std::abs(Lu[v.index()]) <= 1e-12);
    }
}

TEST_CASE("Coding 4: on the unit sphere L x ≈ 2 M x (coordinates are eigenfunctions, Δx = −2x)", "[ch06][coding4]")
{
    Mesh m = generate::icosphere(16);
    const SparseMatrix<double> L = test::laplacianInVertexOrder(m);
    const DenseMatrix<double> f = test::positionMatrix(m);
    const DenseMatrix<double> Mf = test::barycentricAreas(m).asDiagonal() * f;
    const double relative = (L * f - 2.0 * Mf).norm() / (2.0 * Mf).norm();
    INFO("|Lf - 2Mf| / |2Mf| = " << relative);
    CHECK(relative < 0.01);
}

TEST_CASE("Coding 4: rows and columns follow vertexIndex", "[ch06][coding4]")
{
    Mesh m = generate::icosphere(3);
    m.indexVertices();
    SparseMatrix<double> identityOrder;
    m.buildLaplacian(identityOrder);
    // Number the vertices backwards by hand: L must be the same matrix, permuted.
    const VertexData<int> firstIndex = m.vertexIndex;
    for (Vertex v : m.vertices()) m.vertexIndex[v] = m.nVertices() - 1 - firstIndex[v];
    SparseMatrix<double> reversed;
    m.buildLaplacian(reversed);
    for (Vertex a : m.vertices())
        for (Vertex b : a.adjacentVertices())
            CHECK(reversed.coeff(m.vertexIndex[a], m.vertexIndex[b]) == identityOrder.coeff(firstIndex[a], firstIndex[b]));
}
