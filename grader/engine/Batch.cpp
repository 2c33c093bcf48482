#include "Batch.h"

#include "Sandbox.h"
#include "SubmissionBuild.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

namespace dec::grader {
namespace {

using Clock = std::chrono::steady_clock;

bool makeDirectory(const std::string& path) { return mkdir(path.c_str(), 0711) == 0 || errno == EEXIST; }

bool isFile(const std::string& path)
{
    struct stat s {};
    return stat(path.c_str(), &s) == 0 && S_ISREG(s.st_mode);
}

std::string realPath(const std::string& path)
{
    char* resolved = realpath(path.c_str(), nullptr);
    if (!resolved) return path;
    std::string result = resolved;
    free(resolved);
    return result;
}

// The submission folders: every sub-folder that is not hidden, sorted by name.
std::vector<std::string> submissionNames(const std::string& dir, const std::string& exclude)
{
    std::vector<std::string> names;
    DIR* d = opendir(dir.c_str());
    if (!d) throw std::runtime_error("cannot read the submissions folder " + dir);
    const std::string excluded = realPath(exclude);
    while (const dirent* e = readdir(d)) {
        const std::string name = e->d_name;
        if (name.empty() || name[0] == '.') continue;
        const std::string path = dir + "/" + name;
        struct stat s {};
        if (stat(path.c_str(), &s) != 0 || !S_ISDIR(s.st_mode) || realPath(path) == excluded) continue;
        names.push_back(name);
    }
    closedir(d);
    std::sort(names.begin(), names.end());
    return names;
}

std::string csvField(const std::string& s)
{
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string quoted = "\"";
    for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::string number(double x)
{
    std::ostringstream s;
    s << std::setprecision(10) << x;
    return s.str();
}

// One CSV row from a submission's summary: its total, the maximum, and one score per assignment.
std::string csvRow(const std::string& name, const nlohmann::json& summary, const std::vector<std::string>& assignments)
{
    std::map<std::string, double> perAssignment;
    for (const auto& t : summary.value("tests", nlohmann::json::array()))
        perAssignment[t.value("assignment", "")] += t.value("score", 0.0);
    std::string row = csvField(name) + "," + number(summary.value("score", 0.0)) + "," + number(summary.value("max_score", 0.0));
    for (const std::string& a : assignments) row += "," + number(perAssignment[a]);
    return row;
}

void writeTextAtomically(const std::string& path, const std::string& text)
{
    const std::string temporary = path + ".tmp-" + std::to_string(getpid());
    {
        std::ofstream out(temporary);
        out << text;
        out.close();
        if (!out) throw std::runtime_error("cannot write " + temporary);
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot move " + temporary + " to " + path);
}

// "[######--------------] 12/40  2.1/min  about 13 min left", on stderr; redrawn in place on a terminal.
class Progress {
public:
    Progress(std::size_t total, std::size_t done) : total_(total), done_(done), started_(Clock::now()), tty_(isatty(2) != 0) {}

    void start(std::size_t todo, int jobs)
    {
        std::cerr << "grade: " << total_ << " submissions, " << done_ << " already graded, " << todo << " to grade with " << jobs
                  << (jobs == 1 ? " job" : " jobs") << '\n';
        if (tty_) std::cerr << bar() << std::flush;
    }

    void finished(const std::string& name, double score, double max)
    {
        ++done_;
        ++gradedNow_;
        std::ostringstream line;
        line << name << ": " << number(score) << "/" << number(max);
        if (tty_) std::cerr << "\r\033[K" << line.str() << '\n' << bar() << std::flush;
        else std::cerr << bar() << "  " << line.str() << '\n';
    }

    void end()
    {
        if (tty_) std::cerr << '\n';
    }

private:
    std::string bar() const
    {
        const int width = 20;
        const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
        std::ostringstream s;
        s << "[" << std::string(filled, '#') << std::string(width - filled, '-') << "] " << done_ << "/" << total_;
        const double minutes = std::chrono::duration<double>(Clock::now() - started_).count() / 60.0;
        if (gradedNow_ > 0 && minutes > 0) {
            const double rate = gradedNow_ / minutes;
            const double left = (total_ - done_) / rate;
            s << "  " << std::fixed << std::setprecision(1) << rate << "/min  ";
            if (done_ == total_) s << "done in " << std::setprecision(1) << minutes << " min";
            else if (left < 1.0) s << "under a minute left";
            else s << "about " << static_cast<long>(std::ceil(left)) << " min left";
        }
        return s.str();
    }

    std::size_t total_, done_, gradedNow_ = 0;
    Clock::time_point started_;
    bool tty_;
};

TestResult notBuilt(const SelectedTest& test, const std::string& file, const std::string& why)
{
    TestResult r;
    r.assignment = test.first->assignment;
    r.spec = *test.second;
    r.status = Status::CompileError;
    r.score = 0.0;
    r.message = file + " " + why;
    return r;
}

}  // namespace

SubmissionOutcome gradeSubmission(const std::string& folder, const GraderKit& kit, const std::vector<SelectedTest>& tests,
                                  const JudgeOptions& judge, const MeshCatalog& meshes, double compileSeconds, int compileJobs)
{
    const auto started = Clock::now();
    SubmissionOutcome outcome;
    makeDirectory(judge.workDir);
    std::set<std::string> underTest;
    {
        JudgeOptions probeOptions = judge;
        probeOptions.workDir = judge.workDir + "/run";
        const Judge probe(probeOptions, meshes);
        for (const SelectedTest& t : tests)
            if (const std::string unit = probe.unitOf(*t.second); !unit.empty()) underTest.insert(unit);
    }
    BuildRequest request;
    request.buildDir = judge.workDir + "/build";
    request.unitsUnderTest = underTest;
    request.cumulative = judge.mode == Mode::Cumulative;
    request.compileSeconds = compileSeconds;
    request.jobs = compileJobs;
    makeDirectory(request.buildDir);
    const SubmissionBuild build = buildSubmission(folder, kit, request);

    std::string graded;
    for (const auto& [id, file] : build.files) graded += (graded.empty() ? "" : ", ") + file.relative;
    outcome.notes.push_back(graded.empty() ? "No exercise file was found in the submission: everything is graded as the untouched stubs."
                                           : "Graded files: " + graded + ". Exercise files not submitted count as the untouched stubs.");
    outcome.notes.insert(outcome.notes.end(), build.notes.begin(), build.notes.end());

    JudgeOptions options = judge;
    options.submissionBinDir = build.binDir;
    options.workDir = judge.workDir + "/run";
    Judge run(options, meshes);
    for (const SelectedTest& t : tests) {
        const std::string unit = run.unitOf(*t.second);
        const auto failed = build.failures.find(unit);
        if (failed != build.failures.end()) {
            outcome.results.push_back(notBuilt(t, build.files.at(unit).relative, failed->second));
        } else if (request.cumulative && !build.studentRunnerFailure.empty()) {
            outcome.results.push_back(notBuilt(t, "your code", build.studentRunnerFailure));
        } else {
            outcome.results.push_back(run.run(*t.first, *t.second));
            if (outcome.results.back().status == Status::NotRun) outcome.interrupted = true;
        }
    }
    if (Judge::interrupted()) outcome.interrupted = true;
    if (!judge.keepWork) removeTree(judge.workDir);
    outcome.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    return outcome;
}

nlohmann::json submissionResults(const SubmissionOutcome& outcome, const RunInfo& info)
{
    nlohmann::json results = gradescopeResults(outcome.results, info);
    std::string notes;
    for (const std::string& n : outcome.notes) notes += n + "\n";
    results["output"] = notes + results["output"].get<std::string>();
    results["execution_time"] = outcome.seconds;
    return results;
}

int runBatch(const BatchOptions& options, const GraderKit& kit, const std::vector<SelectedTest>& tests, const MeshCatalog& meshes,
             const RunInfo& info)
{
    makeDirectory(options.jsonDir);
    const std::string csvPath = options.csvPath.empty() ? options.jsonDir + "/grades.csv" : options.csvPath;
    const std::vector<std::string> names = submissionNames(options.submissionsDir, options.jsonDir);
    std::vector<std::string> assignments;
    for (const SelectedTest& t : tests)
        if (std::find(assignments.begin(), assignments.end(), t.first->assignment) == assignments.end())
            assignments.push_back(t.first->assignment);

    std::map<std::string, std::string> rows;  // by submission name
    std::vector<std::string> todo;
    for (const std::string& name : names) {
        const std::string summaryPath = options.jsonDir + "/" + name + ".summary.json";
        if (options.resume && isFile(summaryPath)) {
            std::ifstream in(summaryPath);
            const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
            if (summary.is_object()) {
                rows[name] = csvRow(name, summary, assignments);
                continue;
            }
        }
        todo.push_back(name);
    }
    std::mutex lock;
    auto writeCsv = [&] {
        std::string text = "submission,score,max_score";
        for (const std::string& a : assignments) text += "," + csvField(a);
        text += "\n";
        for (const auto& [name, row] : rows) text += row + "\n";
        writeTextAtomically(csvPath, text);
    };
    writeCsv();

    if (!fileSystemIsolated())
        std::cerr << "grade: warning: this kernel has no Landlock, so the compiler and the runners are not kept from reading files; "
                     "make solutions/ readable by its owner only (chmod -R go-rwx solutions) and grade as root\n";
    Progress progress(names.size(), names.size() - todo.size());
    const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
    progress.start(todo.size(), jobs);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stopped{false};
    std::string firstError;
    auto worker = [&] {
        for (std::size_t i; !stopped && (i = next++) < todo.size();) {
            const std::string& name = todo[i];
            JudgeOptions judge = options.judge;
            judge.workDir = options.judge.workDir + "/submission-" + std::to_string(i);
            const SubmissionOutcome outcome =
                gradeSubmission(options.submissionsDir + "/" + name, kit, tests, judge, meshes, options.compileSeconds, 1);
            if (outcome.interrupted) {
                stopped = true;
                break;
            }
            RunInfo submissionInfo = info;
            submissionInfo.seconds = outcome.seconds;
            nlohmann::json s = summary(outcome.results, submissionInfo);
            s["submission"] = name;
            s["notes"] = outcome.notes;
            std::lock_guard<std::mutex> guard(lock);
            try {
                writeJsonAtomically(options.jsonDir + "/" + name + ".json", submissionResults(outcome, submissionInfo));
                writeJsonAtomically(options.jsonDir + "/" + name + ".summary.json", s);  // last: marks the submission done
                rows[name] = csvRow(name, s, assignments);
                writeCsv();
            } catch (const std::exception& e) {
                if (firstError.empty()) firstError = e.what();
                stopped = true;
            }
            progress.finished(name, s["score"].get<double>(), s["max_score"].get<double>());
        }
    };
    std::vector<std::thread> workers;
    for (int j = 0; j < jobs; ++j) workers.emplace_back(worker);
    for (std::thread& t : workers) t.join();
    progress.end();
    if (!firstError.empty()) throw std::runtime_error(firstError);
    std::cerr << "grade: " << rows.size() << " of " << names.size() << " submissions graded; " << csvPath << ", results in "
              << options.jsonDir << '\n';
    if (rows.size() < names.size()) {
        std::cerr << "grade: interrupted; run the same command with --resume to grade the rest\n";
        return 1;
    }
    return 0;
}

}  // namespace dec::grader
