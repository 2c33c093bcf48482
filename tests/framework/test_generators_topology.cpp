// Every generator's V, E, F, boundary loops and genus against the closed-form counts its header
// states, over several parameters.

#include "TestSupport.h"
#include "test_generators_support.h"

#include <dec/MeshGenerators.h>

#include <catch2/catch.hpp>

using namespace dec;

namespace {

struct Counts {
    long vertices, edges, faces;
    int boundaryLoops, genus;
};

void requireCounts(const Mesh& m, const Counts& expected)
{
    CHECK(m.nVertices() == expected.vertices);
    CHECK(m.nEdges() == expected.edges);
    CHECK(m.nFaces() == expected.faces);
    CHECK(m.nBoundaryLoops() == expected.boundaryLoops);
    CHECK(m.genus() == expected.genus);
    CHECK(m.connectedComponents() == 1);
    CHECK(m.eulerCharacteristic() == 2 - 2 * expected.genus - expected.boundaryLoops);
}

long pow4(int k) { return 1L << (2 * k); }

}  // namespace

TEST_CASE("icosphere and noisy sphere counts", "[generate]")
{
    for (long n : {1, 2, 5, 8, 13}) {
        INFO("frequency " << n);
        const Counts c{10 * n * n + 2, 30 * n * n, 20 * n * n, 0, 0};
        requireCounts(generate::icosphere(static_cast<int>(n)), c);
        requireCounts(generate::noisySphere(static_cast<int>(n), 0.1, 7), c);
    }
}

TEST_CASE("torus counts", "[generate]")
{
    for (auto [nu, nv] : {std::pair<long, long>{3, 3}, {12, 8}, {48, 24}, {7, 30}}) {
        INFO("nu " << nu << ", nv " << nv);
        requireCounts(generate::torus(2.0, 0.5, static_cast<int>(nu), static_cast<int>(nv)), {nu * nv, 3 * nu * nv, 2 * nu * nv, 0, 1});
    }
}

TEST_CASE("ring disk, hemisphere and curved patch counts", "[generate]")
{
    for (long r : {1, 2, 5, 16}) {
        INFO("rings " << r);
        // Ring k has 6k vertices; the 6r outer edges are the only boundary edges.
        const long faces = 6 * r * r;
        const Counts c{1 + 3 * r * (r + 1), (3 * faces + 6 * r) / 2, faces, 1, 0};
        requireCounts(generate::disk(static_cast<int>(r)), c);
        requireCounts(generate::hemisphere(static_cast<int>(r)), c);
        requireCounts(generate::curvedPatch(static_cast<int>(r), 0.8), c);
    }
}

TEST_CASE("genus surface counts for genus 0 to 4", "[generate][genus]")
{
    for (int g = 0; g <= 4; ++g) {
        for (int level = 0; level <= 3; ++level) {
            INFO("genus " << g << ", resolution " << level);
            const long faces = (72L * g + 56) * pow4(level);
            requireCounts(generate::genusSurface(g, level), {faces / 2 + 2 - 2 * g, 3 * faces / 2, faces, 0, g});
        }
    }
}

TEST_CASE("disk with 0 to 3 holes: counts and boundary loops", "[generate][holes]")
{
    for (long n : {1, 2, 3, 6}) {
        INFO("resolution " << n);
        const Mesh none = generate::diskWithHoles(0, static_cast<int>(n));
        CHECK(generate::disk(static_cast<int>(2 * n)).nFaces() == none.nFaces());
        requireCounts(none, {1 + 6 * n * (2 * n + 1), (3 * 24 * n * n + 12 * n) / 2, 24 * n * n, 1, 0});

        // Annulus: 8n points per ring, n + 1 rings, 16n boundary edges.
        requireCounts(generate::diskWithHoles(1, static_cast<int>(n)), {8 * n * (n + 1), (3 * 16 * n * n + 16 * n) / 2, 16 * n * n, 2, 0});

        for (long k : {2, 3}) {
            INFO(k << " holes");
            const long faces = 16 * k * n * n;
            const long boundaryEdges = (4 * k * n + 4 * n) + 8 * k * n;  // rectangle, then the holes
            const long vertices = 8 * k * n * n + 8 * k * n - (k - 1) * (2 * n + 1);
            requireCounts(generate::diskWithHoles(static_cast<int>(k), static_cast<int>(n)),
                          {vertices, (3 * faces + boundaryEdges) / 2, faces, static_cast<int>(k) + 1, 0});
        }
    }
}

TEST_CASE("planar grid counts", "[generate]")
{
    for (auto [nx, ny] : {std::pair<long, long>{1, 1}, {3, 2}, {10, 40}}) {
        INFO(nx << " x " << ny);
        requireCounts(generate::planarGrid(static_cast<int>(nx), static_cast<int>(ny), 2.0, 0.5),
                      {(nx + 1) * (ny + 1), nx * (ny + 1) + ny * (nx + 1) + nx * ny, 2 * nx * ny, 1, 0});
    }
}

TEST_CASE("generators refuse parameters they cannot mesh", "[generate]")
{
    CHECK_THROWS_AS(generate::genusSurface(-1, 2), std::invalid_argument);
    CHECK_THROWS_AS(generate::genusSurface(2, -1), std::invalid_argument);
    CHECK_THROWS_AS(generate::diskWithHoles(-1, 2), std::invalid_argument);
    CHECK_THROWS_AS(generate::diskWithHoles(2, 0), std::invalid_argument);
    CHECK_THROWS_AS(generate::planarGrid(0, 3, 1.0, 1.0), std::invalid_argument);
    CHECK_THROWS_AS(generate::planarGrid(3, 3, -1.0, 1.0), std::invalid_argument);
}
