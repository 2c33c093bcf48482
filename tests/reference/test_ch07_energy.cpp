// Coding 8: the conformal energy matrix E, with E_C(z) = zᴴ E z = E_D(z) − A(z).

#include "TestSupport.h"
#include "test_ch07_support.h"

#include <catch2/catch.hpp>

using namespace dec;

namespace {

SparseMatrix<Complex> energyOf(Mesh& mesh)
{
    SparseMatrix<Complex> E;
    ConformalParameterization(mesh).buildEnergy(E);
    return E;
}

std::vector<std::pair<std::string, Mesh>> testMeshes()
{
    return {{"disk(5)", generate::disk(5)},
            {"curvedPatch(5, 1)", generate::curvedPatch(5, 1.0)},
            {"hemisphere(5)", generate::hemisphere(5)},
            {"warped flat disk", test::warpedFlatDisk(4)}};
}

}  // namespace

TEST_CASE("E_C is Hermitian, positive semidefinite, with the constants in its kernel", "[ch07][energy]")
{
    for (auto& [name, mesh] : testMeshes()) {
        INFO(name);
        const SparseMatrix<Complex> E = energyOf(mesh);
        REQUIRE(E.rows() == mesh.nVertices());
        REQUIRE(E.cols() == mesh.nVertices());
        const SparseMatrix<Complex> asymmetry = E - SparseMatrix<Complex>(E.adjoint());
        CHECK(asymmetry.norm() <= 1e-13 * E.norm());
        const DenseMatrix<Complex> ones = DenseMatrix<Complex>::Ones(mesh.nVertices(), 1);
        CHECK((E * ones).cwiseAbs().maxCoeff() <= 1e-12);
        const auto eig = test::denseEigen(E);
        REQUIRE(eig.info() == Eigen::Success);
        const double largest = eig.eigenvalues().maxCoeff();
        CHECK(eig.eigenvalues().minCoeff() >= -1e-12 * largest);
        CHECK(std::abs(eig.eigenvalues()[0]) <= 1e-12 * largest);  // the constants
    }
}

TEST_CASE("E_C entries: ¼ of the cotan weights off the diagonal, ±ı/4 on boundary edges", "[ch07][energy]")
{
    Mesh mesh = generate::curvedPatch(4, 1.5);
    const SparseMatrix<Complex> E = energyOf(mesh);
    for (Edge e : mesh.edges()) {
        const int i = e.halfedge().vertex().index(), j = e.halfedge().tipVertex().index();
        INFO("edge " << e.index() << " (" << i << ", " << j << ")");
        CHECK(E.coeff(i, j).real() == Approx(-0.25 * test::cotanSum(mesh, e)).margin(1e-12));
        // Imaginary part: +1/4 at (a, b) when the interior halfedge a→b runs along the boundary.
        double expectedImaginary = 0.0;
        if (e.halfedge().flip().onBoundary()) expectedImaginary = 0.25;
        if (e.halfedge().onBoundary()) expectedImaginary = -0.25;
        CHECK(E.coeff(i, j).imag() == Approx(expectedImaginary).margin(1e-14));
    }
    // Vertices not joined by an edge get nothing.
    int nonzeros = 0;
    for (int k = 0; k < E.outerSize(); ++k)
        for (SparseMatrix<Complex>::InnerIterator it(E, k); it; ++it)
            if (std::abs(it.value()) > 0.0) ++nonzeros;
    CHECK(nonzeros <= mesh.nVertices() + 2 * mesh.nEdges());
}

TEST_CASE("E_C vanishes on the identity map of a flat disk and is twice the area on its mirror image", "[ch07][energy]")
{
    for (Mesh mesh : {generate::disk(6), test::warpedFlatDisk(5)}) {
        const SparseMatrix<Complex> E = energyOf(mesh);
        const DenseMatrix<Complex> z = test::planarCoordinates(mesh);
        const double area = mesh.totalArea();
        // A conformal map: E_D = A = area, so E_C = 0, and as E ≥ 0 also E z = 0.
        CHECK((E * z).norm() <= 1e-12 * z.norm());
        CHECK(std::abs(test::quadraticForm(E, z)) <= 1e-12 * area);
        // The reflection z̄ reverses orientation: E_D = area, A = −area, E_C = 2·area.
        CHECK(test::quadraticForm(E, z.conjugate()) == Approx(2.0 * area).epsilon(1e-12));
    }
}

TEST_CASE("zᴴ E z equals the Dirichlet energy minus the signed area, computed from scratch", "[ch07][energy]")
{
    Mesh mesh = generate::hemisphere(5);
    const SparseMatrix<Complex> E = energyOf(mesh);
    // A few maps: the projection x + iy, a non-holomorphic map, and a rotated copy with an offset.
    const DenseMatrix<Complex> projection = test::planarCoordinates(mesh);
    DenseMatrix<Complex> wavy(mesh.nVertices(), 1);
    for (Vertex v : mesh.vertices()) {
        const Vector3& p = mesh.position[v];
        wavy(v.index(), 0) = Complex(p.x() + 0.3 * p.z() * p.z(), std::sin(2.0 * p.y()) + p.x() * p.z());
    }
    const DenseMatrix<Complex> rotated = (projection * Complex(0.6, 0.8)).array() + Complex(2.0, -1.0);
    for (const DenseMatrix<Complex>& z : {projection, wavy, rotated}) {
        const double expected = test::dirichletEnergy(mesh, z) - test::signedImageArea(mesh, z);
        CHECK(test::quadraticForm(E, z) == Approx(expected).epsilon(1e-11));
    }
    // The projection of the hemisphere covers the unit disk once, counter-clockwise.
    CHECK(test::signedImageArea(mesh, projection) > 0.0);
}
