#pragma once
// Checks: the properties the judge verifies on what a runner computed. A check kind is C++ in
// grader/checks/; a spec (grader/specs/*.json) instantiates it with meshes, params, tolerance
// and points. Checks see only framework code and the runner's data, never student code.
//
//   DEC_CHECK({
//       .name = "laplacian_symmetric",
//       .task = "laplacian",
//       .summary = "L equals its transpose",
//       .params = {},
//       .perMesh = [](const CheckInput& in, const MeshRun& run) -> CheckOutcome { ... },
//   });

#include <grader/RunnerData.h>

#include <dec/Mesh.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace dec::grader {

// What a test's meshes must be; a mesh given with --mesh that does not qualify is skipped with
// the reason.
enum class MeshRequirement { Any, Closed, WithBoundary, DiskTopology, GenusAtLeastOne, Genus0Closed };
// Empty when `mesh` satisfies `r`, else why not ("has 2 boundary loops; the test needs a disk").
std::string unmetRequirement(const Mesh& mesh, MeshRequirement r);

enum class ParamType { Number, Integer, String, Boolean, Array, Object };
struct ParamSpec {
    std::string name;
    ParamType type;
    bool required = false;
    std::string doc;
};

// The result of one mesh's runner call, as the judge holds it.
struct MeshRun {
    std::string name;  // manifest name or path, for messages
    const Mesh* mesh;  // loaded by the judge itself
    RunnerData data;
};

struct CheckInput {
    const nlohmann::json& params;  // the test's params, validated against the check's ParamSpecs
    double tolerance;
    std::uint64_t seed;
};

struct CheckOutcome {
    bool passed = false;
    std::string message;  // on failure: what is wrong, naming the element and the numbers
    // Optional numbers behind the verdict, e.g. a convergence table (see grader/engine/Plot.h);
    // copied to the summary and drawn by `grade --plot`.
    nlohmann::json measurements;
    static CheckOutcome pass(std::string summary = {}) { return {true, std::move(summary), {}}; }
    static CheckOutcome fail(std::string why) { return {false, std::move(why), {}}; }
};

struct CheckKind {
    std::string name;
    std::string task;     // the runner task run on every mesh of the test ("": the test's params.task)
    std::string summary;  // one line for `grade --list-checks` and the spec documentation
    std::vector<ParamSpec> params;
    MeshRequirement requirement = MeshRequirement::Any;
    // Extra params for the runner task, computed from the test's params (default: the same).
    std::function<nlohmann::json(const nlohmann::json& params)> taskParams;
    // Exactly one of these: a property of each mesh's data, or one of all meshes together
    // (convergence under refinement, comparisons between meshes).
    std::function<CheckOutcome(const CheckInput&, const MeshRun&)> perMesh;
    std::function<CheckOutcome(const CheckInput&, const std::vector<MeshRun>&)> allMeshes;
};

struct CheckRegistration {
    explicit CheckRegistration(CheckKind kind);
};
const CheckKind* findCheck(const std::string& name);
std::vector<const CheckKind*> allChecks();

}  // namespace dec::grader

#define DEC_CHECK_CONCAT_INNER(a, b) a##b
#define DEC_CHECK_CONCAT(a, b) DEC_CHECK_CONCAT_INNER(a, b)
#define DEC_CHECK(...) static ::dec::grader::CheckRegistration DEC_CHECK_CONCAT(decCheck_, __LINE__)(::dec::grader::CheckKind __VA_ARGS__)
