// The Gradescope autograder zip, run end to end in a folder laid out like Gradescope's
// /autograder: setup.sh builds it, run_autograder grades /autograder/submission and always
// leaves a valid results.json.

#include "grader/BatchSupport.h"

#include "engine/Spec.h"

#include <catch2/catch.hpp>

#include <dirent.h>

#include <algorithm>
#include <fstream>
#include <set>

using namespace dec::test;

namespace {

const std::string kSource = DEC_SOURCE_DIR;

// Every shipped spec test as (exercise label, points).
std::vector<std::pair<std::string, double>> shippedTests()
{
    std::vector<std::string> files;
    if (DIR* d = opendir((kSource + "/grader/specs").c_str())) {
        while (const dirent* e = readdir(d)) {
            const std::string n = e->d_name;
            if (n.size() > 5 && n.substr(n.size() - 5) == ".json") files.push_back(kSource + "/grader/specs/" + n);
        }
        closedir(d);
    }
    const dec::grader::MeshCatalog meshes(kSource);
    std::vector<std::pair<std::string, double>> tests;
    for (const std::string& f : files)
        for (const auto& t : dec::grader::loadSpec(f, meshes).tests) tests.emplace_back(t.exercise, t.points);
    return tests;
}

void checkResultsFormat(const nlohmann::json& r)
{
    REQUIRE(r.is_object());
    CHECK(r["score"].is_number());
    CHECK(r["output"].is_string());
    REQUIRE(r["tests"].is_array());
    for (const auto& t : r["tests"]) {
        CHECK(t["name"].is_string());
        CHECK(t["score"].is_number());
        CHECK(t["max_score"].is_number());
        CHECK((t["status"] == "passed" || t["status"] == "failed"));
        CHECK(t["output"].is_string());
    }
}

}  // namespace

TEST_CASE("the Gradescope zip builds in a fake /autograder and grades submissions", "[grader][gradescope][slow]")
{
    const std::string folder = freshFolder("gradescope");
    const std::string root = folder + "/autograder", zip = folder + "/autograder.zip";
    const CommandRun made = runCommand(kSource + "/scripts/make-gradescope-zip " + zip);
    INFO(made.output);
    REQUIRE(made.exitStatus == 0);
    std::system(("mkdir -p " + root + "/source " + root + "/submission " + root + "/results").c_str());
    REQUIRE(runCommand("cd " + root + "/source && cmake -E tar xf " + zip).exitStatus == 0);
    struct stat info {};
    for (const char* script : {"setup.sh", "run_autograder"}) {
        INFO(script);
        REQUIRE(stat((root + "/source/" + script).c_str(), &info) == 0);
        CHECK((info.st_mode & 0111) != 0);
    }
    CHECK(exists(root + "/source/solutions"));
    CHECK(exists(root + "/source/CMakeLists.txt"));
    std::system(("cp " + root + "/source/run_autograder " + root + "/run_autograder").c_str());
    const std::string env = "DEC_AUTOGRADER_ROOT=" + root + " ";
    const std::string results = root + "/results/results.json";
    const std::string runAutograder = "cd " + root + " && " + env + root + "/run_autograder";

    {
        INFO("before setup.sh has built anything, results.json still says why, with 0 points");
        REQUIRE(runCommand(runAutograder).exitStatus == 0);
        const nlohmann::json r = readJson(results);
        checkResultsFormat(r);
        CHECK(r["score"] == 0.0);
        CHECK(r["output"].get<std::string>().find("not built") != std::string::npos);
    }

    const CommandRun setup = runCommand("cd " + root + "/source && " + env +
                                        "DEC_AUTOGRADER_CMAKE_ARGS='-DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0' bash setup.sh");
    INFO(setup.output);
    REQUIRE(setup.exitStatus == 0);
    struct stat solutions {};
    REQUIRE(stat((root + "/source/solutions").c_str(), &solutions) == 0);
    CHECK((solutions.st_mode & 0077) == 0);  // readable by root alone

    const auto tests = shippedTests();
    if (tests.empty()) WARN("the tree has no grader/specs/*.json yet: only the empty grading is checked");

    {
        INFO("an empty submission: every test graded as the untouched stub, 0 points");
        std::remove(results.c_str());
        REQUIRE(runCommand(runAutograder).exitStatus == 0);
        const nlohmann::json r = readJson(results);
        checkResultsFormat(r);
        CHECK(r["score"] == 0.0);
        CHECK(r["tests"].size() == tests.size());
        for (const auto& t : r["tests"]) CHECK(t["output"].get<std::string>().find("not implemented") != std::string::npos);
    }

    if (!tests.empty()) {
        INFO("one reference file submitted: exactly its unit's tests pass");
        const std::string label = tests.front().first, unit = unitWithLabel(label);
        REQUIRE_FALSE(unit.empty());
        std::set<std::string> unitLabels;
        for (const auto& u : exerciseUnits())
            if (u["unit"] == unit)
                for (const auto& l : u["labels"]) unitLabels.insert(l.get<std::string>());
        double expected = 0.0;
        std::size_t expectedPassed = 0;
        for (const auto& [exercise, points] : tests)
            if (unitLabels.count(exercise)) {
                expected += points;
                ++expectedPassed;
            }
        writeText(root + "/submission/" + fileName(unit), readText(kSource + "/solutions/" + unit + ".cpp"));
        std::remove(results.c_str());
        REQUIRE(runCommand(runAutograder).exitStatus == 0);
        const nlohmann::json r = readJson(results);
        checkResultsFormat(r);
        INFO(r.dump(1).substr(0, 6000));
        CHECK(r["score"].get<double>() == Approx(expected));
        std::size_t passed = 0;
        for (const auto& t : r["tests"]) passed += t["status"] == "passed";
        CHECK(passed == expectedPassed);
        CHECK(r["output"].get<std::string>().find("Graded files: " + fileName(unit)) != std::string::npos);
    }
    removeFolder(folder);
}
