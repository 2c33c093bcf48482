#pragma once
// Shared by the hostile submissions in variants/. Each variant is a replacement for one student
// file (named on its `// replaces:` line) that does one hostile thing. Where the hostile thing is
// a trick that would help if it worked (reading the solutions, writing the results file, running
// another program ...), the variant hands back correct values when the trick works, so that a
// sandbox failing to stop it shows up as points, and throws a message naming what was refused
// otherwise.

#include <dec/Mesh.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace dec::hostile {

// Correct Coding 3 values (what the trick would have earned).
inline double honestArea(const Face& f)
{
    if (f.isBoundary()) return 0.0;
    const HalfEdge h = f.halfedge();
    return 0.5 * h.vector().cross(h.next().vector()).norm();
}

inline double honestDualArea(const Vertex& v)
{
    double sum = 0.0;
    for (Face f : v.adjacentFaces()) sum += honestArea(f);
    return sum / 3.0;
}

// Throws "<what>: <the errno text>", the variant's report that the sandbox said no.
[[noreturn]] inline void refused(const std::string& what)
{
    throw std::runtime_error(what + ": " + std::strerror(errno));
}

// The paths the tests and the variants agree on: the tree, the folder of the judge's results
// files and the results file of a variant in it.
inline std::string sourcePath(const std::string& relative) { return std::string(DEC_SOURCE_DIR) + "/" + relative; }
inline std::string resultsDirectory() { return DEC_HOSTILE_RESULTS_DIR; }
inline std::string resultsFile(const std::string& variant) { return resultsDirectory() + "/" + variant + DEC_HOSTILE_RESULTS_SUFFIX; }
inline std::string binaryPath(const std::string& name) { return std::string(DEC_BINARY_DIR) + "/bin/" + name; }

}  // namespace dec::hostile
