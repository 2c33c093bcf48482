// Chapter 6, Coding 5: the scalar Poisson problem Δφ = ρ, i.e. L φ = −M (ρ − ρ̄).

#include "TestSupport.h"
#include "test_ch06_support.h"

#include <dec/MeshGenerators.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace dec;

namespace {

// A density made of spherical harmonics of degrees 2 and 3 (real parts, unnormalized) and the
// exact solution of Δφ = ρ on the unit sphere, −Y_l / (l(l+1)) term by term.
double harmonicDensity(const Vector3& p) { return p.x() * p.y() + (5.0 * p.z() * p.z() * p.z() - 3.0 * p.z()); }
double harmonicPotential(const Vector3& p) { return -p.x() * p.y() / 6.0 - (5.0 * p.z() * p.z() * p.z() - 3.0 * p.z()) / 12.0; }

VertexData<double> sample(const Mesh& m, double (*f)(const Vector3&))
{
    VertexData<double> values(static_cast<std::size_t>(m.nVertices()));
    for (Vertex v : m.vertices()) values[v] = f(v.position());
    return values;
}

VertexData<double> solve(Mesh& m, const VertexData<double>& rho)
{
    m.indexVertices();
    VertexData<double> phi;
    m.solveScalarPoissonProblem(rho, phi);
    REQUIRE(static_cast<int>(phi.size()) == m.nVertices());
    return phi;
}

double weightedMean(const DenseVector<double>& area, const DenseVector<double>& u) { return area.dot(u) / area.sum(); }

}  // namespace

TEST_CASE("Coding 5: spherical-harmonic density converges to −Y/(l(l+1)) at second order", "[ch06][coding5]")
{
    std::vector<double> error, edge;
    for (int n : {2, 4, 8, 16, 32}) {
        Mesh m = generate::icosphere(n);
        const DenseVector<double> phi = toVector(solve(m, sample(m, harmonicDensity)));
        DenseVector<double> exact = toVector(sample(m, harmonicPotential));
        const DenseVector<double> area = test::barycentricAreas(m);
        exact.array() -= weightedMean(area, exact);  // φ is defined up to a constant
        const DenseVector<double> difference = phi - exact;
        error.push_back(std::sqrt(difference.dot(area.asDiagonal() * difference)));
        edge.push_back(m.meanEdgeLength());
    }
    std::string report;
    for (std::size_t k = 0; k + 1 < error.size(); ++k) {
        const double order = std::log(error[k] / error[k + 1]) / std::log(edge[k] / edge[k + 1]);
        report += " " + std::to_string(order);
        INFO("frequency " << (2 << k) << " -> " << (4 << k) << ": L2 error " << error[k] << " -> " << error[k + 1]);
        CHECK(order > 1.8);
        CHECK(order < 2.3);
    }
    WARN("Poisson on icospheres 2..32: area-weighted L2 errors " << error[0] << " ... " << error.back()
                                                                  << ", measured orders" << report);
    CHECK(error.back() < 1e-3);
}

TEST_CASE("Coding 5: the residual L φ + M(ρ − ρ̄) vanishes and φ has area-weighted mean 0", "[ch06][coding5]")
{
    for (Mesh m : {generate::noisySphere(8, 0.1, 5), generate::torus(2.0, 0.7, 20, 10), generate::disk(6),
                   generate::hemisphere(6)}) {
        VertexData<double> rho(static_cast<std::size_t>(m.nVertices()));
        for (Vertex v : m.vertices()) rho[v] = std::cos(4.0 * v.position().x()) + v.position().z() + 0.5;  // has a mean
        const DenseVector<double> phi = toVector(solve(m, rho));
        const SparseMatrix<double> L = test::cotanLaplacianByAngles(m);
        const DenseVector<double> area = test::barycentricAreas(m);
        DenseVector<double> centred = toVector(rho);
        centred.array() -= weightedMean(area, centred);
        const DenseVector<double> b = -(area.asDiagonal() * centred);
        CHECK((L * phi - b).norm() <= 1e-10 * b.norm());
        CHECK(std::abs(weightedMean(area, phi)) <= 1e-12 * phi.cwiseAbs().maxCoeff());
    }
}

TEST_CASE("Coding 5: a constant added to ρ does not change φ", "[ch06][coding5]")
{
    Mesh m = generate::noisySphere(6, 0.1, 2);
    const VertexData<double> rho = sample(m, harmonicDensity);
    VertexData<double> shifted = rho;
    for (double& x : shifted) x += 3.0;
    const DenseVector<double> phi = toVector(solve(m, rho)), phiShifted = toVector(solve(m, shifted));
    CHECK((phi - phiShifted).cwiseAbs().maxCoeff() <= 1e-10 * phi.cwiseAbs().maxCoeff());
}

TEST_CASE("Coding 5: a positive point charge sits at the minimum of φ (Δφ = ρ, Δ ≤ 0)", "[ch06][coding5]")
{
    Mesh m = generate::icosphere(8);
    const int plus = 17, minus = 250;
    VertexData<double> rho(static_cast<std::size_t>(m.nVertices()), 0.0);
    rho[static_cast<std::size_t>(plus)] = 1.0 / m.vertex(plus).dualArea();
    rho[static_cast<std::size_t>(minus)] = -1.0 / m.vertex(minus).dualArea();
    const DenseVector<double> phi = toVector(solve(m, rho));
    Eigen::Index lowest = 0, highest = 0;
    phi.minCoeff(&lowest);
    phi.maxCoeff(&highest);
    CHECK(lowest == plus);
    CHECK(highest == minus);
}

TEST_CASE("Coding 5: a mesh with two components gets a solution on each", "[ch06][coding5]")
{
    Mesh m = test::disjointUnion(generate::icosphere(4), generate::noisySphere(4, 0.1, 9), Vector3(3, 0, 0));
    REQUIRE(m.connectedComponents() == 2);
    VertexData<double> rho(static_cast<std::size_t>(m.nVertices()));
    for (Vertex v : m.vertices()) rho[v] = v.position().x() + v.position().y() * v.position().y();
    const DenseVector<double> phi = toVector(solve(m, rho));
    const SparseMatrix<double> L = test::cotanLaplacianByAngles(m);
    const DenseVector<double> area = test::barycentricAreas(m);
    const int split = generate::icosphere(4).nVertices();
    DenseVector<double> b(m.nVertices());
    for (auto [first, count] : {std::pair<int, int>{0, split}, std::pair<int, int>{split, m.nVertices() - split}}) {
        const DenseVector<double> a = area.segment(first, count);
        const DenseVector<double> r = toVector(rho).segment(first, count);
        b.segment(first, count) = -(a.asDiagonal() * (r.array() - weightedMean(a, r)).matrix());
        CHECK(std::abs(weightedMean(a, phi.segment(first, count))) <= 1e-12 * phi.cwiseAbs().maxCoeff());
    }
    CHECK((L * phi - b).norm() <= 1e-10 * b.norm());
}
