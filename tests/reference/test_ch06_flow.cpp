// Chapter 6, Codings 6 and 7: the flow operator M + hL and implicit mean curvature flow.

#include "TestSupport.h"
#include "test_ch06_support.h"

#include <dec/MeshGenerators.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace dec;

namespace {

// Distances of the vertices from their centroid: the mean, the spread (max − min) / mean and
// the relative root-mean-square deviation from the mean.
struct Radii {
    double mean = 0.0, spread = 0.0, deviation = 0.0;
};

Radii radii(const Mesh& m)
{
    Vector3 centroid = Vector3::Zero();
    for (const Vector3& p : m.position) centroid += p;
    centroid /= m.nVertices();
    double lo = 1e300, hi = 0.0, sum = 0.0;
    for (const Vector3& p : m.position) {
        const double r = (p - centroid).norm();
        lo = std::min(lo, r);
        hi = std::max(hi, r);
        sum += r;
    }
    Radii result;
    result.mean = sum / m.nVertices();
    result.spread = (hi - lo) / result.mean;
    double squares = 0.0;
    for (const Vector3& p : m.position) squares += std::pow((p - centroid).norm() - result.mean, 2);
    result.deviation = std::sqrt(squares / m.nVertices()) / result.mean;
    return result;
}

// The flow operator of the exercise code in vertex order.
SparseMatrix<double> flowOperatorInVertexOrder(Mesh& m, double h)
{
    m.indexVertices();
    SparseMatrix<double> A;
    m.buildFlowOperator(A, h);
    std::vector<Triplet<double>> t;
    std::vector<int> vertexOfRow(static_cast<std::size_t>(m.nVertices()));
    for (Vertex v : m.vertices()) vertexOfRow[static_cast<std::size_t>(m.vertexIndex[v])] = v.index();
    for (int k = 0; k < A.outerSize(); ++k)
        for (SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
            t.emplace_back(vertexOfRow[static_cast<std::size_t>(it.row())], vertexOfRow[static_cast<std::size_t>(it.col())], it.value());
    SparseMatrix<double> result(A.rows(), A.cols());
    result.setFromTriplets(t.begin(), t.end());
    return result;
}

}  // namespace

TEST_CASE("Coding 6: the flow operator is M + hL", "[ch06][coding6]")
{
    for (Mesh m : {generate::noisySphere(5, 0.1, 4), generate::hemisphere(5), generate::torus(2.0, 0.5, 12, 8)}) {
        for (double h : {0.0, 1e-3, 0.25, 10.0}) {
            INFO("h = " << h);
            const SparseMatrix<double> A = flowOperatorInVertexOrder(m, h);
            REQUIRE(A.rows() == m.nVertices());
            REQUIRE(A.cols() == m.nVertices());
            const SparseMatrix<double> M = diagonal<double>(test::barycentricAreas(m));
            const SparseMatrix<double> expected = M + h * test::cotanLaplacianByAngles(m);
            CHECK(maxAbs(SparseMatrix<double>(A - expected)) <= 1e-12 * maxAbs(expected));
        }
    }
}

TEST_CASE("Coding 7: one step solves (M + hL) f1 = M f0 with M, L at f0", "[ch06][coding7]")
{
    for (Mesh m : {generate::noisySphere(8, 0.1, 6), generate::hemisphere(6), generate::torus(2.0, 0.6, 24, 12)}) {
        const double h = 0.02;
        const DenseMatrix<double> f0 = test::positionMatrix(m);
        const DenseVector<double> area = test::barycentricAreas(m);
        const SparseMatrix<double> A = diagonal<double>(area) + h * test::cotanLaplacianByAngles(m);
        m.computeImplicitMeanCurvatureFlow(h, 1);
        const DenseMatrix<double> f1 = test::positionMatrix(m);
        const DenseMatrix<double> rhs = area.asDiagonal() * f0;
        CHECK((A * f1 - rhs).norm() <= 1e-10 * rhs.norm());
        CHECK((f1 - f0).norm() > 1e-3 * f0.norm());  // it moved
    }
}

TEST_CASE("Coding 7: a closed surface keeps its old-area-weighted centroid", "[ch06][coding7]")
{
    // 1ᵀL = 0, so 1ᵀ M0 f1 = 1ᵀ (M0 + hL0) f1 = 1ᵀ M0 f0.
    Mesh m = generate::noisySphere(8, 0.2, 8);
    for (Vector3& p : m.position) p += Vector3(0.3, -1.0, 2.0);
    const DenseVector<double> area = test::barycentricAreas(m);
    const Eigen::RowVector3d before = area.transpose() * test::positionMatrix(m);
    m.computeImplicitMeanCurvatureFlow(0.05, 1);
    const Eigen::RowVector3d after = area.transpose() * test::positionMatrix(m);
    CHECK((after - before).norm() <= 1e-12 * before.norm());
}

TEST_CASE("Coding 7: a sphere stays round, shrinks as backward Euler on dr/dt = −2/r predicts, loses area every step", "[ch06][coding7]")
{
    Mesh m = generate::icosphere(8);
    const double h = 0.01;
    double area = m.totalArea(), radiusSquared = 1.0;
    for (int step = 1; step <= 20; ++step) {
        m.computeImplicitMeanCurvatureFlow(h, 1);
        const Radii r = radii(m);
        INFO("step " << step << ": mean radius " << r.mean << ", spread " << r.spread);
        CHECK(m.totalArea() < area);
        CHECK(r.spread < 1e-2);
        // On a sphere of radius r, Δf = −2f/r², so a backward Euler step is r' = r / (1 + 2h/r²).
        radiusSquared /= (1.0 + 2.0 * h / radiusSquared) * (1.0 + 2.0 * h / radiusSquared);
        CHECK(r.mean == Approx(std::sqrt(radiusSquared)).epsilon(0.01));
        area = m.totalArea();
    }
}

TEST_CASE("Coding 7: steps = N is N single steps, with one factorization each", "[ch06][coding7]")
{
    const Mesh start = generate::noisySphere(6, 0.1, 12);
    Mesh once = start, stepwise = start;
    const long before = SparseFactor<double>::factorizationCount();
    once.computeImplicitMeanCurvatureFlow(0.01, 4);
    CHECK(SparseFactor<double>::factorizationCount() - before == 4);
    for (int k = 0; k < 4; ++k) stepwise.computeImplicitMeanCurvatureFlow(0.01, 1);
    for (Vertex v : start.vertices())
        CHECK((once.position[v] - stepwise.position[v]).norm() <= 1e-13);
}

TEST_CASE("Coding 7: the flow smooths a noisy sphere", "[ch06][coding7]")
{
    Mesh m = generate::noisySphere(16, 0.05, 21);
    const Radii start = radii(m);
    const double before = start.deviation;
    m.computeImplicitMeanCurvatureFlow(1e-3, 5);
    const double after = radii(m).deviation;
    // The noise is removed while the sphere itself barely shrinks, by (1 + 2h)^−5 in radius.
    CHECK(radii(m).mean == Approx(start.mean / std::pow(1.0 + 2e-3, 5)).epsilon(0.01));
    WARN("noisy sphere, 5 steps of h = 1e-3: relative rms radius deviation " << before << " -> " << after);
    CHECK(after < 0.5 * before);
}
