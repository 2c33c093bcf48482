#pragma once
// The malformed OBJ files in tests/data/, each with the line its error must name (0: none, the
// message is "FILE: ..."; −1: any line holding an `f` statement) and phrases the message must
// contain. Shared by the reader tests and the `dec info` tests.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

namespace dec::test {

struct MalformedCase {
    std::string file;
    long line;
    std::vector<std::string> phrases;
    bool triangulate = false;
};

inline const std::vector<MalformedCase>& malformedCases()
{
    static const std::vector<MalformedCase> cases = {
        {"empty.obj", 0, {"the file is empty"}},
        {"blank_lines.obj", 0, {"the file is empty"}},
        {"comments_only.obj", 0, {"no faces"}},
        {"vertices_only.obj", 0, {"no faces"}},
        {"nul_byte.obj", 3, {"NUL byte"}},
        {"quad.obj", 6, {"face 1 has 4 vertices", "only triangles", "--triangulate"}},
        {"quad_crlf.obj", 6, {"face 1 has 4 vertices"}},
        {"quad_cr.obj", 6, {"face 1 has 4 vertices"}},
        {"cube_quads.obj", 10, {"face 1 has 4 vertices"}},
        {"mixed_line_endings.obj", 10, {"face 2", "vertex index 5 is out of range", "only 4 vertices"}},
        {"face_two_vertices.obj", 5, {"face 2 has 2 vertices", "at least three"}},
        {"index_out_of_range.obj", 7, {"face 3", "vertex index 5 is out of range", "only 4 vertices"}},
        {"index_zero.obj", 4, {"vertex index 0 is invalid", "start at 1"}},
        {"index_negative_out_of_range.obj", 6, {"face 2", "relative vertex index -5 is out of range", "only 4 vertices"}},
        {"index_huge.obj", 4, {"'99999999999' is out of range"}},
        {"index_wraps_int.obj", 4, {"'4294967297' is out of range"}},
        {"index_garbage.obj", 4, {"malformed corner '3x'"}},
        {"corner_malformed.obj", 4, {"malformed corner '1/'"}},
        {"corner_too_many_slashes.obj", 6, {"malformed corner '1/1/1/1'"}},
        {"texcoord_out_of_range.obj", 6, {"texture coordinate index 3 is out of range", "only 2 texture coordinates"}},
        {"normal_out_of_range.obj", 5, {"normal index 2 is out of range", "only 1 normal"}},
        {"error_in_second_group.obj", 13, {"face 4", "vertex index 9 is out of range"}},
        {"repeated_index.obj", 4, {"face 1 uses vertex 1 twice"}},
        {"repeated_index_relative.obj", 4, {"face 1 uses vertex 1 twice"}},
        {"repeated_index_polygon.obj", 5, {"face 1 uses vertex 2 twice"}, true},
        {"coordinate_nan.obj", 2, {"'nan' is not a finite number"}},
        {"coordinate_inf.obj", 3, {"'-inf' is not a finite number"}},
        {"coordinate_overflow.obj", 1, {"'1e400' is not a finite number", "overflows"}},
        {"coordinate_msvc_inf.obj", 2, {"'1.#INF' is not a finite number"}},
        {"coordinate_garbage.obj", 2, {"'1.2.3' is not a number"}},
        {"coordinate_missing.obj", 3, {"3 coordinates", "this one has 2 numbers"}},
        {"texcoord_nan.obj", 4, {"texture coordinate 'nan' is not a finite number"}},
        {"nonmanifold_edge.obj", 8, {"non-manifold edge between vertex 1 and vertex 2", "shared by 3 faces", "face 3"}},
        {"bowtie.obj", 4, {"non-manifold vertex 3", "bow-tie"}},
        {"bowtie_closed_fans.obj", 5, {"non-manifold vertex 4", "bow-tie"}},
        {"duplicate_face.obj", 9, {"face 5 has the same three vertices as face 2", "duplicate face"}},
        {"duplicate_face_reversed.obj", 9, {"face 5 has the same three vertices as face 2", "duplicate face"}},
        {"inconsistent_orientation.obj", 7, {"inconsistent orientation", "face 3", "reversing the vertex order of 1 face(s)"}},
        {"moebius.obj", -1, {"non-orientable"}},
    };
    return cases;
}

// Lines of moebius.obj that hold its faces (a non-orientable surface has no single culprit).
inline bool isMoebiusFaceLine(long line) { return line >= 12 && line <= 21; }

// A fresh per-process scratch directory for files a test writes; `name` is a file in it.
inline std::string scratchPath(const std::string& name)
{
    struct Scratch {
        std::filesystem::path dir = std::filesystem::temp_directory_path() / ("dec-loader-tests-" + std::to_string(getpid()));
        Scratch()
        {
            std::filesystem::remove_all(dir);
            std::filesystem::create_directories(dir);
        }
        ~Scratch()
        {
            std::error_code ignored;
            std::filesystem::permissions(dir, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ignored);
            std::filesystem::remove_all(dir, ignored);
        }
    };
    static const Scratch scratch;
    return (scratch.dir / name).string();
}

// The line number a "FILE:LINE: ..." message names: 0 for "FILE: ...", −2 when it does not start
// with FILE followed by a colon.
inline long messageLine(const std::string& message, const std::string& file)
{
    if (message.compare(0, file.size() + 1, file + ":") != 0) return -2;
    std::size_t i = file.size() + 1;
    long line = 0;
    bool digits = false;
    while (i < message.size() && message[i] >= '0' && message[i] <= '9') {
        line = line * 10 + (message[i++] - '0');
        digits = true;
    }
    if (!digits) return message.compare(i, 1, " ") == 0 ? 0 : -2;
    return message.compare(i, 2, ": ") == 0 ? line : -2;
}

}  // namespace dec::test
