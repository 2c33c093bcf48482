#pragma once
// Running the tests of a spec: one sandboxed runner per test and mesh, then the check, in the
// judge's own process, on the data the runners handed back.

#include "Sandbox.h"
#include "Spec.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace dec::grader {

enum class Status { Passed, Failed, NotImplemented, Crashed, TimedOut, OutOfMemory, ExitedEarly, CompileError, SpecError, Skipped, NotRun };
std::string statusName(Status s);  // "passed", "not implemented", "timed out", ...

enum class Mode { Reference, Isolated, Cumulative };
std::string modeName(Mode m);

struct MeshRecord {
    std::string name;
    std::string path;
    std::string hash;  // FNV-1a 64 of the file's bytes, hex
    std::string skipped;  // why the mesh does not qualify, when it does not
    double seconds = 0.0;
    long maxRssKilobytes = 0;
};

struct TestResult {
    std::string assignment;
    TestSpec spec;
    Status status = Status::NotRun;
    double score = 0.0;
    std::string message;  // what happened, with the hint on failure
    std::string output;   // the runners' captured stdout/stderr (truncated)
    double seconds = 0.0;
    std::uint64_t seed = 0;
    std::string runner;  // which runner program
    std::vector<MeshRecord> meshes;
    nlohmann::json measurements;  // the check's CheckOutcome::measurements (null if none)
};

struct JudgeOptions {
    Mode mode = Mode::Isolated;
    std::string binDir;   // where the runner programs are
    std::string submissionBinDir;  // batch grading: runners built for one submission, tried before binDir
    std::string root;     // repository root (meshes, specs)
    std::string workDir;  // scratch space, one folder per runner call
    std::vector<std::string> meshOverride;  // --mesh: run on these instead of the spec's meshes
    std::uint64_t seed = 1;
    bool verbose = false;
    double timeScale = 1.0;  // multiplies every timeout
    bool keepWork = false;   // keep the runners' scratch folders (for debugging)
    std::string runnerOverride;  // one runner for every test (the grader's own tests)
};

class Judge {
public:
    Judge(JudgeOptions options, const MeshCatalog& meshes);

    // Runs one test; never throws for anything a runner does.
    TestResult run(const AssignmentSpec& spec, const TestSpec& test);

    // The id of the exercise unit a test grades (the unit marked TODO(test.exercise)), or "".
    std::string unitOf(const TestSpec& test) const;

    // Set from a signal handler: tests not yet started are reported as "not run".
    static std::atomic<bool>& interrupted();

private:
    std::string runnerFor(const TestSpec& test, std::string& problem) const;

    JudgeOptions options_;
    const MeshCatalog& meshes_;
    std::vector<std::pair<std::string, std::vector<std::string>>> units_;  // runner id -> labels
    int callCounter_ = 0;
};

}  // namespace dec::grader
