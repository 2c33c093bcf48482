// Chapter 8, Coding 18-19: closed 1-forms of generators and harmonic bases.

#include "TestSupport.h"
#include "checks/IndependentHomology.h"
#include "test_ch08_meshes.h"

#include <dec/HarmonicBases.h>
#include <dec/MeshGenerators.h>
#include <dec/TreeCotree.h>

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>

using namespace dec;

namespace {

void checkHarmonicBases(const Mesh& m, int genus)
{
    TreeCotree tc(m);
    tc.build();
    HarmonicBases hb(m);
    SparseMatrix<double> d1;
    ExteriorDerivative1Form<double>::build(m, d1);

    // Coding 18: the closed 1-form of each generator is the loop's chain: closed, integer valued.
    for (const DualLoop& loop : tc.generators) {
        const DenseVector<double> omega = hb.buildClosedPrimalOneForm(loop);
        REQUIRE(omega.size() == m.nEdges());
        CHECK(DenseVector<double>(d1 * omega).cwiseAbs().maxCoeff() == 0.0);
        DenseVector<double> chain = DenseVector<double>::Zero(m.nEdges());
        for (HalfEdge h : loop) chain[h.edge().index()] += h.index() % 2 == 0 ? 1.0 : -1.0;
        CHECK((omega - chain).cwiseAbs().maxCoeff() == 0.0);
    }

    // Coding 19: 2g forms, closed and co-closed, one factorization for all of them.
    std::vector<DenseVector<double>> bases;
    const long before = SparseFactor<double>::factorizationCount();
    hb.build(tc.generators, bases);
    CHECK(SparseFactor<double>::factorizationCount() - before == 1);
    CHECK_FALSE(hb.laplacian.empty());
    REQUIRE(static_cast<int>(bases.size()) == 2 * genus);
    const SparseMatrix<double> codifferential = hb.d0.transpose() * hb.star1;
    for (const DenseVector<double>& gamma : bases) {
        const double scale = gamma.cwiseAbs().maxCoeff();
        CHECK(scale > 0.0);
        CHECK(DenseVector<double>(d1 * gamma).cwiseAbs().maxCoeff() <= 1e-10 * scale);
        CHECK(DenseVector<double>(codifferential * gamma).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    }
    if (genus == 0) return;
    // Well conditioned Gram matrix in the star1 inner product: a basis, not nearly dependent forms.
    DenseMatrix<double> gram(2 * genus, 2 * genus);
    for (int i = 0; i < 2 * genus; ++i)
        for (int j = 0; j < 2 * genus; ++j)
            gram(i, j) = bases[static_cast<std::size_t>(i)].dot(hb.star1 * bases[static_cast<std::size_t>(j)]);
    const Eigen::SelfAdjointEigenSolver<DenseMatrix<double>> eig(gram);
    CHECK(eig.eigenvalues().minCoeff() > 0.0);
    CHECK(eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff() < 1e4);
    // Each harmonic form keeps its closed form's periods: the intersection numbers with primal loops.
    const auto primal = grader::primalHomologyBasis(m);
    const DenseMatrix<double> M = grader::intersectionMatrix(m, primal, tc.generators);
    for (std::size_t i = 0; i < primal.size(); ++i)
        for (std::size_t j = 0; j < bases.size(); ++j)
            CHECK(grader::integratePrimal(primal[i], bases[j]) ==
                  Approx(M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j))).margin(1e-9));
}

}  // namespace

TEST_CASE("harmonic bases of a sphere: none, and the Laplacian is still factored", "[ch08][harmonic]")
{
    checkHarmonicBases(generate::icosphere(3), 0);
}

TEST_CASE("harmonic bases of a torus", "[ch08][harmonic]") { checkHarmonicBases(generate::torus(2.0, 0.7, 24, 12), 1); }

TEST_CASE("harmonic bases of genus 2 and 3 surfaces", "[ch08][harmonic]")
{
    checkHarmonicBases(test::holedPlate(2, 2), 2);
    checkHarmonicBases(test::holedPlate(3), 3);
    checkHarmonicBases(generate::genusSurface(2, 1), 2);
}

TEST_CASE("harmonic bases reuse a factored Laplacian", "[ch08][harmonic]")
{
    const Mesh m = generate::torus(2.0, 0.7, 10, 8);
    TreeCotree tc(m);
    tc.build();
    HarmonicBases hb(m);
    std::vector<DenseVector<double>> first, second;
    hb.build(tc.generators, first);
    const long before = SparseFactor<double>::factorizationCount();
    hb.build(tc.generators, second);
    CHECK(SparseFactor<double>::factorizationCount() == before);
    REQUIRE(second.size() == 2);
    CHECK((first[0] - second[0]).cwiseAbs().maxCoeff() == 0.0);
}
