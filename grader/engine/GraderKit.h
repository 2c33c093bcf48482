#pragma once
// The grader kit (<build>/bin/grader-kit.json, written by grader/GraderKit.cmake): how the main
// build compiles an exercise unit and links a runner, so that batch grading can build one
// submission's runners out of tree with exactly the same compiler, flags and objects.

#include <string>
#include <vector>

namespace dec::grader {

struct KitUnit {
    std::string id;               // "ch06_laplacian_coding02_cotan"
    std::string chapter, file;    // "ch06-laplacian", "coding02_cotan" (the unit file is <file>.cpp)
    std::string stubObject;       // assignments/<chapter>/<file>.cpp compiled
    std::string referenceObject;  // solutions/<chapter>/<file>.cpp compiled; "" without solutions
};

struct GraderKit {
    std::string path;
    std::string compiler;
    std::vector<std::string> compileArguments;  // everything but -o and -c
    std::vector<std::string> includeDirs;
    std::string sourceDir;
    std::vector<std::string> linkFlags;
    std::vector<std::string> taskObjects;  // the runner's main and its tasks
    std::vector<std::string> libraries;    // in link order
    std::string prebuiltRunners;           // folder of the main build's runners, "" for none
    bool haveSolutions = false;
    std::vector<KitUnit> units;

    // Reads and checks a kit; throws std::runtime_error naming the file and what is wrong (a
    // missing object file means the main build has not been built).
    static GraderKit load(const std::string& path);

    const KitUnit* unit(const std::string& id) const;
    // Every file a link reads: objects and libraries (for the linker's sandbox).
    std::vector<std::string> linkInputs() const;
};

}  // namespace dec::grader
