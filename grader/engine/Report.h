#pragma once
// Reporters: the table printed for people, Gradescope's results.json, and a machine-readable
// summary. Files are written atomically (a temporary file renamed into place).

#include "Judge.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace dec::grader {

struct RunInfo {
    Mode mode;
    std::uint64_t seed;
    std::string buildType, solverBackend, sandbox;
    double seconds = 0.0;
};

void printTable(std::ostream& out, const std::vector<TestResult>& results, const RunInfo& info, bool verbose);
nlohmann::json gradescopeResults(const std::vector<TestResult>& results, const RunInfo& info);
nlohmann::json summary(const std::vector<TestResult>& results, const RunInfo& info);
void writeJsonAtomically(const std::string& path, const nlohmann::json& j);

}  // namespace dec::grader
