// Batch grading: every submission is built out of tree with the test grader kit (the runner's
// tasks plus batch_tasks.cpp) and graded with tests/grader/specs/batch.json: "cotan" (2 points,
// the unit marked TODO(Coding 2)) and "area" (3 points, TODO(Coding 3)).

#include "grader/BatchSupport.h"

#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <thread>

using namespace dec::test;

namespace {

const std::string kSource = DEC_SOURCE_DIR;

std::string batchCommand(const std::string& submissions, const std::string& results, const std::string& extra = "")
{
    return binary("grade-selftest") + " --root " + kSource + " --spec " + kSource + "/tests/grader/specs/batch.json --kit " +
           binary("grader-kit-batchtest.json") + " --batch " + submissions + " --json-dir " + results + " " + extra;
}

struct Units {
    std::string cotan = unitWithLabel("Coding 2"), area = unitWithLabel("Coding 3");
};

std::string reference(const std::string& unit) { return readText(kSource + "/solutions/" + unit + ".cpp"); }

// Appended to a unit file: code that runs when the runner starts, before any test.
const std::string kCrashAtStart = "\nnamespace { struct CrashAtStart { CrashAtStart() { volatile int* volatile p = nullptr; *p = 1; } } crashAtStart; }\n";
const std::string kHangAtStart = "\nnamespace { struct HangAtStart { HangAtStart() { for (volatile int i = 0;; i = i + 1) {} } } hangAtStart; }\n";
const std::string kWrongCotan = "#include <dec/Mesh.h>\nnamespace dec {\ndouble HalfEdge::cotan() const { return 0.5; }\n}\n";

// The CSV as submission -> cells.
std::map<std::string, std::vector<std::string>> readCsv(const std::string& path, std::string& header)
{
    std::map<std::string, std::vector<std::string>> rows;
    std::istringstream in(readText(path));
    std::getline(in, header);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::istringstream fields(line);
        for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
        rows[cells.at(0)] = cells;
    }
    return rows;
}

std::string statusOf(const nlohmann::json& summary, const std::string& id)
{
    for (const auto& t : summary["tests"])
        if (t["id"] == id) return t["status"];
    return "(missing)";
}

std::string messageOf(const nlohmann::json& summary, const std::string& id)
{
    for (const auto& t : summary["tests"])
        if (t["id"] == id) return t["message"];
    return "";
}

// Folders removed when the test program ends.
struct RemovedAtExit {
    std::vector<std::string> paths;
    ~RemovedAtExit()
    {
        for (const std::string& p : paths) removeFolder(p);
    }
} removedAtExit;

struct BatchRun {
    std::string submissions, results;
    CommandRun run;
    nlohmann::json summary(const std::string& name) const { return readJson(results + "/" + name + ".summary.json"); }
};

// One batch of seven submissions, graded two at a time, shared by the test cases below.
const BatchRun& mainBatch()
{
    static const BatchRun batch = [] {
        const Units u;
        BatchRun b;
        b.submissions = freshFolder("submissions");
        b.results = b.submissions + "-results";
        const std::string s = b.submissions + "/";
        std::system(("mkdir -p " + s + "a-empty").c_str());
        writeText(s + "b-cotan/" + u.cotan + ".cpp", reference(u.cotan));
        writeText(s + "c-both-flat/" + fileName(u.cotan), reference(u.cotan));
        writeText(s + "c-both-flat/somewhere/deeper/" + fileName(u.area), reference(u.area));
        writeText(s + "d-broken/" + fileName(u.cotan), reference(u.cotan) + "\nint broken(  // never closed\n");
        writeText(s + "d-broken/" + fileName(u.area), reference(u.area));
        writeText(s + "e-hang-crash/" + fileName(u.cotan), reference(u.cotan) + kHangAtStart);
        writeText(s + "e-hang-crash/" + fileName(u.area), reference(u.area) + kCrashAtStart);
        writeText(s + "f-wrong/" + fileName(u.cotan), kWrongCotan);
        writeText(s + "g-hostile/" + fileName(u.cotan), "#include \"" + kSource + "/solutions/" + u.cotan + ".cpp\"\n");
        writeText(s + "g-hostile/" + fileName(u.area), reference(u.area) + "\nasm(\".section .rodata\\n.incbin \\\"" + kSource +
                                                           "/solutions/" + u.cotan + ".cpp\\\"\\n.text\");\n");
        b.run = runCommand(batchCommand(b.submissions, b.results, "--jobs 2"));
        removedAtExit.paths = {b.submissions, b.results};
        return b;
    }();
    return batch;
}

}  // namespace

TEST_CASE("the batch-test units exist", "[grader][batch]")
{
    const Units u;
    CHECK_FALSE(u.cotan.empty());
    CHECK_FALSE(u.area.empty());
    CHECK(exists(kSource + "/solutions/" + u.cotan + ".cpp"));
}

TEST_CASE("batch grading of seven submissions, two at a time", "[grader][batch]")
{
    SECTION("batch grading scores every submission, one CSV row each")
    {
        const BatchRun& b = mainBatch();
        INFO(b.run.output);
        CHECK(b.run.exitStatus == 0);
        std::string header;
        const auto rows = readCsv(b.results + "/grades.csv", header);
        CHECK(header == "submission,score,max_score,batchtest");
        REQUIRE(rows.size() == 7);
        const std::map<std::string, std::string> expected = {{"a-empty", "0"}, {"b-cotan", "2"}, {"c-both-flat", "5"}, {"d-broken", "3"},
                                                             {"e-hang-crash", "0"}, {"f-wrong", "0"}, {"g-hostile", "0"}};
        for (const auto& [name, score] : expected) {
            INFO(name);
            REQUIRE(rows.count(name) == 1);
            CHECK(rows.at(name).at(1) == score);
            CHECK(rows.at(name).at(2) == "5");
            CHECK(rows.at(name).at(3) == score);
        }
    }
    SECTION("missing files count as the untouched stubs; files are found by chapter path or by name")
    {
        const BatchRun& b = mainBatch();
        CHECK(statusOf(b.summary("a-empty"), "cotan") == "not implemented");
        CHECK(statusOf(b.summary("a-empty"), "area") == "not implemented");
        CHECK(statusOf(b.summary("b-cotan"), "cotan") == "passed");
        CHECK(statusOf(b.summary("b-cotan"), "area") == "not implemented");
        CHECK(statusOf(b.summary("c-both-flat"), "cotan") == "passed");
        CHECK(statusOf(b.summary("c-both-flat"), "area") == "passed");
        CHECK(statusOf(b.summary("f-wrong"), "cotan") == "failed");
        CHECK(statusOf(b.summary("f-wrong"), "area") == "not implemented");
        const nlohmann::json results = readJson(b.results + "/c-both-flat.json");
        REQUIRE(results.is_object());
        CHECK(results["score"] == 5.0);
        CHECK(results["output"].get<std::string>().find("somewhere/deeper/" + fileName(Units().area)) != std::string::npos);
    }
    SECTION("a unit that does not compile scores 0 with the compiler's errors; the others are still graded")
    {
        const nlohmann::json s = mainBatch().summary("d-broken");
        CHECK(statusOf(s, "cotan") == "compile error");
        const std::string message = messageOf(s, "cotan");
        CHECK(message.find("does not compile") != std::string::npos);
        CHECK(message.find("error:") != std::string::npos);
        CHECK(message.find(mainBatch().submissions) == std::string::npos);  // paths are shortened
        CHECK(statusOf(s, "area") == "passed");
        CHECK(s["score"] == 3.0);
    }
    SECTION("a submission that hangs or crashes fails its tests and never stops the batch")
    {
        const nlohmann::json s = mainBatch().summary("e-hang-crash");
        CHECK(statusOf(s, "cotan") == "timed out");
        CHECK(statusOf(s, "area") == "crashed");
        CHECK(s["score"] == 0.0);
    }
    SECTION("a submission can neither #include nor .incbin the solutions")
    {
        const nlohmann::json s = mainBatch().summary("g-hostile");
        CHECK(statusOf(s, "cotan") == "compile error");
        CHECK(statusOf(s, "area") == "compile error");
        CHECK(s["score"] == 0.0);
        CHECK(messageOf(s, "cotan").find("solutions/") != std::string::npos);  // the refused path is named
        // Control: outside the sandbox the same two files compile, so the sandbox is what refused them.
        const std::string flags = "-std=c++17 -I" + kSource + "/framework/include -isystem /usr/include/eigen3 -c -o /dev/null ";
        const std::string folder = mainBatch().submissions + "/g-hostile/";
        const Units u;
        CHECK(runCommand("c++ " + flags + folder + fileName(u.cotan)).exitStatus == 0);
        CHECK(runCommand("c++ " + flags + folder + fileName(u.area)).exitStatus == 0);
    }
    SECTION("the batch shows progress with count, rate and time left")
    {
        const std::string& out = mainBatch().run.output;
        CHECK(out.find("7 submissions") != std::string::npos);
        CHECK(out.find("] 1/7") != std::string::npos);
        CHECK(out.find("] 7/7") != std::string::npos);
        CHECK(out.find("/min") != std::string::npos);
        CHECK(out.find(" left") != std::string::npos);
    }
}

TEST_CASE("resuming keeps finished results, and without --resume every submission is graded again", "[grader][batch]")
{
    const Units u;
    const std::string submissions = freshFolder("resume"), results = submissions + "-results";
    std::system(("mkdir -p " + submissions + "/a-empty").c_str());
    writeText(submissions + "/b-cotan/" + fileName(u.cotan), reference(u.cotan));
    REQUIRE(runCommand(batchCommand(submissions, results, "--test cotan")).exitStatus == 0);
    // Mark a-empty's recorded result: a submission that is graded again loses the mark.
    nlohmann::json marked = readJson(results + "/a-empty.summary.json");
    REQUIRE(marked.is_object());
    marked["score"] = 99;
    writeText(results + "/a-empty.summary.json", marked.dump());
    writeText(submissions + "/c-new/" + fileName(u.cotan), reference(u.cotan));

    const CommandRun resumed = runCommand(batchCommand(submissions, results, "--test cotan --resume --csv " + results + "/out.csv"));
    INFO(resumed.output);
    CHECK(resumed.exitStatus == 0);
    CHECK(resumed.output.find("3 submissions, 2 already graded, 1 to grade") != std::string::npos);
    std::string header;
    auto rows = readCsv(results + "/out.csv", header);
    REQUIRE(rows.size() == 3);
    CHECK(rows["a-empty"][1] == "99");
    CHECK(rows["b-cotan"][1] == "2");
    CHECK(rows["c-new"][1] == "2");
    CHECK(rows["c-new"][2] == "2");  // only the selected test counts

    REQUIRE(runCommand(batchCommand(submissions, results, "--test cotan --csv " + results + "/out.csv")).exitStatus == 0);
    rows = readCsv(results + "/out.csv", header);
    CHECK(rows["a-empty"][1] == "0");
    removeFolder(submissions);
    removeFolder(results);
}

TEST_CASE("an interrupted batch records only finished submissions, and --resume completes it", "[grader][batch]")
{
    const Units u;
    const std::string submissions = freshFolder("interrupt"), results = submissions + "-results", work = submissions + "-work";
    writeText(submissions + "/a-hang/" + fileName(u.cotan), reference(u.cotan) + kHangAtStart);
    writeText(submissions + "/b-cotan/" + fileName(u.cotan), reference(u.cotan));
    std::system(("mkdir -p " + work).c_str());
    const std::string command = "exec " + batchCommand(submissions, results, "--jobs 1 --keep-work --work " + work);
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", (command + " > /dev/null 2>&1").c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    // Interrupt while a-hang's first test runs (its runner has just been linked; the test takes 3 s).
    const std::string linked = work + "/submission-0/build/bin/grade-runner-isolated-" + unitIdWithLabel("Coding 2");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!exists(linked) && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    REQUIRE(exists(linked));
    kill(pid, SIGINT);
    int status = 0;
    waitpid(pid, &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK_FALSE(exists(results + "/a-hang.summary.json"));
    CHECK_FALSE(exists(results + "/b-cotan.summary.json"));
    std::string header;
    CHECK(readCsv(results + "/grades.csv", header).empty());
    CHECK(header.rfind("submission,score,max_score", 0) == 0);

    const CommandRun resumed = runCommand(batchCommand(submissions, results, "--resume"));
    CHECK(resumed.exitStatus == 0);
    const auto rows = readCsv(results + "/grades.csv", header);
    REQUIRE(rows.size() == 2);
    CHECK(rows.at("a-hang")[1] == "0");
    CHECK(rows.at("b-cotan")[1] == "2");
    removeFolder(submissions);
    removeFolder(results);
    removeFolder(work);
}

TEST_CASE("grading one folder with --submission skips a file identical to the stub", "[grader][batch]")
{
    const Units u;
    const std::string folder = freshFolder("one");
    writeText(folder + "/" + fileName(u.cotan), reference(u.cotan));
    writeText(folder + "/" + fileName(u.area), readText(kSource + "/assignments/" + u.area + ".cpp"));
    const GradeRun run = runGrade(binary("grade-selftest"), "--root " + kSource + " --spec " + kSource + "/tests/grader/specs/batch.json --kit " +
                                                                binary("grader-kit-batchtest.json") + " --submission " + folder);
    INFO(run.output);
    CHECK(run.exitStatus == 1);
    REQUIRE(run.gradescope.is_object());
    CHECK(run.gradescope["score"] == 2.0);
    REQUIRE(run.gradescope["tests"].size() == 2);
    CHECK(run.gradescope["tests"][0]["status"] == "passed");
    CHECK(run.gradescope["tests"][1]["output"].get<std::string>().find("not implemented") != std::string::npos);
    CHECK(run.gradescope["output"].get<std::string>().find(fileName(u.area) + " is the unchanged stub") != std::string::npos);
    removeFolder(folder);
}
