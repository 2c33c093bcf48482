// Both ends of the scale: the reference solutions pass every shipped test, and the untouched
// stubs score 0 with every test "not implemented" and nothing crashing.

#include "grader/GraderRun.h"

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <fstream>
#include <map>
#include <sstream>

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

TEST_CASE("the convergence checks hand their error table to the summary and to grade --plot", "[grader][reference][plot]")
{
    const std::string svg = temporaryPath("convergence.svg");
    const GradeRun run = runGrade(binary("grade"), "--reference --assignment ch06 --test poisson-convergence --plot " + svg);
    INFO(run.output);
    CHECK(run.exitStatus == 0);
    const nlohmann::json* test = findTest(run.summary, "poisson-convergence");
    REQUIRE(test);
    const nlohmann::json& points = (*test)["measurements"]["points"];
    REQUIRE(points.size() == 5);  // icosphere-1 .. icosphere-5
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
        // Halving the edges divides a second-order error by about 4.
        CHECK(points[k + 1]["x"].get<double>() < 0.6 * points[k]["x"].get<double>());
        CHECK(points[k + 1]["y"].get<double>() < 0.35 * points[k]["y"].get<double>());
    }
    std::ifstream in(svg);
    std::stringstream text;
    text << in.rdbuf();
    CHECK(text.str().find("<polyline") != std::string::npos);
    CHECK(text.str().find(">icosphere-5<") != std::string::npos);
    std::remove(svg.c_str());

    const GradeRun none = runGrade(binary("grade"), "--reference --assignment ch06 --test dual-areas --plot " + svg);
    CHECK(none.exitStatus == 2);
    CHECK(none.output.find("none of the selected tests measured a convergence table") != std::string::npos);
    const GradeRun two = runGrade(binary("grade"), "--reference --assignment ch06 --test poisson-convergence --test area-refinement --plot " + svg);
    CHECK(two.exitStatus == 2);
    CHECK(two.output.find("2 of the selected tests measured a convergence table") != std::string::npos);
}

TEST_CASE("the folder given with --work is created, or grade says why it cannot be", "[grader][work]")
{
    const std::string parent = temporaryPath("work");
    const std::string nested = parent + "/one/two";
    const GradeRun run = runGrade(binary("grade"), "--reference --assignment ch05-normals --test equal-unit --keep-work --work " + nested);
    INFO(run.output);
    CHECK(run.exitStatus == 0);
    struct stat info {};
    CHECK((stat(nested.c_str(), &info) == 0 && S_ISDIR(info.st_mode)));
    std::system(("rm -rf " + parent).c_str());

    const GradeRun refused = runGrade(binary("grade"), "--reference --assignment ch05-normals --work /proc/self/no/such");
    CHECK(refused.exitStatus == 2);
    CHECK(refused.output.find("--work /proc/self/no/such: cannot create it") != std::string::npos);
}
