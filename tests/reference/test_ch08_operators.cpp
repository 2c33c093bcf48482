// Chapter 8, Coding 14-15: exterior derivatives and diagonal Hodge stars.

#include "TestSupport.h"
#include "test_ch08_meshes.h"

#include <dec/DiscreteExteriorCalculus.h>
#include <dec/MeshGenerators.h>
#include <dec/OneForms.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace dec;

namespace {

// The value of a sparse matrix at (i, j), and its number of stored nonzeros in row i.
double at(const SparseMatrix<double>& A, int i, int j) { return A.coeff(i, j); }
int rowCount(const SparseMatrix<double>& A, int i)
{
    const SparseMatrix<double> row = A.row(i);
    int n = 0;
    for (int k = 0; k < row.outerSize(); ++k)
        for (SparseMatrix<double>::InnerIterator it(row, k); it; ++it)
            if (it.value() != 0.0) ++n;
    return n;
}

// The edge between vertices a and b, or -1.
int edgeBetween(const Mesh& m, int a, int b)
{
    for (Edge e : m.edges()) {
        const HalfEdge h = e.halfedge();
        if ((h.vertex().index() == a && h.tipVertex().index() == b) ||
            (h.vertex().index() == b && h.tipVertex().index() == a))
            return e.index();
    }
    return -1;
}

std::vector<Mesh> someMeshes()
{
    std::vector<Mesh> meshes;
    meshes.push_back(test::cornerTetrahedron());
    meshes.push_back(generate::icosphere(3));
    meshes.push_back(generate::torus(2.0, 0.7, 12, 8));
    meshes.push_back(generate::disk(4));
    meshes.push_back(generate::hemisphere(3));
    meshes.push_back(test::holedPlate(2));
    return meshes;
}

}  // namespace

TEST_CASE("d1 d0 is exactly zero", "[ch08][dec]")
{
    for (const Mesh& m : someMeshes()) {
        SparseMatrix<double> d0, d1;
        ExteriorDerivative0Form<double>::build(m, d0);
        ExteriorDerivative1Form<double>::build(m, d1);
        REQUIRE(d0.rows() == m.nEdges());
        REQUIRE(d0.cols() == m.nVertices());
        REQUIRE(d1.rows() == m.nFaces());
        REQUIRE(d1.cols() == m.nEdges());
        const SparseMatrix<double> dd = d1 * d0;
        CHECK(maxAbs(dd) == 0.0);
    }
}

TEST_CASE("d0: row e is -1 at the tail and +1 at the tip of edge e, nothing else", "[ch08][dec]")
{
    for (const Mesh& m : someMeshes()) {
        SparseMatrix<double> d0;
        ExteriorDerivative0Form<double>::build(m, d0);
        CHECK(d0.nonZeros() == 2 * m.nEdges());
        for (Edge e : m.edges()) {
            const HalfEdge h = e.halfedge();
            CHECK(at(d0, e.index(), h.vertex().index()) == -1.0);
            CHECK(at(d0, e.index(), h.tipVertex().index()) == 1.0);
            CHECK(rowCount(d0, e.index()) == 2);
        }
    }
}

TEST_CASE("d1: row f is +1 at edges whose halfedge 2e lies in f, -1 at those whose 2e+1 does", "[ch08][dec]")
{
    for (const Mesh& m : someMeshes()) {
        SparseMatrix<double> d1;
        ExteriorDerivative1Form<double>::build(m, d1);
        CHECK(d1.nonZeros() == 3 * m.nFaces());
        for (Face f : m.faces()) {
            CHECK(rowCount(d1, f.index()) == 3);
            for (HalfEdge h : f.halfedges())
                CHECK(at(d1, f.index(), h.edge().index()) == (h.index() % 2 == 0 ? 1.0 : -1.0));
        }
    }
}

TEST_CASE("d0 of a function is its difference along each edge, d1 of a 1-form its circulation", "[ch08][dec]")
{
    const Mesh m = generate::torus(2.0, 0.5, 9, 7);
    SparseMatrix<double> d0, d1;
    ExteriorDerivative0Form<double>::build(m, d0);
    ExteriorDerivative1Form<double>::build(m, d1);
    DenseVector<double> f(m.nVertices());
    for (Vertex v : m.vertices()) f[v.index()] = std::sin(v.position().x()) + 3.0 * v.position().z();
    const DenseVector<double> df = d0 * f;
    for (Edge e : m.edges())
        CHECK(df[e.index()] ==
              Approx(f[e.halfedge().tipVertex().index()] - f[e.halfedge().vertex().index()]).margin(1e-14));
    // A 1-form equal to 1 on a single edge circulates +1 around the face of its halfedge 2e.
    DenseVector<double> w = DenseVector<double>::Zero(m.nEdges());
    const Edge e = m.edge(17);
    w[e.index()] = 1.0;
    const DenseVector<double> dw = d1 * w;
    CHECK(dw[e.halfedge().face().index()] == 1.0);
    CHECK(dw[e.halfedge().flip().face().index()] == -1.0);
    CHECK(dw.cwiseAbs().sum() == 2.0);
}

TEST_CASE("Hodge stars of the corner tetrahedron, entry by entry", "[ch08][dec]")
{
    const Mesh m = test::cornerTetrahedron();
    SparseMatrix<double> s0, s1, s2;
    HodgeStar0Form<double>::build(m, s0);
    HodgeStar1Form<double>::build(m, s1);
    HodgeStar2Form<double>::build(m, s2);
    REQUIRE(s0.rows() == 4);
    REQUIRE(s1.rows() == 6);
    REQUIRE(s2.rows() == 4);
    CHECK(s0.nonZeros() == 4);
    CHECK(s1.nonZeros() == 6);
    CHECK(s2.nonZeros() == 4);
    // star0: one third of the incident areas. O touches three right faces (area 1/2 each);
    // A, B, C touch two of those and the equilateral face (area sqrt(3)/2).
    CHECK(at(s0, 0, 0) == Approx(0.5).epsilon(1e-14));
    for (int v = 1; v < 4; ++v) CHECK(at(s0, v, v) == Approx((1.0 + std::sqrt(3.0) / 2.0) / 3.0).epsilon(1e-14));
    // star1: a leg OA lies in two right faces, opposite a 45 degree angle in each: (1 + 1)/2 = 1.
    // A hypotenuse AB is opposite the right angle (cot 0) and a 60 degree angle: (0 + 1/sqrt 3)/2.
    for (int v = 1; v < 4; ++v) CHECK(at(s1, edgeBetween(m, 0, v), edgeBetween(m, 0, v)) == Approx(1.0).epsilon(1e-13));
    for (auto [a, b] : {std::pair{1, 2}, std::pair{2, 3}, std::pair{1, 3}}) {
        const int e = edgeBetween(m, a, b);
        CHECK(at(s1, e, e) == Approx(0.5 / std::sqrt(3.0)).epsilon(1e-13));
    }
    // star2: one over the face areas; face 3 is the equilateral one.
    for (int f = 0; f < 3; ++f) CHECK(at(s2, f, f) == Approx(2.0).epsilon(1e-14));
    CHECK(at(s2, 3, 3) == Approx(2.0 / std::sqrt(3.0)).epsilon(1e-14));
}

TEST_CASE("Hodge stars of a 3-4-5 triangle: boundary edges have a single cotan", "[ch08][dec]")
{
    const Mesh m = test::triangle345();
    SparseMatrix<double> s0, s1, s2;
    HodgeStar0Form<double>::build(m, s0);
    HodgeStar1Form<double>::build(m, s1);
    HodgeStar2Form<double>::build(m, s2);
    REQUIRE(s2.rows() == 1);  // the boundary loop is not a 2-cell
    CHECK(at(s2, 0, 0) == Approx(1.0 / 6.0).epsilon(1e-14));
    for (int v = 0; v < 3; ++v) CHECK(at(s0, v, v) == Approx(2.0).epsilon(1e-14));
    // Opposite P2 (cot = 4/3) is edge P0P1; opposite P1 (cot = 3/4) is P2P0; opposite the right angle is P1P2.
    CHECK(at(s1, edgeBetween(m, 0, 1), edgeBetween(m, 0, 1)) == Approx(2.0 / 3.0).epsilon(1e-13));
    CHECK(at(s1, edgeBetween(m, 2, 0), edgeBetween(m, 2, 0)) == Approx(3.0 / 8.0).epsilon(1e-13));
    CHECK(at(s1, edgeBetween(m, 1, 2), edgeBetween(m, 1, 2)) == Approx(0.0).margin(1e-14));
}

TEST_CASE("star1 on an interior edge of a sphere: (cot a + cot b)/2 from the geometry", "[ch08][dec]")
{
    const Mesh m = generate::icosphere(4);
    SparseMatrix<double> s1;
    HodgeStar1Form<double>::build(m, s1);
    CHECK(s1.nonZeros() == m.nEdges());
    auto cotOpposite = [](HalfEdge h) {
        const Vector3 c = h.next().tipVertex().position();
        const Vector3 u = h.vertex().position() - c, w = h.tipVertex().position() - c;
        return u.dot(w) / u.cross(w).norm();
    };
    for (Edge e : m.edges())
        CHECK(at(s1, e.index(), e.index()) ==
              Approx(0.5 * (cotOpposite(e.halfedge()) + cotOpposite(e.halfedge().flip()))).epsilon(1e-12));
}

TEST_CASE("complex operators have the real operators' entries and no imaginary part", "[ch08][dec]")
{
    const Mesh m = generate::hemisphere(3);
    SparseMatrix<double> r;
    SparseMatrix<Complex> c;
    auto compare = [&](const char* name) {
        INFO(name);
        REQUIRE(c.rows() == r.rows());
        REQUIRE(c.cols() == r.cols());
        const SparseMatrix<double> re = c.real(), im = c.imag();
        CHECK(maxAbs(SparseMatrix<double>(re - r)) == 0.0);
        CHECK(maxAbs(im) == 0.0);
    };
    HodgeStar0Form<double>::build(m, r);
    HodgeStar0Form<Complex>::build(m, c);
    compare("star0");
    HodgeStar1Form<double>::build(m, r);
    HodgeStar1Form<Complex>::build(m, c);
    compare("star1");
    HodgeStar2Form<double>::build(m, r);
    HodgeStar2Form<Complex>::build(m, c);
    compare("star2");
    ExteriorDerivative0Form<double>::build(m, r);
    ExteriorDerivative0Form<Complex>::build(m, c);
    compare("d0");
    ExteriorDerivative1Form<double>::build(m, r);
    ExteriorDerivative1Form<Complex>::build(m, c);
    compare("d1");
}

TEST_CASE("Stokes: star0 sums to the area, star2 inverts the face areas", "[ch08][dec]")
{
    const Mesh m = generate::torus(3.0, 1.0, 16, 10);
    SparseMatrix<double> s0, s2;
    HodgeStar0Form<double>::build(m, s0);
    HodgeStar2Form<double>::build(m, s2);
    CHECK(DenseVector<double>(s0.diagonal()).sum() == Approx(m.totalArea()).epsilon(1e-12));
    for (Face f : m.faces()) CHECK(at(s2, f.index(), f.index()) * f.area() == Approx(1.0).epsilon(1e-12));
}
