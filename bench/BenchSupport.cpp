#include "BenchSupport.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <time.h>

namespace dec::bench {

Options parseOptions(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string key = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument(key + " needs a value");
            return argv[++i];
        };
        auto count = [&]() {
            const std::string text = value();
            std::size_t used = 0;
            int n = -1;
            try {
                n = std::stoi(text, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != text.size() || n < 0) throw std::invalid_argument(key + " needs a whole number, not '" + text + "'");
            return n;
        };
        if (key == "--sizes") {
            o.sizes.clear();
            std::stringstream list(value());
            for (std::string s; std::getline(list, s, ',');) o.sizes.push_back(s);
        } else if (key == "--reps") {
            o.reps = count();
        } else if (key == "--warmup") {
            o.warmup = count();
        } else if (key == "--malloc") {
            o.malloc = value();
        } else if (key == "--quick") {
            o.sizes = {"10k"};
        } else {
            throw std::invalid_argument("unknown option " + key +
                                        " (expected --sizes LIST, --reps N, --warmup N, --malloc LABEL, --quick)");
        }
    }
    for (const std::string& s : o.sizes) icosphereFrequency(s);  // validates the labels
    return o;
}

int runBenchmark(int argc, char** argv, int (*body)(const Options&))
{
    const std::string program = std::filesystem::path(argc > 0 ? argv[0] : "bench").filename().string();
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::cout << "usage: " << program << " [--sizes 10k,100k,1M] [--reps N] [--warmup N] [--malloc LABEL] [--quick]\n"
                      << "Prints one JSON object per line (results and targets); scripts/bench runs it (bench/README.md).\n";
            return 0;
        }
    }
    Options options;
    try {
        options = parseOptions(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << program << ": " << e.what() << '\n';
        return 2;
    }
    try {
        return body(options);
    } catch (const std::exception& e) {
        std::cerr << program << ": " << e.what() << '\n';
        return 1;
    }
}

int icosphereFrequency(const std::string& size)
{
    if (size == "10k") return 22;
    if (size == "100k") return 71;
    if (size == "1M") return 224;
    throw std::invalid_argument("unknown size " + size + " (expected 10k, 100k or 1M)");
}

int diskRings(const std::string& size)
{
    if (size == "10k") return 41;    // 10086 faces
    if (size == "100k") return 129;  // 99846 faces
    if (size == "1M") return 409;    // 1003686 faces
    throw std::invalid_argument("unknown size " + size + " (expected 10k, 100k or 1M)");
}

std::vector<std::array<int, 3>> triangleList(const Mesh& mesh)
{
    std::vector<std::array<int, 3>> triangles;
    triangles.reserve(static_cast<std::size_t>(mesh.nFaces()));
    for (Face f : mesh.faces()) {
        const HalfEdge h = f.halfedge();
        triangles.push_back({h.vertex().index(), h.next().vertex().index(), h.next().next().vertex().index()});
    }
    return triangles;
}

int repetitionsFor(const Options& options, double expectedMs)
{
    if (options.reps > 0) return options.reps;
    if (expectedMs < 20) return 21;
    if (expectedMs < 200) return 11;
    if (expectedMs < 2000) return 5;
    if (expectedMs < 20000) return 3;
    return 1;  // steps of half a minute and more: one run, or the full benchmark takes far too long
}

namespace {

double wallNow()
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double cpuNow()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> x)
{
    std::sort(x.begin(), x.end());
    const std::size_t n = x.size();
    return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

double statusField(const char* field)
{
    std::ifstream status("/proc/self/status");
    const std::string key = std::string(field) + ":";
    for (std::string line; std::getline(status, line);) {
        if (line.compare(0, key.size(), key) == 0) return std::stod(line.substr(key.size())) / 1024.0;  // kB → MiB
    }
    return -1.0;
}

}  // namespace

double peakRssMb() { return statusField("VmHWM"); }
double currentRssMb() { return statusField("VmRSS"); }

bool resetPeakRss()
{
    std::ofstream clear("/proc/self/clear_refs");
    if (!clear) return false;
    clear << "5";
    clear.flush();
    return static_cast<bool>(clear);
}

Timing measure(const std::function<void()>& step, int warmup, int reps, const std::function<void()>& prepare)
{
    for (int i = 0; i < warmup; ++i) {
        if (prepare) prepare();
        step();
    }
    const bool peakKnown = resetPeakRss();
    const double before = currentRssMb();
    std::vector<double> cpu, wall;
    for (int i = 0; i < reps; ++i) {
        if (prepare) prepare();
        const double wallStart = wallNow(), cpuStart = cpuNow();
        step();
        cpu.push_back(cpuNow() - cpuStart);
        wall.push_back(wallNow() - wallStart);
    }
    Timing t;
    t.reps = reps;
    if (peakKnown) t.peakRssMb = std::max(0.0, peakRssMb() - before);
    t.medianMs = median(cpu);
    t.minMs = *std::min_element(cpu.begin(), cpu.end());
    t.maxMs = *std::max_element(cpu.begin(), cpu.end());
    t.wallMedianMs = median(wall);
    return t;
}

std::vector<Timing> measureInterleaved(const std::vector<std::function<void()>>& steps, int warmup, int reps,
                                       const std::function<void()>& prepare)
{
    for (int round = 0; round < warmup; ++round)
        for (const auto& step : steps) measure(step, 0, 1, prepare);
    std::vector<std::vector<Timing>> runs(steps.size());
    for (int round = 0; round < reps; ++round)
        for (std::size_t k = 0; k < steps.size(); ++k) {
            const std::size_t s = (k + static_cast<std::size_t>(round)) % steps.size();
            runs[s].push_back(measure(steps[s], 0, 1, prepare));
        }
    std::vector<Timing> result;
    for (const auto& r : runs) result.push_back(summarize(r));
    return result;
}

Timing summarize(const std::vector<Timing>& runs)
{
    std::vector<double> cpu, wall;
    for (const Timing& r : runs) {
        cpu.push_back(r.medianMs);
        wall.push_back(r.wallMedianMs);
    }
    Timing t;
    t.reps = static_cast<int>(runs.size());
    if (runs.empty()) return t;
    t.medianMs = median(cpu);
    t.minMs = *std::min_element(cpu.begin(), cpu.end());
    t.maxMs = *std::max_element(cpu.begin(), cpu.end());
    t.wallMedianMs = median(wall);
    return t;
}

void Report::result(const std::string& step, long faces, const Timing& t, nlohmann::json extra)
{
    nlohmann::json j = {{"kind", "result"}, {"step", step},      {"faces", faces},       {"median_ms", t.medianMs},
                        {"min_ms", t.minMs}, {"max_ms", t.maxMs}, {"wall_median_ms", t.wallMedianMs}, {"reps", t.reps},       {"malloc", options_.malloc}};
    if (t.peakRssMb >= 0) j["peak_rss_mb"] = t.peakRssMb;
    if (extra.is_object())
        for (auto& [k, v] : extra.items()) j[k] = v;
    std::cout << j.dump() << std::endl;
    std::fprintf(stderr, "  %-34s %9ld faces %11.3f ms (median of %d)\n", step.c_str(), faces, t.medianMs, t.reps);
}

void Report::target(const std::string& name, double value, double limit, const std::string& what)
{
    const nlohmann::json j = {{"kind", "target"}, {"name", name}, {"value", value},           {"limit", limit},
                              {"met", value <= limit}, {"what", what}, {"malloc", options_.malloc}};
    std::cout << j.dump() << std::endl;
    std::fprintf(stderr, "  target %-40s %10.4g <= %-8.4g %s\n", name.c_str(), value, limit, value <= limit ? "met" : "MISSED");
}

void Report::note(const std::string& name, double value, const std::string& unit, long faces)
{
    nlohmann::json j = {{"kind", "note"}, {"name", name}, {"value", value}, {"unit", unit}, {"malloc", options_.malloc}};
    if (faces > 0) j["faces"] = faces;
    std::cout << j.dump() << std::endl;
    std::fprintf(stderr, "  %-40s %12.4g %s\n", name.c_str(), value, unit.c_str());
}

void Report::info(const std::string& name, const std::string& text)
{
    const nlohmann::json j = {{"kind", "note"}, {"name", name}, {"text", text}, {"malloc", options_.malloc}};
    std::cout << j.dump() << std::endl;
    std::fprintf(stderr, "  %s: %s\n", name.c_str(), text.c_str());
}

volatile double keptValue = 0.0;

void keep(double value) { keptValue = value; }

}  // namespace dec::bench
