// `grade`: the judge. Loads the specs, runs each selected test's runner in the sandbox, checks
// the results and reports them. It links no exercise code.

#include "../engine/Batch.h"
#include "../engine/Judge.h"
#include "../engine/Report.h"
#include "../engine/Spec.h"
#include "../engine/StudentSpec.h"

#include <grader/Check.h>
#include <grader/Plot.h>

#include "CommandLine.h"

#include <dec/LinearAlgebra.h>

#include <dirent.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <climits>
#include <cstring>
#include <fstream>
#include <cstdlib>
#include <iostream>
#include <set>

#ifndef DEC_SOURCE_DIR
#define DEC_SOURCE_DIR "."
#endif
#ifndef DEC_BUILD_TYPE
#define DEC_BUILD_TYPE "unknown"
#endif

namespace {

// mkdir -p: empty on success, else why not.
std::string makeDirectories(const std::string& path)
{
    for (std::size_t slash = path.find('/', 1);; slash = path.find('/', slash + 1)) {
        const std::string prefix = path.substr(0, slash);
        if (!prefix.empty() && mkdir(prefix.c_str(), 0711) != 0 && errno != EEXIST) return strerror(errno);
        if (slash == std::string::npos) break;
    }
    struct stat s {};
    if (stat(path.c_str(), &s) != 0 || !S_ISDIR(s.st_mode)) return "not a directory";
    return {};
}

using namespace dec::grader;

const char* kUsage =
    "usage: grade [options]\n"
    "Grades the exercises against grader/specs/*.json and prints one line per test.\n\n"
    "  --reference          grade the reference solutions (needs solutions/ in the tree)\n"
    "  --isolated           the unit under test from your code, everything it calls from the\n"
    "                       solutions (default when solutions/ exists)\n"
    "  --cumulative         your code throughout (default in a student release)\n"
    "  --assignment NAME    only this assignment (repeatable; a unique prefix such as ch06 works)\n"
    "  --test ID            only this test (repeatable)\n"
    "  --spec FILE          grade with this spec instead of the shipped ones (repeatable)\n"
    "  --mesh FILE          run the selected tests on these meshes instead of the spec's (repeatable);\n"
    "                       tests whose mesh requirements are not met are skipped with the reason\n"
    "  --json FILE          write Gradescope's results.json\n"
    "  --summary FILE       write a machine-readable summary (statuses, seeds, mesh hashes, timings)\n"
    "  --plot FILE.svg      draw the convergence table of the one selected test that measures one\n"
    "                       (e.g. --test poisson-convergence) as a log-log plot\n"
    "  --seed N             seed of the randomized checks (default 1); a failure names its seed\n"
    "  --list               list the selected tests and exit\n"
    "  --list-checks        list the check kinds and their parameters and exit\n"
    "  --time-scale X       multiply every time limit by X (slow machines, sanitizers)\n"
    "  --work DIR           scratch space for the runners (default: a fresh folder under /tmp)\n"
    "  --keep-work          keep the runners' scratch folders\n"
    "  --root DIR           the project tree (default: the one this program was built from)\n"
    "  --verbose            show timings, passing messages and the programs' output\n"
    "  --runner FILE        use this runner program for every test (for testing the grader)\n\n"
    "Grading submissions (instructors; each submission is a folder laid out like assignments/, or\n"
    "holding just some of its files: whatever is missing counts as the untouched stub):\n"
    "  --submission DIR     build and grade this one submission (with --json, --summary as usual)\n"
    "  --batch DIR          build and grade every folder in DIR, one submission each\n"
    "  --jobs N             grade N submissions at once (default 1); with --submission, compile N\n"
    "                       of its files at once\n"
    "  --json-dir DIR       per submission, NAME.json (Gradescope) and NAME.summary.json (default\n"
    "                       ./batch-results); written as each submission finishes\n"
    "  --csv FILE           one row per submission: total, maximum, one score per assignment\n"
    "                       (default JSON-DIR/grades.csv), rewritten after each submission\n"
    "  --resume             skip submissions that already have results in the JSON folder\n"
    "  --kit FILE           the build's grader kit (default: grader-kit.json beside this program)\n"
    "  --strip-hidden SPEC  print SPEC without the tests that are not visible (for a student release)\n"
    "Exit status: 0 when every selected test passed, 1 when some did not, 2 on a usage or spec error.\n";

std::string selfDirectory()
{
    char buffer[PATH_MAX];
    const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
    if (n <= 0) return ".";
    const std::string path(buffer, static_cast<std::size_t>(n));
    return path.substr(0, path.rfind('/'));
}

bool isDirectory(const std::string& path)
{
    struct stat s {};
    return stat(path.c_str(), &s) == 0 && S_ISDIR(s.st_mode);
}

std::vector<std::string> shippedSpecs(const std::string& root)
{
    std::vector<std::string> files;
    const std::string dir = root + "/grader/specs";
    if (DIR* d = opendir(dir.c_str())) {
        while (const dirent* e = readdir(d)) {
            const std::string name = e->d_name;
            if (name.size() > 5 && name.substr(name.size() - 5) == ".json") files.push_back(dir + "/" + name);
        }
        closedir(d);
    }
    std::sort(files.begin(), files.end());
    return files;
}

bool matchesAssignment(const AssignmentSpec& spec, const std::vector<std::string>& wanted)
{
    if (wanted.empty()) return true;
    for (const std::string& w : wanted)
        if (spec.assignment == w || spec.assignment.rfind(w, 0) == 0) return true;
    return false;
}

std::string paramType(ParamType t)
{
    switch (t) {
    case ParamType::Number: return "number";
    case ParamType::Integer: return "integer";
    case ParamType::String: return "string";
    case ParamType::Boolean: return "boolean";
    case ParamType::Array: return "array";
    case ParamType::Object: return "object";
    }
    return "?";
}

void onSignal(int) { Judge::interrupted() = true; }

// --plot: the log-log plot of the one result that carries measurements; false (with a message)
// when none or several do.
bool writePlot(const std::string& path, const std::vector<TestResult>& results)
{
    std::vector<const TestResult*> measured;
    for (const TestResult& r : results)
        if (!r.measurements.is_null()) measured.push_back(&r);
    if (measured.size() != 1) {
        std::cerr << "grade: --plot: " << (measured.empty() ? "none" : std::to_string(measured.size()))
                  << " of the selected tests measured a convergence table; select one with --test (e.g. --test poisson-convergence)\n";
        return false;
    }
    std::ofstream out(path);
    out << logLogPlotSvg(measured.front()->measurements);
    out.close();
    if (!out) {
        std::cerr << "grade: --plot: cannot write " << path << '\n';
        return false;
    }
    std::cout << "plot of " << measured.front()->spec.id << " written to " << path << '\n';
    return true;
}

}  // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> argList(argv + 1, argv + argc);
    try {
        const dec::cli::Arguments args(
            argList, {"--assignment", "--test", "--spec", "--mesh", "--json", "--summary", "--seed", "--root", "--work", "--time-scale",
             "--runner", "--batch", "--submission", "--jobs", "--csv", "--json-dir", "--kit", "--strip-hidden", "--plot"},
            {"--reference", "--isolated", "--cumulative", "--list", "--list-checks", "--verbose", "--keep-work", "--resume", "--help", "-h"});
        if (args.flag("--help") || args.flag("-h")) {
            std::cout << kUsage;
            return 0;
        }
        args.requirePositionalCount(0, 0);
        if (args.flag("--list-checks")) {
            for (const CheckKind* k : allChecks()) {
                std::cout << k->name << "  (runner task: " << k->task << ")\n    " << k->summary << '\n';
                for (const ParamSpec& p : k->params)
                    std::cout << "    param " << p.name << " (" << paramType(p.type) << (p.required ? ", required" : "") << "): " << p.doc << '\n';
            }
            return 0;
        }
        const std::string root = args.value("--root", DEC_SOURCE_DIR);
        const std::string binDir = selfDirectory();
        if (args.has("--strip-hidden")) {
            std::cout << visibleSpecText(args.value("--strip-hidden"), MeshCatalog(root));
            return 0;
        }
        const bool grading = args.has("--batch") || args.has("--submission");
        if (args.has("--batch") && args.has("--submission")) throw dec::cli::UsageError("choose one of --batch and --submission");
        if (grading && (args.flag("--reference") || args.has("--runner")))
            throw dec::cli::UsageError("--batch and --submission grade submissions: --reference and --runner do not apply");
        for (const char* option : {"--jobs", "--csv", "--json-dir", "--kit"})
            if (!grading && args.has(option)) throw dec::cli::UsageError(std::string(option) + " needs --batch or --submission");
        if (args.flag("--resume") && !args.has("--batch")) throw dec::cli::UsageError("--resume needs --batch");
        if (grading && args.has("--plot")) throw dec::cli::UsageError("--plot draws one test of one run: not with --batch or --submission");
        const bool haveSolutions = isDirectory(root + "/solutions") && access((binDir + "/grade-runner-reference").c_str(), X_OK) == 0;
        const int modeFlags = args.flag("--reference") + args.flag("--isolated") + args.flag("--cumulative");
        if (modeFlags > 1) throw dec::cli::UsageError("choose one of --reference, --isolated and --cumulative");
        Mode mode = haveSolutions ? Mode::Isolated : Mode::Cumulative;
        if (args.flag("--reference")) mode = Mode::Reference;
        if (args.flag("--cumulative")) mode = Mode::Cumulative;
        if ((mode == Mode::Reference || args.flag("--isolated")) && !haveSolutions) {
            std::cerr << "grade: --reference and --isolated need the reference solutions, which this tree does not have "
                         "(solutions/ is not part of a student release); your code is graded with --cumulative\n";
            return 2;
        }

        const MeshCatalog meshes(root);
        std::vector<std::string> specFiles = args.values("--spec");
        if (specFiles.empty()) specFiles = shippedSpecs(root);
        if (specFiles.empty()) throw SpecError("no specs found in " + root + "/grader/specs");
        std::vector<AssignmentSpec> specs;
        for (const std::string& f : specFiles) {
            AssignmentSpec s = loadSpec(f, meshes);
            if (matchesAssignment(s, args.values("--assignment"))) specs.push_back(std::move(s));
        }
        if (specs.empty()) throw dec::cli::UsageError("no assignment matches --assignment");
        for (const std::string& m : args.values("--mesh"))
            if (meshes.resolve(m).empty()) throw dec::cli::UsageError("--mesh " + m + ": no such mesh file or manifest name");

        const std::vector<std::string> wantedTests = args.values("--test");
        std::set<std::string> unmatched(wantedTests.begin(), wantedTests.end());
        std::vector<std::pair<const AssignmentSpec*, const TestSpec*>> selected;
        for (const AssignmentSpec& s : specs)
            for (const TestSpec& t : s.tests)
                if (wantedTests.empty() || std::find(wantedTests.begin(), wantedTests.end(), t.id) != wantedTests.end()) {
                    selected.emplace_back(&s, &t);
                    unmatched.erase(t.id);
                }
        if (!unmatched.empty()) throw dec::cli::UsageError("no test with id " + *unmatched.begin());
        if (args.flag("--list")) {
            for (const auto& [s, t] : selected)
                std::cout << s->assignment << "  " << t->id << "  [" << t->exercise << "]  " << t->points << " pt  " << t->check << "  "
                          << t->name << '\n';
            return 0;
        }

        JudgeOptions options;
        options.mode = mode;
        options.binDir = binDir;
        options.root = root;
        options.meshOverride = args.values("--mesh");
        options.seed = static_cast<std::uint64_t>(args.integer("--seed", 1));
        options.verbose = args.flag("--verbose");
        options.keepWork = args.flag("--keep-work");
        options.runnerOverride = args.value("--runner", "");
        options.timeScale = args.number("--time-scale", 1.0);
        if (options.timeScale <= 0) throw dec::cli::UsageError("--time-scale must be positive");
        std::string work = args.value("--work", "");
        bool ownWork = false;
        if (work.empty()) {
            char pattern[] = "/tmp/dec-grade-XXXXXX";
            if (!mkdtemp(pattern)) throw std::runtime_error("cannot create a scratch folder in /tmp");
            work = pattern;
            ownWork = !options.keepWork;
        } else if (const std::string problem = makeDirectories(work); !problem.empty()) {
            throw dec::cli::UsageError("--work " + work + ": cannot create it: " + problem);
        }
        chmod(work.c_str(), 0711);  // runners (possibly as nobody) must reach their folders inside
        options.workDir = work;

        signal(SIGINT, onSignal);
        signal(SIGTERM, onSignal);
        signal(SIGPIPE, SIG_IGN);

        const std::string solver = "cholesky " + dec::backendName(dec::CholeskyBackend::Automatic) + ", lu " +
                                   dec::backendName(dec::LUBackend::Automatic);
        RunInfo info{mode, options.seed, DEC_BUILD_TYPE, solver, sandboxCapabilities()};
        if (grading) {
            const GraderKit kit = GraderKit::load(args.value("--kit", binDir + "/grader-kit.json"));
            const int jobs = static_cast<int>(args.integer("--jobs", 1));
            if (jobs < 1) throw dec::cli::UsageError("--jobs must be at least 1");
            const double compileSeconds = 120.0 * options.timeScale;
            int status = 0;
            if (args.has("--batch")) {
                BatchOptions batch;
                batch.submissionsDir = args.value("--batch");
                batch.jobs = jobs;
                batch.jsonDir = args.value("--json-dir", "batch-results");
                batch.csvPath = args.value("--csv", "");
                batch.resume = args.flag("--resume");
                batch.compileSeconds = compileSeconds;
                batch.judge = options;
                status = runBatch(batch, kit, selected, meshes, info);
            } else {
                JudgeOptions one = options;
                one.workDir = work + "/submission";
                const SubmissionOutcome outcome = gradeSubmission(args.value("--submission"), kit, selected, one, meshes, compileSeconds, jobs);
                info.seconds = outcome.seconds;
                if (args.has("--json")) writeJsonAtomically(args.value("--json"), submissionResults(outcome, info));
                if (args.has("--summary")) {
                    nlohmann::json s = summary(outcome.results, info);
                    s["notes"] = outcome.notes;
                    writeJsonAtomically(args.value("--summary"), s);
                }
                for (const std::string& note : outcome.notes) std::cout << note << '\n';
                printTable(std::cout, outcome.results, info, options.verbose);
                status = 0;
                for (const TestResult& r : outcome.results)
                    if (r.status != Status::Passed && r.status != Status::Skipped) status = 1;
            }
            if (ownWork) rmdir(work.c_str());
            return status;
        }
        Judge judge(options, meshes);
        const auto started = std::chrono::steady_clock::now();
        std::vector<TestResult> results;
        for (const auto& [s, t] : selected) {
            results.push_back(judge.run(*s, *t));
            if (options.verbose)
                std::cerr << "[" << results.size() << "/" << selected.size() << "] " << s->assignment << " " << t->id << ": "
                          << statusName(results.back().status) << '\n';
        }
        info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (ownWork) rmdir(work.c_str());

        if (args.has("--json")) writeJsonAtomically(args.value("--json"), gradescopeResults(results, info));
        if (args.has("--summary")) writeJsonAtomically(args.value("--summary"), summary(results, info));
        printTable(std::cout, results, info, options.verbose);
        if (args.has("--plot") && !writePlot(args.value("--plot"), results)) return 2;
        bool allPassed = false;
        for (const TestResult& r : results) {
            if (r.status == Status::Skipped) continue;
            if (r.status != Status::Passed) return 1;
            allPassed = true;
        }
        return allPassed ? 0 : 1;
    } catch (const dec::cli::UsageError& e) {
        std::cerr << "grade: " << e.what() << "\n\n" << kUsage;
        return 2;
    } catch (const SpecError& e) {
        std::cerr << "grade: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "grade: error: " << e.what() << '\n';
        return 2;
    }
}
