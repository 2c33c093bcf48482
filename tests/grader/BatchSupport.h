#pragma once
// Shared by the batch, release and Gradescope tests: running shell commands, making folders and
// files, and finding exercise units by their label in grader/exercise-units.json.

#include "grader/GraderRun.h"

#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace dec::test {

struct CommandRun {
    int exitStatus = -1;
    std::string output;  // stdout and stderr together
};

// Runs `command` with /bin/sh, stdout and stderr captured.
inline CommandRun runCommand(const std::string& command)
{
    const std::string output = temporaryPath("command-output.txt");
    const int status = std::system(("(" + command + ") > " + output + " 2>&1").c_str());
    CommandRun run;
    run.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(output);
    std::stringstream text;
    text << in.rdbuf();
    run.output = text.str();
    std::remove(output.c_str());
    return run;
}

inline std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

inline void writeText(const std::string& path, const std::string& text)
{
    std::system(("mkdir -p '" + path.substr(0, path.rfind('/')) + "'").c_str());
    std::ofstream(path, std::ios::binary) << text;
}

inline bool exists(const std::string& path)
{
    struct stat s {};
    return stat(path.c_str(), &s) == 0;
}

inline nlohmann::json readJson(const std::string& path)
{
    std::ifstream in(path);
    return in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
}

// A fresh empty folder under /tmp, removed by the caller with removeFolder.
inline std::string freshFolder(const std::string& stem)
{
    const std::string path = temporaryPath(stem);
    std::system(("rm -rf '" + path + "' && mkdir -p '" + path + "'").c_str());
    return path;
}

inline void removeFolder(const std::string& path) { std::system(("rm -rf '" + path + "'").c_str()); }

// "chapter/file" of the exercise unit whose stub is marked TODO(label), or "" when none is.
// The table the judge maps exercise labels to units with.
inline nlohmann::json exerciseUnits()
{
    const nlohmann::json table = readJson(std::string(DEC_SOURCE_DIR) + "/grader/exercise-units.json");
    return table.is_object() && table.contains("units") ? table["units"] : nlohmann::json::array();
}

inline std::string unitWithLabel(const std::string& label)
{
    const nlohmann::json units = exerciseUnits();
    for (const auto& u : units)
        for (const auto& l : u["labels"])
            if (l == label) return u["unit"].get<std::string>();
    return {};
}

// The id of that unit ("ch06_laplacian_coding02_cotan"), or "".
inline std::string unitIdWithLabel(const std::string& label)
{
    const nlohmann::json units = exerciseUnits();
    for (const auto& u : units)
        for (const auto& l : u["labels"])
            if (l == label) return u["id"].get<std::string>();
    return {};
}

inline std::string fileName(const std::string& unit) { return unit.substr(unit.find('/') + 1) + ".cpp"; }

}  // namespace dec::test
