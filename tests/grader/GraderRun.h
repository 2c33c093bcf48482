#pragma once
// Running the real `grade` programs from tests and reading their machine-readable summary.

#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace dec::test {

struct GradeRun {
    int exitStatus = -1;
    bool signalled = false;
    std::string output;  // stdout and stderr
    nlohmann::json summary;
    nlohmann::json gradescope;
};

inline std::string binary(const std::string& name) { return std::string(DEC_BINARY_DIR) + "/bin/" + name; }

inline std::string temporaryPath(const std::string& stem)
{
    static int counter = 0;
    return "/tmp/dec-test-" + std::to_string(getpid()) + "-" + std::to_string(++counter) + "-" + stem;
}

// Runs `program args` with --summary and --json added; parses both files.
inline GradeRun runGrade(const std::string& program, const std::string& args)
{
    const std::string summary = temporaryPath("summary.json"), gradescope = temporaryPath("results.json"),
                      output = temporaryPath("output.txt");
    const std::string command = program + " " + args + " --summary " + summary + " --json " + gradescope + " > " + output + " 2>&1";
    const int status = std::system(command.c_str());
    GradeRun run;
    run.signalled = WIFSIGNALED(status);
    run.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream o(output);
    std::stringstream text;
    text << o.rdbuf();
    run.output = text.str();
    std::ifstream s(summary), g(gradescope);
    if (s) run.summary = nlohmann::json::parse(s, nullptr, false);
    if (g) run.gradescope = nlohmann::json::parse(g, nullptr, false);
    std::remove(summary.c_str());
    std::remove(gradescope.c_str());
    std::remove(output.c_str());
    return run;
}

// A copy of a spec template with SOURCE and BINARY replaced by the tree's paths.
inline std::string instantiateSpec(const std::string& templatePath)
{
    std::ifstream in(templatePath);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"SOURCE", DEC_SOURCE_DIR}, {"BINARY", DEC_BINARY_DIR}})
        for (std::size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) s.replace(at, key.size(), value);
    const std::string path = temporaryPath("spec.json");
    std::ofstream(path) << s;
    return path;
}

inline const nlohmann::json* findTest(const nlohmann::json& summary, const std::string& id)
{
    for (const auto& t : summary["tests"])
        if (t["id"] == id) return &t;
    return nullptr;
}

}  // namespace dec::test
