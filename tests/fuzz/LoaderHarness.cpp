// The loader fuzz target: one input is the text of an OBJ file. Whatever the bytes, reading them
// must either refuse the file with one MeshError line naming it (and a line that exists), or
// give a mesh that is sound: every halfedge invariant holds, every number is finite, every
// warning is one line, splitting polygons changes nothing about a triangle file, and the mesh
// written back as OBJ reads back as the same mesh. Anything else aborts, which libFuzzer
// records as a finding (and the replay program as a failed test). Crashes, leaks, hangs and
// sanitizer reports are found by the instrumentation itself.

#include "LoaderHarness.h"

#include "MeshInvariants.h"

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

void checkLoader(const std::string& text)
{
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
