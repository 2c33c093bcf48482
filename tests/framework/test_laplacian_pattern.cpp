// LaplacianPattern::assemble against a matrix built entry by entry from triplets: closed and
// open meshes, a permuted vertexIndex, the scale and the per-corner diagonal terms, refilling
// matrices that hold some other pattern, and a nested call that must not share buffers.

#include <dec/LaplacianPattern.h>
#include <dec/MeshGenerators.h>

#include <catch2/catch.hpp>

#include <array>
#include <vector>

using namespace dec;

namespace {

// Edge weights that differ from triangle to triangle and from edge to edge, so an entry that
// picks up the wrong triangle, misses one, or takes a weight twice changes the matrix.
LaplacianPattern::EdgeWeights edgeWeights(int a, int b, int c)
{
    return {1.0 + 0.5 * a + 0.25 * b + 0.125 * c, 2.0 + 0.75 * b - 0.1 * c, 0.3 + 0.01 * (a + b) + 0.02 * c};
}
double cornerTerm(int a, int b, int c) { return 0.1 * (a + 1) + 0.01 * b + 0.001 * c; }

// The same operator from triplets, face by face, in the mesh's own terms.
SparseMatrix<double> expectedOperator(const Mesh& mesh, double scale, bool withCornerTerms)
{
    std::vector<Triplet<double>> t;
    for (Face f : mesh.faces()) {
        const HalfEdge h0 = f.halfedge();
        const std::array<HalfEdge, 3> h = {h0, h0.next(), h0.next().next()};
        const int a = h[0].vertex().index(), b = h[1].vertex().index(), c = h[2].vertex().index();
        const LaplacianPattern::EdgeWeights w = edgeWeights(a, b, c);
        for (int k = 0; k < 3; ++k) {
            const int i = mesh.vertexIndex[h[static_cast<std::size_t>(k)].vertex()];
            const int j = mesh.vertexIndex[h[static_cast<std::size_t>(k)].tipVertex()];
            const double x = scale * w[static_cast<std::size_t>(k)];
            t.emplace_back(i, j, -x);
            t.emplace_back(j, i, -x);
            t.emplace_back(i, i, x);
            t.emplace_back(j, j, x);
        }
        if (withCornerTerms)
            for (const int v : {a, b, c}) {
                const int i = mesh.vertexIndex[static_cast<std::size_t>(v)];
                t.emplace_back(i, i, cornerTerm(a, b, c));
            }
    }
    return fromTriplets<double>(mesh.nVertices(), mesh.nVertices(), t);
}

void numberVertices(Mesh& mesh, bool reversed)
{
    const int n = mesh.nVertices();
    mesh.vertexIndex = VertexData<int>(static_cast<std::size_t>(n));
    for (int v = 0; v < n; ++v) mesh.vertexIndex[static_cast<std::size_t>(v)] = reversed ? n - 1 - v : v;
}

double maxDifference(const SparseMatrix<double>& A, const SparseMatrix<double>& B)
{
    REQUIRE(A.rows() == B.rows());
    REQUIRE(A.cols() == B.cols());
    return DenseMatrix<double>(A - B).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("assembled operator equals the triplet sum on a closed mesh", "[laplacian-pattern]")
{
    Mesh mesh = generate::icosphere(4);
    numberVertices(mesh, false);
    const LaplacianPattern pattern(mesh);
    SparseMatrix<double> A;
    pattern.assemble(A, edgeWeights);
    CHECK(A.nonZeros() == mesh.nVertices() + 2 * mesh.nEdges());
    CHECK(pattern.nonZeros() == A.nonZeros());
    CHECK(maxDifference(A, expectedOperator(mesh, 1.0, false)) < 1e-12);
}

TEST_CASE("boundary edges, a reversed numbering, the scale and corner terms", "[laplacian-pattern]")
{
    Mesh mesh = generate::disk(5);
    REQUIRE(mesh.nBoundaryLoops() == 1);
    numberVertices(mesh, true);
    const LaplacianPattern pattern(mesh);
    SparseMatrix<double> A;
    pattern.assemble(A, [](int a, int b, int c) { return LaplacianPattern::TriangleTerms{edgeWeights(a, b, c), cornerTerm(a, b, c)}; },
                     0.375);
    CHECK(maxDifference(A, expectedOperator(mesh, 0.375, true)) < 1e-12);
    // Every column of the weighted graph Laplacian sums to zero; only the corner terms remain.
    SparseMatrix<double> W;
    pattern.assemble(W, edgeWeights, 2.0);
    const DenseMatrix<double> columnSums = DenseMatrix<double>::Ones(1, W.rows()) * W;
    CHECK(columnSums.cwiseAbs().maxCoeff() < 1e-12);
    CHECK(maxDifference(W, expectedOperator(mesh, 2.0, false)) < 1e-12);
}

TEST_CASE("refilling a matrix that holds another pattern rewrites its structure", "[laplacian-pattern]")
{
    Mesh mesh = generate::icosphere(3);
    numberVertices(mesh, false);
    const LaplacianPattern pattern(mesh);
    const SparseMatrix<double> expected = expectedOperator(mesh, 1.0, false);

    SECTION("another size")
    {
        SparseMatrix<double> A = identity<double>(7);
        pattern.assemble(A, edgeWeights);
        CHECK(maxDifference(A, expected) < 1e-12);
    }
    SECTION("the same size and number of entries, other rows")
    {
        SparseMatrix<double> A;
        pattern.assemble(A, edgeWeights);
        // Swap two row indices in one column and move a column boundary: still nnz entries.
        int* inner = A.innerIndexPtr();
        const int* outer = A.outerIndexPtr();
        std::swap(inner[outer[5]], inner[outer[5] + 1]);
        A.outerIndexPtr()[9] += 1;
        pattern.assemble(A, edgeWeights);
        CHECK(maxDifference(A, expected) < 1e-12);
    }
    SECTION("an uncompressed matrix")
    {
        SparseMatrix<double> A(mesh.nVertices(), mesh.nVertices());
        A.insert(3, 4) = 9.0;
        REQUIRE_FALSE(A.isCompressed());
        pattern.assemble(A, edgeWeights);
        CHECK(A.isCompressed());
        CHECK(maxDifference(A, expected) < 1e-12);
    }
}

TEST_CASE("a call nested in another's weights gets buffers of its own", "[laplacian-pattern]")
{
    Mesh mesh = generate::icosphere(3);
    numberVertices(mesh, false);
    const LaplacianPattern pattern(mesh);
    SparseMatrix<double> outer, inner;
    bool nested = false;
    pattern.assemble(outer, [&](int a, int b, int c) {
        if (!nested) {
            nested = true;
            pattern.assemble(inner, [](int x, int y, int z) {
                const LaplacianPattern::EdgeWeights w = edgeWeights(x, y, z);
                return LaplacianPattern::EdgeWeights{-w[0], -w[1], -w[2]};
            });
        }
        return edgeWeights(a, b, c);
    });
    const SparseMatrix<double> expected = expectedOperator(mesh, 1.0, false);
    CHECK(maxDifference(outer, expected) < 1e-12);
    CHECK(maxDifference(inner, SparseMatrix<double>(-expected)) < 1e-12);
}

TEST_CASE("a numbering that is not a permutation is refused by name", "[laplacian-pattern]")
{
    Mesh mesh = generate::icosphere(2);
    numberVertices(mesh, false);
    mesh.vertexIndex[static_cast<std::size_t>(4)] = 2;
    CHECK_THROWS_WITH(LaplacianPattern(mesh), Catch::Contains("share the index 2"));
    mesh.vertexIndex[static_cast<std::size_t>(4)] = mesh.nVertices();
    CHECK_THROWS_WITH(LaplacianPattern(mesh), Catch::Contains("vertex 4 has index"));
}
