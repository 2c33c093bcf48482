#include <dec/MeshIO.h>

#include <tiny_obj_loader.h>

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <regex>
#include <sstream>

namespace dec {
namespace {

[[noreturn]] void fileError(const std::string& path, long line, const std::string& message)
{
    std::string where = path + ":";
    if (line > 0) where += std::to_string(line) + ":";
    throw MeshError(where + " " + message);
}

std::string readWholeFile(const std::string& path)
{
    struct stat info {};
    if (stat(path.c_str(), &info) != 0) fileError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    if (S_ISDIR(info.st_mode)) fileError(path, 0, "is a directory, not an OBJ file");
    std::ifstream in(path, std::ios::binary);
    if (!in) fileError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    std::string text;
    if (S_ISREG(info.st_mode)) text.reserve(static_cast<std::size_t>(info.st_size));
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) fileError(path, 0, "read error");
    return text;
}

// Where each vertex and face statement sits in the file, found by the same line rules
// tinyobjloader uses (lines end at \n, \r\n or a lone \r; leading blanks skipped).
struct LineIndex {
    std::vector<long> vertexLine;  // line of the i-th "v" statement
    std::vector<long> faceLine;    // line of the i-th "f" statement
    std::vector<int> faceDegree;   // number of vertex references on it
};

bool isBlank(char c) { return c == ' ' || c == '\t'; }

// A token tinyobjloader would read as a number (it silently reads garbage as 0).
bool isFiniteNumber(const char* begin, const char* end)
{
    const std::string token(begin, end);
    char* stop = nullptr;
    errno = 0;
    const double value = std::strtod(token.c_str(), &stop);
    return stop == token.c_str() + token.size() && !token.empty() && std::isfinite(value);
}

LineIndex indexLines(const std::string& path, const std::string& text)
{
    LineIndex index;
    long line = 0;
    const char* p = text.data();
    const char* const end = p + text.size();
    while (p < end) {
        ++line;
        const char* lineEnd = p;
        while (lineEnd < end && *lineEnd != '\n' && *lineEnd != '\r') ++lineEnd;
        const char* q = p;
        while (q < lineEnd && isBlank(*q)) ++q;
        if (lineEnd - q >= 2 && isBlank(q[1]) && (q[0] == 'v' || q[0] == 'f')) {
            const bool vertex = q[0] == 'v';
            int tokens = 0;
            for (const char* t = q + 2; t < lineEnd;) {
                while (t < lineEnd && isBlank(*t)) ++t;
                if (t >= lineEnd) break;
                const char* tokenEnd = t;
                while (tokenEnd < lineEnd && !isBlank(*tokenEnd)) ++tokenEnd;
                if (vertex && tokens < 3) {
                    bool plain = true;
                    for (const char* c = t; c < tokenEnd; ++c)
                        plain = plain && (std::isdigit(static_cast<unsigned char>(*c)) || *c == '.' || *c == '-' || *c == '+');
                    if (!plain && !isFiniteNumber(t, tokenEnd))
                        fileError(path, line, "vertex coordinate '" + std::string(t, tokenEnd) + "' is not a finite number");
                }
                ++tokens;
                t = tokenEnd;
            }
            if (vertex) {
                if (tokens < 3) fileError(path, line, "a vertex needs three coordinates, this one has " + std::to_string(tokens));
                index.vertexLine.push_back(line);
            } else {
                if (tokens < 3) fileError(path, line, "a face needs at least three vertices, this one has " + std::to_string(tokens));
                index.faceLine.push_back(line);
                index.faceDegree.push_back(tokens);
            }
        }
        p = lineEnd;
        if (p < end && *p == '\r') ++p;
        if (p < end && *p == '\n' && (p == lineEnd || p[-1] == '\r')) ++p;
    }
    return index;
}

long lineOf(const std::vector<long>& lines, int i)
{
    return i >= 0 && static_cast<std::size_t>(i) < lines.size() ? lines[static_cast<std::size_t>(i)] : 0;
}

// Replaces "vertex N" / "face N" (0-based, as MeshBuilder says them) by the OBJ's own
// numbering, so that every number in a message can be found in the file.
std::string withFileNumbering(const std::string& message, const std::vector<long>& triangleFace)
{
    static const std::regex element(R"(\b(vertex|face)( )(\d+))");
    std::string out;
    std::sregex_iterator it(message.begin(), message.end(), element), last;
    std::size_t copied = 0;
    for (; it != last; ++it) {
        const std::smatch& m = *it;
        out.append(message, copied, static_cast<std::size_t>(m.position(3)) - copied);
        long n = std::stol(m.str(3));
        if (m.str(1) == "face" && n >= 0 && static_cast<std::size_t>(n) < triangleFace.size()) n = triangleFace[static_cast<std::size_t>(n)];
        out += std::to_string(n + 1);
        copied = static_cast<std::size_t>(m.position(3) + m.length(3));
    }
    out.append(message, copied, std::string::npos);
    return out;
}

}  // namespace

ReadResult readOBJ(const std::string& path, const ReadOptions& options)
{
    const std::string text = readWholeFile(path);
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) fileError(path, 0, "the file is empty");
    if (text.find('\0') != std::string::npos) fileError(path, 0, "not a text file (it contains NUL bytes)");
    const LineIndex lines = indexLines(path, text);
    if (lines.faceLine.empty()) fileError(path, 0, "no faces ('f' lines) in the file");

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::istringstream stream(text);
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, nullptr, false, false);
    if (!ok || !err.empty()) {
        static const std::regex lineNumber(R"(line:? (\d+))");
        std::smatch m;
        const long line = std::regex_search(err, m, lineNumber) ? std::stol(m.str(1)) : 0;
        fileError(path, line, line > 0 ? "malformed face: a vertex index is zero or not a number"
                                       : "cannot be parsed as OBJ: " + err.substr(0, err.find('\n')));
    }

    const int nVertices = static_cast<int>(attrib.vertices.size() / 3);
    std::vector<Vector3> positions(static_cast<std::size_t>(nVertices));
    for (int v = 0; v < nVertices; ++v) {
        const std::size_t i = static_cast<std::size_t>(3 * v);
        positions[static_cast<std::size_t>(v)] = Vector3(attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]);
        if (!positions[static_cast<std::size_t>(v)].allFinite())
            fileError(path, lineOf(lines.vertexLine, v), "vertex " + std::to_string(v + 1) + " has a coordinate out of range (overflows to infinity)");
    }

    std::vector<std::array<int, 3>> triangles;
    std::vector<long> triangleFace;  // the OBJ face (0-based) each triangle came from
    std::vector<std::array<int, 3>> triangleTexcoords;
    bool allTexcoords = !attrib.texcoords.empty();
    int face = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        std::size_t offset = 0;
        for (const unsigned char degreeByte : shape.mesh.num_face_vertices) {
            const int degree = static_cast<int>(degreeByte);
            const long line = lineOf(lines.faceLine, face);
            if (degree != 3 && !options.triangulate) {
                fileError(path, line, "face " + std::to_string(face + 1) + " has " + std::to_string(degree) +
                                          " vertices; only triangles are accepted (use --triangulate to split polygons)");
            }
            std::vector<int> corner(static_cast<std::size_t>(degree)), cornerTexcoord(static_cast<std::size_t>(degree));
            for (int k = 0; k < degree; ++k) {
                const tinyobj::index_t& idx = shape.mesh.indices[offset + static_cast<std::size_t>(k)];
                if (idx.vertex_index < 0 || idx.vertex_index >= nVertices) {
                    fileError(path, line, "face " + std::to_string(face + 1) + " refers to vertex " +
                                              std::to_string(idx.vertex_index + 1) + ", but the file defines only " +
                                              std::to_string(nVertices) + " vertices");
                }
                corner[static_cast<std::size_t>(k)] = idx.vertex_index;
                cornerTexcoord[static_cast<std::size_t>(k)] = idx.texcoord_index;
                if (idx.texcoord_index < 0 || static_cast<std::size_t>(2 * idx.texcoord_index + 1) >= attrib.texcoords.size())
                    allTexcoords = false;
            }
            for (int k = 0; k < degree; ++k)
                for (int j = k + 1; j < degree; ++j)
                    if (corner[static_cast<std::size_t>(k)] == corner[static_cast<std::size_t>(j)])
                        fileError(path, line, "face " + std::to_string(face + 1) + " uses vertex " +
                                                  std::to_string(corner[static_cast<std::size_t>(k)] + 1) + " twice");
            for (int k = 1; k + 1 < degree; ++k) {  // a fan; just the triangle itself when degree is 3
                triangles.push_back({corner[0], corner[static_cast<std::size_t>(k)], corner[static_cast<std::size_t>(k) + 1]});
                triangleTexcoords.push_back({cornerTexcoord[0], cornerTexcoord[static_cast<std::size_t>(k)],
                                             cornerTexcoord[static_cast<std::size_t>(k) + 1]});
                triangleFace.push_back(face);
            }
            offset += static_cast<std::size_t>(degree);
            ++face;
        }
    }

    ReadResult result;
    std::vector<MeshProblem> problems;
    std::vector<int> vertexMap;
    try {
        MeshBuilder::build(result.mesh, std::move(positions), triangles, &problems, &vertexMap);
    } catch (const MeshError& e) {
        if (!e.hasProblem()) throw;
        const MeshProblem& p = e.problem();
        const long line = p.face >= 0 ? lineOf(lines.faceLine, static_cast<int>(triangleFace[static_cast<std::size_t>(p.face)]))
                                      : lineOf(lines.vertexLine, p.vertex);
        fileError(path, line, withFileNumbering(p.message, triangleFace));
    }
    for (const MeshProblem& p : problems) {
        const long line = p.face >= 0 ? lineOf(lines.faceLine, static_cast<int>(triangleFace[static_cast<std::size_t>(p.face)]))
                                      : lineOf(lines.vertexLine, p.vertex);
        result.warnings.push_back(path + ":" + (line > 0 ? std::to_string(line) + ":" : "") + " warning: " +
                                  withFileNumbering(p.message, triangleFace));
    }

    if (allTexcoords) {
        Mesh& mesh = result.mesh;
        std::vector<int> chosen(static_cast<std::size_t>(mesh.nVertices()), -1);
        int seams = 0;
        for (std::size_t t = 0; t < triangles.size(); ++t) {
            for (int k = 0; k < 3; ++k) {
                const int v = vertexMap[static_cast<std::size_t>(triangles[t][static_cast<std::size_t>(k)])];
                const int vt = triangleTexcoords[t][static_cast<std::size_t>(k)];
                int& c = chosen[static_cast<std::size_t>(v)];
                if (c < 0) {
                    c = vt;
                    mesh.texcoord[static_cast<std::size_t>(v)] =
                        Vector2(attrib.texcoords[static_cast<std::size_t>(2 * vt)], attrib.texcoords[static_cast<std::size_t>(2 * vt + 1)]);
                } else if (c != vt) {
                    ++seams;
                }
            }
        }
        mesh.hasTexcoords = true;
        if (seams > 0)
            result.warnings.push_back(path + ": warning: " + std::to_string(seams) +
                                      " corner(s) give a vertex a second texture coordinate (a seam); each vertex keeps its first");
    }
    return result;
}

Mesh loadMesh(const std::string& path, const ReadOptions& options) { return readOBJ(path, options).mesh; }

std::string toOBJ(const Mesh& mesh)
{
    std::ostringstream out;
    out << std::setprecision(17);
    for (const Vector3& p : mesh.position) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    if (mesh.hasTexcoords)
        for (const Vector2& t : mesh.texcoord) out << "vt " << t.x() << ' ' << t.y() << '\n';
    for (Face f : mesh.faces()) {
        out << 'f';
        for (Vertex v : f.vertices()) {
            out << ' ' << v.index() + 1;
            if (mesh.hasTexcoords) out << '/' << v.index() + 1;
        }
        out << '\n';
    }
    return out.str();
}

void writeOBJ(const Mesh& mesh, const std::string& path)
{
    std::ofstream out(path, std::ios::binary);
    if (!out) throw MeshError(path + ": cannot write: " + std::strerror(errno));
    out << toOBJ(mesh);
    out.close();
    if (!out) throw MeshError(path + ": write failed: " + std::strerror(errno));
}

}  // namespace dec
