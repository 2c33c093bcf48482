// The OBJ reader: every malformed file in tests/data/ is refused with one line naming the file,
// the line and the problem; the accepted variants (line ends, comments, corner forms, relative
// indices, groups, polygons) all give the same mesh; warnings name their line.

#include "MeshInvariants.h"
#include "TestSupport.h"
#include "test_halfedge_shapes.h"
#include "test_loader_support.h"

#include <dec/MeshGenerators.h>
#include <dec/MeshIO.h>

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>

using namespace dec;
using test::dataPath;

namespace {

// The message readOBJ throws for `path`; fails the test when it reads the file instead.
std::string refusalMessage(const std::string& path, bool triangulate = false)
{
    ReadOptions options;
    options.triangulate = triangulate;
    try {
        readOBJ(path, options);
    } catch (const MeshError& e) {
        return e.what();
    }
    FAIL("readOBJ accepted " << path);
    return {};
}

void checkMessage(const std::string& message, const std::string& path, long line, const std::vector<std::string>& phrases)
{
    INFO("message: " << message);
    CHECK(message.find('\n') == std::string::npos);
    CHECK(message.find('\r') == std::string::npos);
    const long named = test::messageLine(message, path);
    if (line == -1) CHECK(test::isMoebiusFaceLine(named));
    else CHECK(named == line);
    for (const std::string& phrase : phrases) CHECK(message.find(phrase) != std::string::npos);
}

std::vector<std::array<int, 3>> faceTriples(const Mesh& m)
{
    std::vector<std::array<int, 3>> out;
    for (Face f : m.faces()) {
        std::array<int, 3> t{};
        int k = 0;
        for (Vertex v : f.vertices()) t[static_cast<std::size_t>(k++)] = v.index();
        out.push_back(t);
    }
    return out;
}

void writeText(const std::string& path, const std::string& text)
{
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// An n-gon in the plane z = 0: n vertices on the unit circle, one `f` line.
std::string polygonOBJ(int n)
{
    std::string text;
    for (int i = 0; i < n; ++i)
        text += "v " + std::to_string(std::cos(2 * PI * i / n)) + " " + std::to_string(std::sin(2 * PI * i / n)) + " 0\n";
    text += "f";
    for (int i = 1; i <= n; ++i) text += " " + std::to_string(i);
    return text + "\n";
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("every malformed file is refused naming its file and line and problem", "[io][validation]")
{
    for (const test::MalformedCase& c : test::malformedCases()) {
        SECTION(c.file)
        {
            const std::string path = dataPath(c.file);
            checkMessage(refusalMessage(path, c.triangulate), path, c.line, c.phrases);
        }
    }
}

TEST_CASE("problems found by MeshBuilder keep their kind and name the OBJ face", "[io][validation]")
{
    struct Expected {
        const char* file;
        MeshProblemKind kind;
        int face, vertex;  // 0-based OBJ face (statement order) and vertex
    };
    for (const Expected& x : {Expected{"nonmanifold_edge.obj", MeshProblemKind::NonManifoldEdge, 2, -1},
                              Expected{"bowtie.obj", MeshProblemKind::NonManifoldVertex, -1, 2},
                              Expected{"bowtie_closed_fans.obj", MeshProblemKind::NonManifoldVertex, -1, 3},
                              Expected{"duplicate_face.obj", MeshProblemKind::DuplicateFace, 4, -1},
                              Expected{"inconsistent_orientation.obj", MeshProblemKind::InconsistentOrientation, 2, -1}}) {
        INFO(x.file);
        try {
            readOBJ(dataPath(x.file));
            FAIL("accepted");
        } catch (const MeshError& e) {
            REQUIRE(e.hasProblem());
            CHECK(e.problem().kind == x.kind);
            CHECK(e.problem().face == x.face);
            CHECK(e.problem().vertex == x.vertex);
        }
    }
    try {
        readOBJ(dataPath("moebius.obj"));
        FAIL("accepted");
    } catch (const MeshError& e) {
        REQUIRE(e.hasProblem());
        CHECK(e.problem().kind == MeshProblemKind::NonOrientable);
    }
}

TEST_CASE("files that cannot be read are refused without hanging", "[io][validation]")
{
    SECTION("missing")
    {
        const std::string path = dataPath("no_such_file.obj");
        checkMessage(refusalMessage(path), path, 0, {"cannot open", "No such file"});
    }
    SECTION("a directory")
    {
        const std::string path = test::sourcePath("tests/data");
        checkMessage(refusalMessage(path), path, 0, {"directory"});
    }
    SECTION("a FIFO (would block a plain read forever)")
    {
        const std::string path = test::scratchPath("pipe.obj");
        REQUIRE(mkfifo(path.c_str(), 0600) == 0);
        checkMessage(refusalMessage(path), path, 0, {"not a regular file"});
    }
    SECTION("a character device")
    {
        checkMessage(refusalMessage("/dev/null"), "/dev/null", 0, {"not a regular file"});
    }
    SECTION("no read permission")
    {
        if (geteuid() == 0) {
            WARN("running as root, which may read any file: permission test skipped");
            return;
        }
        const std::string path = test::scratchPath("unreadable.obj");
        writeText(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        REQUIRE(chmod(path.c_str(), 0) == 0);
        checkMessage(refusalMessage(path), path, 0, {"cannot open", "Permission denied"});
    }
    SECTION("an empty file name")
    {
        CHECK_THROWS_AS(readOBJ(""), MeshError);
    }
}

TEST_CASE("line ends and comments and corner forms and relative indices and groups and a BOM all read the same mesh", "[io]")
{
    const ReadResult reference = readOBJ(dataPath("tetrahedron.obj"));
    const Mesh& t = reference.mesh;
    CHECK(reference.warnings.empty());
    CHECK_MESH_SOUND(t);
    const test::Topology topology = test::topologyOf(t);
    CHECK(topology.vertices == 4);
    CHECK(topology.edges == 6);
    CHECK(topology.faces == 4);
    CHECK(topology.genus == 0);
    CHECK(topology.boundaryLoops == 0);
    CHECK(test::signedVolume(t) == Approx(1.0 / 6.0));
    CHECK(faceTriples(t) == std::vector<std::array<int, 3>>{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});

    for (const char* file : {"tetrahedron_crlf.obj", "tetrahedron_cr.obj", "tetrahedron_no_final_newline.obj", "bom.obj",
                             "comments_and_blanks.obj", "negative_indices.obj", "forward_reference.obj", "groups.obj",
                             "normals_only.obj", "texcoords_vt.obj", "texcoords_vtvn.obj"}) {
        INFO(file);
        const ReadResult r = readOBJ(dataPath(file));
        CHECK(r.warnings.empty());
        CHECK(r.mesh.position.raw() == t.position.raw());
        CHECK(faceTriples(r.mesh) == faceTriples(t));
        CHECK_MESH_SOUND(r.mesh);
    }
}

TEST_CASE("texture coordinates are read exactly when every corner has one", "[io]")
{
    SECTION("v/vt/vn")
    {
        const Mesh m = loadMesh(dataPath("texcoords_vtvn.obj"));
        REQUIRE(m.hasTexcoords);
        CHECK(sameBits(m.texcoord[0].x(), 0.1));
        CHECK(sameBits(m.texcoord[0].y(), 0.30000000000000004));
        CHECK(sameBits(m.texcoord[1].x(), 1.0));
        CHECK(sameBits(m.texcoord[2].x(), 0.33333333333333331));
        CHECK(sameBits(m.texcoord[2].y(), 1e-300));
        CHECK(sameBits(m.texcoord[3].x(), -0.0));
        CHECK(sameBits(m.texcoord[3].y(), 0.5));
    }
    SECTION("v/vt")
    {
        const Mesh m = loadMesh(dataPath("texcoords_vt.obj"));
        REQUIRE(m.hasTexcoords);
        CHECK(m.texcoord[3] == Vector2(0.5, 0.5));
    }
    SECTION("v//vn carries none") { CHECK_FALSE(loadMesh(dataPath("normals_only.obj")).hasTexcoords); }
    SECTION("some corners without: ignored, with a warning naming the face")
    {
        const ReadResult r = readOBJ(dataPath("texcoords_partial.obj"));
        CHECK_FALSE(r.mesh.hasTexcoords);
        REQUIRE(r.warnings.size() == 1);
        CHECK(test::messageLine(r.warnings[0], dataPath("texcoords_partial.obj")) == 11);
        CHECK(r.warnings[0].find("texture coordinates ignored: face 3") != std::string::npos);
    }
    SECTION("a seam: each vertex keeps its first")
    {
        const ReadResult r = readOBJ(dataPath("texcoords_seam.obj"));
        REQUIRE(r.mesh.hasTexcoords);
        CHECK(r.mesh.texcoord[0] == Vector2(0, 0));
        REQUIRE(r.warnings.size() == 1);
        CHECK(r.warnings[0].find("1 corner(s)") != std::string::npos);
    }
}

TEST_CASE("warnings name their line and do not stop the read", "[io]")
{
    SECTION("zero-area face")
    {
        const std::string path = dataPath("zero_area_face.obj");
        const ReadResult r = readOBJ(path);
        CHECK(r.mesh.nFaces() == 2);
        REQUIRE(r.warnings.size() == 1);
        CHECK(test::messageLine(r.warnings[0], path) == 6);
        CHECK(r.warnings[0].find("warning: 1 face(s) have zero area (the first is face 2)") != std::string::npos);
    }
    SECTION("unreferenced vertex: dropped")
    {
        const std::string path = dataPath("unreferenced_vertex.obj");
        const ReadResult r = readOBJ(path);
        CHECK(r.mesh.nVertices() == 4);
        for (const Vector3& p : r.mesh.position) CHECK(p != Vector3(5, 5, 5));
        CHECK_MESH_SOUND(r.mesh);
        CHECK(r.mesh.genus() == 0);
        REQUIRE(r.warnings.size() == 1);
        CHECK(test::messageLine(r.warnings[0], path) == 3);
        CHECK(r.warnings[0].find("(the first is vertex 3)") != std::string::npos);
    }
    SECTION("unknown statement")
    {
        const std::string path = dataPath("unknown_statement.obj");
        const ReadResult r = readOBJ(path);
        CHECK(r.mesh.nFaces() == 4);
        REQUIRE(r.warnings.size() == 1);
        CHECK(test::messageLine(r.warnings[0], path) == 5);
        CHECK(r.warnings[0].find("'frobnicate'") != std::string::npos);
    }
}

TEST_CASE("polygons are split into fans only when asked to", "[io]")
{
    ReadOptions triangulate;
    triangulate.triangulate = true;
    SECTION("a cube of six quads")
    {
        const Mesh m = loadMesh(dataPath("cube_quads.obj"), triangulate);
        CHECK_MESH_SOUND(m);
        const test::Topology t = test::topologyOf(m);
        CHECK(t.vertices == 8);
        CHECK(t.edges == 18);
        CHECK(t.faces == 12);
        CHECK(t.genus == 0);
        CHECK(test::signedVolume(m) == Approx(1.0));
    }
    SECTION("polygons of 255, 256 and 300 vertices (more than tinyobjloader's one-byte count)")
    {
        for (int n : {255, 256, 300}) {
            INFO(n << "-gon");
            const std::string path = test::scratchPath("polygon" + std::to_string(n) + ".obj");
            writeText(path, polygonOBJ(n));
            const Mesh m = loadMesh(path, triangulate);
            CHECK_MESH_SOUND(m);
            CHECK(m.nFaces() == n - 2);
            CHECK(test::topologyOf(m).boundaryLengths == std::vector<int>{n});
            checkMessage(refusalMessage(path), path, n + 1, {"face 1 has " + std::to_string(n) + " vertices"});
        }
    }
    SECTION("a 100000-gon is split quickly, and refused quickly when a corner repeats")
    {
        const int n = 100000;
        const std::string text = polygonOBJ(n);
        const std::string good = test::scratchPath("polygon_huge.obj"), bad = test::scratchPath("polygon_huge_repeat.obj");
        writeText(good, text);
        writeText(bad, text.substr(0, text.size() - 1) + " 77\n");
        const auto start = std::chrono::steady_clock::now();
        const Mesh m = loadMesh(good, triangulate);
        CHECK(m.nFaces() == n - 2);
        CHECK(m.vertex(0).degree() == n - 1);
        checkMessage(refusalMessage(bad, true), bad, n + 1, {"face 1 uses vertex 77 twice"});
        CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 20.0);
    }
}

TEST_CASE("faces spread over many groups are all read and keep their line numbers", "[io]")
{
    // 300 groups of five lines, each holding one separate triangle, alternating g and o.
    std::string text;
    for (int i = 0; i < 300; ++i) {
        text += (i % 2 ? "o object" : "g group") + std::to_string(i) + "\n";
        text += "v " + std::to_string(i) + " 0 0\nv " + std::to_string(i) + " 1 0\nv " + std::to_string(i) + " 0 1\n";
        text += "f -3 -2 -1\n";
    }
    const std::string good = test::scratchPath("many_groups.obj");
    writeText(good, text);
    const Mesh m = loadMesh(good);
    CHECK_MESH_SOUND(m);
    CHECK(m.nFaces() == 300);
    CHECK(m.nVertices() == 900);
    CHECK(m.connectedComponents() == 300);
    CHECK(m.nBoundaryLoops() == 300);

    const std::string bad = test::scratchPath("many_groups_bad.obj");
    writeText(bad, text + "g last\nf 2 1 3\n");  // line 1502 repeats face 1 reversed
    checkMessage(refusalMessage(bad), bad, 1502, {"face 301 has the same three vertices as face 1"});
}

TEST_CASE("write then read gives the same positions bit for bit and the same faces and texcoords", "[io]")
{
    Mesh m = generate::icosphere(3);
    std::mt19937_64 rng(20240611);
    const double specials[] = {-0.0, 0.1, 1.0 / 3.0, 4.9406564584124654e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                               -123456789.123456789, 0.30000000000000004};
    std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-1070, 1020);  // denormals to near the largest double
    std::size_t k = 0;
    for (Vector3& p : m.position) {
        for (int i = 0; i < 3; ++i)
            p[i] = k < std::size(specials) ? specials[k++] : std::ldexp(mantissa(rng), exponent(rng));
    }
    const std::string path = test::scratchPath("roundtrip.obj");

    SECTION("positions and faces")
    {
        writeOBJ(m, path);
        const ReadResult r = readOBJ(path);  // such wild positions may warn of zero-area faces
        REQUIRE(r.mesh.nVertices() == m.nVertices());
        int differing = 0;
        for (int v = 0; v < m.nVertices(); ++v)
            for (int i = 0; i < 3; ++i) differing += !sameBits(r.mesh.position[static_cast<std::size_t>(v)][i], m.position[static_cast<std::size_t>(v)][i]);
        CHECK(differing == 0);
        CHECK(faceTriples(r.mesh) == faceTriples(m));
        CHECK_FALSE(r.mesh.hasTexcoords);
        CHECK(toOBJ(r.mesh) == toOBJ(m));
    }
    SECTION("texture coordinates")
    {
        m.hasTexcoords = true;
        for (Vector2& t : m.texcoord) t = Vector2(std::ldexp(mantissa(rng), exponent(rng)), mantissa(rng));
        writeOBJ(m, path);
        const Mesh r = loadMesh(path);
        REQUIRE(r.hasTexcoords);
        int differing = 0;
        for (int v = 0; v < m.nVertices(); ++v)
            for (int i = 0; i < 2; ++i) differing += !sameBits(r.texcoord[static_cast<std::size_t>(v)][i], m.texcoord[static_cast<std::size_t>(v)][i]);
        CHECK(differing == 0);
        CHECK(faceTriples(r) == faceTriples(m));
    }
}

TEST_CASE("meshes with boundaries and higher genus survive the round trip with their topology", "[io]")
{
    test::Soup slab = test::voxelSurface(test::slab(7, 3, test::holesAlongMiddle(3)));
    test::jitter(slab, 0.25, 5);
    test::Soup holes = test::grid(9, 3, test::holesAlongMiddle(4));
    test::squash(holes, 1, 1e-6);
    for (const test::Soup* s : {&slab, &holes}) {
        const Mesh m(s->positions, s->triangles);
        const std::string path = test::scratchPath("topology.obj");
        writeOBJ(m, path);
        const Mesh r = loadMesh(path);
        CHECK_MESH_SOUND(r);
        const test::Topology a = test::topologyOf(m), b = test::topologyOf(r);
        INFO(a.str() << " / " << b.str());
        CHECK(b.str() == a.str());
        CHECK(b.boundaryLengths == a.boundaryLengths);
        CHECK(r.position.raw() == m.position.raw());
    }
}

TEST_CASE("randomly damaged files load as sound meshes or are refused in one line", "[io][validation]")
{
    std::vector<std::string> originals;
    for (const char* file : {"texcoords_vtvn.obj", "cube_quads.obj", "groups.obj", "moebius.obj"}) {
        std::ifstream in(dataPath(file), std::ios::binary);
        originals.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::string alphabet = "0123456789 -+./#\r\n\tvfte";
    std::mt19937 rng(4242);
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    const std::string path = test::scratchPath("damaged.obj");
    int accepted = 0, refused = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::string text = originals[pick(originals.size())];
        for (int edits = 1 + static_cast<int>(pick(3)); edits > 0 && !text.empty(); --edits) {
            const std::size_t at = pick(text.size());
            switch (pick(4)) {
            case 0: text.insert(at, 1, alphabet[pick(alphabet.size())]); break;
            case 1: text.erase(at, 1); break;
            case 2: text[at] = static_cast<char>(pick(256)); break;
            default: text.insert(at, text.substr(at, pick(40))); break;
            }
        }
        writeText(path, text);
        ReadOptions options;
        options.triangulate = trial % 2 == 0;
        try {
            const Mesh m = readOBJ(path, options).mesh;
            ++accepted;
            const std::vector<std::string> violations = test::halfedgeViolations(m);
            if (!violations.empty()) FAIL("accepted an unsound mesh:\n" << text << "\n" << test::joinLines(violations));
            for (const Vector3& p : m.position) REQUIRE(p.allFinite());
        } catch (const MeshError& e) {
            ++refused;
            const std::string message = e.what();
            if (message.find('\n') != std::string::npos || test::messageLine(message, path) < 0)
                FAIL("bad message '" << message << "' for:\n" << text);
        }
    }
    CHECK(accepted > 100);  // the damage is varied: some survives, much does not
    CHECK(refused > 100);
}

TEST_CASE("writing to a place that cannot be written is a MeshError", "[io]")
{
    const Mesh m = test::octahedron();
    CHECK_THROWS_AS(writeOBJ(m, test::sourcePath("tests/data/no_such_directory/out.obj")), MeshError);
    CHECK_THROWS_AS(writeOBJ(m, test::sourcePath("tests/data")), MeshError);
}
