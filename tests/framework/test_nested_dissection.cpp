// nestedDissection: a permutation of every unknown on mesh graphs, their dual graphs, disconnected
// and isolated unknowns; less factorization work than AMD on a sphere; an empty answer where a
// level set cannot be a small separator (a dense block, an expander); and CHOLMOD factors solving
// with either order (a sphere's dual graph, a disk, an expander).

#include <dec/LinearAlgebra.h>
#include <dec/MeshGenerators.h>
#include <dec/NestedDissection.h>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

using namespace dec;

namespace {

// Diagonally dominant, so symmetric positive definite: -1 per adjacent pair, degree + 1 on the diagonal.
SparseMatrix<double> graphMatrix(int n, const std::vector<std::pair<int, int>>& pairs)
{
    std::vector<Triplet<double>> t;
    std::vector<double> degree(static_cast<std::size_t>(n), 1.0);
    for (auto [i, j] : pairs) {
        t.emplace_back(i, j, -1.0);
        t.emplace_back(j, i, -1.0);
        degree[static_cast<std::size_t>(i)] += 1.0;
        degree[static_cast<std::size_t>(j)] += 1.0;
    }
    for (int i = 0; i < n; ++i) t.emplace_back(i, i, degree[static_cast<std::size_t>(i)]);
    return fromTriplets<double>(n, n, t);
}

std::vector<std::pair<int, int>> vertexPairs(const Mesh& mesh)
{
    std::vector<std::pair<int, int>> pairs;
    for (Edge e : mesh.edges()) pairs.emplace_back(e.halfedge().vertex().index(), e.halfedge().tipVertex().index());
    return pairs;
}

std::vector<std::pair<int, int>> facePairs(const Mesh& mesh)
{
    std::vector<std::pair<int, int>> pairs;
    for (Edge e : mesh.edges())
        if (!e.onBoundary()) pairs.emplace_back(e.halfedge().face().index(), e.halfedge().flip().face().index());
    return pairs;
}

bool isPermutation(const std::vector<int>& order, int n)
{
    if (static_cast<int>(order.size()) != n) return false;
    std::vector<char> seen(static_cast<std::size_t>(n), 0);
    for (int v : order) {
        if (v < 0 || v >= n || seen[static_cast<std::size_t>(v)]) return false;
        seen[static_cast<std::size_t>(v)] = 1;
    }
    return true;
}

// Σ_j (entries of column j of L)²: the multiply-adds of a Cholesky factorization, up to a constant.
double choleskyWork(const SparseMatrix<double>& A, const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>& P)
{
    SparseMatrix<double> B;
    B = A.twistedBy(P);
    Eigen::SimplicialLLT<SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> llt(B);
    REQUIRE(llt.info() == Eigen::Success);
    const SparseMatrix<double> L = llt.matrixL();
    double work = 0;
    for (int j = 0; j < L.outerSize(); ++j) {
        const double c = L.outerIndexPtr()[j + 1] - L.outerIndexPtr()[j];
        work += c * c;
    }
    return work;
}

// P maps unknown order[k] to position k.
Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> eliminatingInOrder(const std::vector<int>& order)
{
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(static_cast<int>(order.size()));
    for (std::size_t k = 0; k < order.size(); ++k) P.indices()[order[k]] = static_cast<int>(k);
    return P;
}

}  // namespace

TEST_CASE("nestedDissection orders every unknown of mesh graphs and their duals exactly once")
{
    for (const Mesh& mesh : {generate::icosphere(12), generate::torus(2.0, 0.7, 40, 24), generate::genusSurface(2, 6),
                             generate::disk(10)}) {
        const SparseMatrix<double> vertices = graphMatrix(mesh.nVertices(), vertexPairs(mesh));
        REQUIRE(isPermutation(nestedDissection(vertices), mesh.nVertices()));
        const SparseMatrix<double> faces = graphMatrix(mesh.nFaces(), facePairs(mesh));
        REQUIRE(isPermutation(nestedDissection(faces), mesh.nFaces()));
    }
}

TEST_CASE("nestedDissection handles disconnected pieces and isolated unknowns")
{
    const Mesh sphere = generate::icosphere(8);
    const int V = sphere.nVertices();
    std::vector<std::pair<int, int>> pairs = vertexPairs(sphere);
    for (auto [i, j] : vertexPairs(sphere)) pairs.emplace_back(i + V + 50, j + V + 50);  // a second sphere
    const int n = 2 * V + 100;  // unknowns V .. V + 49 and the last 50 touch nothing
    REQUIRE(isPermutation(nestedDissection(graphMatrix(n, pairs)), n));
    REQUIRE(isPermutation(nestedDissection(graphMatrix(5000, {})), 5000));
    REQUIRE(nestedDissection(SparseMatrix<double>(0, 0)).empty());
    REQUIRE_THROWS_AS(nestedDissection(SparseMatrix<double>(3, 4)), LinearAlgebraError);
}

TEST_CASE("nestedDissection needs less factorization work than AMD on a sphere and on its dual graph")
{
    const Mesh sphere = generate::icosphere(48);  // 23 042 vertices, 46 080 faces
    for (const SparseMatrix<double>& A : {graphMatrix(sphere.nVertices(), vertexPairs(sphere)),
                                          graphMatrix(sphere.nFaces(), facePairs(sphere))}) {
        const std::vector<int> order = nestedDissection(A);
        REQUIRE(isPermutation(order, static_cast<int>(A.rows())));
        Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> amd;
        Eigen::AMDOrdering<int>()(A.selfadjointView<Eigen::Lower>(), amd);
        const double nd = choleskyWork(A, eliminatingInOrder(order));
        const double minimumDegree = choleskyWork(A, amd.inverse());
        INFO("work: nested dissection " << nd << ", AMD " << minimumDegree);
        REQUIRE(nd < 0.9 * minimumDegree);
    }
}

TEST_CASE("nestedDissection gives up on graphs without small separators")
{
    std::vector<std::pair<int, int>> clique;
    for (int i = 0; i < 400; ++i)
        for (int j = 0; j < i; ++j) clique.emplace_back(i, j);
    REQUIRE(nestedDissection(graphMatrix(400, clique)).empty());

    std::vector<std::pair<int, int>> expander;  // 20 000 unknowns, 4 pseudo-random neighbours each
    std::uint64_t state = 12345;
    for (int i = 0; i < 20000; ++i)
        for (int k = 0; k < 2; ++k) {
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            const int j = static_cast<int>((state >> 33) % 20000);
            if (j != i) expander.emplace_back(std::max(i, j), std::min(i, j));
        }
    REQUIRE(nestedDissection(graphMatrix(20000, expander)).empty());
}

TEST_CASE("CHOLMOD factors solve whichever order they were analysed on")
{
    if (!cholmodAvailable()) return;
    const Mesh sphere = generate::icosphere(32);  // 20 480 faces: SparseFactor offers the dissection from 20 000
    std::vector<std::pair<int, int>> expander;
    std::uint64_t state = 99;
    for (int i = 0; i < 3000; ++i) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const int j = static_cast<int>((state >> 33) % 3000);
        if (j != i) expander.emplace_back(std::max(i, j), std::min(i, j));
    }
    const Mesh disk = generate::disk(90);  // 24 571 vertices, where AMD's order has the smaller factor
    for (const SparseMatrix<double>& A : {graphMatrix(sphere.nFaces(), facePairs(sphere)),
                                          graphMatrix(disk.nVertices(), vertexPairs(disk)), graphMatrix(3000, expander)}) {
        SparseFactor<double> factor;
        factor.build(A, SparseFactor<double>::Kind::Cholesky, CholeskyBackend::Cholmod);
        REQUIRE(factor.backend() == CholeskyBackend::Cholmod);
        DenseVector<double> b(A.rows());
        for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = std::sin(0.37 * static_cast<double>(i)) + 0.1;
        const DenseMatrix<double> x = factor.solve(b);
        REQUIRE((A * x - b).norm() < 1e-10 * b.norm());

        const SparseMatrix<Complex> C = A.cast<Complex>() * Complex(2.0, 0.0);
        SparseFactor<Complex> complexFactor;
        complexFactor.build(C, SparseFactor<Complex>::Kind::Cholesky, CholeskyBackend::Cholmod);
        const DenseVector<Complex> c = b.cast<Complex>() * Complex(1.0, -0.5);
        const DenseMatrix<Complex> y = complexFactor.solve(c);
        REQUIRE((C * y - c).norm() < 1e-10 * c.norm());
    }
}
