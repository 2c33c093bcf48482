// Chapter 8, Coding 20-22: Gauss curvature, period matrix, trivial connections.

#include "TestSupport.h"
#include "test_ch08_meshes.h"

#include <dec/Connection.h>
#include <dec/MeshGenerators.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace dec;

namespace {

double totalCurvature(const Mesh& m)
{
    double sum = 0.0;
    for (Vertex v : m.vertices()) sum += v.totalGaussCurvature();
    return sum;
}

// k with sum chi: `count` random vertices get +-1 and the rest of chi goes to further vertices.
VertexData<int> randomSingularities(const Mesh& m, unsigned seed, int count)
{
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> vertex(0, m.nVertices() - 1);
    VertexData<int> k(static_cast<std::size_t>(m.nVertices()), 0);
    int sum = 0;
    for (int i = 0; i < count; ++i) {
        const int s = (i % 2 == 0) ? 1 : -1;
        k[static_cast<std::size_t>(vertex(random))] += s;
        sum += s;
    }
    while (sum != m.eulerCharacteristic()) {
        const int s = sum < m.eulerCharacteristic() ? 1 : -1;
        k[static_cast<std::size_t>(vertex(random))] += s;
        sum += s;
    }
    return k;
}

// Index of the unit field around each vertex, from the vectors alone: the field's turn relative to
// Levi-Civita transport, crossing by crossing, plus the angle defect, over 2 pi.
std::vector<double> fieldIndices(const Mesh& m, const FaceData<Vector3>& u)
{
    std::vector<double> index(static_cast<std::size_t>(m.nVertices()), 0.0);
    for (Vertex v : m.vertices()) {
        double turn = v.totalGaussCurvature();
        for (HalfEdge h : v.outgoing()) {
            // Counter-clockwise around v we cross h's edge from h.flip().face() into h.face() (h leaves v).
            const Face from = h.flip().face(), to = h.face();
            const double rho = orientationSign(h) * transportAngle(h.edge());
            turn += wrapAngle(angleInFace(to, u[to]) - angleInFace(from, u[from]) - rho);
        }
        index[static_cast<std::size_t>(v.index())] = turn / (2.0 * PI);
    }
    return index;
}

void checkConnection(const Mesh& m, const Connection& c, const VertexData<int>& k)
{
    DenseVector<double> phi;
    const long factorizations = SparseFactor<double>::factorizationCount();
    c.compute(k, phi);
    CHECK(SparseFactor<double>::factorizationCount() == factorizations);
    REQUIRE(phi.size() == m.nEdges());
    // Holonomy of every dual cell: d0^T phi = -K + 2 pi k.
    const DenseVector<double> cells = c.harmonicBases.d0.transpose() * phi;
    for (Vertex v : m.vertices()) {
        INFO("vertex " << v.index());
        CHECK(cells[v.index()] == Approx(-c.gaussCurvature[v] + 2.0 * PI * k[v]).margin(1e-8));
    }
    // Along each generator the prescribed value.
    for (std::size_t i = 0; i < c.generators().size(); ++i)
        CHECK(integrate(c.generators()[i], phi) == Approx(c.generatorTargets[i]).margin(1e-8));
    // The field it defines: unit vectors, consistent across every dual edge, with indices k.
    const FaceData<Vector3> u = connectionToFaceVectors(m, phi);
    for (Face f : m.faces()) {
        CHECK(u[f].norm() == Approx(1.0).margin(1e-12));
        CHECK(std::abs(u[f].dot(f.normal())) < 1e-12);
    }
    for (Edge e : m.edges()) {
        const HalfEdge h = e.halfedge();
        const double transported =
            angleInFace(h.flip().face(), u[h.flip().face()]) + transportAngle(e) - phi[e.index()];
        INFO("edge " << e.index());
        CHECK(std::abs(wrapAngle(angleInFace(h.face(), u[h.face()]) - transported)) < 1e-8);
    }
    // From the vectors alone the index is only visible where the field turns by less than pi per
    // crossing: check it when every |k| <= 2.
    if (std::all_of(k.begin(), k.end(), [](int i) { return std::abs(i) <= 2; })) {
        const std::vector<double> index = fieldIndices(m, u);
        for (Vertex v : m.vertices()) {
            INFO("vertex " << v.index());
            CHECK(index[static_cast<std::size_t>(v.index())] == Approx(k[v]).margin(1e-8));
        }
    }
}

}  // namespace

TEST_CASE("totalGaussCurvature: angle defects of the corner tetrahedron", "[ch08][connection]")
{
    const Mesh m = test::cornerTetrahedron();
    CHECK(m.vertex(0).totalGaussCurvature() == Approx(2.0 * PI - 1.5 * PI).epsilon(1e-14));
    for (int v = 1; v < 4; ++v)
        CHECK(m.vertex(v).totalGaussCurvature() == Approx(2.0 * PI - (PI / 4 + PI / 4 + PI / 3)).epsilon(1e-14));
    // A flat disk: interior vertices have no defect; the boundary turns by 2 pi in total.
    const Mesh disk = generate::disk(4);
    for (Vertex v : disk.vertices())
        if (!v.onBoundary()) CHECK(v.totalGaussCurvature() == Approx(0.0).margin(1e-12));
}

TEST_CASE("Gauss-Bonnet: total curvature is 2 pi chi", "[ch08][connection]")
{
    CHECK(totalCurvature(generate::icosphere(4)) == Approx(4.0 * PI).epsilon(1e-12));
    CHECK(totalCurvature(generate::torus(2.0, 0.5, 20, 10)) == Approx(0.0).margin(1e-10));
    CHECK(totalCurvature(test::holedPlate(2, 2)) == Approx(-4.0 * PI).epsilon(1e-12));
    CHECK(totalCurvature(test::holedPlate(3)) == Approx(-8.0 * PI).epsilon(1e-12));
    CHECK(totalCurvature(generate::hemisphere(4)) == Approx(2.0 * PI).epsilon(1e-12));
    CHECK(totalCurvature(generate::noisySphere(3, 0.1, 7)) == Approx(4.0 * PI).epsilon(1e-12));
    CHECK(totalCurvature(generate::genusSurface(3, 1)) == Approx(-8.0 * PI).epsilon(1e-12));
    CHECK(totalCurvature(generate::diskWithHoles(3, 3)) == Approx(2.0 * PI * -2).epsilon(1e-12));
}

TEST_CASE("period matrix: integrals of the harmonic dual forms along the generators, invertible", "[ch08][connection]")
{
    for (const Mesh& m : {generate::torus(2.0, 0.6, 24, 12), test::holedPlate(2, 2), test::holedPlate(3)}) {
        const Connection c(m);
        const int n = 2 * m.genus();
        REQUIRE(c.periodMatrix.rows() == n);
        REQUIRE(c.periodMatrix.cols() == n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                CHECK(c.periodMatrix(i, j) == Approx(integrate(c.generators()[static_cast<std::size_t>(i)],
                                                               c.dualBases[static_cast<std::size_t>(j)]))
                                                  .margin(1e-12));
        const Eigen::JacobiSVD<DenseMatrix<double>> svd(c.periodMatrix);
        CHECK(svd.singularValues().minCoeff() > 1e-3 * svd.singularValues().maxCoeff());
    }
}

TEST_CASE("period matrix is the star1 Gram matrix of the harmonic bases", "[ch08][connection]")
{
    // The integral of star1 gamma_j along generator i is <omega_i, gamma_j>, and omega_i differs from
    // gamma_i by an exact form, orthogonal to gamma_j: P_ij = <gamma_i, gamma_j>.
    const Mesh m = test::holedPlate(2, 2);
    const Connection c(m);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            CHECK(c.periodMatrix(i, j) ==
                  Approx(c.bases[static_cast<std::size_t>(i)].dot(c.dualBases[static_cast<std::size_t>(j)]))
                      .epsilon(1e-9)
                      .margin(1e-12));
}

TEST_CASE("trivial connection on a sphere with two +1 singularities", "[ch08][connection]")
{
    const Mesh m = generate::icosphere(5);
    const Connection c(m);
    VertexData<int> k(static_cast<std::size_t>(m.nVertices()), 0);
    k[0] = 1;
    k[static_cast<std::size_t>(m.nVertices() / 2)] = 1;
    checkConnection(m, c, k);
}

TEST_CASE("trivial connection on a sphere: one +2, and +3 -1", "[ch08][connection]")
{
    const Mesh m = generate::icosphere(6);
    const Connection c(m);
    VertexData<int> k(static_cast<std::size_t>(m.nVertices()), 0);
    k[5] = 2;
    checkConnection(m, c, k);
    k[5] = 3;
    k[100] = -1;
    checkConnection(m, c, k);
}

TEST_CASE("trivial connection on a torus without singularities and with a +-1 pair", "[ch08][connection]")
{
    const Mesh m = generate::torus(2.0, 0.8, 40, 20);
    const Connection c(m);
    VertexData<int> k(static_cast<std::size_t>(m.nVertices()), 0);
    checkConnection(m, c, k);
    k[10] = 1;
    k[410] = -1;
    checkConnection(m, c, k);
}

TEST_CASE("trivial connection on genus 2 and 3 with random singularities", "[ch08][connection]")
{
    for (const Mesh& m : {test::holedPlate(2, 3), test::holedPlate(3, 2), generate::genusSurface(2, 1)}) {
        const Connection c(m);
        for (unsigned seed : {1u, 2u}) checkConnection(m, c, randomSingularities(m, seed, 2));
    }
}

TEST_CASE("trivial connection honours changed generator targets", "[ch08][connection]")
{
    const Mesh m = test::holedPlate(2, 2);
    Connection c(m);
    for (std::size_t i = 0; i < c.generatorTargets.size(); ++i)
        c.generatorTargets[i] += 2.0 * PI * (i % 2 == 0 ? 1 : -1);
    checkConnection(m, c, randomSingularities(m, 3, 0));
}

TEST_CASE("singularity indices must sum to chi", "[ch08][connection]")
{
    const Mesh m = generate::icosphere(2);
    VertexData<int> k(static_cast<std::size_t>(m.nVertices()), 0);
    k[0] = 1;
    CHECK_THROWS_WITH(requireValidSingularities(m, k), Catch::Contains("sum to 1") && Catch::Contains("must sum to 2"));
    k[1] = 1;
    CHECK_NOTHROW(requireValidSingularities(m, k));
}
