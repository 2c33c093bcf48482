#include "TestSupport.h"

#include <dec/MeshGenerators.h>

#include <catch2/catch.hpp>

using namespace dec;

namespace {
// Sum over faces of (centroid · normal) · area: positive when faces point away from the origin.
double outwardFlux(const Mesh& m)
{
    double flux = 0.0;
    for (Face f : m.faces()) {
        const HalfEdge h = f.halfedge();
        flux += f.centroid().dot(h.vector().cross(h.next().vector()));
    }
    return flux;
}
}  // namespace

TEST_CASE("icosphere counts, radius and outward orientation", "[generate]")
{
    for (int n : {1, 2, 3, 7}) {
        const Mesh m = generate::icosphere(n);
        CHECK(m.nFaces() == 20 * n * n);
        CHECK(m.nVertices() == 10 * n * n + 2);
        CHECK(m.genus() == 0);
        CHECK(m.isClosed());
        for (const Vector3& p : m.position) CHECK(p.norm() == Approx(1.0));
        CHECK(outwardFlux(m) > 0.0);
    }
}

TEST_CASE("torus, disk and hemisphere topology", "[generate]")
{
    const Mesh t = generate::torus(2.0, 0.5, 12, 8);
    CHECK(t.genus() == 1);
    CHECK(t.nFaces() == 2 * 12 * 8);
    CHECK(outwardFlux(t) > 0.0);
    const Mesh d = generate::disk(5);
    CHECK(d.nVertices() == 1 + 3 * 5 * 6);
    CHECK(d.nFaces() == 6 * 25);
    CHECK(d.nBoundaryLoops() == 1);
    CHECK(d.genus() == 0);
    CHECK(d.totalArea() == Approx(PI).epsilon(0.05));
    for (Face f : d.faces()) CHECK(f.normal().z() == Approx(1.0));
    const Mesh h = generate::hemisphere(6);
    CHECK(h.nBoundaryLoops() == 1);
    CHECK(h.eulerCharacteristic() == 1);
    CHECK(outwardFlux(h) > 0.0);
}
