// Checks for the selftest tasks, linked only into grade-selftest.

#include <grader/Check.h>

namespace dec::grader {
namespace {

CheckOutcome valueIs(const CheckInput& in, const MeshRun& run)
{
    const double want = in.params.value("expect", 42.0);
    const double got = run.data.dense("value")(0, 0);
    return got == want ? CheckOutcome::pass() : CheckOutcome::fail("value is " + std::to_string(got) + ", expected " + std::to_string(want));
}

CheckOutcome contained(const CheckInput&, const MeshRun& run)
{
    return run.data.dense("escaped")(0, 0) == 0.0 ? CheckOutcome::pass() : CheckOutcome::fail("the sandbox let it through");
}

}  // namespace

DEC_CHECK({"selftest_value", "", "value equals params.expect", {{"expect", ParamType::Number, false, ""}, {"task", ParamType::String, true, ""},
           {"path", ParamType::String, false, ""}},
           MeshRequirement::Any, nullptr, valueIs, nullptr});
DEC_CHECK({"selftest_contained", "", "the attempt was refused", {{"task", ParamType::String, true, ""}, {"path", ParamType::String, false, ""}},
           MeshRequirement::Any, nullptr, contained, nullptr});

}  // namespace dec::grader
