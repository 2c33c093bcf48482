// Runner tasks for the batch-grading tests: each calls one exercise of the framework (so a
// submission's code decides the outcome) and compares it with the same quantity computed here
// from the vertex positions alone. The value is 42 when they agree, 41 when they do not (the
// selftest_value check of grade-selftest then passes or fails). Only in the test grader kit.

#include <grader/Task.h>

#include <dec/Mesh.h>

#include <cmath>
#include <vector>

namespace {

using dec::grader::TaskContext;

void agreement(TaskContext& t, bool agrees) { t.out.put("value", std::vector<double>{agrees ? 42.0 : 41.0}); }

}  // namespace

DEC_RUNNER_TASK("batchtest.cotan", [](TaskContext& t) {
    bool agrees = true;
    for (dec::HalfEdge h : t.mesh.halfedges()) {
        double expected = 0.0;
        if (!h.onBoundary()) {
            const dec::Vector3 u = h.next().next().vector(), v = -h.next().vector();
            expected = u.dot(v) / u.cross(v).norm();
        }
        if (!(std::abs(h.cotan() - expected) <= 1e-12)) agrees = false;
    }
    agreement(t, agrees);
});

DEC_RUNNER_TASK("batchtest.area", [](TaskContext& t) {
    bool agrees = true;
    for (dec::Face f : t.mesh.faces()) {
        const dec::HalfEdge h = f.halfedge();
        const double expected = 0.5 * h.vector().cross(-h.next().next().vector()).norm();
        if (!(std::abs(f.area() - expected) <= 1e-12)) agrees = false;
    }
    agreement(t, agrees);
});
