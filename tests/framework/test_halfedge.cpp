#include "TestSupport.h"

#include <catch2/catch.hpp>

using namespace dec;

TEST_CASE("octahedron: counts, topology and halfedge invariants", "[mesh]")
{
    const Mesh m = test::octahedron();
    CHECK(m.nVertices() == 6);
    CHECK(m.nEdges() == 12);
    CHECK(m.nFaces() == 8);
    CHECK(m.nBoundaryLoops() == 0);
    CHECK(m.eulerCharacteristic() == 2);
    CHECK(m.genus() == 0);
    for (HalfEdge h : m.halfedges()) {
        CHECK(h.flip().flip() == h);
        CHECK(h.flip() != h);
        CHECK(h.next().next().next() == h);
        CHECK(h.next().vertex() == h.tipVertex());
        CHECK(h.edge() == h.flip().edge());
    }
    for (Vertex v : m.vertices()) CHECK(v.degree() == 4);
}

TEST_CASE("single triangle has one boundary loop of three halfedges", "[mesh]")
{
    const Mesh m = test::singleTriangle();
    REQUIRE(m.nBoundaryLoops() == 1);
    const Face b = *m.boundaries().begin();
    CHECK(b.isBoundary());
    CHECK(b.degree() == 3);
    for (HalfEdge h : b.halfedges()) {
        CHECK(h.onBoundary());
        CHECK_FALSE(h.flip().onBoundary());
    }
    for (Vertex v : m.vertices()) CHECK(v.onBoundary());
    CHECK(m.eulerCharacteristic() == 1);
    CHECK(m.genus() == 0);
}
