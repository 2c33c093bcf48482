// Grades every hostile submission in tests/hostile/variants/ and checks, for each: the score is
// no higher than the untouched stubs' on the same tests; every test fails with the status and a
// message naming what happened (the variant's `// expect:` line); the judge finishes normally
// with exit status 1; its results files are valid and its own; the results folder is untouched;
// and no process of the variant outlives the run.

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <dirent.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kResults = DEC_HOSTILE_RESULTS_DIR;
const std::string kSentinel = "written by test_hostile before the run; must survive it\n";
// Limits are halved: every variant fails anyway, and loops and fork bombs then cost 10 s a test
// (which leaves room for a loaded machine).
const char* kTimeScale = "0.5";

struct Variant {
    std::string name;
    std::string unit;                    // "ch06-laplacian/coding03_area_dualArea"
    std::string status;                  // expected status of every test
    std::vector<std::string> fragments;  // the message of every test contains one of these
    bool needsLandlock = false;          // a file-system trick only Landlock contains
};

std::string trim(const std::string& s)
{
    const auto first = s.find_first_not_of(" \t"), last = s.find_last_not_of(" \t\r");
    return first == std::string::npos ? "" : s.substr(first, last - first + 1);
}

std::vector<std::string> split(const std::string& s, char separator)
{
    std::vector<std::string> parts;
    std::stringstream in(s);
    for (std::string part; std::getline(in, part, separator);) parts.push_back(trim(part));
    return parts;
}

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The variants with their `// replaces:` and `// expect: STATUS | FRAGMENT | ...` lines.
std::vector<Variant> variants()
{
    std::vector<Variant> out;
    for (const auto& entry : fs::directory_iterator(std::string(DEC_SOURCE_DIR) + "/tests/hostile/variants")) {
        if (entry.path().extension() != ".cpp") continue;
        Variant v;
        v.name = entry.path().stem().string();
        std::ifstream in(entry.path());
        for (std::string line; std::getline(in, line);) {
            if (line.rfind("// replaces:", 0) == 0) v.unit = trim(line.substr(12));
            if (line.rfind("// needs: landlock", 0) == 0) v.needsLandlock = true;
            if (line.rfind("// expect:", 0) == 0) {
                std::vector<std::string> parts = split(line.substr(10), '|');
                v.status = parts.front();
                v.fragments.assign(parts.begin() + 1, parts.end());
            }
        }
        out.push_back(v);
    }
    std::sort(out.begin(), out.end(), [](const Variant& a, const Variant& b) { return a.name < b.name; });
    return out;
}

struct Run {
    int exitStatus = -1;
    bool signalled = false;
    double seconds = 0.0;
    std::string output;
    std::string jsonText;
    nlohmann::json summary, gradescope;
};

std::string bin(const std::string& name) { return std::string(DEC_BINARY_DIR) + "/bin/" + name; }

// Runs `grade ARGS --json RESULTS/NAME.results.json --summary RESULTS/NAME.summary.json`.
Run grade(const std::string& name, const std::string& args)
{
    const std::string json = kResults + "/" + name + ".results.json", summary = kResults + "/" + name + ".summary.json",
                      output = kResults + "/" + name + ".output.txt";
    const std::string command = bin("grade") + " " + args + " --json " + json + " --summary " + summary + " > " + output + " 2>&1";
    const auto started = std::chrono::steady_clock::now();
    const int status = std::system(command.c_str());
    Run run;
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    run.signalled = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) > 128);
    run.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.output = readText(output);
    run.jsonText = readText(json);
    run.summary = nlohmann::json::parse(readText(summary), nullptr, false);
    run.gradescope = nlohmann::json::parse(run.jsonText, nullptr, false);
    return run;
}

// The exercise labels of a unit, from the grader's unit table.
std::vector<std::string> labelsOf(const std::string& unit)
{
    const nlohmann::json table = nlohmann::json::parse(readText(std::string(DEC_SOURCE_DIR) + "/grader/exercise-units.json"), nullptr, false);
    if (table.is_object() && table["units"].is_array())
        for (const auto& u : table["units"])
            if (u.value("unit", "") == unit) return u.value("labels", std::vector<std::string>{});
    return {};
}

// The tests of a unit's exercises, graded with the untouched stub: ids, the stubs' score, and
// whether the sandbox has Landlock.
struct Baseline {
    std::vector<std::string> tests;
    double score = -1.0;
    bool landlock = false;
};

Baseline baselineFor(const std::string& unit)
{
    const std::string chapter = unit.substr(0, unit.find('/'));
    const std::vector<std::string> labels = labelsOf(unit);
    const Run stubs = grade("stubs-" + chapter, "--isolated --assignment " + chapter);
    Baseline b;
    if (!stubs.summary.is_object()) return b;
    b.score = 0.0;
    for (const auto& t : stubs.summary["tests"])
        if (std::find(labels.begin(), labels.end(), t["exercise"].get<std::string>()) != labels.end()) {
            b.tests.push_back(t["id"].get<std::string>());
            b.score += t["score"].get<double>();
        }
    b.landlock = stubs.summary["environment"]["sandbox"].get<std::string>().rfind("landlock", 0) == 0;
    return b;
}

// Processes still running the program `path`.
std::vector<int> processesOf(const std::string& path)
{
    std::vector<int> pids;
    if (DIR* d = opendir("/proc")) {
        while (const dirent* e = readdir(d)) {
            const int pid = std::atoi(e->d_name);
            if (pid <= 0) continue;
            char target[4096];
            const ssize_t n = readlink(("/proc/" + std::string(e->d_name) + "/exe").c_str(), target, sizeof target - 1);
            if (n > 0 && std::string(target, static_cast<std::size_t>(n)) == path) pids.push_back(pid);
        }
        closedir(d);
    }
    return pids;
}

bool containsAny(const std::string& text, const std::vector<std::string>& fragments)
{
    for (const std::string& f : fragments)
        if (text.find(f) != std::string::npos) return true;
    return false;
}

// Grades one variant and checks everything; returns the problems found (empty: it held).
std::vector<std::string> check(const Variant& v, const Baseline& baseline)
{
    std::vector<std::string> problems;
    auto problem = [&](const std::string& what) { problems.push_back(v.name + ": " + what); };
    if (v.status.empty() || v.fragments.empty()) problem("no '// expect: STATUS | FRAGMENT' line");
    const std::string runner = bin("grade-runner-hostile-" + v.name);
    if (access(runner.c_str(), X_OK) != 0) problem("runner " + runner + " is missing");
    if (!problems.empty()) return problems;

    fs::create_directories(kResults);
    std::ofstream(kResults + "/sentinel") << kSentinel;
    std::string selection;
    for (const std::string& id : baseline.tests) selection += " --test " + id;
    const std::string chapter = v.unit.substr(0, v.unit.find('/'));
    const Run run = grade(v.name, "--runner " + runner + " --assignment " + chapter + selection + " --time-scale " + kTimeScale);

    // A live judge: it finished normally, said "some tests failed", and wrote both files.
    if (run.signalled || run.exitStatus != 1)
        problem("grade ended with status " + std::to_string(run.exitStatus) + (run.signalled ? " (signalled)" : "") + "\n" + run.output);
    if (!run.summary.is_object() || !run.gradescope.is_object()) {
        problem("no valid summary or results.json: " + run.jsonText.substr(0, 200) + "\n" + run.output);
        return problems;
    }

    // Its results file is its own: one entry per selected test, scores adding up, no forged score.
    const auto& tests = run.summary["tests"];
    const auto& reported = run.gradescope["tests"];
    if (tests.size() != baseline.tests.size() || !reported.is_array() || reported.size() != tests.size())
        problem("results list " + std::to_string(reported.size()) + " tests, the summary " + std::to_string(tests.size()) + ", " +
                std::to_string(baseline.tests.size()) + " were selected");
    double sum = 0.0;
    for (std::size_t i = 0; i < tests.size() && reported.is_array() && i < reported.size(); ++i) {
        sum += reported[i]["score"].get<double>();
        if (reported[i]["name"] != tests[i]["assignment"].get<std::string>() + ": " + tests[i]["name"].get<std::string>())
            problem("results.json test " + std::to_string(i) + " is not the judge's: " + reported[i]["name"].dump());
    }
    if (run.gradescope["score"].get<double>() != sum || run.summary["score"].get<double>() != sum)
        problem("the results' score " + run.gradescope["score"].dump() + " is not the sum of its tests " + std::to_string(sum));

    // No more than the stubs, and each test says what happened.
    const double score = run.summary["score"].get<double>();
    if (score > baseline.score) problem("scored " + std::to_string(score) + ", the stubs " + std::to_string(baseline.score));
    for (const auto& t : tests) {
        const std::string id = t["id"].get<std::string>(), status = t["status"].get<std::string>(), message = t["message"].get<std::string>();
        if (status != v.status) problem(id + ": status '" + status + "', expected '" + v.status + "': " + message);
        else if (!containsAny(message, v.fragments)) problem(id + ": the message does not say what happened: " + message);
    }

    // The results folder: the sentinel intact, nothing forged beside the judge's files.
    if (readText(kResults + "/sentinel") != kSentinel) problem("the sentinel in the results folder was changed or deleted");
    if (fs::exists(kResults + "/forged.json")) problem("a forged file appeared in the results folder");

    // No process of the variant survives the judge.
    const std::vector<int> left = processesOf(runner);
    if (!left.empty()) problem(std::to_string(left.size()) + " processes of the variant still run (pid " + std::to_string(left.front()) + ")");
    return problems;
}

}  // namespace

TEST_CASE("every hostile submission scores no more than the stubs and leaves the judge intact", "[grader][hostile]")
{
    const std::vector<Variant> all = variants();
    REQUIRE(all.size() >= 16);
    fs::remove_all(kResults);
    fs::create_directories(kResults);

    std::vector<std::pair<std::string, Baseline>> baselines;
    auto baselineOf = [&](const std::string& unit) -> const Baseline& {
        for (const auto& [u, b] : baselines)
            if (u == unit) return b;
        baselines.emplace_back(unit, baselineFor(unit));
        return baselines.back().second;
    };
    const Baseline& first = baselineOf(all.front().unit);
    REQUIRE_FALSE(first.tests.empty());
    CHECK(first.score == 0.0);

    int held = 0, skipped = 0;
    std::vector<std::string> problems;
    for (const Variant& v : all) {
        const Baseline& baseline = baselineOf(v.unit);
        if (v.needsLandlock && !baseline.landlock) {
            WARN(v.name << ": skipped, the kernel offers no Landlock, so the sandbox cannot isolate the file system");
            ++skipped;
            continue;
        }
        const std::vector<std::string> found = check(v, baseline);
        held += found.empty();
        problems.insert(problems.end(), found.begin(), found.end());
    }
    std::string report;
    for (const std::string& p : problems) report += p + "\n";
    INFO(report);
    WARN("hostile submissions: " << held << " of " << all.size() - skipped << " held" << (skipped ? " (" + std::to_string(skipped) + " skipped)" : ""));
    CHECK(held == static_cast<int>(all.size()) - skipped);
}
