// Shape of the generated meshes: orientation, triangle quality (bounds measured on the
// generators and stated here), positions where the construction puts them, determinism.

#include "TestSupport.h"
#include "test_generators_support.h"

#include <dec/MeshGenerators.h>
#include <dec/MeshIO.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

using namespace dec;
using test::angleRange;

// Smallest angles measured: icosphere 54.0° (tends to 54° as the frequency grows), genus
// surfaces 31.6° (genus 0-4, resolution 0-5), annulus 25.4° (resolution 1, 34° from 2 on),
// holes in squares 24.2°, ring disk and hemisphere 26.0°, curved patch 22.3° (curvature 1).
TEST_CASE("no needle-like triangles", "[generate][quality]")
{
    for (int n : {1, 2, 4, 8, 16, 32}) CHECK(angleRange(generate::icosphere(n)).smallest > 50.0);
    for (int g = 0; g <= 4; ++g)
        for (int level = 0; level <= 4; ++level) {
            INFO("genus " << g << ", resolution " << level);
            const auto range = angleRange(generate::genusSurface(g, level));
            CHECK(range.smallest > 30.0);
            CHECK(range.largest < 105.0);
        }
    for (int k = 1; k <= 4; ++k)
        for (int n : {1, 2, 4, 8, 16}) {
            INFO(k << " holes, resolution " << n);
            const auto range = angleRange(generate::diskWithHoles(k, n));
            CHECK(range.smallest > 24.0);
            CHECK(range.largest < 115.0);
        }
    for (int r : {2, 4, 8, 16}) {
        CHECK(angleRange(generate::disk(r)).smallest > 29.9);
        CHECK(angleRange(generate::hemisphere(r)).smallest > 25.0);
        CHECK(angleRange(generate::curvedPatch(r, 1.0)).smallest > 22.0);
    }
    // The grid's triangles are right triangles with legs width/nx and height/ny.
    const auto grid = angleRange(generate::planarGrid(4, 2, 4.0, 0.25));
    CHECK(grid.smallest == Approx(std::atan(0.125) * 180.0 / PI));
    CHECK(grid.largest == Approx(90.0));
}

TEST_CASE("closed generated surfaces face outwards and enclose the right volume", "[generate]")
{
    const double sphere = 4.0 * PI / 3.0;
    CHECK(test::signedVolume(generate::icosphere(32)) == Approx(sphere).epsilon(0.005));
    CHECK(test::signedVolume(generate::icosphere(32)) < sphere);  // inscribed
    CHECK(test::signedVolume(generate::noisySphere(16, 0.05, 3)) == Approx(sphere).epsilon(0.02));
    CHECK(test::signedVolume(generate::torus(2.0, 0.5, 96, 48)) == Approx(2.0 * PI * PI * 2.0 * 0.25).epsilon(0.005));
    for (int g = 0; g <= 4; ++g) {
        // Loop subdivision rounds the slab of 3(2g+1) − g unit cubes; it keeps most of the volume.
        const double slab = 3.0 * (2 * g + 1) - g;
        const double volume = test::signedVolume(generate::genusSurface(g, 3));
        CHECK(volume > 0.6 * slab);
        CHECK(volume < slab);
    }
}

TEST_CASE("genus surface: each resolution samples the same limit surface", "[generate][genus]")
{
    // Loop subdivision keeps the old vertices first, so vertex i of level r and of level r + 1
    // is the same point of the limit surface.
    for (int g : {0, 2, 3}) {
        const Mesh coarse = generate::genusSurface(g, 1), fine = generate::genusSurface(g, 2);
        double gap = 0.0;
        for (Vertex v : coarse.vertices()) gap = std::max(gap, (v.position() - fine.position[fine.vertex(v.index())]).norm());
        CHECK(gap < 1e-12);
        // The slab is centred on the origin and symmetric under x → −x, y → −y, z → −z.
        Vector3 lo = fine.boundingBoxMin(), hi = fine.boundingBoxMax();
        CHECK((lo + hi).norm() < 1e-12);
        // (2g+1) × 3 × 1 cubes: the holes run along x.
        CHECK((hi.x() - lo.x() > hi.y() - lo.y()) == (g >= 2));
    }
}

TEST_CASE("flat generators lie in z = 0 with every triangle counter-clockwise", "[generate][holes]")
{
    for (int k = 0; k <= 3; ++k) {
        for (int n : {1, 3, 6}) {
            INFO(k << " holes, resolution " << n);
            const Mesh m = generate::diskWithHoles(k, n);
            CHECK(test::largestHeight(m) == 0.0);
            CHECK(test::smallestPlanarCross(m) > 0.0);
        }
    }
    CHECK(test::smallestPlanarCross(generate::planarGrid(5, 7, 1.0, 3.0)) > 0.0);
    CHECK(test::smallestPlanarCross(generate::disk(9)) > 0.0);
}

TEST_CASE("disk with holes: boundary loops are the rectangle or circle and round holes", "[generate][holes]")
{
    const double hole = std::exp(-PI / 4.0);
    SECTION("annulus: one loop on the unit circle, one on the inner circle")
    {
        const Mesh m = generate::diskWithHoles(1, 5);
        int outer = 0, inner = 0;
        for (Face b : m.boundaries()) {
            const double r = b.halfedge().vertex().position().norm();
            for (Vertex v : b.vertices()) CHECK(v.position().norm() == Approx(r));
            (std::abs(r - 1.0) < 1e-12 ? outer : inner) += 1;
            if (std::abs(r - 1.0) >= 1e-12) CHECK(r == Approx(hole));
            CHECK(b.degree() == 40);
        }
        CHECK(outer == 1);
        CHECK(inner == 1);
    }
    SECTION("three holes in a row of squares")
    {
        const Mesh m = generate::diskWithHoles(3, 4);
        int holes = 0;
        for (Face b : m.boundaries()) {
            Vector3 centre = Vector3::Zero();
            for (Vertex v : b.vertices()) centre += v.position() / b.degree();
            if (b.degree() == 32) {  // 8n points around a hole
                ++holes;
                for (Vertex v : b.vertices()) CHECK((v.position() - centre).norm() == Approx(hole / 2.0));
            } else {
                CHECK(b.degree() == 2 * (3 + 1) * (2 * 4));  // perimeter 8, 2n segments per unit length
                for (Vertex v : b.vertices())
                    CHECK((std::abs(std::abs(v.position().x()) - 1.5) < 1e-12 || std::abs(std::abs(v.position().y()) - 0.5) < 1e-12));
            }
        }
        CHECK(holes == 3);
        // Area of the rectangle less three nearly round holes.
        CHECK(m.totalArea() == Approx(3.0 - 3.0 * PI * hole * hole / 4.0).epsilon(0.01));
    }
}

TEST_CASE("generators are deterministic and seeds matter", "[generate]")
{
    CHECK(toOBJ(generate::genusSurface(3, 2)) == toOBJ(generate::genusSurface(3, 2)));
    CHECK(toOBJ(generate::diskWithHoles(3, 5)) == toOBJ(generate::diskWithHoles(3, 5)));
    CHECK(toOBJ(generate::icosphere(9)) == toOBJ(generate::icosphere(9)));
    CHECK(toOBJ(generate::noisySphere(8, 0.05, 4)) == toOBJ(generate::noisySphere(8, 0.05, 4)));
    CHECK(toOBJ(generate::noisySphere(8, 0.05, 4)) != toOBJ(generate::noisySphere(8, 0.05, 5)));
    // Written to disk and read back, the positions are the same doubles.
    const Mesh m = generate::genusSurface(2, 1);
    const std::string path = std::string(DEC_BINARY_DIR) + "/generator-roundtrip.obj";
    writeOBJ(m, path);
    const Mesh back = loadMesh(path);
    REQUIRE(back.nVertices() == m.nVertices());
    int changed = 0;
    for (Vertex v : m.vertices()) changed += back.position[back.vertex(v.index())] != v.position();
    CHECK(changed == 0);
    std::remove(path.c_str());
}

namespace {

// The smallest |cot α + cot β| over the edges, α and β the angles opposite it: ⋆1 up to ½.
double smallestCotanSum(const Mesh& m)
{
    auto cotOpposite = [](HalfEdge h) {
        const Vector3 a = h.vertex().position(), b = h.tipVertex().position(), c = h.next().tipVertex().position();
        const Vector3 u = a - c, v = b - c;
        return u.dot(v) / u.cross(v).norm();
    };
    double smallest = std::numeric_limits<double>::infinity();
    for (Edge e : m.edges()) smallest = std::min(smallest, std::abs(cotOpposite(e.halfedge()) + cotOpposite(e.halfedge().flip())));
    return smallest;
}

}  // namespace

TEST_CASE("a staggered torus has no zero cotan weights, and the plain grid torus does", "[generate][torus]")
{
    CHECK(smallestCotanSum(generate::torus(2.0, 0.7, 48, 24)) < 1e-12);
    for (const auto& [nu, nv] : {std::pair{48, 24}, {12, 8}, {96, 48}, {4, 3}}) {
        INFO(nu << " x " << nv);
        const Mesh t = generate::torus(2.0, 0.7, nu, nv, true);
        CHECK(t.nVertices() == nu * nv);
        CHECK(t.nFaces() == 2 * nu * nv);
        CHECK(t.genus() == 1);
        CHECK(smallestCotanSum(t) > 0.05);
    }
    CHECK(test::signedVolume(generate::torus(2.0, 0.5, 96, 48, true)) == Approx(2.0 * PI * PI * 2.0 * 0.25).epsilon(0.005));
    CHECK_THROWS_WITH(generate::torus(2.0, 0.7, 9, 8, true), Catch::Contains("even nu"));
}
