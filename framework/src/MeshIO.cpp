#include <dec/MeshIO.h>

#include <tiny_obj_loader.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <locale>
#include <sstream>

namespace dec {
namespace {

// ---- messages ------------------------------------------------------------------------------

std::string location(const std::string& path, long line)
{
    return path + ":" + (line > 0 ? std::to_string(line) + ":" : "");
}

[[noreturn]] void fileError(const std::string& path, long line, const std::string& message)
{
    throw MeshError(location(path, line) + " " + message);
}

// A piece of the file quoted in a message: at most 40 characters, control bytes shown as '?',
// so that a message always stays one printable line.
std::string quoted(const char* begin, const char* end)
{
    std::string s = "'";
    for (const char* c = begin; c < end && c < begin + 40; ++c) s += (static_cast<unsigned char>(*c) < 0x20 || *c == 0x7f) ? '?' : *c;
    if (end - begin > 40) s += "...";
    return s + "'";
}

// "1 normal", "2 normals".
std::string counted(long long n, const char* singular, const char* plural)
{
    return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

// ---- reading the bytes ---------------------------------------------------------------------

// Reads a regular file whole. Refuses directories and special files (a FIFO would block forever).
std::string readWholeFile(const std::string& path)
{
    if (path.empty()) throw MeshError("(empty file name): cannot open: no file name given");
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) fileError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat info {};
    if (::fstat(fd, &info) != 0) fileError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    if (S_ISDIR(info.st_mode)) fileError(path, 0, "cannot read: it is a directory, not an OBJ file");
    if (!S_ISREG(info.st_mode)) fileError(path, 0, "cannot read: it is not a regular file");
    std::string text(static_cast<std::size_t>(info.st_size) + 1, '\0');  // a spare byte notices growth
    std::size_t size = 0;
    for (;;) {
        if (size == text.size()) text.resize(2 * text.size());
        const ssize_t n = ::read(fd, &text[size], text.size() - size);
        if (n == 0) break;
        if (n < 0) {
            if (errno == EINTR) continue;
            fileError(path, 0, std::string("cannot read: ") + std::strerror(errno));
        }
        size += static_cast<std::size_t>(n);
    }
    text.resize(size);
    return text;
}

// ---- the validating scan -------------------------------------------------------------------
//
// tinyobjloader is lenient: it reads a malformed number as 0, an index with atoi (so
// "99999999999" wraps around and "3x" is 3), keeps a face's vertex count in one byte, and its
// number parser is not correctly rounded. So every line is first checked here, by the same line
// rules (a line ends at \n, \r\n or a lone \r; leading blanks are skipped), and this scan
// supplies the line numbers and the exact values; tinyobjloader then reads the vetted text and
// must agree with it.

struct Token {
    const char* begin;
    const char* end;
};

struct Corner {
    int vertex = -1, texcoord = -1, normal = -1;  // 0-based after resolving relative indices; -1 absent
};

struct ObjScan {
    std::vector<Vector3> positions;
    std::vector<long> vertexLine;
    std::vector<Vector2> texcoords;
    long normals = 0;
    std::vector<long> faceLine;
    std::vector<std::size_t> faceStart{0};  // face f has corners [faceStart[f], faceStart[f+1])
    std::vector<Corner> corners;
    std::string vettedText;  // what tinyobjloader reads: f, o, g lines as written, v/vt/vn as placeholders
    long unknownStatements = 0, firstUnknownLine = 0;
    std::string firstUnknown;

    int faceCount() const { return static_cast<int>(faceLine.size()); }
    int degree(int f) const { return static_cast<int>(faceStart[f + 1] - faceStart[f]); }
};

bool isBlank(char c) { return c == ' ' || c == '\t'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

enum class NumberStatus { Ok, NotANumber, NotFinite, Overflow };

// A decimal number: [+-] (digits [. digits] | . digits) [(e|E) [+-] digits]. Converted with
// correct rounding (std::from_chars), independent of the C locale.
NumberStatus parseNumber(const char* begin, const char* end, double& value)
{
    const char* c = begin;
    if (c < end && (*c == '+' || *c == '-')) ++c;
    const char* mantissa = c;
    long integerDigits = 0, leadingZeros = 0, digits = 0;
    bool nonzeroSeen = false;
    for (; c < end && isDigit(*c); ++c, ++digits) {
        if (*c != '0') nonzeroSeen = true;
        if (nonzeroSeen) ++integerDigits;
    }
    if (c < end && *c == '.') {
        for (++c; c < end && isDigit(*c); ++c, ++digits) {
            if (*c != '0') nonzeroSeen = true;
            if (!nonzeroSeen) ++leadingZeros;
        }
    }
    long exponent = 0;
    if (digits > 0 && c < end && (*c == 'e' || *c == 'E')) {
        ++c;
        const bool negative = c < end && *c == '-';
        if (c < end && (*c == '+' || *c == '-')) ++c;
        const char* expDigits = c;
        for (; c < end && isDigit(*c); ++c) exponent = std::min(exponent * 10 + (*c - '0'), 100000L);
        if (c == expDigits) digits = 0;
        if (negative) exponent = -exponent;
    }
    if (digits == 0 || c != end) {
        std::string word(begin, end);
        for (char& ch : word) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        if (!word.empty() && (word[0] == '+' || word[0] == '-')) word.erase(0, 1);
        const bool nonFinite = word == "nan" || word == "inf" || word == "infinity" || word.compare(0, 4, "nan(") == 0 ||
                               word.find("#inf") != std::string::npos || word.find("#ind") != std::string::npos ||
                               word.find("#qnan") != std::string::npos || word.find("#snan") != std::string::npos;
        return nonFinite ? NumberStatus::NotFinite : NumberStatus::NotANumber;
    }
    const auto result = std::from_chars(mantissa, end, value);
    if (result.ec == std::errc::result_out_of_range) {
        // Either too large for a double or so small that it rounds to zero.
        const long magnitude = exponent + (integerDigits > 0 ? integerDigits : -leadingZeros);
        if (magnitude > 0) return NumberStatus::Overflow;
        value = 0.0;
    } else if (result.ec != std::errc() || result.ptr != end) {
        return NumberStatus::NotANumber;
    }
    if (*begin == '-') value = -value;
    return NumberStatus::Ok;
}

// Reads the numbers of a v or vt statement (`required` to `maximum` of them, all finite) and
// stores the first three in `out`.
void parseCoordinates(const std::string& path, long line, const char* what, const std::vector<Token>& tokens,
                      std::size_t required, std::size_t maximum, const char* layout, double* out)
{
    const std::size_t n = tokens.size() - 1;
    if (n < required || n > maximum) {
        fileError(path, line, std::string("a ") + what + " statement takes " + layout + ", this one has " +
                                  std::to_string(n) + (n == 1 ? " number" : " numbers"));
    }
    for (std::size_t i = 0; i < n; ++i) {
        const Token& t = tokens[i + 1];
        double value = 0.0;
        switch (parseNumber(t.begin, t.end, value)) {
        case NumberStatus::Ok: break;
        case NumberStatus::NotANumber:
            fileError(path, line, std::string(what) + " coordinate " + quoted(t.begin, t.end) + " is not a number");
        case NumberStatus::NotFinite:
            fileError(path, line, std::string(what) + " coordinate " + quoted(t.begin, t.end) + " is not a finite number (NaN or infinity)");
        case NumberStatus::Overflow:
            fileError(path, line, std::string(what) + " coordinate " + quoted(t.begin, t.end) +
                                      " is not a finite number (too large for a double: it overflows to infinity)");
        }
        if (i < 3) out[i] = value;
    }
}

// An OBJ index: a nonzero integer, negative ones counting back from the last element defined
// so far (`plural` names those elements in messages). Returns it 0-based.
int parseIndex(const std::string& path, long line, int face, const char* what, const char* plural, const char* begin,
                     const char* end, long long definedSoFar, const Token& corner)
{
    const char* c = begin;
    const bool negative = c < end && *c == '-';
    if (c < end && (*c == '+' || *c == '-')) ++c;
    bool digitsOnly = c < end;
    for (const char* d = c; d < end; ++d) digitsOnly = digitsOnly && isDigit(*d);
    if (!digitsOnly) {
        fileError(path, line, "face " + std::to_string(face) + ": malformed corner " + quoted(corner.begin, corner.end) +
                                  " (expected v, v/vt, v//vn or v/vt/vn with integer indices)");
    }
    long long value = 0;
    if (std::from_chars(c, end, value).ec == std::errc::result_out_of_range || value > INT_MAX) {
        fileError(path, line, "face " + std::to_string(face) + ": " + what + " index " + quoted(begin, end) +
                                  " is out of range (larger than any mesh this program can hold)");
    }
    if (value == 0) {
        fileError(path, line, "face " + std::to_string(face) + ": " + what + " index 0 is invalid (OBJ indices start at 1)");
    }
    if (!negative) return static_cast<int>(value - 1);
    if (value > definedSoFar) {
        fileError(path, line, "face " + std::to_string(face) + ": relative " + what + " index -" + std::to_string(value) +
                                  " is out of range: only " + std::to_string(definedSoFar) + " " +
                                  (definedSoFar == 1 ? what : plural) + (definedSoFar == 1 ? " is" : " are") + " defined above this line");
    }
    return static_cast<int>(definedSoFar - value);
}

Corner parseCorner(const std::string& path, long line, int face, const Token& t, const ObjScan& scan)
{
    const char* slash1 = std::find(t.begin, t.end, '/');
    const char* slash2 = slash1 == t.end ? t.end : std::find(slash1 + 1, t.end, '/');
    const bool tooManySlashes = slash2 != t.end && std::find(slash2 + 1, t.end, '/') != t.end;
    const bool emptyPart = slash1 == t.begin || (slash1 != t.end && slash2 == t.end && slash1 + 1 == t.end) ||
                           (slash2 != t.end && slash2 + 1 == t.end);
    if (tooManySlashes || emptyPart) {
        fileError(path, line, "face " + std::to_string(face) + ": malformed corner " + quoted(t.begin, t.end) +
                                  " (expected v, v/vt, v//vn or v/vt/vn with integer indices)");
    }
    Corner c;
    c.vertex = parseIndex(path, line, face, "vertex", "vertices", t.begin, slash1, static_cast<long long>(scan.positions.size()), t);
    if (slash1 != t.end && slash1 + 1 != slash2) {
        c.texcoord = parseIndex(path, line, face, "texture coordinate", "texture coordinates", slash1 + 1, slash2,
                                static_cast<long long>(scan.texcoords.size()), t);
    }
    if (slash2 != t.end) c.normal = parseIndex(path, line, face, "normal", "normals", slash2 + 1, t.end, scan.normals, t);
    return c;
}

bool ignoredKeyword(const std::string& k)
{
    static const char* const known[] = {"s", "usemtl", "mtllib", "l", "p", "vp", "cstype", "deg", "bmat", "step",
                                        "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con",
                                        "mg", "lod", "maplib", "usemap", "shadow_obj", "trace_obj", "ctech", "stech",
                                        "bevel", "c_interp", "d_interp", "call", "csh", "vw", "t"};
    for (const char* name : known)
        if (k == name) return true;
    return false;
}

ObjScan scanObj(const std::string& path, const std::string& text)
{
    ObjScan scan;
    scan.vettedText.reserve(text.size());
    std::vector<Token> tokens;
    const char* p = text.data();
    const char* const end = p + text.size();
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) p += 3;  // a UTF-8 byte order mark
    long line = 0;
    while (p < end) {
        ++line;
        const char* lineEnd = p;
        while (lineEnd < end && *lineEnd != '\n' && *lineEnd != '\r') ++lineEnd;
        // A comment starts at a '#' that begins a word ("1.#INF" is a malformed number, not a comment).
        const char* contentEnd = p;
        while (contentEnd < lineEnd && !(*contentEnd == '#' && (contentEnd == p || isBlank(contentEnd[-1])))) ++contentEnd;

        tokens.clear();
        for (const char* t = p; t < contentEnd;) {
            while (t < contentEnd && isBlank(*t)) ++t;
            if (t >= contentEnd) break;
            const char* tokenEnd = t;
            while (tokenEnd < contentEnd && !isBlank(*tokenEnd)) ++tokenEnd;
            tokens.push_back({t, tokenEnd});
            t = tokenEnd;
        }
        bool pass = false;  // hand the line to tinyobjloader
        // The values are this scan's; tinyobjloader only counts the statements. Its own number
        // parser overflows a signed int on exponents such as 0e2147483648 (found by fuzzing).
        const char* placeholder = nullptr;
        if (!tokens.empty()) {
            const std::string keyword(tokens[0].begin, tokens[0].end);
            if (keyword == "v") {
                double xyz[3] = {0, 0, 0};
                parseCoordinates(path, line, "vertex", tokens, 3, 6, "3 coordinates x y z (optionally followed by w or r g b)", xyz);
                scan.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
                scan.vertexLine.push_back(line);
                placeholder = "v 0 0 0";
            } else if (keyword == "vt") {
                double uvw[3] = {0, 0, 0};
                parseCoordinates(path, line, "texture", tokens, 1, 3, "1 to 3 numbers u [v [w]]", uvw);
                scan.texcoords.emplace_back(uvw[0], uvw[1]);
                placeholder = "vt 0 0";
            } else if (keyword == "vn") {
                ++scan.normals;  // normals are not used; only references to them are checked
                placeholder = "vn 0 0 0";
            } else if (keyword == "f") {
                const int face = scan.faceCount() + 1;
                if (tokens.size() < 4) {
                    fileError(path, line, "face " + std::to_string(face) + " has " + std::to_string(tokens.size() - 1) +
                                              " vertices; a face needs at least three");
                }
                for (std::size_t i = 1; i < tokens.size(); ++i) scan.corners.push_back(parseCorner(path, line, face, tokens[i], scan));
                scan.faceLine.push_back(line);
                scan.faceStart.push_back(scan.corners.size());
                pass = true;
            } else if (keyword == "o" || keyword == "g") {
                pass = true;  // kept: tinyobjloader splits its output at groups, which the cross-check covers
            } else if (!ignoredKeyword(keyword)) {
                if (scan.unknownStatements++ == 0) {
                    scan.firstUnknownLine = line;
                    scan.firstUnknown = quoted(tokens[0].begin, tokens[0].end);
                }
            }
        }
        if (placeholder) scan.vettedText += placeholder;
        else if (pass) scan.vettedText.append(p, contentEnd);
        scan.vettedText += '\n';

        p = lineEnd;
        if (p < end && *p == '\r') ++p;
        if (p < end && *p == '\n' && (p == lineEnd || p[-1] == '\r')) ++p;
    }
    return scan;
}

// Index checks that need the whole file: references past the last element (forward references
// are allowed), repeated vertices and, unless triangulating, faces that are not triangles.
void checkFaces(const std::string& path, const ObjScan& scan, bool triangulate)
{
    const long long nV = static_cast<long long>(scan.positions.size());
    const long long nT = static_cast<long long>(scan.texcoords.size());
    std::vector<int> sorted;
    for (int f = 0; f < scan.faceCount(); ++f) {
        const long line = scan.faceLine[static_cast<std::size_t>(f)];
        const std::string face = "face " + std::to_string(f + 1);
        for (std::size_t i = scan.faceStart[f]; i < scan.faceStart[f + 1]; ++i) {
            const Corner& c = scan.corners[i];
            auto number = [](long long index) { return std::to_string(index + 1); };
            if (c.vertex >= nV) {
                fileError(path, line, face + ": vertex index " + number(c.vertex) + " is out of range: the file defines only " +
                                          counted(nV, "vertex", "vertices"));
            }
            if (c.texcoord >= nT) {
                fileError(path, line, face + ": texture coordinate index " + number(c.texcoord) +
                                          " is out of range: the file defines only " + counted(nT, "texture coordinate", "texture coordinates"));
            }
            if (c.normal >= scan.normals) {
                fileError(path, line, face + ": normal index " + number(c.normal) + " is out of range: the file defines only " +
                                          counted(scan.normals, "normal", "normals"));
            }
        }
        // Sorted, so that a polygon with a huge number of corners costs O(n log n).
        sorted.clear();
        for (std::size_t i = scan.faceStart[f]; i < scan.faceStart[f + 1]; ++i) sorted.push_back(scan.corners[i].vertex);
        std::sort(sorted.begin(), sorted.end());
        const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
        if (twice != sorted.end()) fileError(path, line, face + " uses vertex " + std::to_string(*twice + 1) + " twice");
        if (scan.degree(f) != 3 && !triangulate) {
            fileError(path, line, face + " has " + std::to_string(scan.degree(f)) +
                                      " vertices; only triangles are accepted (use --triangulate to split polygons)");
        }
    }
}

// An input stream buffer over a string, so that tinyobjloader reads it without a copy.
struct ReadOnlyBuffer : std::streambuf {
    explicit ReadOnlyBuffer(const std::string& text)
    {
        char* begin = const_cast<char*>(text.data());  // only ever read through the get area
        setg(begin, begin, begin + text.size());
    }
};

// tinyobjloader's reading of the vetted text must match the scan, face by face and corner by corner.
void crossCheck(const std::string& path, const ObjScan& scan, const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes)
{
    auto disagree = [&](long line, const std::string& what) {
        fileError(path, line, "internal error: tinyobjloader and the validating scan disagree about " + what);
    };
    if (attrib.vertices.size() != 3 * scan.positions.size()) disagree(0, "the number of vertices");
    if (attrib.texcoords.size() != 2 * scan.texcoords.size()) disagree(0, "the number of texture coordinates");
    int f = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        std::size_t offset = 0;
        for (const unsigned char degree : shape.mesh.num_face_vertices) {
            if (f >= scan.faceCount()) disagree(0, "the number of faces");
            const long line = scan.faceLine[static_cast<std::size_t>(f)];
            // tinyobjloader keeps the vertex count of a face in one byte.
            const int n = scan.degree(f);
            if (degree != static_cast<unsigned char>(n) || offset + static_cast<std::size_t>(n) > shape.mesh.indices.size())
                disagree(line, "the vertex count of face " + std::to_string(f + 1));
            for (int k = 0; k < n; ++k) {
                const tinyobj::index_t& idx = shape.mesh.indices[offset + static_cast<std::size_t>(k)];
                const Corner& c = scan.corners[scan.faceStart[f] + static_cast<std::size_t>(k)];
                if (idx.vertex_index != c.vertex || idx.texcoord_index != c.texcoord)
                    disagree(line, "a corner of face " + std::to_string(f + 1));
            }
            offset += static_cast<std::size_t>(n);
            ++f;
        }
    }
    if (f != scan.faceCount()) disagree(0, "the number of faces");
}

// Rewrites "vertex N" and "face N" in a MeshBuilder message (0-based input indices, triangles)
// into the file's numbering (1-based, OBJ faces), so every number can be found in the file.
std::string withFileNumbering(const std::string& message, const std::vector<int>& triangleFace)
{
    std::string out;
    std::size_t i = 0;
    while (i < message.size()) {
        std::size_t numberAt = std::string::npos;
        bool isFace = false;
        for (const char* word : {"vertex ", "face "}) {
            const std::size_t n = std::strlen(word);
            const bool boundary = i == 0 || !std::isalnum(static_cast<unsigned char>(message[i - 1]));
            if (boundary && message.compare(i, n, word) == 0 && i + n < message.size() && isDigit(message[i + n])) {
                numberAt = i + n;
                isFace = word[0] == 'f';
            }
        }
        if (numberAt == std::string::npos) {
            out += message[i++];
            continue;
        }
        std::size_t j = numberAt;
        while (j < message.size() && isDigit(message[j])) ++j;
        long n = std::stol(message.substr(numberAt, j - numberAt));
        if (isFace && n >= 0 && static_cast<std::size_t>(n) < triangleFace.size()) n = triangleFace[static_cast<std::size_t>(n)];
        out.append(message, i, numberAt - i);
        out += std::to_string(n + 1);
        i = j;
    }
    return out;
}

}  // namespace

ReadResult readOBJ(const std::string& path, const ReadOptions& options)
{
    return readOBJText(readWholeFile(path), path, options);
}

ReadResult readOBJText(const std::string& text, const std::string& path, const ReadOptions& options)
{
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) fileError(path, 0, "the file is empty");
    const std::size_t nul = text.find('\0');
    if (nul != std::string::npos) {
        long line = 1;
        for (std::size_t i = 0; i < nul; ++i)
            if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) ++line;
        fileError(path, line, "the file contains a NUL byte: it is not a text OBJ file");
    }
    const ObjScan scan = scanObj(path, text);
    if (scan.faceCount() == 0) {
        fileError(path, 0, scan.positions.empty() ? "no vertices and no faces: this is not an OBJ mesh"
                                                  : "no faces ('f' lines): a mesh needs at least one triangle");
    }
    checkFaces(path, scan, options.triangulate);

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    ReadOnlyBuffer buffer(scan.vettedText);
    std::istream stream(&buffer);
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, nullptr, false, false) || !err.empty())
        fileError(path, 0, "tinyobjloader cannot read the file: " + err.substr(0, err.find('\n')));
    crossCheck(path, scan, attrib, shapes);

    // Triangles (fans of polygons when triangulating) and the face each came from.
    std::vector<std::array<int, 3>> triangles;
    std::vector<std::array<int, 3>> triangleTexcoords;
    std::vector<int> triangleFace;
    bool allTexcoords = true;
    int firstFaceWithoutTexcoords = -1;
    triangles.reserve(scan.corners.size());
    for (int f = 0; f < scan.faceCount(); ++f) {
        const Corner* c = scan.corners.data() + scan.faceStart[f];
        for (int k = 0; k < scan.degree(f); ++k) {
            if (c[k].texcoord < 0 && allTexcoords) {
                allTexcoords = false;
                firstFaceWithoutTexcoords = f;
            }
        }
        for (int k = 1; k + 1 < scan.degree(f); ++k) {
            triangles.push_back({c[0].vertex, c[k].vertex, c[k + 1].vertex});
            triangleTexcoords.push_back({c[0].texcoord, c[k].texcoord, c[k + 1].texcoord});
            triangleFace.push_back(f);
        }
    }

    ReadResult result;
    std::vector<MeshProblem> problems;
    std::vector<int> vertexMap;
    auto lineOf = [&](const MeshProblem& p) -> long {
        if (p.face >= 0) return scan.faceLine[static_cast<std::size_t>(triangleFace[static_cast<std::size_t>(p.face)])];
        if (p.vertex >= 0) return scan.vertexLine[static_cast<std::size_t>(p.vertex)];
        return 0;
    };
    try {
        MeshBuilder::build(result.mesh, std::move(scan.positions), triangles, &problems, &vertexMap);
    } catch (const MeshError& e) {
        if (!e.hasProblem()) throw;
        MeshProblem problem = e.problem();
        const std::string message = location(path, lineOf(problem)) + " " + withFileNumbering(problem.message, triangleFace);
        if (problem.face >= 0) problem.face = triangleFace[static_cast<std::size_t>(problem.face)];
        problem.message = message;
        throw MeshError(problem, message);
    }
    for (const MeshProblem& p : problems)
        result.warnings.push_back(location(path, lineOf(p)) + " warning: " + withFileNumbering(p.message, triangleFace));
    if (scan.unknownStatements > 0) {
        result.warnings.push_back(location(path, scan.firstUnknownLine) + " warning: unknown statement " + scan.firstUnknown +
                                  " ignored" + (scan.unknownStatements > 1 ? " (and " + std::to_string(scan.unknownStatements - 1) +
                                                                                 " more unknown lines)" : ""));
    }

    if (!scan.texcoords.empty() && !allTexcoords) {
        result.warnings.push_back(location(path, scan.faceLine[static_cast<std::size_t>(firstFaceWithoutTexcoords)]) +
                                  " warning: texture coordinates ignored: face " + std::to_string(firstFaceWithoutTexcoords + 1) +
                                  " has a corner without one");
    }
    if (!scan.texcoords.empty() && allTexcoords) {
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
                    mesh.texcoord[static_cast<std::size_t>(v)] = scan.texcoords[static_cast<std::size_t>(vt)];
                } else if (c != vt) {
                    ++seams;
                }
            }
        }
        mesh.hasTexcoords = true;
        if (seams > 0)
            result.warnings.push_back(location(path, 0) + " warning: " + std::to_string(seams) +
                                      " corner(s) give a vertex a second texture coordinate (a seam); each vertex keeps its first");
    }
    return result;
}

Mesh loadMesh(const std::string& path, const ReadOptions& options) { return readOBJ(path, options).mesh; }

std::string toOBJ(const Mesh& mesh)
{
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out << std::setprecision(17);  // enough digits for every double to read back exactly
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
