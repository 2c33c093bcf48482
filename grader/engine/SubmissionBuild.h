#pragma once
// Building one submission's runners out of tree with the grader kit. The submission's unit files
// are copied into a build folder, compiled one by one and linked against the framework, the
// task objects and — for the units it does not hold — the stubs or the reference objects. The
// compiler and the linker run in the sandbox (as nobody when root, Landlock where available):
// they read the system, the framework's headers and the build folder, and nothing else, so a
// submission cannot #include or .incbin the solutions.

#include "GraderKit.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace dec::grader {

// A unit file found in a submission.
struct SubmittedFile {
    std::string path;      // absolute
    std::string relative;  // inside the submission, for messages
};

// The unit files `submission` holds, by unit id: <chapter>/<file>.cpp anywhere in it, or else
// <file>.cpp anywhere (unit file names are unique). Symbolic links, hidden folders and files
// identical to the stub are ignored; `notes` says what was found, ignored or ambiguous.
std::map<std::string, SubmittedFile> findUnitFiles(const std::string& submission, const GraderKit& kit, const std::string& stubDir,
                                                   std::vector<std::string>& notes);

struct BuildRequest {
    std::string buildDir;              // an existing, empty folder
    std::set<std::string> unitsUnderTest;  // units whose tests will run
    bool cumulative = false;           // link grade-runner-student (the submission's units + stubs)
    double compileSeconds = 120.0;     // per compiler or linker call
    int jobs = 1;                      // compiler calls at once
};

struct SubmissionBuild {
    std::string binDir;  // the runners built for this submission (next to nothing when it holds nothing)
    std::map<std::string, SubmittedFile> files;    // the unit files it holds, by unit id
    std::map<std::string, std::string> failures;   // unit id -> compiler or linker errors, trimmed
    std::string studentRunnerFailure;              // cumulative: why grade-runner-student did not link
    std::vector<std::string> notes;
};

// Never throws for anything the submission contains; a unit that does not compile is a failure.
SubmissionBuild buildSubmission(const std::string& submission, const GraderKit& kit, const BuildRequest& request);

// The first errors of a compiler's or linker's output: diagnostics only, paths shortened by
// removing `prefix`, at most `maxLines` lines.
std::string firstErrors(const std::string& output, const std::string& prefix, std::size_t maxLines = 20);

// Removes a folder and everything in it (no symbolic link is followed).
void removeTree(const std::string& path);

}  // namespace dec::grader
