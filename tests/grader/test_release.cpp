// The student release: without solutions/ and hidden tests, it builds on its own and grades every
// shipped visible test as "not implemented"; --reference and --isolated are refused.

#include "grader/BatchSupport.h"

#include "engine/Spec.h"
#include "engine/StudentSpec.h"

#include <catch2/catch.hpp>

#include <dirent.h>

#include <algorithm>
#include <set>

using namespace dec::test;
using dec::grader::AssignmentSpec;
using dec::grader::loadSpec;
using dec::grader::MeshCatalog;

namespace {

const std::string kSource = DEC_SOURCE_DIR;

std::vector<std::string> shippedSpecs(const std::string& root)
{
    std::vector<std::string> names;
    if (DIR* d = opendir((root + "/grader/specs").c_str())) {
        while (const dirent* e = readdir(d)) {
            const std::string n = e->d_name;
            if (n.size() > 5 && n.substr(n.size() - 5) == ".json") names.push_back(n);
        }
        closedir(d);
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<std::string> ids(const AssignmentSpec& spec, bool visibleOnly)
{
    std::vector<std::string> out;
    for (const auto& t : spec.tests)
        if (!visibleOnly || t.visibility == "visible") out.push_back(t.id);
    return out;
}

std::size_t occurrences(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE("a spec for students keeps exactly the visible tests and everything else", "[grader][release]")
{
    const std::string path = temporaryPath("visibility.json");
    writeText(path, R"({
  "assignment": "release-check", "title": "Visibility",
  "defaults": { "visibility": "hidden", "points": 2 },
  "tests": [
    { "id": "by-default", "exercise": "Coding 2", "check": "matrix_expression", "meshes": ["tests/data/octahedron.obj"], "params": {"expression": "L", "property": "symmetric"} },
    { "id": "shown", "exercise": "Coding 2", "check": "matrix_expression", "meshes": ["tests/data/octahedron.obj"], "params": {"expression": "L", "property": "symmetric"}, "visibility": "visible", "points": 3 },
    { "id": "later", "exercise": "Coding 2", "check": "matrix_expression", "meshes": ["tests/data/octahedron.obj"], "params": {"expression": "L", "property": "zero"}, "visibility": "after_due_date" },
    { "id": "published", "exercise": "Coding 2", "check": "matrix_expression", "meshes": ["tests/data/octahedron.obj"], "params": {"expression": "L", "property": "zero"}, "visibility": "after_published" },
    { "id": "also-shown", "exercise": "Coding 2", "check": "matrix_expression", "meshes": ["tests/data/octahedron.obj"], "params": {"expression": "M", "property": "pattern", "pattern": "diagonal"}, "visibility": "visible", "hint": "diagonal" }
  ]
})");
    const MeshCatalog meshes(kSource);
    const std::string text = dec::grader::visibleSpecText(path, meshes);
    const std::string released = temporaryPath("released.json");
    writeText(released, text);
    const AssignmentSpec spec = loadSpec(released, meshes);
    CHECK(spec.assignment == "release-check");
    CHECK(spec.title == "Visibility");
    REQUIRE(spec.tests.size() == 2);
    CHECK(spec.tests[0].id == "shown");
    CHECK(spec.tests[0].points == 3.0);
    CHECK(spec.tests[1].id == "also-shown");
    CHECK(spec.tests[1].points == 2.0);  // from the kept defaults
    CHECK(spec.tests[1].params["pattern"] == "diagonal");
    CHECK(spec.tests[1].hint == "diagonal");
    CHECK(text == nlohmann::ordered_json::parse(text).dump(2) + "\n");  // indented like the shipped specs
    CHECK(text.find("\"title\": \"Visibility\",\n  \"defaults\"") != std::string::npos);  // keys keep their order
    std::remove(path.c_str());
    std::remove(released.c_str());
}

TEST_CASE("a student release has no solutions, only visible tests, and builds and grades on its own", "[grader][release][slow]")
{
    const std::string folder = freshFolder("release");
    const std::string release = folder + "/course";
    const CommandRun made = runCommand("DEC_BUILD=" + std::string(DEC_BINARY_DIR) + " " + kSource + "/scripts/make-student-release --github-classroom " + release);
    INFO(made.output);
    REQUIRE(made.exitStatus == 0);
    CHECK_FALSE(exists(release + "/solutions"));
    CHECK_FALSE(exists(release + "/tests/reference"));
    CHECK_FALSE(exists(release + "/mutants"));  // the patches carry lines of the solutions
    CHECK_FALSE(exists(release + "/scripts/mutation-test"));
    CHECK_FALSE(exists(release + "/scripts/make-gradescope-zip"));
    CHECK_FALSE(exists(release + "/grader/gradescope"));
    CHECK(exists(release + "/CMakeLists.txt"));
    CHECK(runCommand("grep -rl 'TODO(' " + release + "/assignments | wc -l").output ==
          runCommand("grep -rl 'TODO(' " + kSource + "/assignments | wc -l").output);

    // Exactly the visible tests of each shipped spec.
    const MeshCatalog sourceMeshes(kSource), releaseMeshes(release);
    std::size_t visible = 0;
    const std::vector<std::string> specs = shippedSpecs(kSource);
    CHECK(shippedSpecs(release) == specs);
    for (const std::string& name : specs) {
        INFO(name);
        const AssignmentSpec original = loadSpec(kSource + "/grader/specs/" + name, sourceMeshes);
        const AssignmentSpec shipped = loadSpec(release + "/grader/specs/" + name, releaseMeshes);
        CHECK(ids(shipped, false) == ids(original, true));
        visible += shipped.tests.size();
    }
    const std::string workflow = readText(release + "/.github/workflows/classroom.yml");
    CHECK(occurrences(workflow, "uses: classroom-resources/autograding-command-grader@v1") == visible);
    CHECK(occurrences(workflow, "autograding-grading-reporter@v1") == 1);

    // Build the grader of the release alone (unoptimized: only stubs run), then grade.
    const std::string build = folder + "/build";
    const CommandRun built = runCommand("cmake -S " + release + " -B " + build +
                                        " -DDEC_BUILD_VIEWER=OFF -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0 && cmake --build " + build +
                                        " --target grading -j2");
    INFO(built.output.substr(built.output.size() > 4000 ? built.output.size() - 4000 : 0));
    REQUIRE(built.exitStatus == 0);
    CHECK(built.output.find("reference solutions: OFF") != std::string::npos);
    const std::string grade = build + "/bin/grade";
    const GradeRun graded = runGrade(grade, "");
    INFO(graded.output);
    if (visible == 0) {
        CHECK(graded.exitStatus == 2);
        CHECK(graded.output.find("no specs found") != std::string::npos);
    } else {
        CHECK(graded.exitStatus == 1);
        REQUIRE(graded.summary.is_object());
        CHECK(graded.summary["environment"]["mode"] == "cumulative");
        CHECK(graded.summary["tests"].size() == visible);
        CHECK(graded.summary["score"] == 0.0);
        for (const auto& t : graded.summary["tests"]) {
            INFO(t["id"]);
            CHECK(t["status"] == "not implemented");
        }
    }
    for (const char* refused : {"--reference", "--isolated"}) {
        const CommandRun r = runCommand(grade + " " + refused);
        CHECK(r.exitStatus == 2);
        CHECK(r.output.find("not part of a student release") != std::string::npos);
    }

    // The same release as a tarball.
    const CommandRun tarball = runCommand("DEC_BUILD=" + std::string(DEC_BINARY_DIR) + " " + kSource + "/scripts/make-student-release " + folder +
                                          "/course-release.tar.gz && tar -tzf " + folder + "/course-release.tar.gz");
    CHECK(tarball.exitStatus == 0);
    CHECK(tarball.output.find("course-release/CMakeLists.txt") != std::string::npos);
    CHECK(tarball.output.find("course-release/assignments/") != std::string::npos);
    CHECK(tarball.output.find("/solutions/") == std::string::npos);
    removeFolder(folder);
}
