// pinVertexConstants and pinFaceConstants on a mesh of three components (two closed spheres and a
// disk) whose vertices are shuffled, so that the components interleave in index order: exactly
// one diagonal entry moves per component, at its first vertex, and one per closed component, at
// its first face; the disk keeps its faces' diagonal as it was.

#include "test_halfedge_shapes.h"

#include <dec/MeshBuilder.h>
#include <dec/MeshGenerators.h>
#include <dec/OneForms.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

using namespace dec;

namespace {

struct ShuffledComponents {
    Mesh mesh;
    std::vector<int> componentOfVertex;  // 0, 1: the spheres, 2: the disk
};

ShuffledComponents threeComponents()
{
    const test::Soup sphere = test::soupOf(generate::icosphere(2));
    const test::Soup disk = test::soupOf(generate::disk(3));
    const test::Soup soup = test::concatenate(test::concatenate(sphere, disk), sphere);
    const int n = static_cast<int>(soup.positions.size());
    const int sphereVertices = static_cast<int>(sphere.positions.size());
    const int diskVertices = static_cast<int>(disk.positions.size());

    std::vector<int> newIndex(static_cast<std::size_t>(n));
    std::iota(newIndex.begin(), newIndex.end(), 0);
    std::mt19937 random(20261214);
    std::shuffle(newIndex.begin(), newIndex.end(), random);

    ShuffledComponents result;
    std::vector<Vector3> positions(static_cast<std::size_t>(n));
    result.componentOfVertex.assign(static_cast<std::size_t>(n), -1);
    for (int old = 0; old < n; ++old) {
        const int v = newIndex[static_cast<std::size_t>(old)];
        positions[static_cast<std::size_t>(v)] = soup.positions[static_cast<std::size_t>(old)];
        result.componentOfVertex[static_cast<std::size_t>(v)] =
            old < sphereVertices ? 0 : old < sphereVertices + diskVertices ? 2 : 1;
    }
    test::Triangles triangles = soup.triangles;
    for (auto& t : triangles)
        for (int& v : t) v = newIndex[static_cast<std::size_t>(v)];
    MeshBuilder::build(result.mesh, positions, triangles);
    return result;
}

SparseMatrix<double> scaledIdentity(int n, double s)
{
    SparseMatrix<double> I = identity<double>(n);
    return s * I;
}

// The indices whose diagonal entry differs between A and B.
std::vector<int> changedDiagonal(const SparseMatrix<double>& A, const SparseMatrix<double>& B)
{
    std::vector<int> changed;
    for (int i = 0; i < A.rows(); ++i)
        if (A.coeff(i, i) != B.coeff(i, i)) changed.push_back(i);
    return changed;
}

}  // namespace

TEST_CASE("pinning moves one diagonal entry per component, at its first vertex or first face", "[oneforms][pin]")
{
    const ShuffledComponents c = threeComponents();
    const Mesh& mesh = c.mesh;
    REQUIRE(mesh.nVertices() == static_cast<int>(c.componentOfVertex.size()));

    std::vector<int> firstVertex(3, -1), firstFace(3, -1);
    for (int v = mesh.nVertices() - 1; v >= 0; --v) firstVertex[static_cast<std::size_t>(c.componentOfVertex[static_cast<std::size_t>(v)])] = v;
    for (Face f : mesh.faces()) {
        int& first = firstFace[static_cast<std::size_t>(c.componentOfVertex[static_cast<std::size_t>(f.halfedge().vertex().index())])];
        if (first < 0) first = f.index();
    }
    // The shuffle interleaves the components: none of them owns a prefix of the indices.
    REQUIRE(*std::max_element(firstVertex.begin(), firstVertex.end()) > 0);
    REQUIRE(std::count(c.componentOfVertex.begin(), c.componentOfVertex.begin() + 20, 0) < 20);

    SECTION("vertices: one pin per component, the spheres and the disk alike")
    {
        const SparseMatrix<double> before = scaledIdentity(mesh.nVertices(), 3.0);
        SparseMatrix<double> A = before;
        pinVertexConstants(mesh, A);
        std::vector<int> expected = firstVertex;
        std::sort(expected.begin(), expected.end());
        CHECK(changedDiagonal(before, A) == expected);
        for (int v : expected) CHECK(A.coeff(v, v) == Approx(6.0));  // the pin is the mean diagonal entry
    }
    SECTION("faces: one pin per closed component, none on the disk")
    {
        const SparseMatrix<double> before = scaledIdentity(mesh.nFaces(), 2.0);
        SparseMatrix<double> B = before;
        pinFaceConstants(mesh, B);
        std::vector<int> expected = {firstFace[0], firstFace[1]};
        std::sort(expected.begin(), expected.end());
        CHECK(changedDiagonal(before, B) == expected);
        for (int f : expected) CHECK(B.coeff(f, f) == Approx(4.0));
    }
}
