// supernodal::solve against dense solves: factors written by hand from a random sparse L (every
// supernode width from 1 to 17, so full panels of eight columns and leftovers; a permutation; the
// never-read entries above each block's triangle set to NaN), packed in place for the sweeps and
// solved with both kernels and in place; and
// SparseFactor on CHOLMOD solving like Eigen's LDLᵀ, several columns at once and from two threads.

#include <dec/LinearAlgebra.h>
#include <dec/MeshGenerators.h>
#include <dec/SupernodalSolve.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

using namespace dec;

namespace {

// A supernodal factor of A = Pᵀ L Lᵀ P with the arrays it points into, its values in CHOLMOD's
// layout until pack() rewrites them.
struct HandFactor {
    Eigen::MatrixXd A;
    std::vector<int> firstColumn, rowStart, rows, valueStart, permutation, panelStart;
    std::vector<double> values;
    supernodal::Structure structure() const
    {
        return {static_cast<int>(A.rows()), static_cast<int>(firstColumn.size()) - 1, firstColumn.data(),
                rowStart.data(),           rows.data(),                                permutation.data()};
    }
    supernodal::Factor pack()
    {
        panelStart = supernodal::packInPlace({structure(), valueStart.data(), values.data()});
        return {structure(), panelStart.data(), values.data()};
    }
};

// L lower triangular with diagonal 2..3 and a third of the entries below it nonzero; supernodes of
// the given widths, each storing the union of its columns' rows below it (explicit zeros where a
// column lacks one).
HandFactor randomFactor(const std::vector<int>& widths, unsigned seed)
{
    const int n = std::accumulate(widths.begin(), widths.end(), 0);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < n; ++j) {
        L(j, j) = 2.0 + unit(random);
        for (int i = j + 1; i < n; ++i)
            if (unit(random) < 1.0 / 3.0) L(i, j) = unit(random) - 0.5;
    }
    HandFactor h;
    h.permutation.resize(static_cast<std::size_t>(n));
    std::iota(h.permutation.begin(), h.permutation.end(), 0);
    std::shuffle(h.permutation.begin(), h.permutation.end(), random);
    // (P b)[k] = b[permutation[k]], so A = Pᵀ (L Lᵀ) P has A(p[k], p[l]) = (L Lᵀ)(k, l).
    const Eigen::MatrixXd LLt = L * L.transpose();
    h.A.resize(n, n);
    for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l) h.A(h.permutation[k], h.permutation[l]) = LLt(k, l);

    const double nan = std::numeric_limits<double>::quiet_NaN();
    int k = 0;
    h.firstColumn.push_back(0);
    h.rowStart.push_back(0);
    for (int width : widths) {
        const int end = k + width;
        std::vector<int> pattern;
        for (int c = k; c < end; ++c) pattern.push_back(c);
        for (int i = end; i < n; ++i)
            if ((L.block(i, k, 1, width).array() != 0.0).any()) pattern.push_back(i);
        h.valueStart.push_back(static_cast<int>(h.values.size()));
        for (int c = k; c < end; ++c)
            for (int i : pattern) h.values.push_back(i < c ? nan : L(i, c));
        h.rows.insert(h.rows.end(), pattern.begin(), pattern.end());
        k = end;
        h.firstColumn.push_back(k);
        h.rowStart.push_back(static_cast<int>(h.rows.size()));
    }
    return h;
}

double relativeError(const Eigen::VectorXd& x, const Eigen::VectorXd& expected)
{
    return (x - expected).norm() / expected.norm();
}

std::vector<supernodal::Kernel> kernelsHere()
{
    std::vector<supernodal::Kernel> kernels = {supernodal::Kernel::Portable, supernodal::Kernel::Automatic};
    if (supernodal::avx2Available()) kernels.push_back(supernodal::Kernel::Avx2);
    return kernels;
}

}  // namespace

TEST_CASE("supernodal solve matches a dense solve for every supernode width and both kernels", "[supernodal]")
{
    const std::vector<std::vector<int>> partitions = {
        {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17}, {17, 16, 9, 8, 1}, {64}, {1, 1, 1, 1, 1, 1}};
    unsigned seed = 1;
    for (const auto& widths : partitions) {
        HandFactor h = randomFactor(widths, seed++);
        // The sweeps' layout keeps the entries on and below each supernode's triangle, nothing else.
        long kept = 0;
        for (std::size_t s = 0; s + 1 < h.firstColumn.size(); ++s) {
            const long ncols = h.firstColumn[s + 1] - h.firstColumn[s], nrows = h.rowStart[s + 1] - h.rowStart[s];
            kept += ncols * (ncols + 1) / 2 + ncols * (nrows - ncols);
        }
        const supernodal::Factor f = h.pack();
        CHECK(h.panelStart.back() == kept);
        const int n = f.structure.n;
        const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0).array().sin() + 0.25;
        const Eigen::VectorXd expected = h.A.llt().solve(b);
        for (supernodal::Kernel kernel : kernelsHere()) {
            std::vector<double> workspace;
            Eigen::VectorXd x(n);
            supernodal::solve(f, b.data(), x.data(), workspace, kernel);
            INFO("n = " << n << ", " << widths.size() << " supernodes, kernel " << static_cast<int>(kernel));
            CHECK(relativeError(x, expected) < 1e-12);

            Eigen::VectorXd inPlace = b;  // b and x the same array, the workspace reused
            supernodal::solve(f, inPlace.data(), inPlace.data(), workspace, kernel);
            CHECK(relativeError(inPlace, expected) < 1e-12);
        }
    }
}

TEST_CASE("supernodal solve on CHOLMOD's factor agrees with Eigen's LDLT, column by column and from two threads",
          "[supernodal]")
{
    if (!cholmodAvailable()) return;
    const Mesh sphere = generate::icosphere(20);  // 4 002 vertices
    const int n = static_cast<int>(sphere.vertices().size());
    std::vector<Triplet<double>> t;
    std::vector<double> diagonal(static_cast<std::size_t>(n), 0.5);
    for (Edge e : sphere.edges()) {
        const int i = e.halfedge().vertex().index(), j = e.halfedge().tipVertex().index();
        const double w = 1.0 + 0.1 * ((i + 3 * j) % 7);
        t.emplace_back(i, j, -w);
        t.emplace_back(j, i, -w);
        diagonal[static_cast<std::size_t>(i)] += w;
        diagonal[static_cast<std::size_t>(j)] += w;
    }
    for (int i = 0; i < n; ++i) t.emplace_back(i, i, diagonal[static_cast<std::size_t>(i)]);
    const SparseMatrix<double> A = fromTriplets<double>(n, n, t);

    SparseFactor<double> cholmod, ldlt;
    cholmod.build(A, SparseFactor<double>::Kind::Cholesky, CholeskyBackend::Cholmod);
    ldlt.build(A, SparseFactor<double>::Kind::Cholesky, CholeskyBackend::EigenLDLT);
    REQUIRE(cholmod.backend() == CholeskyBackend::Cholmod);

    DenseMatrix<double> b(n, 3);
    for (int i = 0; i < n; ++i) {
        b(i, 0) = 1.0;
        b(i, 1) = std::cos(0.01 * i);
        b(i, 2) = i % 5 == 0 ? 1.0 : -0.25;
    }
    const DenseMatrix<double> expected = ldlt.solve(b);
    const DenseMatrix<double> x = cholmod.solve(b);
    REQUIRE(x.cols() == 3);
    for (int c = 0; c < 3; ++c) {
        CHECK(relativeError(x.col(c), expected.col(c)) < 1e-10);
        CHECK((A * x.col(c) - b.col(c)).norm() / b.col(c).norm() < 1e-12);
    }

    std::vector<double> error(2, 1.0);
    auto solveRepeatedly = [&](int who) {
        double worst = 0.0;
        for (int r = 0; r < 20; ++r) worst = std::max(worst, relativeError(cholmod.solve(b.col(who)), expected.col(who)));
        error[static_cast<std::size_t>(who)] = worst;
    };
    std::thread first(solveRepeatedly, 0), second(solveRepeatedly, 1);
    first.join();
    second.join();
    CHECK(error[0] < 1e-10);
    CHECK(error[1] < 1e-10);
}
