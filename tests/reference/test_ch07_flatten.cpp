// Coding 12 (and everything under it): conformal flattening of disks.

#include "TestSupport.h"
#include "test_ch07_support.h"

#include <catch2/catch.hpp>

#include <iostream>

using namespace dec;

namespace {

std::vector<Vector2> texcoords(const Mesh& mesh) { return mesh.texcoord.raw(); }

DistortionSummary flattenAndMeasure(Mesh& mesh)
{
    ConformalParameterization(mesh).update();
    return summarizeDistortion(mesh, mesh.texcoord);
}

}  // namespace

TEST_CASE("update writes the unit, zero-mean eigenvector into the texcoords, factoring once", "[ch07][flatten]")
{
    Mesh mesh = generate::hemisphere(6);
    mesh.texcoord.fill(Vector2(7.0, 7.0));
    const long before = SparseFactor<Complex>::factorizationCount();
    ConformalParameterization(mesh).update();
    CHECK(SparseFactor<Complex>::factorizationCount() - before == 1);
    CHECK(mesh.hasTexcoords);
    DenseMatrix<Complex> z(mesh.nVertices(), 1);
    for (Vertex v : mesh.vertices()) {
        REQUIRE(mesh.texcoord[v].allFinite());
        z(v.index(), 0) = Complex(mesh.texcoord[v].x(), mesh.texcoord[v].y());
    }
    CHECK(z.norm() == Approx(1.0).epsilon(1e-12));
    CHECK(std::abs(z.mean()) <= 1e-12);
    // (Re z, Im z), not another pairing: compare with the eigenvector computed here.
    SparseMatrix<Complex> E;
    ConformalParameterization(mesh).buildEnergy(E);
    const auto eig = test::denseEigen(E);
    CHECK(test::alignment<Complex>(z, DenseMatrix<Complex>(eig.eigenvectors().col(1))) >= 1.0 - 1e-9);
    CHECK(test::quadraticForm(E, z) == Approx(eig.eigenvalues()[1]).epsilon(1e-9));
}

TEST_CASE("a flat disk is flattened to itself up to a similarity", "[ch07][flatten]")
{
    for (Mesh mesh : {generate::disk(8), test::warpedFlatDisk(7)}) {
        ConformalParameterization(mesh).update();
        const SimilarityFit fit = fitSimilarity(test::planarPoints(mesh), texcoords(mesh));
        INFO("similarity fit: max error " << fit.maxError << " at vertex " << fit.worstPoint << ", scale "
                                          << std::abs(fit.a));
        CHECK(fit.relativeMaxError() <= 1e-8);
        CHECK(std::abs(fit.a) > 0.0);
    }
}

TEST_CASE("a flat disk in a tilted plane is flattened to its in-plane coordinates", "[ch07][flatten]")
{
    Mesh mesh = generate::disk(6);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vector3(1.0, 2.0, 0.5).normalized()).toRotationMatrix();
    std::vector<Vector2> inPlane;
    for (Vector3& p : mesh.position) {
        inPlane.emplace_back(p.x(), p.y());
        p = R * p + Vector3(0.3, -2.0, 1.0);
    }
    ConformalParameterization(mesh).update();
    CHECK(fitSimilarity(inPlane, texcoords(mesh)).relativeMaxError() <= 1e-8);
}

TEST_CASE("normalizeTexcoords centres the map and puts the farthest vertex at distance 1", "[ch07][flatten]")
{
    Mesh mesh = generate::disk(6);
    const std::vector<Vector2> original = test::planarPoints(mesh);
    ConformalParameterization(mesh).update();
    normalizeTexcoords(mesh);
    Vector2 mean = Vector2::Zero();
    double farthest = 0.0;
    for (const Vector2& t : mesh.texcoord) {
        mean += t / mesh.nVertices();
        farthest = std::max(farthest, t.norm());
    }
    CHECK(mean.norm() <= 1e-12);
    CHECK(farthest == Approx(1.0).epsilon(1e-12));
    // The unit disk comes back as the unit disk: a rotation about the origin, no scaling.
    const SimilarityFit fit = fitSimilarity(original, texcoords(mesh));
    CHECK(std::abs(fit.a) == Approx(1.0).epsilon(1e-8));
    CHECK(std::abs(fit.b) <= 1e-8);
    CHECK(fit.maxError <= 1e-8);
    Mesh collapsed = generate::disk(2);
    CHECK_THROWS_AS(normalizeTexcoords(collapsed), std::invalid_argument);  // all texcoords zero
}

TEST_CASE("curved disks: no flipped triangle, distortion near 1 and falling under refinement", "[ch07][flatten]")
{
    struct Case {
        std::string name;
        Mesh coarse, fine;
        double bound;  // on the mean distortion of the coarse mesh
    };
    std::vector<Case> cases;
    cases.push_back({"curvedPatch(rings, 1)", generate::curvedPatch(10, 1.0), generate::curvedPatch(20, 1.0), 1.05});
    cases.push_back({"hemisphere(rings)", generate::hemisphere(10), generate::hemisphere(20), 1.1});
    for (Case& c : cases) {
        INFO(c.name);
        const DistortionSummary coarse = flattenAndMeasure(c.coarse);
        const DistortionSummary fine = flattenAndMeasure(c.fine);
        std::cout << "  " << c.name << ": mean quasi-conformal distortion " << coarse.meanDistortion << " (10 rings), "
                  << fine.meanDistortion << " (20 rings); max " << coarse.maxDistortion << ", " << fine.maxDistortion
                  << '\n';
        CHECK(coarse.flippedFaces == 0);
        CHECK(fine.flippedFaces == 0);
        CHECK(coarse.meanDistortion >= 1.0);
        CHECK(coarse.meanDistortion <= c.bound);
        // The smooth map is exactly conformal, so the discrete one converges to distortion 1: the
        // excess roughly halves with the edge length (first order).
        CHECK(fine.meanDistortion - 1.0 <= 0.7 * (coarse.meanDistortion - 1.0));
        CHECK(fine.maxDistortion < coarse.maxDistortion);
    }
}

TEST_CASE("the conformal map beats the naive projection by far on the hemisphere", "[ch07][flatten]")
{
    Mesh mesh = generate::hemisphere(10);
    VertexData<Vector2> projection(static_cast<std::size_t>(mesh.nVertices()), Vector2::Zero());
    for (Vertex v : mesh.vertices()) projection[v] = Vector2(mesh.position[v].x(), mesh.position[v].y());
    const DistortionSummary naive = summarizeDistortion(mesh, projection);
    const DistortionSummary conformal = flattenAndMeasure(mesh);
    CHECK(naive.meanDistortion > 1.5);
    CHECK(conformal.meanDistortion - 1.0 < 0.1 * (naive.meanDistortion - 1.0));
}

TEST_CASE("only topological disks are flattened", "[ch07][flatten]")
{
    Mesh closed = test::octahedron();
    CHECK_THROWS_WITH(ConformalParameterization{closed}, Catch::Contains("closed"));
    Mesh ring = test::annulus();
    CHECK_THROWS_WITH(ConformalParameterization{ring}, Catch::Contains("2 boundary loops"));
    CHECK(diskTopologyProblem(generate::disk(3)).empty());
    CHECK(diskTopologyProblem(generate::hemisphere(3)).empty());
    CHECK_FALSE(diskTopologyProblem(generate::torus(2.0, 0.5, 8, 6)).empty());
}
