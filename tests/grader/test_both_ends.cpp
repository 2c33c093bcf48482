// Both ends of the scale: the reference solutions pass every shipped test, and the untouched
// stubs score 0 with every test "not implemented" and nothing crashing.

#include "grader/GraderRun.h"

#include <catch2/catch.hpp>

#include <map>

using namespace dec::test;

TEST_CASE("grade --reference passes every shipped test", "[grader][reference]")
{
    const GradeRun run = runGrade(binary("grade"), "--reference");
    INFO(run.output);
    REQUIRE(run.summary.is_object());
    CHECK(run.exitStatus == 0);
    CHECK_FALSE(run.summary["tests"].empty());
    for (const auto& t : run.summary["tests"]) {
        INFO(t["assignment"].get<std::string>() << " " << t["id"].get<std::string>() << ": " << t["message"].get<std::string>());
        CHECK(t["status"] == "passed");
    }
    CHECK(run.summary["score"].get<double>() == Approx(run.summary["max_score"].get<double>()));
}

TEST_CASE("the untouched stubs score 0, every test not implemented", "[grader][stubs]")
{
    for (const char* mode : {"--cumulative", "--isolated"}) {
        const GradeRun run = runGrade(binary("grade"), mode);
        INFO(mode << "\n" << run.output);
        REQUIRE(run.summary.is_object());
        CHECK(run.exitStatus == 1);
        CHECK(run.summary["score"] == 0);
        for (const auto& t : run.summary["tests"]) {
            INFO(t["assignment"].get<std::string>() << " " << t["id"].get<std::string>() << ": " << t["message"].get<std::string>());
            CHECK(t["status"] == "not implemented");
        }
    }
}
