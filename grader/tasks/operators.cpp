// The "operators" task: evaluates the named operators a matrix-expression test uses
// (params.operators) with the exercise code, each stored under its own name.

#include <grader/Task.h>

#include <stdexcept>

DEC_RUNNER_TASK("operators", [](dec::grader::TaskContext& t) {
    if (!t.params.contains("operators") || !t.params["operators"].is_array())
        throw std::invalid_argument("the operators task needs params.operators");
    for (const auto& name : t.params["operators"]) {
        const dec::grader::OperatorFunction* op = dec::grader::findOperator(name.get<std::string>());
        if (!op) throw std::invalid_argument("no operator named '" + name.get<std::string>() + "'");
        (*op)(t, name.get<std::string>());
    }
});
