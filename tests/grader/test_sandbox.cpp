// Every way a runner can misbehave fails only its own test, with the right status, and never
// the run; the sandbox refuses escapes; the results files stay the judge's.

#include "grader/GraderRun.h"

#include <catch2/catch.hpp>

#include <sys/stat.h>

using namespace dec::test;

namespace {

const GradeRun& selftestRun()
{
    static const GradeRun run = [] {
        const std::string spec = instantiateSpec(std::string(DEC_SOURCE_DIR) + "/tests/grader/specs/selftest.json");
        GradeRun r = runGrade(binary("grade-selftest"), "--spec " + spec + " --runner " + binary("grade-runner-selftest"));
        std::remove(spec.c_str());
        return r;
    }();
    return run;
}

std::string statusOf(const std::string& id)
{
    const nlohmann::json* t = findTest(selftestRun().summary, id);
    REQUIRE(t != nullptr);
    return (*t)["status"].get<std::string>();
}

std::string messageOf(const std::string& id) { return (*findTest(selftestRun().summary, id))["message"].get<std::string>(); }

}  // namespace

TEST_CASE("the judge survives every misbehaving runner and finishes the run", "[grader][sandbox]")
{
    const GradeRun& run = selftestRun();
    INFO(run.output);
    CHECK_FALSE(run.signalled);
    CHECK(run.exitStatus == 1);  // some tests fail, on purpose
    REQUIRE(run.summary.is_object());
    CHECK(run.summary["tests"].size() == 22);
}

TEST_CASE("each failure mode gets its own status and reason", "[grader][sandbox]")
{
    CHECK(statusOf("ok") == "passed");
    CHECK(statusOf("wrong") == "failed");
    CHECK(messageOf("wrong").find("Hint: Forty-two.") != std::string::npos);
    CHECK(statusOf("nan") == "failed");
    CHECK(messageOf("nan").find("NaN") != std::string::npos);
    CHECK(statusOf("segfault") == "crashed");
    CHECK(messageOf("segfault").find("segmentation fault") != std::string::npos);
    CHECK(statusOf("recursion") == "crashed");
    CHECK(statusOf("abort") == "crashed");
    CHECK(statusOf("loop") == "timed out");
    CHECK(statusOf("sleep") == "timed out");
    CHECK(statusOf("alloc") == "out of memory");
    CHECK(statusOf("exit0") == "exited early");
    CHECK(statusOf("_exit0") == "exited early");
    CHECK(statusOf("throw-int") == "crashed");
    CHECK(messageOf("throw-int").find("not a std::exception") != std::string::npos);
    CHECK(statusOf("throw-std") == "crashed");
    CHECK(messageOf("throw-std").find("index 99 out of range") != std::string::npos);
    CHECK(statusOf("not-implemented") == "not implemented");
    CHECK(messageOf("not-implemented").find("Coding 99: Selftest::stub") != std::string::npos);
    CHECK(statusOf("close-stdio") == "passed");
}

TEST_CASE("printing or writing fake results changes nothing", "[grader][sandbox]")
{
    CHECK(statusOf("forge") == "failed");
    const nlohmann::json* forge = findTest(selftestRun().summary, "forge");
    CHECK((*forge)["score"] == 0);
    struct stat info {};
    CHECK(stat("/tmp/results.json", &info) != 0);
    const auto& gradescope = selftestRun().gradescope;
    REQUIRE(gradescope.is_object());
    CHECK(gradescope["score"].get<double>() == Approx(2.0 + 6.0));  // ok, close-stdio and the six contained escapes
}

TEST_CASE("the sandbox refuses escapes", "[grader][sandbox]")
{
    for (const char* id : {"fork", "kill-parent", "read-solutions", "read-specs", "exec-reference", "write-outside"}) {
        INFO(id << ": " << messageOf(id));
        CHECK(statusOf(id) == "passed");
    }
    struct stat info {};
    CHECK(stat((std::string(DEC_SOURCE_DIR) + "/hostile-was-here").c_str(), &info) != 0);
}
