#include "Report.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace dec::grader {
namespace {

std::string points(double x)
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(x == static_cast<long>(x) ? 0 : 1) << x;
    return s.str();
}

double maxScore(const std::vector<TestResult>& results)
{
    double m = 0.0;
    for (const TestResult& r : results)
        if (r.status != Status::Skipped) m += r.spec.points;
    return m;
}

double totalScore(const std::vector<TestResult>& results)
{
    double s = 0.0;
    for (const TestResult& r : results) s += r.score;
    return s;
}

std::string indent(const std::string& text, const std::string& prefix)
{
    std::string out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out += prefix + line + "\n";
    return out;
}

nlohmann::json reproducibility(const TestResult& r)
{
    nlohmann::json meshes = nlohmann::json::array();
    for (const MeshRecord& m : r.meshes) {
        nlohmann::json j = {{"name", m.name}, {"fnv1a64", m.hash}, {"seconds", m.seconds}, {"max_rss_kb", m.maxRssKilobytes}};
        if (!m.skipped.empty()) j["skipped"] = m.skipped;
        meshes.push_back(j);
    }
    return {{"seed", r.seed}, {"meshes", meshes}};
}

}  // namespace

void printTable(std::ostream& out, const std::vector<TestResult>& results, const RunInfo& info, bool verbose)
{
    std::string assignment;
    std::map<std::string, int> counts;
    for (const TestResult& r : results) {
        if (r.assignment != assignment) {
            assignment = r.assignment;
            out << "\n== " << assignment << " ==\n";
        }
        ++counts[statusName(r.status)];
        std::ostringstream score;
        score << points(r.score) << "/" << points(r.spec.points);
        out << "  " << std::setw(7) << std::left << score.str() << " " << std::setw(16) << statusName(r.status) << " " << r.spec.id
            << " [" << r.spec.exercise << "]";
        if (verbose) out << "  (" << std::fixed << std::setprecision(2) << r.seconds << " s)";
        out << '\n';
        if (!r.message.empty() && (r.status != Status::Passed || verbose)) out << indent(r.message, "           ");
        if (verbose && !r.output.empty()) out << indent(r.output, "           | ");
    }
    out << "\nscore " << points(totalScore(results)) << " / " << points(maxScore(results));
    std::string sep = "  (";
    for (const auto& [name, n] : counts) {
        out << sep << n << " " << name;
        sep = ", ";
    }
    out << (counts.empty() ? "" : ")") << "\n";
    out << "mode " << modeName(info.mode) << ", seed " << info.seed << ", " << info.buildType << " build, solver " << info.solverBackend
        << ", " << std::fixed << std::setprecision(1) << info.seconds << " s\n";
}

nlohmann::json gradescopeResults(const std::vector<TestResult>& results, const RunInfo& info)
{
    nlohmann::json tests = nlohmann::json::array();
    int number = 0;
    for (const TestResult& r : results) {
        ++number;
        if (r.status == Status::Skipped) continue;
        std::string output = statusName(r.status);
        if (!r.message.empty()) output += ": " + r.message;
        if (!r.output.empty()) output += "\n\nProgram output:\n" + r.output;
        nlohmann::json tags = r.spec.tags;
        tags.push_back(r.spec.exercise);
        tests.push_back({{"name", r.assignment + ": " + r.spec.name},
                         {"number", std::to_string(number)},
                         {"score", r.score},
                         {"max_score", r.spec.points},
                         {"status", r.status == Status::Passed ? "passed" : "failed"},
                         {"output", output},
                         {"visibility", r.spec.visibility},
                         {"tags", tags},
                         {"extra_data", reproducibility(r)}});
    }
    std::ostringstream banner;
    banner << "Graded in " << modeName(info.mode) << " mode (seed " << info.seed << ", solver " << info.solverBackend << ").";
    return {{"score", totalScore(results)},
            {"execution_time", info.seconds},
            {"output", banner.str()},
            {"stdout_visibility", "hidden"},
            {"tests", tests}};
}

nlohmann::json summary(const std::vector<TestResult>& results, const RunInfo& info)
{
    nlohmann::json tests = nlohmann::json::array();
    std::map<std::string, int> counts;
    for (const TestResult& r : results) {
        ++counts[statusName(r.status)];
        nlohmann::json t = {{"assignment", r.assignment}, {"id", r.spec.id}, {"name", r.spec.name}, {"exercise", r.spec.exercise},
                            {"check", r.spec.check}, {"status", statusName(r.status)}, {"score", r.score},
                            {"max_score", r.spec.points}, {"message", r.message}, {"seconds", r.seconds}, {"runner", r.runner}};
        t.update(reproducibility(r));
        if (!r.measurements.is_null()) t["measurements"] = r.measurements;
        tests.push_back(t);
    }
    const double max = maxScore(results);
    return {{"score", totalScore(results)},
            {"max_score", max},
            {"all_passed", counts.size() == 1 && counts.count("passed") == 1},
            {"counts", counts},
            {"environment",
             {{"mode", modeName(info.mode)}, {"seed", info.seed}, {"build_type", info.buildType},
              {"solver_backend", info.solverBackend}, {"sandbox", info.sandbox}}},
            {"seconds", info.seconds},
            {"tests", tests}};
}

void writeJsonAtomically(const std::string& path, const nlohmann::json& j)
{
    const std::string temporary = path + ".tmp-" + std::to_string(getpid());
    {
        std::ofstream out(temporary);
        out << j.dump(2) << '\n';
        out.close();
        if (!out) throw std::runtime_error("cannot write " + temporary);
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot move results into " + path);
}

}  // namespace dec::grader
