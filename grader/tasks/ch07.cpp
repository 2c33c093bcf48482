// Chapter 7 runner tasks: the conformal energy (operator E_C), residual, smallestEig and the
// flattening. They call the exercise code and record what it returns; the judge checks it.

#include "../checks/ch07_inputs.h"

#include <grader/Task.h>

#include <dec/ConformalParameterization.h>
#include <dec/NotImplemented.h>

namespace {

using namespace dec;
using namespace dec::grader;

// Coding 8, for the matrix checks: E_C in vertex order.
void conformalEnergy(TaskContext& t, const std::string& name)
{
    SparseMatrix<Complex> E;
    ConformalParameterization(t.mesh).buildEnergy(E);
    t.out.put(name, E);
}

// Coding 10: residual(A, x) for each test vector x of the matrix params.matrix.
template <class T>
void residuals(TaskContext& t, const std::string& kind)
{
    const SparseMatrix<T> A = ch07::testMatrix<T>(t.mesh, kind, t.seed);
    const std::vector<DenseMatrix<T>> xs = ch07::residualVectors<T>(A.rows(), t.seed);
    for (std::size_t k = 0; k < xs.size(); ++k) t.out.put("r" + std::to_string(k), residual<T>(A, xs[k]));
}

// Coding 9/11/13: smallestEig from a seeded start, with the number of factorizations it did.
// With params.expect_failure the task records whether it gave up (threw) instead.
template <class T>
void smallestEigenvector(TaskContext& t, const std::string& kind)
{
    const SparseMatrix<T> A = ch07::testMatrix<T>(t.mesh, kind, t.seed);
    const DenseMatrix<T> start = ch07::seededVector<T>(A.rows(), t.seed, 0);
    const int maxIterations = t.params.value("max_iterations", 1000);
    const long before = SparseFactor<T>::factorizationCount();
    if (t.params.value("expect_failure", false)) {
        try {
            const DenseMatrix<T> y = smallestEig<T>(A, start, 1e-12, maxIterations);
            t.out.put("y", y);
            t.out.putText("outcome", "returned");
        } catch (const NotImplemented&) {
            throw;
        } catch (const std::exception& e) {
            t.out.putText("outcome", std::string("threw: ") + e.what());
        }
    } else {
        t.out.put("y", smallestEig<T>(A, start, 1e-12, maxIterations));
    }
    t.out.put("factorizations", std::vector<int>{static_cast<int>(SparseFactor<T>::factorizationCount() - before)});
}

}  // namespace

DEC_OPERATOR("E_C", conformalEnergy);

DEC_RUNNER_TASK("ch07.residual", [](TaskContext& t) {
    const std::string kind = t.params.at("matrix").get<std::string>();
    if (ch07::isComplexMatrix(kind))
        residuals<Complex>(t, kind);
    else
        residuals<double>(t, kind);
});

DEC_RUNNER_TASK("ch07.smallest_eig", [](TaskContext& t) {
    const std::string kind = t.params.at("matrix").get<std::string>();
    if (ch07::isComplexMatrix(kind))
        smallestEigenvector<Complex>(t, kind);
    else
        smallestEigenvector<double>(t, kind);
});

// Coding 12 (and 13 through it): the flattening's texcoords as an n×2 matrix, whether
// hasTexcoords was set, and how many complex factorizations update() did.
DEC_RUNNER_TASK("ch07.flatten", [](TaskContext& t) {
    t.mesh.hasTexcoords = false;
    t.mesh.texcoord.fill(Vector2::Zero());
    const long before = SparseFactor<Complex>::factorizationCount();
    ConformalParameterization(t.mesh).update();
    const long factorizations = SparseFactor<Complex>::factorizationCount() - before;
    DenseMatrix<double> uv(t.mesh.nVertices(), 2);
    for (Vertex v : t.mesh.vertices()) uv.row(v.index()) = t.mesh.texcoord[v].transpose();
    t.out.put("texcoords", uv);
    t.out.put("has_texcoords", std::vector<int>{t.mesh.hasTexcoords ? 1 : 0});
    t.out.put("factorizations", std::vector<int>{static_cast<int>(factorizations)});
});
