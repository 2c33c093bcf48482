#pragma once
// What every benchmark program shares: options, the meshes of the three sizes, timing with
// warm-up and repetitions (medians), peak resident memory, and the JSON lines the programs print
// for scripts/bench to collect (bench/README.md describes the protocol).

#include <dec/Mesh.h>

#include <nlohmann/json.hpp>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace dec::bench {

// --sizes 10k,100k,1M   --reps N   --warmup N   --malloc LABEL   --quick (only 10k, fewer reps)
struct Options {
    std::vector<std::string> sizes{"10k", "100k", "1M"};
    int reps = 0;      // 0: the step's own default, which depends on the size
    int warmup = 1;
    std::string malloc = "plain";  // how malloc was configured, copied into every record
};
Options parseOptions(int argc, char** argv);  // throws std::invalid_argument naming what is wrong

// A benchmark program's main: parses the options (--help prints them), runs `body`, and turns
// any exception into one line "<program>: <what>" and exit status 2 (bad options) or 1.
int runBenchmark(int argc, char** argv, int (*body)(const Options&));

// Icosphere frequency and face count of a size label: 10k → 22 (9680 faces), 100k → 71
// (100820), 1M → 224 (1003520). Throws std::invalid_argument on an unknown label.
int icosphereFrequency(const std::string& size);
// Rings of the generated disk / curved patch of about that many faces (F = 6 rings²).
int diskRings(const std::string& size);

// The vertex indices of every real face, in the order of its halfedges from f.halfedge().
std::vector<std::array<int, 3>> triangleList(const Mesh& mesh);

// Repetitions for a step of about `expectedMs` per run: many for fast steps, 3 for slow ones, 1 from 20 s.
int repetitionsFor(const Options& options, double expectedMs);

// Times are the process's CPU time (user + system, page faults included): for these single-threaded
// steps that is the wall time of an idle machine, and it stays meaningful when other programs share
// the cores. The wall-clock median is kept beside it.
struct Timing {
    double medianMs = 0.0;  // CPU time
    double minMs = 0.0;
    double maxMs = 0.0;
    double wallMedianMs = 0.0;
    int reps = 0;
    double peakRssMb = -1.0;  // growth of the peak resident set during the timed runs (−1: unknown)
};

// Runs `prepare` (untimed) and then `step` (timed) warmup + reps times; medians over the reps.
Timing measure(const std::function<void()>& step, int warmup, int reps, const std::function<void()>& prepare = {});

// Runs the steps in turn, one run each per round (`prepare` before every run), warmup + reps
// rounds: a drift in the machine's speed then reaches every step alike, which keeps ratios of
// their medians honest on a shared machine. Each round starts one step further on, so that no
// step always runs in the memory its same predecessor just freed. One Timing per step.
std::vector<Timing> measureInterleaved(const std::vector<std::function<void()>>& steps, int warmup, int reps,
                                       const std::function<void()>& prepare = {});

// One Timing from single-run Timings (medians of their CPU and wall times, min, max).
Timing summarize(const std::vector<Timing>& runs);

// Peak resident set size of this process in MiB, and a reset of that peak to the current size
// (Linux's /proc/self/clear_refs; false when not supported).
double peakRssMb();
double currentRssMb();
bool resetPeakRss();

// Prints one JSON object per line on stdout: results and targets, tagged with the malloc label.
class Report {
public:
    explicit Report(const Options& options) : options_(options) {}
    void result(const std::string& step, long faces, const Timing& t, nlohmann::json extra = {});
    // A target: value ≤ limit is met. `what` says in words what the value is.
    void target(const std::string& name, double value, double limit, const std::string& what);
    void note(const std::string& name, double value, const std::string& unit, long faces = 0);
    void info(const std::string& name, const std::string& text);

private:
    const Options& options_;
};

// Keeps the optimizer from dropping a computation whose result is otherwise unused.
void keep(double value);

}  // namespace dec::bench
