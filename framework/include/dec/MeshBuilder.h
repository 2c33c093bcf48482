#pragma once
// Turns a face list into a halfedge Mesh, validating as it goes. Errors name the offending
// face or vertex by its index in the input; MeshIO turns those into file:line messages.

#include <dec/Mesh.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace dec {

enum class MeshProblemKind {
    NoFaces,
    IndexOutOfRange,
    RepeatedIndex,
    NonFiniteCoordinate,
    NonManifoldEdge,
    NonManifoldVertex,
    DuplicateFace,
    InconsistentOrientation,
    NonOrientable,
    ZeroAreaFace,        // warning only
    UnreferencedVertex,  // warning only: such vertices are dropped
};

// One problem found in the input. `face` and `vertex` are input indices (−1 when not
// applicable); `message` says what is wrong without naming a file.
struct MeshProblem {
    MeshProblemKind kind;
    int face = -1;
    int vertex = -1;
    std::string message;
};

class MeshError : public std::runtime_error {
public:
    explicit MeshError(const std::string& what) : std::runtime_error(what) {}
    MeshError(MeshProblem problem, const std::string& what)
        : std::runtime_error(what), problem_(std::move(problem)), hasProblem_(true) {}
    bool hasProblem() const { return hasProblem_; }
    const MeshProblem& problem() const { return problem_; }

private:
    MeshProblem problem_{MeshProblemKind::NoFaces, -1, -1, {}};
    bool hasProblem_ = false;
};

class MeshBuilder {
public:
    // Builds `mesh` from positions and triangles (indices into positions). Unreferenced vertices
    // are dropped; `vertexMap`, when given, receives for each input vertex its new index or −1.
    // Throws MeshError on the first error, leaving `mesh` unchanged; fills `warnings` with the rest.
    // Of several errors of one kind, the one reported is completed by the earliest face.
    static void build(Mesh& mesh, std::vector<Vector3> positions,
                      const std::vector<std::array<int, 3>>& triangles,
                      std::vector<MeshProblem>* warnings = nullptr, std::vector<int>* vertexMap = nullptr);
};

}  // namespace dec
