// Spec validation: every mistake an instructor can make is reported with the file and the JSON
// path, before anything runs.

#include "engine/Spec.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <unistd.h>

using namespace dec::grader;

namespace {

std::string writeSpec(const std::string& text)
{
    static int n = 0;
    const std::string path = "/tmp/dec-spec-test-" + std::to_string(getpid()) + "-" + std::to_string(++n) + ".json";
    std::ofstream(path) << text;
    return path;
}

// The message loadSpec throws for `text`, or "" when it loads.
std::string specError(const std::string& text)
{
    const std::string path = writeSpec(text);
    const MeshCatalog meshes(DEC_SOURCE_DIR);
    try {
        loadSpec(path, meshes);
    } catch (const SpecError& e) {
        std::remove(path.c_str());
        std::string message = e.what();
        REQUIRE(message.rfind(path + ": ", 0) == 0);  // always starts with the file
        return message.substr(path.size() + 2);
    }
    std::remove(path.c_str());
    return "";
}

std::string withTest(const std::string& fields)
{
    return R"({"assignment": "a", "tests": [{"id": "t", "exercise": "Coding 1", "check": "matrix_expression",
               "meshes": ["tests/data/octahedron.obj"], "params": {"expression": "L", "property": "symmetric"})" +
           fields + "}]}";
}

}  // namespace

TEST_CASE("a valid spec loads with defaults applied", "[grader][spec]")
{
    const std::string path = writeSpec(R"({"assignment": "a", "defaults": {"points": 3, "timeout_s": 7},
        "tests": [{"id": "t", "exercise": "Coding 1", "check": "matrix_expression", "meshes": ["tests/data/octahedron.obj"],
                   "params": {"expression": "d1*d0", "property": "zero"}, "visibility": "hidden"}]})");
    const AssignmentSpec spec = loadSpec(path, MeshCatalog(DEC_SOURCE_DIR));
    std::remove(path.c_str());
    REQUIRE(spec.tests.size() == 1);
    CHECK(spec.tests[0].points == 3);
    CHECK(spec.tests[0].timeoutSeconds == 7);
    CHECK(spec.tests[0].visibility == "hidden");
}

TEST_CASE("spec errors name the JSON path", "[grader][spec]")
{
    CHECK(specError("{not json").find("not valid JSON") != std::string::npos);
    CHECK(specError(R"({"tests": []})") == "/: missing field \"assignment\"");
    CHECK(specError(R"({"assignment": "a", "tests": {}})") == "/tests: expected an array of tests");
    CHECK(specError(R"({"assignment": "a", "colour": 1, "tests": []})") == "/colour: unknown field");
    CHECK(specError(withTest(R"(, "points": "two")")) == "/tests/0/points: expected a number, found string");
    CHECK(specError(withTest(R"(, "points": -1)")).find("/tests/0/points: must be at least") == 0);
    CHECK(specError(withTest(R"(, "visibility": "secret")")).find("/tests/0/visibility: must be one of") == 0);
    CHECK(specError(withTest(R"(, "timeout_s": 0)")).find("/tests/0/timeout_s: must be greater than") == 0);
    CHECK(specError(withTest(R"(, "pointz": 1)")) == "/tests/0/pointz: unknown field");
    CHECK(specError(R"({"assignment": "a", "tests": [{"id": "t", "exercise": "Coding 1", "check": "no_such_check", "meshes": ["tests/data/octahedron.obj"]}]})")
              .find("/tests/0/check: unknown check \"no_such_check\" (known: ") == 0);
    CHECK(specError(R"({"assignment": "a", "tests": [{"id": "t", "exercise": "Coding 1", "check": "matrix_expression", "meshes": ["no-such-mesh"],
                       "params": {"expression": "L", "property": "zero"}}]})")
              .find("/tests/0/meshes/0: unknown mesh \"no-such-mesh\"") == 0);
    CHECK(specError(R"({"assignment": "a", "tests": [{"id": "t", "check": "matrix_expression", "meshes": ["tests/data/octahedron.obj"]}]})") ==
          "/tests/0: missing field \"exercise\"");
}

TEST_CASE("check parameters are validated against the check kind", "[grader][spec]")
{
    const auto spec = [](const std::string& params) {
        return R"({"assignment": "a", "tests": [{"id": "t", "exercise": "Coding 1", "check": "matrix_expression",
                   "meshes": ["tests/data/octahedron.obj"], "params": )" + params + "}]}";
    };
    CHECK(specError(spec(R"({"expression": "L"})")).find("/tests/0/params: missing parameter \"property\"") == 0);
    CHECK(specError(spec(R"({"expression": 3, "property": "zero"})")) == "/tests/0/params/expression: expected a string");
    CHECK(specError(spec(R"({"expression": "L", "property": "zero", "colour": 1})")) ==
          "/tests/0/params/colour: check \"matrix_expression\" has no parameter \"colour\"");
    CHECK(specError(spec(R"({"expression": "L", "property": "round"})")).find("unknown property 'round'") != std::string::npos);
    CHECK(specError(spec(R"({"expression": "L * (d0", "property": "zero"})")).find("missing ')'") != std::string::npos);
    CHECK(specError(spec(R"({"expression": "Q", "property": "zero"})")).find("unknown operator 'Q'") != std::string::npos);
}

TEST_CASE("duplicate test ids are refused", "[grader][spec]")
{
    CHECK(specError(R"({"assignment": "a", "tests": [
        {"id": "t", "exercise": "Coding 1", "check": "matrix_expression", "meshes": ["tests/data/octahedron.obj"], "params": {"expression": "L", "property": "zero"}},
        {"id": "t", "exercise": "Coding 1", "check": "matrix_expression", "meshes": ["tests/data/octahedron.obj"], "params": {"expression": "L", "property": "zero"}}]})") ==
          "/tests/1/id: duplicate test id \"t\"");
}
