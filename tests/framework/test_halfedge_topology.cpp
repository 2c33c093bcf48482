// Topology of surfaces built here from scratch (closed surfaces of genus 2 to 5, planar grids with
// several holes, cylinders, several components; rough, skinny and huge-fan variants) and the
// refusal of everything that is not an oriented manifold (Moebius band, bow-ties, an edge on
// three faces, duplicates, flipped faces). Expected counts are derived from the construction.

#include "MeshInvariants.h"
#include "TestSupport.h"

#include "test_halfedge_shapes.h"

#include <dec/MeshBuilder.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

using namespace dec;
using namespace dec::test;
using test::topologyOf;

namespace {

Mesh build(const Soup& s, std::vector<MeshProblem>* warnings = nullptr)
{
    Mesh m;
    MeshBuilder::build(m, s.positions, s.triangles, warnings);
    return m;
}

// The problem MeshBuilder reports for a soup it must refuse.
MeshProblem refusal(const Soup& s)
{
    try {
        build(s);
    } catch (const MeshError& e) {
        REQUIRE(e.hasProblem());
        CHECK(std::string(e.what()) == e.problem().message);
        CHECK(std::string(e.what()).find('\n') == std::string::npos);
        return e.problem();
    }
    FAIL("the mesh was accepted");
    return {};
}

// Closed slab with h separated single-cell holes: V = 2(nx+1)(ny+1) (every lattice point of
// both layers), squares = 2(nx·ny − h) top and bottom + 2(nx+ny) outer sides + 4h hole walls.
void checkSlab(const Mesh& m, int nx, int ny, int h)
{
    const int squares = 2 * (nx * ny - h) + 2 * (nx + ny) + 4 * h;
    const test::Topology t = topologyOf(m);
    INFO(t.str());
    CHECK(t.vertices == 2 * (nx + 1) * (ny + 1));
    CHECK(t.faces == 2 * squares);
    CHECK(t.edges == 3 * squares);
    CHECK(t.boundaryLoops == 0);
    CHECK(t.euler == 2 - 2 * h);
    CHECK(t.genus == h);
    CHECK(t.components == 1);
}

}  // namespace

TEST_CASE("closed slabs with h holes have genus h", "[mesh][topology]")
{
    for (int h = 1; h <= 5; ++h) {
        INFO("holes " << h);
        const int nx = 2 * h + 1, ny = 3;
        const Mesh m = build(voxelSurface(slab(nx, ny, holesAlongMiddle(h))));
        CHECK_MESH_SOUND(m);
        checkSlab(m, nx, ny, h);
        CHECK(test::signedVolume(m) == Approx(nx * ny - h));  // outward and consistently oriented
    }
}

TEST_CASE("rough and skinny genus-3 slabs keep their topology", "[mesh][topology]")
{
    const Soup base = voxelSurface(slab(7, 3, holesAlongMiddle(3)));
    SECTION("rough: every vertex jittered by up to 0.3")
    {
        for (unsigned seed : {1u, 2u, 3u}) {
            Soup s = base;
            jitter(s, 0.3, seed);
            std::vector<MeshProblem> warnings;
            const Mesh m = build(s, &warnings);
            CHECK(warnings.empty());
            CHECK_MESH_SOUND(m);
            checkSlab(m, 7, 3, 3);
        }
    }
    SECTION("skinny: squashed to a thickness of 1e-7")
    {
        Soup s = base;
        squash(s, 2, 1e-7);
        std::vector<MeshProblem> warnings;
        const Mesh m = build(s, &warnings);
        CHECK(warnings.empty());  // thin is not degenerate
        CHECK_MESH_SOUND(m);
        checkSlab(m, 7, 3, 3);
    }
}

TEST_CASE("a grid with square holes has one boundary loop per hole plus the outer one", "[mesh][topology]")
{
    // 7 × 5 squares, 4 single-square holes that share no vertex with each other or the border.
    const int n = 7, m = 5;
    const std::set<std::pair<int, int>> holes = {{1, 1}, {3, 1}, {5, 1}, {3, 3}};
    const int k = static_cast<int>(holes.size());
    auto check = [&](const Mesh& mesh) {
        CHECK_MESH_SOUND(mesh);
        const test::Topology t = topologyOf(mesh);
        INFO(t.str());
        CHECK(t.vertices == (n + 1) * (m + 1));
        CHECK(t.faces == 2 * (n * m - k));
        CHECK(t.edges == n * (m + 1) + (n + 1) * m + (n * m - k));  // grid lines plus one diagonal per square
        CHECK(t.boundaryLoops == 1 + k);
        CHECK(t.boundaryLengths == std::vector<int>{4, 4, 4, 4, 2 * (n + m)});
        CHECK(t.euler == 1 - k);
        CHECK(t.genus == 0);
        CHECK(t.components == 1);
        int boundaryVertices = 0;
        for (Vertex v : mesh.vertices()) boundaryVertices += v.onBoundary();
        CHECK(boundaryVertices == 2 * (n + m) + 4 * k);
    };
    SECTION("flat") { check(build(grid(n, m, holes))); }
    SECTION("rough")
    {
        Soup s = grid(n, m, holes);
        jitter(s, 0.4, 99);
        check(build(s));
    }
    SECTION("skinny: squashed by 1e-9 in y")
    {
        Soup s = grid(n, m, holes);
        squash(s, 1, 1e-9);
        std::vector<MeshProblem> warnings;
        check(build(s, &warnings));
        CHECK(warnings.empty());
    }
}

TEST_CASE("a cylinder has two boundary loops and χ = 0", "[mesh][topology]")
{
    for (int n : {3, 4, 10}) {
        const Mesh m = build(grid(n, 2, {}, true));
        CHECK_MESH_SOUND(m);
        const test::Topology t = topologyOf(m);
        INFO(t.str());
        CHECK(t.vertices == 3 * n);
        CHECK(t.faces == 4 * n);
        CHECK(t.boundaryLengths == std::vector<int>{n, n});
        CHECK(t.euler == 0);
        CHECK(t.genus == 0);
    }
}

TEST_CASE("several components: genus and χ add up", "[mesh][topology]")
{
    const Soup s = concatenate(concatenate(soupOf(test::octahedron()), voxelSurface(slab(5, 3, holesAlongMiddle(2)))),
                               grid(3, 3, {{1, 1}}));
    const Mesh m = build(s);
    CHECK_MESH_SOUND(m);
    const test::Topology t = topologyOf(m);
    INFO(t.str());
    CHECK(t.components == 3);
    CHECK(t.genus == 0 + 2 + 0);
    CHECK(t.boundaryLoops == 2);
    CHECK(t.euler == 2 + (2 - 2 * 2) + (2 - 2));
}

TEST_CASE("very skinny triangles and a huge fan around one vertex", "[mesh][topology]")
{
    SECTION("a strip of needles 1e-12 wide is sound and not degenerate")
    {
        Soup s = grid(200, 1, {});
        squash(s, 1, 1e-12);
        std::vector<MeshProblem> warnings;
        const Mesh m = build(s, &warnings);
        CHECK(warnings.empty());
        CHECK_MESH_SOUND(m);
        CHECK(topologyOf(m).boundaryLengths == std::vector<int>{2 * 201});
    }
    SECTION("100000 triangles around one vertex, listed in reverse order, build quickly")
    {
        const int n = 100000;
        Soup s;
        s.positions.emplace_back(0, 0, 0);
        for (int i = 0; i < n; ++i) s.positions.emplace_back(std::cos(2 * PI * i / n), std::sin(2 * PI * i / n), 0.0);
        for (int i = n - 1; i >= 0; --i) s.triangles.push_back({0, 1 + i, 1 + (i + 1) % n});
        const auto start = std::chrono::steady_clock::now();
        const Mesh m = build(s);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        CHECK(seconds < 10.0);  // quadratic work here took about a minute
        CHECK(m.vertex(0).degree() == n);
        CHECK(topologyOf(m).boundaryLengths == std::vector<int>{n});
        CHECK(m.genus() == 0);
    }
}

TEST_CASE("a Moebius band is refused as non-orientable", "[mesh][validation]")
{
    for (int n : {3, 5, 8}) {
        // Top vertex 2i, bottom 2i+1; the last quad glues top to bottom (the half twist).
        Soup s;
        for (int i = 0; i < n; ++i) {
            const double t = 2 * PI * i / n;
            for (double w : {0.3, -0.3}) {
                const double r = 1 + w * std::cos(t / 2);
                s.positions.emplace_back(r * std::cos(t), r * std::sin(t), w * std::sin(t / 2));
            }
        }
        for (int i = 0; i < n; ++i) {
            const int top = 2 * i, bottom = 2 * i + 1;
            const int nextTop = i + 1 < n ? 2 * (i + 1) : 1, nextBottom = i + 1 < n ? 2 * (i + 1) + 1 : 0;
            s.triangles.push_back({top, bottom, nextBottom});
            s.triangles.push_back({top, nextBottom, nextTop});
        }
        const MeshProblem p = refusal(s);
        CHECK(p.kind == MeshProblemKind::NonOrientable);
        CHECK(p.face >= 0);
        CHECK(p.message.find("non-orientable") != std::string::npos);
    }
}

TEST_CASE("flipped faces are an inconsistent orientation and the message counts the faces to reverse", "[mesh][validation]")
{
    Soup s = soupOf(test::octahedron());
    SECTION("one face")
    {
        std::swap(s.triangles[5][1], s.triangles[5][2]);
        const MeshProblem p = refusal(s);
        CHECK(p.kind == MeshProblemKind::InconsistentOrientation);
        CHECK(p.face == 5);  // every conflict pairs face 5 with an earlier or later neighbour; 5 completes the first
        CHECK(p.message.find("reversing the vertex order of 1 face(s)") != std::string::npos);
    }
    SECTION("five of eight faces: reversing the other three is cheaper")
    {
        for (int f : {0, 1, 2, 3, 4}) std::swap(s.triangles[static_cast<std::size_t>(f)][1], s.triangles[static_cast<std::size_t>(f)][2]);
        const MeshProblem p = refusal(s);
        CHECK(p.kind == MeshProblemKind::InconsistentOrientation);
        CHECK(p.message.find("of 3 face(s)") != std::string::npos);
    }
}

TEST_CASE("bow-ties are refused as non-manifold vertices", "[mesh][validation]")
{
    SECTION("two triangles sharing one vertex")
    {
        const Soup s{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {2, 2, 0}}, {{0, 1, 2}, {2, 3, 4}}};
        const MeshProblem p = refusal(s);
        CHECK(p.kind == MeshProblemKind::NonManifoldVertex);
        CHECK(p.vertex == 2);
    }
    SECTION("two tetrahedra sharing one vertex (two closed fans)")
    {
        const Soup s{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {0, 0, 2}},
                     {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {3, 5, 4}, {3, 4, 6}, {3, 6, 5}, {4, 5, 6}}};
        const MeshProblem p = refusal(s);
        CHECK(p.kind == MeshProblemKind::NonManifoldVertex);
        CHECK(p.vertex == 3);
    }
    SECTION("two cubes touching at a corner")
    {
        const Soup s = voxelSurface({{0, 0, 0}, {1, 1, 1}});
        const MeshProblem p = refusal(s);
        CHECK(p.kind == MeshProblemKind::NonManifoldVertex);
        REQUIRE(p.vertex >= 0);
        CHECK(s.positions[static_cast<std::size_t>(p.vertex)] == Vector3(1, 1, 1));
    }
    SECTION("a grid whose two holes touch at a corner")
    {
        const MeshProblem p = refusal(grid(4, 4, {{1, 1}, {2, 2}}));
        CHECK(p.kind == MeshProblemKind::NonManifoldVertex);
        CHECK(p.vertex == 2 * 5 + 2);  // lattice point (2, 2)
    }
}

TEST_CASE("edges on more than two faces are refused", "[mesh][validation]")
{
    SECTION("three triangles on one edge")
    {
        const Soup s{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}};
        const MeshProblem p = refusal(s);
        CHECK(p.kind == MeshProblemKind::NonManifoldEdge);
        CHECK(p.face == 2);
        CHECK(p.message.find("shared by 3 faces") != std::string::npos);
    }
    SECTION("two cubes sharing an edge: four faces on it")
    {
        const MeshProblem p = refusal(voxelSurface({{0, 0, 0}, {1, 1, 0}}));
        CHECK(p.kind == MeshProblemKind::NonManifoldEdge);
        CHECK(p.message.find("shared by 4 faces") != std::string::npos);
    }
    SECTION("50000 faces on one edge are refused quickly, with a short message")
    {
        Soup s{{{0, 0, 0}, {1, 0, 0}}, {}};
        for (int i = 0; i < 50000; ++i) {
            s.positions.emplace_back(0.5, std::cos(i * 0.001), std::sin(i * 0.001));
            s.triangles.push_back({0, 1, 2 + i});
        }
        const auto start = std::chrono::steady_clock::now();
        const MeshProblem p = refusal(s);
        CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 10.0);
        CHECK(p.kind == MeshProblemKind::NonManifoldEdge);
        CHECK(p.message.find("and 49996 more") != std::string::npos);
        CHECK(p.message.size() < 200);
    }
}

TEST_CASE("duplicate faces are refused in either orientation", "[mesh][validation]")
{
    Soup s = soupOf(test::octahedron());
    SECTION("same order") { s.triangles.push_back(s.triangles[3]); }
    SECTION("reversed") { s.triangles.push_back({s.triangles[3][2], s.triangles[3][1], s.triangles[3][0]}); }
    const MeshProblem p = refusal(s);
    CHECK(p.kind == MeshProblemKind::DuplicateFace);
    CHECK(p.face == 8);
    CHECK(p.message.find("as face 3") != std::string::npos);
}

TEST_CASE("bad indices and coordinates are refused", "[mesh][validation]")
{
    const Soup tri = soupOf(test::singleTriangle());
    SECTION("out of range")
    {
        Soup s = tri;
        s.triangles.push_back({0, 2, 3});
        CHECK(refusal(s).kind == MeshProblemKind::IndexOutOfRange);
        s.triangles.back() = {0, -1, 2};
        CHECK(refusal(s).kind == MeshProblemKind::IndexOutOfRange);
    }
    SECTION("repeated within a face")
    {
        Soup s = tri;
        s.triangles.push_back({1, 0, 1});
        const MeshProblem p = refusal(s);
        CHECK(p.kind == MeshProblemKind::RepeatedIndex);
        CHECK(p.face == 1);
    }
    SECTION("NaN or infinity, even on a vertex no face uses")
    {
        for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
            Soup s = tri;
            s.positions.emplace_back(0.0, bad, 0.0);
            const MeshProblem p = refusal(s);
            CHECK(p.kind == MeshProblemKind::NonFiniteCoordinate);
            CHECK(p.vertex == 3);
        }
    }
    SECTION("no faces") { CHECK(refusal(Soup{tri.positions, {}}).kind == MeshProblemKind::NoFaces); }
}

TEST_CASE("isolated vertices are dropped with a warning, and zero-area faces are warned about", "[mesh][validation]")
{
    SECTION("isolated vertex")
    {
        Soup s = soupOf(test::octahedron());
        s.positions.insert(s.positions.begin() + 2, Vector3(9, 9, 9));
        for (auto& t : s.triangles)
            for (int& v : t) v += v >= 2;
        std::vector<MeshProblem> warnings;
        std::vector<int> vertexMap;
        Mesh m;
        MeshBuilder::build(m, s.positions, s.triangles, &warnings, &vertexMap);
        REQUIRE(warnings.size() == 1);
        CHECK(warnings[0].kind == MeshProblemKind::UnreferencedVertex);
        CHECK(warnings[0].vertex == 2);
        CHECK(vertexMap == std::vector<int>{0, 1, -1, 2, 3, 4, 5});
        CHECK(m.nVertices() == 6);
        CHECK_MESH_SOUND(m);
        for (int v = 0; v < 7; ++v)
            if (vertexMap[static_cast<std::size_t>(v)] >= 0)
                CHECK(m.position[static_cast<std::size_t>(vertexMap[static_cast<std::size_t>(v)])] == s.positions[static_cast<std::size_t>(v)]);
    }
    SECTION("zero-area face")
    {
        const Soup s{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}}, {{0, 1, 2}, {1, 0, 3}}};
        std::vector<MeshProblem> warnings;
        const Mesh m = build(s, &warnings);
        REQUIRE(warnings.size() == 1);
        CHECK(warnings[0].kind == MeshProblemKind::ZeroAreaFace);
        CHECK(warnings[0].face == 1);
        CHECK(m.nFaces() == 2);
        CHECK_MESH_SOUND(m);
    }
}

TEST_CASE("a refused build leaves the target mesh as it was", "[mesh][validation]")
{
    Mesh m = test::octahedron();
    const Soup bowtie{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {2, 2, 0}}, {{0, 1, 2}, {2, 3, 4}}};
    CHECK_THROWS_AS(MeshBuilder::build(m, bowtie.positions, bowtie.triangles), MeshError);
    CHECK(m.nFaces() == 8);
    CHECK(m.nVertices() == 6);
    CHECK_MESH_SOUND(m);
}
