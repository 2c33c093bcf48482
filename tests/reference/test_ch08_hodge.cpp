// Chapter 8, Coding 16: Helmholtz-Hodge decomposition.

#include "TestSupport.h"
#include "test_ch08_meshes.h"

#include <dec/HodgeDecomposition.h>
#include <dec/MeshGenerators.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace dec;

namespace {

// A 1-form with all three parts on a surface of genus >= 1: the gradient of a function, the
// codifferential of a 2-form and the integral of a rotation about the z axis.
DenseVector<double> mixedField(const Mesh& m, const HodgeDecomposition& h)
{
    DenseVector<double> f(m.nVertices()), g(m.nFaces()), r(m.nEdges());
    for (Vertex v : m.vertices()) f[v.index()] = std::cos(1.7 * v.position().x()) + v.position().y() * v.position().z();
    for (Face face : m.faces())
        g[face.index()] = face.area() * (std::sin(2.0 * face.centroid().z()) + face.centroid().x());
    for (Edge e : m.edges()) {
        const Vector3 mid = 0.5 * (e.halfedge().vertex().position() + e.halfedge().tipVertex().position());
        r[e.index()] = Vector3(-mid.y(), mid.x(), 0.3 * mid.x()).dot(e.halfedge().vector());
    }
    return h.exactPart(f) + h.coexactPart(g) + r;
}

struct Parts {
    DenseVector<double> exact, coexact, harmonic;
};

Parts decompose(const HodgeDecomposition& h, const DenseVector<double>& omega)
{
    const DenseVector<double> alpha = h.computeZeroFormPotential(omega);
    const DenseVector<double> beta = h.computeTwoFormPotential(omega);
    REQUIRE(alpha.size() == h.mesh.nVertices());
    REQUIRE(beta.size() == h.mesh.nFaces());
    return {h.exactPart(alpha), h.coexactPart(beta), h.extractHarmonicPart(omega, alpha, beta)};
}

double inner(const HodgeDecomposition& h, const DenseVector<double>& a, const DenseVector<double>& b)
{
    return a.dot(h.star1 * b);
}
// The same with |star1|: a positive scale even where star1 has negative entries (obtuse meshes).
double absInner(const HodgeDecomposition& h, const DenseVector<double>& a, const DenseVector<double>& b)
{
    return a.cwiseAbs().dot(DenseVector<double>(h.star1.diagonal()).cwiseAbs().cwiseProduct(b.cwiseAbs()));
}

void checkDecomposition(const Mesh& m, bool expectHarmonic)
{
    const HodgeDecomposition h(m);
    const DenseVector<double> omega = mixedField(m, h);
    const Parts p = decompose(h, omega);
    const double scale = omega.cwiseAbs().maxCoeff();
    const double energy = absInner(h, omega, omega);
    CHECK((omega - p.exact - p.coexact - p.harmonic).cwiseAbs().maxCoeff() <= 1e-10 * scale);
    // Mutually orthogonal in the star1 inner product.
    CHECK(std::abs(inner(h, p.exact, p.coexact)) <= 1e-10 * energy);
    CHECK(std::abs(inner(h, p.exact, p.harmonic)) <= 1e-10 * energy);
    CHECK(std::abs(inner(h, p.coexact, p.harmonic)) <= 1e-10 * energy);
    // Exact parts are closed, coexact parts co-closed, harmonic parts both.
    const SparseMatrix<double> codifferential = h.d0.transpose() * h.star1;
    CHECK(DenseVector<double>(h.d1 * p.exact).cwiseAbs().maxCoeff() <= 1e-10 * scale);
    CHECK(DenseVector<double>(codifferential * p.coexact).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    CHECK(DenseVector<double>(h.d1 * p.harmonic).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    CHECK(DenseVector<double>(codifferential * p.harmonic).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    // Each part is a real share of the field; the harmonic one vanishes without topology.
    CHECK(absInner(h, p.exact, p.exact) > 1e-3 * energy);
    CHECK(absInner(h, p.coexact, p.coexact) > 1e-3 * energy);
    if (expectHarmonic)
        CHECK(absInner(h, p.harmonic, p.harmonic) > 1e-3 * energy);
    else
        CHECK(absInner(h, p.harmonic, p.harmonic) <= 1e-18 * energy);
}

}  // namespace

TEST_CASE("Hodge decomposition on a torus: three orthogonal parts that add up to omega", "[ch08][hodge]")
{
    checkDecomposition(test::twistedTorus(2.0, 0.8, 32, 14), true);
}

TEST_CASE("Hodge decomposition on a genus-2 surface", "[ch08][hodge]")
{
    checkDecomposition(test::holedPlate(2, 2), true);
}

TEST_CASE("Hodge decomposition on a smooth genus-3 surface and a region with three holes", "[ch08][hodge]")
{
    checkDecomposition(generate::genusSurface(3, 1), true);
    checkDecomposition(generate::diskWithHoles(3, 3), true);  // harmonic space of dimension 2g + b - 1 = 3
}

TEST_CASE("Hodge decomposition on a sphere has no harmonic part", "[ch08][hodge]")
{
    checkDecomposition(generate::icosphere(4), false);
}

TEST_CASE("Hodge decomposition on an obtuse mesh (some star1 < 0: the 2-form system is indefinite)", "[ch08][hodge]")
{
    const Mesh m = test::twistedTorus(2.0, 0.8, 20, 14);
    SparseMatrix<double> star1;
    HodgeStar1Form<double>::build(m, star1);
    REQUIRE(DenseVector<double>(star1.diagonal()).minCoeff() < 0.0);
    checkDecomposition(m, true);
}

TEST_CASE("Hodge decomposition on a disk (boundary faces are not 2-cells) has no harmonic part", "[ch08][hodge]")
{
    checkDecomposition(generate::hemisphere(5), false);
}

TEST_CASE("Hodge decomposition recovers parts it was built from", "[ch08][hodge]")
{
    const Mesh m = test::twistedTorus(2.0, 0.9, 28, 12);
    const HodgeDecomposition h(m);
    DenseVector<double> f(m.nVertices()), g(m.nFaces());
    for (Vertex v : m.vertices()) f[v.index()] = std::exp(0.3 * v.position().x()) - v.position().z();
    for (Face face : m.faces()) g[face.index()] = face.area() * std::cos(face.centroid().y());
    // A harmonic form: the harmonic part of a rotation about the torus axis.
    DenseVector<double> rotation(m.nEdges());
    for (Edge e : m.edges()) {
        const Vector3 mid = 0.5 * (e.halfedge().vertex().position() + e.halfedge().tipVertex().position());
        rotation[e.index()] = Vector3(-mid.y(), mid.x(), 0.0).dot(e.halfedge().vector());
    }
    const DenseVector<double> gamma = decompose(h, rotation).harmonic;
    const DenseVector<double> exact = h.exactPart(f), coexact = h.coexactPart(g);
    const Parts p = decompose(h, exact + coexact + gamma);
    const double scale = (exact + coexact + gamma).cwiseAbs().maxCoeff();
    CHECK((p.exact - exact).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    CHECK((p.coexact - coexact).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    CHECK((p.harmonic - gamma).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    // The potentials solve their systems.
    const DenseVector<double> omega = exact + coexact + gamma;
    const DenseVector<double> alpha = h.computeZeroFormPotential(omega);
    const DenseVector<double> lhs = h.d0.transpose() * (h.star1 * (h.d0 * alpha));
    const DenseVector<double> rhs = h.d0.transpose() * (h.star1 * omega);
    CHECK((lhs - rhs).cwiseAbs().maxCoeff() <= 1e-9 * rhs.cwiseAbs().maxCoeff());
    const DenseVector<double> beta = h.computeTwoFormPotential(omega);
    const DenseVector<double> d1omega = h.d1 * omega;
    CHECK((h.d1 * h.coexactPart(beta) - d1omega).cwiseAbs().maxCoeff() <= 1e-9 * d1omega.cwiseAbs().maxCoeff());
}

TEST_CASE("Hodge decomposition: Cholesky for the 0-form potential, LU for the 2-form potential", "[ch08][hodge]")
{
    const Mesh m = test::twistedTorus(2.0, 0.7, 12, 8);
    const HodgeDecomposition h(m);
    const DenseVector<double> omega = mixedField(m, h);
    using Kind = SparseFactor<double>::Kind;
    long cholesky = SparseFactor<double>::factorizationCount(Kind::Cholesky),
         lu = SparseFactor<double>::factorizationCount(Kind::LU);
    h.computeZeroFormPotential(omega);
    CHECK(SparseFactor<double>::factorizationCount(Kind::Cholesky) - cholesky == 1);
    CHECK(SparseFactor<double>::factorizationCount(Kind::LU) - lu == 0);
    cholesky = SparseFactor<double>::factorizationCount(Kind::Cholesky);
    lu = SparseFactor<double>::factorizationCount(Kind::LU);
    h.computeTwoFormPotential(omega);
    CHECK(SparseFactor<double>::factorizationCount(Kind::Cholesky) - cholesky == 0);
    CHECK(SparseFactor<double>::factorizationCount(Kind::LU) - lu == 1);
}

TEST_CASE("HodgeDecomposition names an edge whose star1 is zero", "[ch08][hodge]")
{
    // generate::torus is made of isosceles trapezoids: cyclic, so their diagonals have star1 = 0.
    const Mesh m = generate::torus(2.0, 0.7, 12, 8);
    CHECK_THROWS_WITH(HodgeDecomposition(m), Catch::Contains("star1 is") && Catch::Contains("on edge"));
}

TEST_CASE("HodgeDecomposition refuses a mesh with a zero-area face", "[ch08][hodge]")
{
    const Mesh m({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(2, 0, 0), Vector3(1, 1, 0)},
                 {{0, 1, 3}, {1, 2, 3}, {0, 2, 1}});
    CHECK_THROWS_AS(HodgeDecomposition(m), LinearAlgebraError);
}
