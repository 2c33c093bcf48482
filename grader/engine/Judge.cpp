#include "Judge.h"

#include <grader/Check.h>

#include <dec/MeshIO.h>

#include <ftw.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace dec::grader {
namespace {

std::string readFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 1469598103934665603ull)
{
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    return h;
}

std::string hex(std::uint64_t x)
{
    std::ostringstream s;
    s << std::hex << std::setw(16) << std::setfill('0') << x;
    return s.str();
}

// Text a runner produced, made safe to show: printable ASCII and newlines, bounded length.
std::string sanitize(const std::string& text, std::size_t cap = 400)
{
    std::string out;
    for (char c : text.substr(0, cap)) out += (c == '\n' || (c >= 32 && c < 127)) ? c : '?';
    if (text.size() > cap) out += "...";
    return out;
}

std::string shortNumber(double x)
{
    std::ostringstream s;
    s << x;
    return s.str();
}

std::string signalDescription(int sig)
{
    switch (sig) {
    case SIGSEGV: return "segmentation fault (an invalid memory access, e.g. an index out of range, or a stack overflow from endless recursion)";
    case SIGBUS: return "bus error (an invalid memory access)";
    case SIGABRT: return "aborted (an assertion failed, or an exception escaped where none may)";
    case SIGFPE: return "arithmetic exception (e.g. an integer division by zero)";
    case SIGILL: return "illegal instruction";
    case SIGXFSZ: return "wrote a file larger than allowed";
    case SIGKILL: return "killed";
    default: return "killed by signal " + std::to_string(sig);
    }
}

void removeTree(const std::string& path)
{
    nftw(path.c_str(), [](const char* p, const struct stat*, int, FTW*) { return remove(p); }, 16, FTW_DEPTH | FTW_PHYS);
}

bool makeDirectory(const std::string& path)
{
    return mkdir(path.c_str(), 0711) == 0 || errno == EEXIST;
}

// The first non-finite value in the runner's numeric data, described, or "".
std::string firstNonFinite(const RunnerData& data)
{
    for (const std::string& name : data.names()) {
        auto report = [&](Eigen::Index i, Eigen::Index j) {
            return "the result '" + name + "' contains NaN or infinity (at row " + std::to_string(i) + ", column " +
                   std::to_string(j) + ")";
        };
        try {
            const auto& m = data.dense(name);
            for (Eigen::Index j = 0; j < m.cols(); ++j)
                for (Eigen::Index i = 0; i < m.rows(); ++i)
                    if (!std::isfinite(m(i, j))) return report(i, j);
            continue;
        } catch (const RunnerDataError&) {}
        try {
            const auto& m = data.denseComplex(name);
            for (Eigen::Index j = 0; j < m.cols(); ++j)
                for (Eigen::Index i = 0; i < m.rows(); ++i)
                    if (!std::isfinite(m(i, j).real()) || !std::isfinite(m(i, j).imag())) return report(i, j);
            continue;
        } catch (const RunnerDataError&) {}
        try {
            const auto& m = data.sparse(name);
            for (int k = 0; k < m.outerSize(); ++k)
                for (SparseMatrix<double>::InnerIterator it(m, k); it; ++it)
                    if (!std::isfinite(it.value())) return report(it.row(), it.col());
            continue;
        } catch (const RunnerDataError&) {}
        try {
            const auto& m = data.sparseComplex(name);
            for (int k = 0; k < m.outerSize(); ++k)
                for (SparseMatrix<Complex>::InnerIterator it(m, k); it; ++it)
                    if (!std::isfinite(it.value().real()) || !std::isfinite(it.value().imag())) return report(it.row(), it.col());
        } catch (const RunnerDataError&) {}
    }
    return {};
}

}  // namespace

std::string statusName(Status s)
{
    switch (s) {
    case Status::Passed: return "passed";
    case Status::Failed: return "failed";
    case Status::NotImplemented: return "not implemented";
    case Status::Crashed: return "crashed";
    case Status::TimedOut: return "timed out";
    case Status::OutOfMemory: return "out of memory";
    case Status::ExitedEarly: return "exited early";
    case Status::CompileError: return "compile error";
    case Status::SpecError: return "spec error";
    case Status::Skipped: return "skipped";
    case Status::NotRun: return "not run";
    }
    return "?";
}

std::string modeName(Mode m)
{
    switch (m) {
    case Mode::Reference: return "reference";
    case Mode::Isolated: return "isolated";
    case Mode::Cumulative: return "cumulative";
    }
    return "?";
}

std::atomic<bool>& Judge::interrupted()
{
    static std::atomic<bool> flag{false};
    return flag;
}

Judge::Judge(JudgeOptions options, const MeshCatalog& meshes) : options_(std::move(options)), meshes_(meshes)
{
    // grader/exercise-units.json maps exercise labels to units (scripts/update-exercise-units).
    std::ifstream in(options_.root + "/grader/exercise-units.json");
    const nlohmann::json table = nlohmann::json::parse(in, nullptr, false);
    if (table.is_object() && table.contains("units") && table["units"].is_array())
        for (const auto& u : table["units"]) units_.emplace_back(u.value("id", ""), u.value("labels", std::vector<std::string>{}));
    makeDirectory(options_.workDir);
}

std::string Judge::unitOf(const TestSpec& test) const
{
    for (const auto& [id, labels] : units_)
        for (const std::string& label : labels)
            if (label == test.exercise) return id;
    return {};
}

std::string Judge::runnerFor(const TestSpec& test, std::string& problem) const
{
    if (!options_.runnerOverride.empty()) return options_.runnerOverride;
    auto located = [&](const std::string& name) {
        const std::string own = options_.submissionBinDir + "/" + name;
        if (!options_.submissionBinDir.empty() && access(own.c_str(), X_OK) == 0) return own;
        return options_.binDir + "/" + name;
    };
    if (options_.mode == Mode::Reference) return located("grade-runner-reference");
    if (options_.mode == Mode::Cumulative) return located("grade-runner-student");
    const std::string unit = unitOf(test);
    if (!unit.empty()) return located("grade-runner-isolated-" + unit);
    problem = "no exercise unit is marked TODO(" + test.exercise + "); check the test's \"exercise\" field";
    return {};
}

TestResult Judge::run(const AssignmentSpec& spec, const TestSpec& test)
{
    TestResult result;
    result.assignment = spec.assignment;
    result.spec = test;
    result.seed = fnv1a(test.id, fnv1a(spec.assignment, options_.seed));
    const auto started = std::chrono::steady_clock::now();
    auto finish = [&](Status status, std::string message) -> TestResult {
        result.status = status;
        result.message = std::move(message);
        if (status != Status::Passed && status != Status::Skipped && !test.hint.empty() && status != Status::NotImplemented)
            result.message += (result.message.empty() ? "" : "\n") + std::string("Hint: ") + test.hint;
        result.score = status == Status::Passed ? test.points : 0.0;
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return result;
    };
    if (interrupted()) return finish(Status::NotRun, "interrupted before this test started");

    const CheckKind* kind = findCheck(test.check);
    if (!kind) return finish(Status::SpecError, "unknown check " + test.check);
    std::string problem;
    result.runner = runnerFor(test, problem);
    if (result.runner.empty()) return finish(Status::SpecError, problem);
    if (access(result.runner.c_str(), X_OK) != 0)
        return finish(Status::SpecError, "the runner " + result.runner + " is missing; rebuild the project");

    // Meshes: the spec's, or --mesh; each must load and meet the check's requirement.
    const std::vector<std::string>& entries = options_.meshOverride.empty() ? test.meshes : options_.meshOverride;
    std::vector<Mesh> loaded;
    loaded.reserve(entries.size());
    std::vector<std::string> skipped;
    for (const std::string& entry : entries) {
        MeshRecord record;
        record.name = entry;
        record.path = meshes_.resolve(entry);
        if (record.path.empty()) return finish(Status::SpecError, "mesh " + entry + " not found");
        const std::string bytes = readFile(record.path);
        record.hash = hex(fnv1a(bytes));
        Mesh mesh;
        try {
            mesh = loadMesh(record.path);
        } catch (const std::exception& e) {
            return finish(Status::SpecError, std::string("cannot use mesh: ") + e.what());
        }
        record.skipped = unmetRequirement(mesh, kind->requirement);
        if (!record.skipped.empty()) skipped.push_back(entry + " " + record.skipped);
        else loaded.push_back(std::move(mesh));
        result.meshes.push_back(record);
    }
    if (loaded.empty()) {
        std::string why = "does not apply to the given meshes:";
        for (const std::string& s : skipped) why += " " + s + ";";
        return finish(Status::Skipped, why);
    }

    const nlohmann::json taskParams = kind->taskParams ? kind->taskParams(test.params) : test.params;
    std::vector<MeshRun> runs;
    std::size_t meshIndex = 0;
    for (MeshRecord& record : result.meshes) {
        if (!record.skipped.empty()) continue;
        const Mesh& mesh = loaded[meshIndex++];
        if (interrupted()) return finish(Status::NotRun, "interrupted");
        const std::string scratch = options_.workDir + "/run-" + std::to_string(getpid()) + "-" + std::to_string(++callCounter_);
        if (!makeDirectory(scratch)) return finish(Status::SpecError, "cannot create " + scratch);
        struct ScratchCleanup {
            std::string path;
            bool keep;
            ~ScratchCleanup() { if (!keep) removeTree(path); }
        } cleanup{scratch, options_.keepWork};
        chmod(scratch.c_str(), 0755);
        {
            std::ofstream(scratch + "/mesh.obj", std::ios::binary) << readFile(record.path);
            std::ofstream(scratch + "/params.json") << taskParams.dump();
        }
        SandboxLimits limits;
        limits.wallSeconds = test.timeoutSeconds * options_.timeScale;
        limits.cpuSeconds = limits.wallSeconds;
        limits.memoryMegabytes = test.memoryMegabytes;
        const std::string task = kind->task.empty() ? test.params.value("task", std::string()) : kind->task;
        const SandboxResult r = runSandboxed({result.runner, "--task", task, "--mesh", "mesh.obj", "--params", "params.json",
                                              "--seed", std::to_string(result.seed), "--out", scratch},
                                             scratch, limits);
        record.seconds = r.wallSeconds;
        record.maxRssKilobytes = r.maxRssKilobytes;
        std::string captured;
        if (!r.capturedStdout.empty()) captured += "[" + record.name + " stdout]\n" + sanitize(r.capturedStdout, 4000) + "\n";
        if (!r.capturedStderr.empty()) captured += "[" + record.name + " stderr]\n" + sanitize(r.capturedStderr, 4000) + "\n";
        result.output += captured;

        const std::string statusText = readFile(scratch + "/status.json");
        const nlohmann::json status = nlohmann::json::parse(statusText, nullptr, false);
        const std::string runnerMessage =
            status.is_object() && status.contains("message") && status["message"].is_string() ? sanitize(status["message"].get<std::string>()) : "";
        const std::string on = " on " + record.name;
        switch (r.ending) {
        case SandboxResult::Ending::StartFailed:
            return finish(Status::SpecError, "could not start the runner: " + r.startError);
        case SandboxResult::Ending::WallTimeout:
            return finish(Status::TimedOut, "did not finish within " + shortNumber(limits.wallSeconds) + " s" + on +
                                                " (an endless loop, or far too slow)");
        case SandboxResult::Ending::Signalled:
            if (r.code == SIGXCPU || (r.code == SIGKILL && r.cpuSeconds >= limits.cpuSeconds))
                return finish(Status::TimedOut, "used more than " + shortNumber(limits.cpuSeconds) + " s of CPU time" + on);
            return finish(Status::Crashed, "crashed" + on + ": " + signalDescription(r.code));
        case SandboxResult::Ending::Exited: break;
        }
        if (r.code == 3) return finish(Status::NotImplemented, "not implemented: " + (runnerMessage.empty() ? test.exercise : runnerMessage));
        if (r.code == 4) return finish(Status::OutOfMemory, "ran out of memory" + on + " (limit " + std::to_string(limits.memoryMegabytes) + " MB)");
        if (r.code == 5 || r.code == 6) return finish(Status::Crashed, "threw an exception" + on + ": " + runnerMessage);
        if (r.code == 7 || r.code == 8) return finish(Status::SpecError, "runner refused the test: " + runnerMessage);
        if (r.code != 0) return finish(Status::ExitedEarly, "exited with status " + std::to_string(r.code) + on + " before finishing");
        MeshRun run{record.name, &mesh, {}};
        try {
            run.data = RunnerData::read(scratch + "/result.bin");
        } catch (const RunnerDataError&) {
            return finish(Status::ExitedEarly, "stopped" + on + " without handing back results (exit() called before the task finished?)");
        }
        const std::string nonFinite = firstNonFinite(run.data);
        if (!nonFinite.empty()) return finish(Status::Failed, nonFinite + on);
        runs.push_back(std::move(run));
    }

    const CheckInput input{test.params, test.tolerance, result.seed};
    try {
        if (kind->perMesh) {
            std::string summary;
            for (const MeshRun& run : runs) {
                const CheckOutcome o = kind->perMesh(input, run);
                if (!o.passed) return finish(Status::Failed, run.name + ": " + o.message);
                if (!o.message.empty()) summary += (summary.empty() ? "" : "; ") + run.name + ": " + o.message;
            }
            return finish(Status::Passed, summary);
        }
        const CheckOutcome o = kind->allMeshes(input, runs);
        result.measurements = o.measurements;
        return finish(o.passed ? Status::Passed : Status::Failed, o.message);
    } catch (const RunnerDataError& e) {
        return finish(Status::Failed, std::string("the results are incomplete: ") + e.what());
    } catch (const std::exception& e) {
        return finish(Status::Failed, std::string("the results could not be checked: ") + e.what());
    }
}

}  // namespace dec::grader
