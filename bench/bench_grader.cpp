// The grader: the wall time of `grade --reference` over every chapter, and the sandbox's own
// cost per test, measured with an empty test (the selftest task "ok", which stores one number):
// grading 21 copies of it against grading 1 gives the cost of one more test, from which the time
// of running the same runner directly, without the judge, is subtracted. The three kinds of run
// take turns, and the target is the median of the rounds' differences.
//
// Usage: bench_grader --bin DIR --root DIR [--quick] [--malloc LABEL] [--reps N]
// (--quick leaves out the full `grade --reference` run).

#include "BenchSupport.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <spawn.h>

extern char** environ;

using namespace dec::bench;

namespace {

// Wall and CPU milliseconds of one run; CPU counts the program and every child it waited for
// (the judge's runners), user + system.
struct RunTime {
    double wallMs = 0, cpuMs = 0;
};

// Runs argv with stdout and stderr sent to /dev/null; returns its times, or throws when the
// program cannot start or is killed by a signal. `status` receives its exit status.
RunTime runMs(const std::vector<std::string>& argv, int& status)
{
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    const int error = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) throw std::runtime_error("cannot run " + argv[0] + ": " + std::strerror(error));
    int raw = 0;
    rusage usage{};
    wait4(pid, &raw, 0, &usage);
    RunTime t;
    t.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    t.cpuMs = 1e3 * static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
              1e-3 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    if (WIFSIGNALED(raw)) throw std::runtime_error(argv[0] + " was killed by signal " + std::to_string(WTERMSIG(raw)));
    status = WEXITSTATUS(raw);
    return t;
}

// One run of argv that must exit with `expectedStatus`.
RunTime checkedRunMs(const std::vector<std::string>& argv, int expectedStatus)
{
    int status = 0;
    const RunTime t = runMs(argv, status);
    if (status != expectedStatus)
        throw std::runtime_error(argv[0] + " exited with status " + std::to_string(status) + ", expected " +
                                 std::to_string(expectedStatus));
    return t;
}

RunTime medianOf(std::vector<RunTime> runs)
{
    std::vector<double> wall, cpu;
    for (const RunTime& t : runs) {
        wall.push_back(t.wallMs);
        cpu.push_back(t.cpuMs);
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

// A spec with `copies` empty tests.
std::string writeSpec(const std::string& dir, const std::string& root, int copies)
{
    nlohmann::json tests = nlohmann::json::array();
    for (int i = 0; i < copies; ++i)
        tests.push_back({{"id", "ok-" + std::to_string(i)},
                         {"exercise", "Coding 1"},
                         {"check", "selftest_value"},
                         {"meshes", {root + "/tests/data/octahedron.obj"}},
                         {"params", {{"task", "selftest.ok"}}}});
    const nlohmann::json spec = {{"assignment", "selftest"},
                                 {"title", "empty tests for timing the sandbox"},
                                 {"defaults", {{"timeout_s", 10}, {"points", 1}, {"memory_mb", 512}}},
                                 {"tests", tests}};
    const std::string path = dir + "/empty-" + std::to_string(copies) + ".json";
    std::ofstream(path) << spec.dump(1);
    return path;
}

}  // namespace

int main(int argc, char** argv)
{
    std::string bin, root;
    bool quick = false;
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--bin" && i + 1 < argc) bin = argv[++i];
        else if (a == "--root" && i + 1 < argc) root = argv[++i];
        else if (a == "--quick") quick = true;
        else rest.push_back(argv[i]);
    }
    if (bin.empty() || root.empty()) {
        std::cerr << "usage: bench_grader --bin DIR --root DIR [--quick] [--malloc LABEL] [--reps N]\n";
        return 2;
    }
    try {
        const Options options = parseOptions(static_cast<int>(rest.size()), rest.data());
        Report report(options);
        const int reps = options.reps > 0 ? options.reps : 9;
        char dirTemplate[] = "/tmp/dec-bench-grader-XXXXXX";
        const std::string dir = mkdtemp(dirTemplate);

        // The runner alone, as the judge starts it, without the sandbox; the judge with one empty
        // test and with 21. The three run in turns, so that each round's difference is taken
        // between runs made under the same load; the target is the median over the rounds.
        const std::vector<std::string> runner = {bin + "/grade-runner-selftest", "--task", "selftest.ok", "--mesh",
                                                 root + "/tests/data/octahedron.obj", "--out", dir};
        const std::vector<std::string> judge = {bin + "/grade-selftest", "--runner", bin + "/grade-runner-selftest",
                                                "--root", root, "--spec"};
        auto withSpec = [&](int copies) {
            std::vector<std::string> a = judge;
            a.push_back(writeSpec(dir, root, copies));
            return a;
        };
        const std::vector<std::string> judgeOne = withSpec(1), judgeMany = withSpec(21);
        checkedRunMs(runner, 0);  // warm-up: page cache, dynamic loader
        checkedRunMs(judgeOne, 0);
        std::vector<RunTime> directRuns, perTestRuns, overheads;
        for (int round = 0; round < reps; ++round) {
            std::vector<RunTime> direct;
            for (int i = 0; i < 5; ++i) direct.push_back(checkedRunMs(runner, 0));
            const RunTime roundDirect = medianOf(direct);
            const RunTime one = checkedRunMs(judgeOne, 0), many = checkedRunMs(judgeMany, 0);
            // Wall time on a shared machine is mostly waiting for a core, so the target is on CPU time.
            const RunTime perTest{(many.wallMs - one.wallMs) / 20.0, (many.cpuMs - one.cpuMs) / 20.0};
            directRuns.push_back(roundDirect);
            perTestRuns.push_back(perTest);
            overheads.push_back({perTest.wallMs - roundDirect.wallMs, perTest.cpuMs - roundDirect.cpuMs});
        }
        const RunTime direct = medianOf(directRuns), perTest = medianOf(perTestRuns), overhead = medianOf(overheads);
        auto result = [&](const std::string& step, double ms, const char* clock) {
            std::cout << nlohmann::json({{"kind", "result"}, {"step", step}, {"faces", 8}, {"median_ms", ms},
                                         {"malloc", options.malloc}, {"clock", clock}})
                             .dump()
                      << std::endl;
        };
        result("grader.runner_direct", direct.cpuMs, "cpu");
        result("grader.empty_test", perTest.cpuMs, "cpu");
        result("grader.runner_direct_wall", direct.wallMs, "wall");
        result("grader.empty_test_wall", perTest.wallMs, "wall");
        std::fprintf(stderr, "  runner alone %.2f ms CPU (%.2f wall), one more graded empty test %.2f ms CPU (%.2f wall)\n",
                     direct.cpuMs, direct.wallMs, perTest.cpuMs, perTest.wallMs);
        report.target("grader.sandbox_overhead_per_test_ms", overhead.cpuMs, 5.0,
                      "CPU ms (judge + runner) a graded empty test costs beyond running its runner directly, median of " +
                          std::to_string(reps) + " rounds; wall: " + std::to_string(overhead.wallMs) + " ms");

        if (!quick) {
            int status = 0;
            const double all = runMs({bin + "/grade", "--reference", "--root", root}, status).wallMs;
            std::cout << nlohmann::json({{"kind", "result"}, {"step", "grader.reference_all_chapters"}, {"faces", 0},
                                         {"median_ms", all}, {"reps", 1}, {"exit_status", status},
                                         {"malloc", options.malloc}, {"clock", "wall"}})
                             .dump()
                      << std::endl;
            std::fprintf(stderr, "  grade --reference: %.1f s, exit status %d\n", all / 1000.0, status);
            report.target("grader.reference_all_chapters_s", status == 0 ? all / 1000.0 : 1e9, 60.0,
                          "wall seconds of grade --reference over every chapter (all passed: " +
                              std::string(status == 0 ? "yes" : "NO") + ")");
        }
        std::filesystem::remove_all(dir);
    } catch (const std::exception& e) {
        std::cerr << "bench_grader: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
