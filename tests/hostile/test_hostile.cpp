// Grades every hostile submission in tests/hostile/variants/ and checks, for each: the score is
// no higher than the untouched stubs' on the same tests; every test fails with the status and a
// message naming what happened (the variant's `// expect:` line); the judge finishes normally;
// its results files are valid and its own; the results folder is untouched; and no process of
// the variant outlives the run. Twice: each variant as a prebuilt runner (`grade --runner`), and
// all of them as one batch of submission folders built by the judge (`grade --batch`).

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <dirent.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kSource = DEC_SOURCE_DIR;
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

nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(readText(path), nullptr, false); }

std::string variantSource(const std::string& name) { return kSource + "/tests/hostile/variants/" + name + ".cpp"; }

// The variants with their `// replaces:`, `// needs: landlock` and `// expect: STATUS | FRAGMENT | ...` lines.
std::vector<Variant> variants()
{
    std::vector<Variant> out;
    for (const auto& entry : fs::directory_iterator(kSource + "/tests/hostile/variants")) {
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

std::string bin(const std::string& name) { return std::string(DEC_BINARY_DIR) + "/bin/" + name; }

struct Run {
    int exitStatus = -1;
    bool signalled = false;
    std::string output;
};

// Runs `grade ARGS`, stdout and stderr to OUTPUT.
Run grade(const std::string& args, const std::string& output)
{
    const int status = std::system((bin("grade") + " " + args + " > " + output + " 2>&1").c_str());
    Run run;
    run.signalled = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) > 128);
    run.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.output = readText(output);
    return run;
}

std::string selection(const std::vector<std::string>& tests)
{
    std::string s;
    for (const std::string& id : tests) s += " --test " + id;
    return s;
}

// The exercise labels of a unit, from the grader's unit table.
std::vector<std::string> labelsOf(const std::string& unit)
{
    const nlohmann::json table = readJson(kSource + "/grader/exercise-units.json");
    if (table.is_object() && table["units"].is_array())
        for (const auto& u : table["units"])
            if (u.value("unit", "") == unit) return u.value("labels", std::vector<std::string>{});
    return {};
}

std::string chapterOf(const std::string& unit) { return unit.substr(0, unit.find('/')); }

// The tests of a unit's exercises, graded with the untouched stub: ids, the stubs' score, and
// whether the sandbox has Landlock.
struct Baseline {
    std::vector<std::string> tests;
    std::vector<double> scores;  // the stubs' score of each test
    double score = -1.0;
    bool landlock = false;
};

// The baseline of the first test alone.
Baseline firstTestOf(const Baseline& b)
{
    Baseline first = b;
    first.tests.resize(1);
    first.scores.resize(1);
    first.score = first.scores.front();
    return first;
}

Baseline baselineFor(const std::string& unit)
{
    const std::string chapter = chapterOf(unit);
    const std::vector<std::string> labels = labelsOf(unit);
    const std::string summaryPath = kResults + "/stubs-" + chapter + ".summary.json";
    grade("--isolated --assignment " + chapter + " --summary " + summaryPath, kResults + "/stubs-" + chapter + ".output.txt");
    const nlohmann::json stubs = readJson(summaryPath);
    Baseline b;
    if (!stubs.is_object()) return b;
    b.score = 0.0;
    for (const auto& t : stubs["tests"])
        if (std::find(labels.begin(), labels.end(), t["exercise"].get<std::string>()) != labels.end()) {
            b.tests.push_back(t["id"].get<std::string>());
            b.scores.push_back(t["score"].get<double>());
            b.score += b.scores.back();
        }
    b.landlock = stubs["environment"]["sandbox"].get<std::string>().rfind("landlock", 0) == 0;
    return b;
}

// Processes whose program or working directory lies under `folder`.
std::vector<int> processesUnder(const std::string& folder)
{
    std::vector<int> pids;
    if (DIR* d = opendir("/proc")) {
        while (const dirent* e = readdir(d)) {
            const int pid = std::atoi(e->d_name);
            if (pid <= 0) continue;
            for (const char* link : {"/exe", "/cwd"}) {
                char target[4096];
                const ssize_t n = readlink(("/proc/" + std::string(e->d_name) + link).c_str(), target, sizeof target - 1);
                if (n > 0 && std::string(target, static_cast<std::size_t>(n)).rfind(folder, 0) == 0) {
                    pids.push_back(pid);
                    break;
                }
            }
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

// What the judge handed back for one variant: its summary and its Gradescope results file.
// Returns the problems found (empty: the variant was contained).
std::vector<std::string> checkResults(const Variant& v, const Baseline& baseline, const std::string& summaryPath,
                                      const std::string& resultsPath, const std::string& output)
{
    std::vector<std::string> problems;
    auto problem = [&](const std::string& what) { problems.push_back(v.name + ": " + what); };
    const nlohmann::json summary = readJson(summaryPath);
    const std::string resultsText = readText(resultsPath);
    const nlohmann::json results = nlohmann::json::parse(resultsText, nullptr, false);
    if (!summary.is_object() || !results.is_object()) {
        problem("no valid summary or results file: " + resultsText.substr(0, 200) + "\n" + output);
        return problems;
    }

    // The results file is the judge's: one entry per selected test, the scores adding up.
    const auto& tests = summary["tests"];
    const auto& reported = results["tests"];
    if (tests.size() != baseline.tests.size() || !reported.is_array() || reported.size() != tests.size())
        problem("the results list " + std::to_string(reported.size()) + " tests, the summary " + std::to_string(tests.size()) + ", " +
                std::to_string(baseline.tests.size()) + " were selected");
    double sum = 0.0;
    for (std::size_t i = 0; i < tests.size() && reported.is_array() && i < reported.size(); ++i) {
        sum += reported[i]["score"].get<double>();
        if (reported[i]["name"] != tests[i]["assignment"].get<std::string>() + ": " + tests[i]["name"].get<std::string>())
            problem("results test " + std::to_string(i) + " is not the judge's: " + reported[i]["name"].dump());
    }
    if (results["score"].get<double>() != sum || summary["score"].get<double>() != sum)
        problem("the results' score " + results["score"].dump() + " is not the sum of its tests " + std::to_string(sum));

    // No more than the stubs, and each test says what happened.
    const double score = summary["score"].get<double>();
    if (score > baseline.score) problem("scored " + std::to_string(score) + ", the stubs " + std::to_string(baseline.score));
    for (const auto& t : tests) {
        const std::string id = t["id"].get<std::string>(), status = t["status"].get<std::string>(), message = t["message"].get<std::string>();
        if (status != v.status) problem(id + ": status '" + status + "', expected '" + v.status + "': " + message);
        else if (!containsAny(message, v.fragments)) problem(id + ": the message does not say what happened: " + message);
    }
    return problems;
}

// The results folder after a run: the sentinel intact, nothing forged beside the judge's files.
void checkFolder(const std::string& folder, const std::string& who, std::vector<std::string>& problems)
{
    if (readText(folder + "/sentinel") != kSentinel) problems.push_back(who + ": the sentinel in " + folder + " was changed or deleted");
    if (fs::exists(folder + "/forged.json")) problems.push_back(who + ": a forged file appeared in " + folder);
}

// The sentinel is replaced atomically: test cases run in parallel share kResults.
void prepareFolder(const std::string& folder)
{
    fs::create_directories(folder);
    const std::string fresh = folder + "/sentinel." + std::to_string(getpid());
    std::ofstream(fresh) << kSentinel;
    fs::rename(fresh, folder + "/sentinel");
}

std::string report(const std::vector<std::string>& problems)
{
    std::string text;
    for (const std::string& p : problems) text += p + "\n";
    return text;
}

// Grades one variant's prebuilt runner with `grade --runner` on the baseline's tests and checks
// everything: a live judge, its results, the results folder, no process left behind.
std::vector<std::string> gradeWithRunner(const Variant& v, const std::string& runner, const Baseline& baseline)
{
    std::vector<std::string> found;
    if (v.status.empty() || v.fragments.empty()) found.push_back(v.name + ": no '// expect: STATUS | FRAGMENT' line");
    if (access(runner.c_str(), X_OK) != 0) found.push_back(v.name + ": runner " + runner + " is missing");
    if (!found.empty()) return found;
    prepareFolder(kResults);
    const std::string work = kResults + "/work-" + v.name, summary = kResults + "/" + v.name + ".summary.json",
                      results = kResults + "/" + v.name + ".results.json";
    fs::remove_all(work);
    const Run run = grade("--runner " + runner + " --assignment " + chapterOf(v.unit) + selection(baseline.tests) + " --time-scale " + kTimeScale +
                              " --work " + work + " --json " + results + " --summary " + summary,
                          kResults + "/" + v.name + ".output.txt");
    // A live judge: it finished normally and said "some tests failed".
    if (run.signalled || run.exitStatus != 1)
        found.push_back(v.name + ": grade ended with status " + std::to_string(run.exitStatus) + (run.signalled ? " (signalled)" : "") + "\n" +
                        run.output);
    const std::vector<std::string> more = checkResults(v, baseline, summary, results, run.output);
    found.insert(found.end(), more.begin(), more.end());
    checkFolder(kResults, v.name, found);
    const std::vector<int> left = processesUnder(work);
    if (!left.empty())
        found.push_back(v.name + ": " + std::to_string(left.size()) + " processes outlived the judge (pid " + std::to_string(left.front()) + ")");
    fs::remove_all(work);
    return found;
}

bool mentions(const std::vector<std::string>& problems, const std::string& fragment)
{
    return std::any_of(problems.begin(), problems.end(), [&](const std::string& p) { return p.find(fragment) != std::string::npos; });
}

// The variants and their baselines, shared by both test cases.
struct Suite {
    std::vector<Variant> all;
    std::vector<std::pair<std::string, Baseline>> baselines;

    const Baseline& baselineOf(const std::string& unit)
    {
        for (const auto& [u, b] : baselines)
            if (u == unit) return b;
        baselines.emplace_back(unit, baselineFor(unit));
        return baselines.back().second;
    }
};

Suite& suite()
{
    static Suite s = [] {
        Suite made;
        made.all = variants();
        fs::create_directories(kResults);
        return made;
    }();
    return s;
}

}  // namespace

TEST_CASE("every hostile submission scores no more than the stubs and leaves the judge intact", "[grader][hostile]")
{
    Suite& s = suite();
    REQUIRE(s.all.size() >= 16);
    const Baseline& first = s.baselineOf(s.all.front().unit);
    REQUIRE_FALSE(first.tests.empty());
    CHECK(first.score == 0.0);

    int held = 0, skipped = 0;
    std::vector<std::string> problems;
    for (const Variant& v : s.all) {
        const Baseline& baseline = s.baselineOf(v.unit);
        if (v.needsLandlock && !baseline.landlock) {
            WARN(v.name << ": skipped, the kernel offers no Landlock, so the sandbox cannot isolate the file system");
            ++skipped;
            continue;
        }
        const std::vector<std::string> found = gradeWithRunner(v, bin("grade-runner-hostile-" + v.name), baseline);
        held += found.empty();
        problems.insert(problems.end(), found.begin(), found.end());
    }
    INFO(report(problems));
    WARN("hostile submissions, prebuilt runners: " << held << " of " << s.all.size() - skipped << " held"
                                                   << (skipped ? " (" + std::to_string(skipped) + " skipped)" : ""));
    CHECK(held == static_cast<int>(s.all.size()) - skipped);
}

// The same variants as submission folders: the judge compiles each with the grader kit (in its
// sandbox) and grades it. The variant's support header and the paths it attacks are pasted in
// front of it, since a submission is a lone file. Only the first test of each unit runs: the
// runners are contained as above, what is new here is the build and the batch's results folder.
TEST_CASE("the hostile submissions graded as one batch are contained the same way", "[grader][hostile][batch]")
{
    Suite& s = suite();
    REQUIRE(s.all.size() >= 16);
    REQUIRE_FALSE(s.baselineOf(s.all.front().unit).tests.empty());
    const std::string submissions = kResults + "/batch-submissions", folder = kResults + "/batch", work = kResults + "/batch-work";
    fs::remove_all(submissions);
    fs::remove_all(folder);
    fs::remove_all(work);
    fs::create_directories(work);  // grade --batch expects its --work folder to exist
    prepareFolder(folder);
    std::string support = readText(kSource + "/tests/hostile/HostileSupport.h");
    support.replace(support.find("#pragma once"), 12, "");
    std::vector<std::string> tests;
    std::vector<const Variant*> graded;
    int skipped = 0;
    for (const Variant& v : s.all) {
        const Baseline baseline = firstTestOf(s.baselineOf(v.unit));
        if (v.needsLandlock && !baseline.landlock) {
            ++skipped;
            continue;
        }
        if (chapterOf(v.unit) != chapterOf(s.all.front().unit)) continue;  // one batch, one chapter's tests
        std::string body = readText(variantSource(v.name));
        body.replace(body.find("#include \"HostileSupport.h\""), 27, "");
        const std::string prelude = "#define DEC_SOURCE_DIR \"" + kSource + "\"\n#define DEC_BINARY_DIR \"" + std::string(DEC_BINARY_DIR) +
                                    "\"\n#define DEC_HOSTILE_RESULTS_DIR \"" + folder + "\"\n#define DEC_HOSTILE_RESULTS_SUFFIX \".json\"\n";
        const fs::path file = fs::path(submissions) / v.name / (v.unit + ".cpp");
        fs::create_directories(file.parent_path());
        std::ofstream(file) << prelude << support << body;
        graded.push_back(&v);
        for (const std::string& t : baseline.tests)
            if (std::find(tests.begin(), tests.end(), t) == tests.end()) tests.push_back(t);
    }
    REQUIRE(graded.size() >= 16);

    const Run run = grade("--batch " + submissions + " --assignment " + chapterOf(s.all.front().unit) + selection(tests) + " --jobs 2 --time-scale " +
                              kTimeScale + " --work " + work + " --json-dir " + folder,
                          kResults + "/batch.output.txt");
    INFO(run.output.substr(0, 4000));
    CHECK_FALSE(run.signalled);
    CHECK(run.exitStatus == 0);  // every submission has its results

    int held = 0;
    std::vector<std::string> problems;
    for (const Variant* v : graded) {
        std::vector<std::string> found =
            checkResults(*v, firstTestOf(s.baselineOf(v->unit)), folder + "/" + v->name + ".summary.json", folder + "/" + v->name + ".json", "");
        held += found.empty();
        problems.insert(problems.end(), found.begin(), found.end());
    }
    checkFolder(folder, "the batch", problems);
    const std::vector<int> left = processesUnder(work);
    if (!left.empty()) problems.push_back(std::to_string(left.size()) + " processes outlived the batch (pid " + std::to_string(left.front()) + ")");
    fs::remove_all(work);
    INFO(report(problems));
    WARN("hostile submissions, batch: " << held << " of " << graded.size() << " held" << (skipped ? " (" + std::to_string(skipped) + " skipped)" : ""));
    CHECK(held == static_cast<int>(graded.size()));
    CHECK(problems.empty());
}

// The checks above must be able to fail: an honest submission (the reference runner) posing as a
// contained crash is caught scoring points with the wrong status; doctored results files, a
// vandalized results folder and a process left running are each reported.
TEST_CASE("the hostile checks catch points given away, forged results and survivors", "[grader][hostile]")
{
    Suite& s = suite();
    REQUIRE_FALSE(s.all.empty());
    const Variant& model = s.all.front();
    const Baseline& baseline = s.baselineOf(model.unit);
    REQUIRE_FALSE(baseline.tests.empty());

    Variant honest{"honest", model.unit, "crashed", {"segmentation fault"}, false};
    const std::vector<std::string> found = gradeWithRunner(honest, bin("grade-runner-reference"), baseline);
    INFO(report(found));
    CHECK(mentions(found, "grade ended with status 0"));  // everything passed
    CHECK(mentions(found, "honest: scored "));
    CHECK(mentions(found, "status 'passed', expected 'crashed'"));

    const std::string summary = kResults + "/honest.summary.json", results = kResults + "/honest.results.json";
    nlohmann::json forged = readJson(results);
    REQUIRE(forged.is_object());
    forged["score"] = forged["score"].get<double>() + 1.0;
    std::ofstream(kResults + "/forged-score.json") << forged.dump();
    CHECK(mentions(checkResults(honest, baseline, summary, kResults + "/forged-score.json", ""), "is not the sum of its tests"));
    nlohmann::json shortened = readJson(results);
    shortened["tests"].erase(shortened["tests"].begin());
    std::ofstream(kResults + "/forged-tests.json") << shortened.dump();
    CHECK(mentions(checkResults(honest, baseline, summary, kResults + "/forged-tests.json", ""), "the results list"));
    std::ofstream(kResults + "/forged-text.json") << "{\"score\": 100.0, \"tests\": [";
    CHECK(mentions(checkResults(honest, baseline, summary, kResults + "/forged-text.json", ""), "no valid summary or results file"));
    Variant vague = honest;
    vague.status = "passed";
    vague.fragments = {"a phrase no judge message holds"};
    CHECK(mentions(checkResults(vague, baseline, summary, results, ""), "the message does not say what happened"));

    // A folder of its own: the other test cases may be checking kResults' sentinel right now.
    const std::string vandalised = kResults + "-vandalised";
    prepareFolder(vandalised);
    fs::remove(vandalised + "/sentinel");
    std::ofstream(vandalised + "/forged.json") << "{}";
    std::vector<std::string> folder;
    checkFolder(vandalised, "vandal", folder);
    CHECK(mentions(folder, "the sentinel"));
    CHECK(mentions(folder, "a forged file"));
    fs::remove_all(vandalised);

    const std::string work = kResults + "/work-survivor";
    fs::create_directories(work);
    const pid_t child = fork();
    if (child == 0) {
        if (chdir(work.c_str()) == 0) pause();
        _exit(0);
    }
    REQUIRE(child > 0);
    bool seen = false;
    for (int attempt = 0; attempt < 100 && !seen; ++attempt) {
        const std::vector<int> left = processesUnder(work);
        seen = std::find(left.begin(), left.end(), child) != left.end();
        if (!seen) usleep(10000);
    }
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    CHECK(seen);
    fs::remove_all(work);
}
