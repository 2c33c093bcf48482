#pragma once
// Runner tasks: what the runner program does for one test on one mesh. A task calls the
// exercise code (student or reference, whichever the runner was linked with) and puts what it
// computed into a RunnerData. Tasks never judge: the judge checks the data afterwards.
//
// Each chapter registers its tasks in grader/tasks/<chapter>.cpp:
//
//   DEC_RUNNER_TASK("laplacian", [](dec::grader::TaskContext& t) {
//       dec::SparseMatrix<double> L;
//       t.mesh.buildLaplacian(L);
//       t.out.put("L", L);
//   });

#include <grader/RunnerData.h>

#include <dec/Mesh.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace dec::grader {

struct TaskContext {
    Mesh& mesh;                    // loaded by the runner from the test's mesh file
    const nlohmann::json& params;  // the test's "params" object (with the judge's additions)
    std::uint64_t seed;            // for randomized inputs; the judge regenerates the same ones
    RunnerData& out;
};

using TaskFunction = std::function<void(TaskContext&)>;

struct TaskRegistration {
    TaskRegistration(const std::string& name, TaskFunction run);
};

// The task of that name, or nullptr.
const TaskFunction* findTask(const std::string& name);
std::vector<std::string> taskNames();

// Named operators for the generic matrix checks ("L", "M", "d0", "star1", "E_C", ...): each is a
// function computing one sparse matrix from the mesh with the exercise code. The "operators"
// task evaluates the ones a test's expression uses (params.operators), and only those.
using OperatorFunction = std::function<void(TaskContext&, const std::string& name)>;
struct OperatorRegistration {
    OperatorRegistration(const std::string& name, OperatorFunction run);
};
const OperatorFunction* findOperator(const std::string& name);

}  // namespace dec::grader

#define DEC_GRADER_CONCAT_INNER(a, b) a##b
#define DEC_GRADER_CONCAT(a, b) DEC_GRADER_CONCAT_INNER(a, b)
#define DEC_RUNNER_TASK(name, ...) \
    static ::dec::grader::TaskRegistration DEC_GRADER_CONCAT(decRunnerTask_, __LINE__)(name, __VA_ARGS__)
#define DEC_OPERATOR(name, ...) \
    static ::dec::grader::OperatorRegistration DEC_GRADER_CONCAT(decOperator_, __LINE__)(name, __VA_ARGS__)
