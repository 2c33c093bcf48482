// Halfedge invariants and topology of the built-in and generated meshes. Expected numbers come
// from closed formulas (the generators' documented counts, V − E + F = 2 − 2g − b), not from runs.

#include "MeshInvariants.h"
#include "TestSupport.h"

#include <dec/MeshGenerators.h>

#include <catch2/catch.hpp>

using namespace dec;
using test::topologyOf;

TEST_CASE("octahedron: counts and topology and halfedge invariants", "[mesh]")
{
    const Mesh m = test::octahedron();
    CHECK(m.nVertices() == 6);
    CHECK(m.nEdges() == 12);
    CHECK(m.nFaces() == 8);
    CHECK(m.nBoundaryLoops() == 0);
    CHECK(m.eulerCharacteristic() == 2);
    CHECK(m.genus() == 0);
    CHECK(m.connectedComponents() == 1);
    CHECK_MESH_SOUND(m);
    for (HalfEdge h : m.halfedges()) {
        CHECK(h.flip().flip() == h);
        CHECK(h.flip() != h);
        CHECK(h.next().next().next() == h);
        CHECK(h.next().vertex() == h.tipVertex());
        CHECK(h.edge() == h.flip().edge());
        CHECK(h.prev().next() == h);
    }
    for (Vertex v : m.vertices()) CHECK(v.degree() == 4);
    CHECK(test::signedVolume(m) == Approx(4.0 / 3.0));
}

TEST_CASE("single triangle has one boundary loop of three halfedges", "[mesh]")
{
    const Mesh m = test::singleTriangle();
    CHECK_MESH_SOUND(m);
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

TEST_CASE("faces keep the vertex order they were given", "[mesh]")
{
    const std::vector<std::array<int, 3>> triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                                       {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    const Mesh m = test::octahedron();
    for (Face f : m.faces()) {
        std::array<int, 3> got{};
        int k = 0;
        for (Vertex v : f.vertices()) got[static_cast<std::size_t>(k++)] = v.index();
        CHECK(got == triangles[static_cast<std::size_t>(f.index())]);
    }
}

TEST_CASE("icospheres are sound and closed with genus 0 and counts from the frequency", "[mesh][generate]")
{
    for (int n : {1, 2, 3, 5, 8}) {
        INFO("frequency " << n);
        const Mesh m = generate::icosphere(n);
        CHECK_MESH_SOUND(m);
        const test::Topology t = topologyOf(m);
        INFO(t.str());
        CHECK(t.vertices == 10 * n * n + 2);
        CHECK(t.faces == 20 * n * n);
        CHECK(t.edges == 30 * n * n);
        CHECK(t.boundaryLoops == 0);
        CHECK(t.euler == 2);
        CHECK(t.genus == 0);
        CHECK(t.components == 1);
        CHECK(test::signedVolume(m) > 0.0);
    }
}

TEST_CASE("tori are sound and closed with genus 1 at every grid size down to 3 x 3", "[mesh][generate]")
{
    for (auto [nu, nv] : {std::pair{3, 3}, std::pair{4, 3}, std::pair{12, 8}, std::pair{40, 7}}) {
        INFO("nu " << nu << " nv " << nv);
        const Mesh m = generate::torus(2.0, 0.5, nu, nv);
        CHECK_MESH_SOUND(m);
        const test::Topology t = topologyOf(m);
        INFO(t.str());
        CHECK(t.vertices == nu * nv);
        CHECK(t.faces == 2 * nu * nv);
        CHECK(t.edges == 3 * nu * nv);
        CHECK(t.boundaryLoops == 0);
        CHECK(t.euler == 0);
        CHECK(t.genus == 1);
        CHECK(t.components == 1);
    }
}

TEST_CASE("disks and hemispheres and curved patches have one boundary loop of 6 rings edges", "[mesh][generate]")
{
    for (int rings : {1, 2, 5, 9}) {
        INFO("rings " << rings);
        for (const Mesh& m : {generate::disk(rings), generate::hemisphere(rings), generate::curvedPatch(rings, 0.7)}) {
            CHECK_MESH_SOUND(m);
            const test::Topology t = topologyOf(m);
            INFO(t.str());
            CHECK(t.vertices == 1 + 3 * rings * (rings + 1));
            CHECK(t.faces == 6 * rings * rings);
            CHECK(t.boundaryLoops == 1);
            CHECK(t.boundaryLengths == std::vector<int>{6 * rings});
            CHECK(t.euler == 1);
            CHECK(t.genus == 0);
            CHECK(t.components == 1);
            int boundaryVertices = 0;
            for (Vertex v : m.vertices()) boundaryVertices += v.onBoundary();
            CHECK(boundaryVertices == 6 * rings);
        }
    }
}

TEST_CASE("noisy spheres keep the icosphere's connectivity", "[mesh][generate]")
{
    for (unsigned seed : {1u, 7u, 12345u}) {
        const Mesh m = generate::noisySphere(4, 0.2, seed);
        CHECK_MESH_SOUND(m);
        const test::Topology t = topologyOf(m);
        CHECK(t.vertices == 162);
        CHECK(t.faces == 320);
        CHECK(t.genus == 0);
        CHECK(t.boundaryLoops == 0);
    }
}
