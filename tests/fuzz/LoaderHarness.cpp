// The loader fuzz target. An input is the text of an OBJ file. Whatever the bytes, reading them
// must either refuse the file with one MeshError line naming it (and a line that exists), or
// give a mesh that is sound: every halfedge invariant holds, every number is finite, every
// warning is one line, splitting polygons changes nothing about a triangle file, and the mesh
// written back as OBJ reads back as the same mesh.
// An input starting with the byte 0xFF (never the start of a text file) is instead a triangle
// soup handed to MeshBuilder directly, which reaches the halfedge construction with far more
// non-manifold configurations than text does: the result must be sound and be exactly the
// triangles given, or the error must name a face and vertex that exist and leave the mesh as it
// was.
// Anything else aborts, which libFuzzer records as a finding (and the replay program as a
// failed test). Crashes, leaks, hangs and sanitizer reports are found by the instrumentation.

#include "LoaderHarness.h"

#include "MeshInvariants.h"

#include <dec/MeshBuilder.h>
#include <dec/MeshIO.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace dec::fuzz {
namespace {

const char* const kName = "fuzz.obj";

[[noreturn]] void fail(const std::string& what, const std::string& text)
{
    std::fprintf(stderr, "fuzz-loader: %s\n  input (%zu bytes): %s\n", what.c_str(), text.size(),
                 printable(text).c_str());
    std::abort();
}

// Lines of the text by the loader's rules (\n, \r\n or a lone \r end a line).
long lineCount(const std::string& text)
{
    long lines = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) ++lines;
    }
    if (!text.empty() && text.back() != '\n' && text.back() != '\r') ++lines;
    return lines;
}

// A message must be one line "fuzz.obj: ..." or "fuzz.obj:LINE: ..." with LINE in the file.
void checkMessage(const std::string& message, const std::string& text, const char* what)
{
    const std::string prefix = std::string(kName) + ":";
    if (message.find('\n') != std::string::npos || message.find('\r') != std::string::npos)
        fail(std::string(what) + " spans several lines: " + message, text);
    if (message.compare(0, prefix.size(), prefix) != 0) fail(std::string(what) + " does not name the file: " + message, text);
    std::size_t i = prefix.size();
    long line = 0;
    bool digits = false;
    while (i < message.size() && message[i] >= '0' && message[i] <= '9' && line < 1000000000) {
        line = line * 10 + (message[i++] - '0');
        digits = true;
    }
    if (digits && (line < 1 || line > lineCount(text) || message.compare(i, 2, ": ") != 0))
        fail(std::string(what) + " names a line the file does not have: " + message, text);
    if (!digits && message.compare(i, 1, " ") != 0) fail(std::string(what) + " is malformed: " + message, text);
    if (message.size() < prefix.size() + 4) fail(std::string(what) + " says nothing: " + message, text);
}

void checkSound(const Mesh& mesh, const ReadResult& result, const std::string& text, const char* how)
{
    const std::vector<std::string> violations = test::halfedgeViolations(mesh);
    if (!violations.empty()) fail(std::string("accepted an unsound mesh (") + how + "): " + violations.front(), text);
    if (static_cast<int>(mesh.position.size()) != mesh.nVertices()) fail("position count differs from the vertex count", text);
    for (const Vector3& p : mesh.position)
        if (!p.allFinite()) fail(std::string("accepted a non-finite position (") + how + ")", text);
    if (mesh.hasTexcoords) {
        if (static_cast<int>(mesh.texcoord.size()) != mesh.nVertices()) fail("texcoord count differs from the vertex count", text);
        for (const Vector2& t : mesh.texcoord)
            if (!t.allFinite()) fail(std::string("accepted a non-finite texture coordinate (") + how + ")", text);
    }
    for (const std::string& w : result.warnings) checkMessage(w, text, "a warning");
}

}  // namespace

std::string printable(const std::string& text, std::size_t limit)
{
    std::string out;
    for (std::size_t i = 0; i < text.size() && i < limit; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += "\\t";
        else if (c < 0x20 || c >= 0x7f) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        } else out += static_cast<char>(c);
    }
    if (text.size() > limit) out += "...";
    return out;
}

namespace {

// Bytes after the 0xFF marker: [flags] then 3 bytes per triangle. flags & 31 gives 3..34
// vertices at fixed generic positions (vertex 0 NaN when flags & 0x80); a corner byte below 250
// is a vertex modulo the count, 250 is −1 and 251.. are past the end.
void checkBuilder(const std::string& bytes)
{
    if (bytes.size() < 2) return;
    const unsigned flags = static_cast<unsigned char>(bytes[1]);
    const int n = 3 + static_cast<int>(flags & 31);
    std::vector<Vector3> positions;
    for (int i = 0; i < n; ++i) positions.emplace_back(std::cos(2.4 * i) * (1.0 + 0.1 * i), std::sin(2.4 * i), 0.3 * std::sin(1.7 * i));
    if (flags & 0x80) positions[0].x() = std::nan("");
    std::vector<std::array<int, 3>> triangles;
    for (std::size_t at = 2; at + 3 <= bytes.size(); at += 3) {
        std::array<int, 3> t{};
        for (int k = 0; k < 3; ++k) {
            const int b = static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(k)]);
            t[static_cast<std::size_t>(k)] = b < 250 ? b % n : (b == 250 ? -1 : n + (b - 251));
        }
        triangles.push_back(t);
    }
    const int nT = static_cast<int>(triangles.size());
    Mesh mesh({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1)},
              {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}});  // what a refusal must leave alone
    const std::string before = toOBJ(mesh);
    std::vector<MeshProblem> warnings;
    std::vector<int> vertexMap;
    try {
        MeshBuilder::build(mesh, positions, triangles, &warnings, &vertexMap);
    } catch (const MeshError& e) {
        if (!e.hasProblem()) fail(std::string("MeshBuilder threw without a problem: ") + e.what(), bytes);
        const MeshProblem& p = e.problem();
        if (p.kind == MeshProblemKind::ZeroAreaFace || p.kind == MeshProblemKind::UnreferencedVertex)
            fail(std::string("MeshBuilder refused for a warning: ") + e.what(), bytes);
        if (p.face < -1 || p.face >= nT) fail("MeshBuilder names a face that does not exist: " + std::string(e.what()), bytes);
        if (p.kind != MeshProblemKind::IndexOutOfRange && (p.vertex < -1 || p.vertex >= n))
            fail("MeshBuilder names a vertex that does not exist: " + std::string(e.what()), bytes);
        if (p.message.empty() || p.message.find('\n') != std::string::npos) fail("MeshBuilder's message is not one line", bytes);
        if (toOBJ(mesh) != before) fail("MeshBuilder changed the mesh before refusing it", bytes);
        return;
    }
    const std::vector<std::string> violations = test::halfedgeViolations(mesh);
    if (!violations.empty()) fail("MeshBuilder built an unsound mesh: " + violations.front(), bytes);
    if (mesh.nFaces() != nT) fail("MeshBuilder built " + std::to_string(mesh.nFaces()) + " faces from " + std::to_string(nT), bytes);
    if (static_cast<int>(vertexMap.size()) != n) fail("vertexMap has the wrong size", bytes);
    std::vector<int> used(static_cast<std::size_t>(n), 0), hit(static_cast<std::size_t>(mesh.nVertices()), 0);
    for (const auto& t : triangles)
        for (int v : t) used[static_cast<std::size_t>(v)] = 1;
    for (int i = 0; i < n; ++i) {
        const int to = vertexMap[static_cast<std::size_t>(i)];
        if (!used[static_cast<std::size_t>(i)]) {
            if (to != -1) fail("an unreferenced vertex was kept", bytes);
            continue;
        }
        if (to < 0 || to >= mesh.nVertices() || hit[static_cast<std::size_t>(to)]++) fail("vertexMap is not one to one", bytes);
        if (!(mesh.position[static_cast<std::size_t>(to)].array() == positions[static_cast<std::size_t>(i)].array()).all())
            fail("a vertex lost its position", bytes);
    }
    // Face f is triangle f, same orientation (any rotation of its corners).
    for (Face f : mesh.faces()) {
        std::vector<int> corners;
        for (Vertex v : f.vertices()) corners.push_back(v.index());
        const auto& t = triangles[static_cast<std::size_t>(f.index())];
        bool same = false;
        for (int r = 0; r < 3 && !same; ++r)
            same = corners.size() == 3 && corners[0] == vertexMap[static_cast<std::size_t>(t[static_cast<std::size_t>(r)])] &&
                   corners[1] == vertexMap[static_cast<std::size_t>(t[static_cast<std::size_t>((r + 1) % 3)])] &&
                   corners[2] == vertexMap[static_cast<std::size_t>(t[static_cast<std::size_t>((r + 2) % 3)])];
        if (!same) fail("face " + std::to_string(f.index()) + " is not the triangle given", bytes);
    }
}

}  // namespace

void checkLoader(const std::string& text)
{
    if (!text.empty() && static_cast<unsigned char>(text[0]) == 0xFF) return checkBuilder(text);
    ReadOptions plain, split;
    split.triangulate = true;
    bool plainAccepted = false;
    std::string plainOBJ;
    for (const ReadOptions* options : {&plain, &split}) {
        const char* how = options->triangulate ? "with triangulate" : "triangles only";
        ReadResult result;
        try {
            result = readOBJText(text, kName, *options);
        } catch (const MeshError& e) {
            checkMessage(e.what(), text, "the error message");
            if (options->triangulate && plainAccepted) fail(std::string("refused with triangulate, accepted without: ") + e.what(), text);
            continue;
        }
        // Anything but MeshError escapes to libFuzzer as an uncaught exception: a finding too.
        checkSound(result.mesh, result, text, how);
        const std::string written = toOBJ(result.mesh);
        if (!options->triangulate) {
            plainAccepted = true;
            plainOBJ = written;
        } else if (plainAccepted && written != plainOBJ) {
            fail("a triangle file reads differently with triangulate", text);
        }
        // What writeOBJ writes must read back as the same mesh, bit for bit.
        ReadResult again;
        try {
            again = readOBJText(written, kName, plain);
        } catch (const MeshError& e) {
            fail(std::string("the mesh as written back is refused (") + how + "): " + e.what() + "\n  written: " + printable(written),
                 text);
        }
        if (toOBJ(again.mesh) != written)
            fail(std::string("the mesh as written back reads as another mesh (") + how + ")\n  written: " + printable(written), text);
    }
}

}  // namespace dec::fuzz
