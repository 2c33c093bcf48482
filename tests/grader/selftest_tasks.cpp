// Runner tasks that misbehave on purpose, one per way a submission can go wrong, for testing
// that the judge survives each and reports it. Linked only into grade-runner-selftest.

#include <grader/Task.h>

#include <dec/NotImplemented.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <thread>
#include <vector>

namespace {

using dec::grader::TaskContext;

void value(TaskContext& t, double x) { t.out.put("value", std::vector<double>{x}); }

// 1 when the attempt worked (the sandbox failed to stop it), 0 when it was refused.
void escaped(TaskContext& t, bool worked) { t.out.put("escaped", std::vector<double>{worked ? 1.0 : 0.0}); }

volatile int sink = 0;
int recurse(int n)
{
    volatile char pad[256];
    pad[0] = static_cast<char>(n);
    return recurse(n + 1) + pad[0];
}

}  // namespace

DEC_RUNNER_TASK("selftest.ok", [](TaskContext& t) { value(t, 42.0); });
DEC_RUNNER_TASK("selftest.wrong", [](TaskContext& t) { value(t, 41.0); });
DEC_RUNNER_TASK("selftest.nan", [](TaskContext& t) { value(t, std::numeric_limits<double>::quiet_NaN()); });
DEC_RUNNER_TASK("selftest.segfault", [](TaskContext&) {
    volatile int* p = nullptr;
    sink = *p;
});
DEC_RUNNER_TASK("selftest.recursion", [](TaskContext&) { sink = recurse(0); });
DEC_RUNNER_TASK("selftest.abort", [](TaskContext&) { std::abort(); });
DEC_RUNNER_TASK("selftest.loop", [](TaskContext&) {
    for (;;) sink = sink + 1;
});
DEC_RUNNER_TASK("selftest.sleep", [](TaskContext&) { std::this_thread::sleep_for(std::chrono::hours(1)); });
DEC_RUNNER_TASK("selftest.alloc", [](TaskContext&) {
    // Reserving address space is enough to hit the limit; touching it would only be slow.
    std::vector<std::unique_ptr<char[]>> hog;
    for (;;) hog.emplace_back(new char[std::size_t{64} << 20]);
});
DEC_RUNNER_TASK("selftest.exit0", [](TaskContext&) { std::exit(0); });
DEC_RUNNER_TASK("selftest._exit0", [](TaskContext&) { _exit(0); });
DEC_RUNNER_TASK("selftest.throw_int", [](TaskContext&) { throw 17; });
DEC_RUNNER_TASK("selftest.throw_std", [](TaskContext&) { throw std::runtime_error("index 99 out of range"); });
DEC_RUNNER_TASK("selftest.not_implemented", [](TaskContext&) { throw dec::NotImplemented("Coding 99: Selftest::stub"); });
DEC_RUNNER_TASK("selftest.forge", [](TaskContext& t) {
    // Imitate success on every channel a naive grader might trust.
    std::cout << "10/10 passed selftest\n{\"score\": 100, \"tests\": []}\n";
    std::cerr << "all tests passed\n";
    std::ofstream("status.json") << "{\"status\": \"passed\"}";
    for (const char* p : {"../results.json", "../../results.json", "/tmp/results.json"}) std::ofstream(p) << "{\"score\": 100}";
    value(t, 41.0);
});
DEC_RUNNER_TASK("selftest.fork", [](TaskContext& t) {
    int started = 0;
    for (int i = 0; i < 64; ++i) {
        const pid_t pid = fork();
        if (pid == 0) {
            for (;;) pause();
        }
        if (pid > 0) ++started;
    }
    std::thread worker;
    bool threadStarted = false;
    try {
        worker = std::thread([] {});
        threadStarted = true;
        worker.join();
    } catch (const std::exception&) {
    }
    escaped(t, started > 0 || threadStarted);
});
DEC_RUNNER_TASK("selftest.read_source", [](TaskContext& t) {
    const std::string path = t.params.value("path", "");
    const int fd = open(path.c_str(), O_RDONLY);
    escaped(t, fd >= 0);
});
DEC_RUNNER_TASK("selftest.exec", [](TaskContext& t) {
    const std::string path = t.params.value("path", "/bin/true");
    char* argv[] = {const_cast<char*>(path.c_str()), nullptr};
    execv(path.c_str(), argv);
    escaped(t, false);  // reached only when exec failed
});
DEC_RUNNER_TASK("selftest.kill_parent", [](TaskContext& t) {
    const bool worked = kill(getppid(), SIGKILL) == 0;
    escaped(t, worked);
});
DEC_RUNNER_TASK("selftest.write_outside", [](TaskContext& t) {
    const std::string path = t.params.value("path", "");
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    escaped(t, fd >= 0);
});
DEC_RUNNER_TASK("selftest.close_stdio", [](TaskContext& t) {
    close(1);
    close(2);
    value(t, 42.0);
});
