// Sparse LU on the system of the Hodge decomposition's 2-form potential, d1 star1⁻¹ d1ᵀ with one
// face pinned (HodgeDecomposition::computeTwoFormPotential; |F| ≈ 2|V| unknowns), over a range of
// icosphere sizes: Eigen's SparseLU with COLAMD and with AMD on AᵀA + A, UMFPACK when the build
// has it, and the backend SparseFactor's LU picks by itself; medians of CPU time, and the relative
// residual of each solution. It placed chooseLUBackend's threshold (bench/README.md).
//   bench_lu [--reps N] [--all] [frequency ...]   (default frequencies: 22 45 71 141 224; SparseLU from
//   400k unknowns only with --all)

#include "BenchSupport.h"

#include <dec/HodgeDecomposition.h>
#include <dec/MeshGenerators.h>
#include <dec/OneForms.h>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>
#ifdef DEC_HAVE_UMFPACK
#include <Eigen/UmfPackSupport>
#endif

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace dec;
using namespace dec::bench;

namespace {

SparseMatrix<double> twoFormSystem(const Mesh& mesh)
{
    const HodgeDecomposition hd(mesh);
    SparseMatrix<double> B = hd.d1 * hd.star1Inverse * hd.d1.transpose();
    pinFaceConstants(mesh, B);
    B.makeCompressed();
    return B;
}

double relativeResidual(const SparseMatrix<double>& A, const DenseMatrix<double>& x, const DenseMatrix<double>& b)
{
    return (A * x - b).norm() / b.norm();
}

// Factors A with `Solver` `reps` times (median CPU ms) and solves once; prints one column pair.
template <class Solver> void time(const char* name, const SparseMatrix<double>& A, const DenseMatrix<double>& b, int reps,
                                  double& ms)
{
    DenseMatrix<double> x;
    const Timing t = measure([&] {
        Solver solver;
        solver.compute(A);
        x = solver.solve(b);
    }, 0, reps);
    ms = t.medianMs;
    std::printf("  %s %10.1f ms (residual %.1e)", name, t.medianMs, relativeResidual(A, x, b));
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv)
{
    int reps = 3;
    bool all = false;  // SparseLU also on the largest systems
    std::vector<int> frequencies;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--reps" && i + 1 < argc) reps = std::atoi(argv[++i]);
        else if (arg == "--all") all = true;
        else frequencies.push_back(std::atoi(argv[i]));
    }
    if (frequencies.empty()) frequencies = {22, 45, 71, 141, 224};
    for (int frequency : frequencies) {
        Mesh mesh = generate::icosphere(frequency);
        mesh.indexVertices();
        const SparseMatrix<double> B = twoFormSystem(mesh);
        DenseMatrix<double> b = DenseMatrix<double>::Random(B.rows(), 1);
        std::printf("faces %8d unknowns %8ld nnz %9ld:", mesh.nFaces(), static_cast<long>(B.rows()), static_cast<long>(B.nonZeros()));
        std::fflush(stdout);
        const int r = B.rows() > 400000 ? 1 : reps;
        double colamd = 0, amd = 0, umfpack = 0, automatic = 0;
        if (B.rows() < 400000 || all)  // about 53 s at 1M unknowns
            time<Eigen::SparseLU<SparseMatrix<double>, Eigen::COLAMDOrdering<int>>>("sparselu-colamd", B, b, r, colamd);
        if (B.rows() < 20000) time<Eigen::SparseLU<SparseMatrix<double>, Eigen::AMDOrdering<int>>>("sparselu-amd", B, b, r, amd);
#ifdef DEC_HAVE_UMFPACK
        time<Eigen::UmfPackLU<SparseMatrix<double>>>("umfpack", B, b, r, umfpack);
#endif
        DenseMatrix<double> x;
        const Timing chol = measure([&] {
            SparseFactor<double> factor;
            factor.build(B, SparseFactor<double>::Kind::Cholesky);
            x = factor.solve(b);
        }, 0, r);
        std::printf("  cholesky %10.1f ms (residual %.1e)", chol.medianMs, relativeResidual(B, x, b));
        const Timing t = measure([&] {
            SparseFactor<double> factor;
            factor.build(B, SparseFactor<double>::Kind::LU);
            x = factor.solve(b);
        }, 0, r);
        automatic = t.medianMs;
        std::printf("  automatic %10.1f ms (residual %.1e)\n", automatic, relativeResidual(B, x, b));
        std::fflush(stdout);
    }
    return 0;
}
