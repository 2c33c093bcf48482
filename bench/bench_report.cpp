// Collects the JSON lines the benchmark programs print (one file per malloc setting) into a
// table of medians and the list of targets, and optionally one JSON file:
//   {"machine": ..., "date": ..., "results": [{"step", "faces", "median_ms", "peak_rss_mb"?, "malloc", ...}],
//    "targets": [{"name", "value", "limit", "met", "what", "malloc"}]   (plain malloc)
//    "targets_hugetlb": [...]                                          (the same with huge pages)}
//
// Usage: bench_report [--json FILE] LABEL=FILE.jsonl ...

#include <nlohmann/json.hpp>

#include <sys/utsname.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

using nlohmann::json;

namespace {

std::string firstLineWith(const char* path, const std::string& key)
{
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);)
        if (line.compare(0, key.size(), key) == 0) {
            const auto colon = line.find(':');
            return colon == std::string::npos ? line : line.substr(line.find_first_not_of(" \t", colon + 1));
        }
    return "unknown";
}

json machine()
{
    utsname u{};
    uname(&u);
    return {{"cpu", firstLineWith("/proc/cpuinfo", "model name")},
            {"cores", sysconf(_SC_NPROCESSORS_ONLN)},
            {"memory", firstLineWith("/proc/meminfo", "MemTotal")},
            {"kernel", std::string(u.sysname) + " " + u.release},
            {"transparent_hugepages", [] {
                 std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
                 std::string s;
                 std::getline(in, s);
                 return s;
             }()}};
}

std::string today()
{
    char buf[64];
    const std::time_t t = std::time(nullptr);
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
    return buf;
}

}  // namespace

int main(int argc, char** argv)
{
    std::string jsonPath;
    std::vector<std::pair<std::string, std::string>> inputs;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--json" && i + 1 < argc) {
            jsonPath = argv[++i];
        } else if (a.find('=') != std::string::npos) {
            inputs.emplace_back(a.substr(0, a.find('=')), a.substr(a.find('=') + 1));
        } else {
            std::cerr << "usage: bench_report [--json FILE] LABEL=FILE.jsonl ...\n";
            return 2;
        }
    }
    json out = {{"date", today()}, {"machine", machine()},
                {"clock", "process CPU time (user + system) of single-threaded steps; for grader.* CPU of the judge and its runners, wall for *_wall and grader.reference_all_chapters"},
                {"results", json::array()}, {"targets", json::array()}, {"targets_hugetlb", json::array()},
                {"notes", json::array()}};
    std::vector<std::string> labels;
    // (step, faces) -> label -> record, in the order the steps first appear
    std::vector<std::pair<std::string, long>> order;
    std::map<std::pair<std::string, long>, std::map<std::string, json>> table;
    std::vector<std::string> targetOrder;
    std::map<std::string, std::map<std::string, json>> targets;
    for (const auto& [label, path] : inputs) {
        labels.push_back(label);
        std::ifstream in(path);
        if (!in) {
            std::cerr << "bench_report: cannot read " << path << '\n';
            return 1;
        }
        for (std::string line; std::getline(in, line);) {
            if (line.empty() || line[0] != '{') continue;
            json j = json::parse(line, nullptr, false);
            if (j.is_discarded()) continue;
            const std::string kind = j.value("kind", "");
            j.erase("kind");
            if (kind == "result") {
                const auto key = std::make_pair(j["step"].get<std::string>(), j["faces"].get<long>());
                if (!table.count(key)) order.push_back(key);
                table[key][label] = j;
                out["results"].push_back(j);
            } else if (kind == "target") {
                const std::string name = j["name"];
                if (!targets.count(name)) targetOrder.push_back(name);
                targets[name][label] = j;
                out[label == "plain" ? "targets" : "targets_" + label].push_back(j);
            } else if (kind == "note") {
                out["notes"].push_back(j);
            }
        }
    }

    std::printf("Benchmarks of the reference solutions, %s\n", out["date"].get<std::string>().c_str());
    std::printf("machine: %s, %ld cores, %s\n", out["machine"]["cpu"].get<std::string>().c_str(),
                out["machine"]["cores"].get<long>(), out["machine"]["memory"].get<std::string>().c_str());
    std::printf("medians in ms of process CPU time (grader.*: CPU of judge + runners, wall where named so); columns: malloc setting\n\n");
    std::printf("%-36s %9s", "step", "faces");
    for (const std::string& l : labels) std::printf(" %12s", l.c_str());
    std::printf("\n");
    for (const auto& key : order) {
        std::printf("%-36s %9ld", key.first.c_str(), key.second);
        for (const std::string& l : labels) {
            const auto it = table[key].find(l);
            if (it == table[key].end()) std::printf(" %12s", "-");
            else std::printf(" %12.3f", it->second["median_ms"].get<double>());
        }
        std::printf("\n");
    }
    std::printf("\n%-52s %8s", "target", "limit");
    for (const std::string& l : labels) std::printf(" %16s", l.c_str());
    std::printf("\n");
    int missed = 0;
    for (const std::string& name : targetOrder) {
        const json& any = targets[name].begin()->second;
        std::printf("%-52s %8.4g", name.c_str(), any["limit"].get<double>());
        for (const std::string& l : labels) {
            const auto it = targets[name].find(l);
            if (it == targets[name].end()) {
                std::printf(" %16s", "-");
                continue;
            }
            const bool met = it->second["met"].get<bool>();
            missed += !met;
            std::printf(" %9.4g %-6s", it->second["value"].get<double>(), met ? "met" : "MISSED");
        }
        std::printf("\n");
    }
    std::printf("\n%d target value(s) missed\n", missed);
    if (!jsonPath.empty()) {
        std::ofstream f(jsonPath);
        if (!f) {
            std::cerr << "bench_report: cannot write " << jsonPath << '\n';
            return 1;
        }
        f << out.dump(1) << '\n';
    }
    return 0;
}
