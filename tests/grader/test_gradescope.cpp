// results.json follows Gradescope's format, and a results file is written only by the judge.

#include "grader/GraderRun.h"

#include <catch2/catch.hpp>

#include <set>

using namespace dec::test;

TEST_CASE("Gradescope results.json has the documented fields and types", "[grader][gradescope]")
{
    const std::string spec = instantiateSpec(std::string(DEC_SOURCE_DIR) + "/tests/grader/specs/selftest.json");
    const GradeRun run = runGrade(binary("grade-selftest"), "--spec " + spec + " --runner " + binary("grade-runner-selftest") +
                                                                " --test ok --test wrong --test segfault");
    std::remove(spec.c_str());
    INFO(run.output);
    const nlohmann::json& g = run.gradescope;
    REQUIRE(g.is_object());
    CHECK(g["score"].is_number());
    CHECK(g["score"] == 1.0);
    CHECK(g["execution_time"].is_number());
    CHECK(g["output"].is_string());
    REQUIRE(g["tests"].size() == 3);
    const std::set<std::string> visibilities = {"visible", "hidden", "after_due_date", "after_published"};
    for (const auto& t : g["tests"]) {
        CHECK(t["name"].is_string());
        CHECK(t["number"].is_string());
        CHECK(t["score"].is_number());
        CHECK(t["max_score"].is_number());
        CHECK((t["status"] == "passed" || t["status"] == "failed"));
        CHECK(t["output"].is_string());
        CHECK(visibilities.count(t["visibility"].get<std::string>()) == 1);
        CHECK(t["tags"].is_array());
    }
    CHECK(g["tests"][0]["status"] == "passed");
    CHECK(g["tests"][1]["status"] == "failed");
    CHECK(g["tests"][2]["output"].get<std::string>().find("segmentation fault") != std::string::npos);
    CHECK(run.exitStatus == 1);
}

TEST_CASE("grade exits 0 only when every selected test passed", "[grader][cli]")
{
    const std::string spec = instantiateSpec(std::string(DEC_SOURCE_DIR) + "/tests/grader/specs/selftest.json");
    const GradeRun pass = runGrade(binary("grade-selftest"), "--spec " + spec + " --runner " + binary("grade-runner-selftest") + " --test ok");
    const GradeRun unknown = runGrade(binary("grade-selftest"), "--spec " + spec + " --test nope");
    std::remove(spec.c_str());
    CHECK(pass.exitStatus == 0);
    CHECK(unknown.exitStatus == 2);
    CHECK(unknown.output.find("no test with id nope") != std::string::npos);
}
