// Chapter 7: spectral conformal parameterization of a curved disk-like patch. The energy matrix,
// its factorization (shifted, as smallestEig factors it), one backsolve, the inverse power
// iteration (smallestEig) and the whole update(). smallestEig must factor once, and each of
// its iterations (backsolve, mean removal, residual) should cost little more than the backsolve.
// The iterations are timed inside each smallestEig call: its CPU time less the CPU time
// SparseFactor spent factoring meanwhile (SparseFactor::factorizationCpuMs).

#include "BenchSupport.h"

#include <dec/ConformalParameterization.h>
#include <dec/MeshGenerators.h>

#include <algorithm>
#include <iostream>

using namespace dec;
using namespace dec::bench;

int run(const Options& options)
{
    Report report(options);
    double iterationsTotalMs = 0, solveMs = 0, iterations = 0, factorizations = 0;
    long targetFaces = 0;
    for (const std::string& size : options.sizes) {
        Mesh mesh = generate::curvedPatch(diskRings(size), 1.0);
        const long F = mesh.nFaces();
        std::cerr << "chapter 7, curved patch " << size << ": " << F << " faces\n";
        ConformalParameterization scp(mesh);
        const double expected = 4e-3 * static_cast<double>(F);  // rough ms of one complex factorization
        const int warmup = expected > 2000 ? 0 : options.warmup;

        SparseMatrix<Complex> E;
        report.result("scp.build_energy", F, measure([&] { scp.buildEnergy(E); keep(E.nonZeros()); }, options.warmup,
                                                     repetitionsFor(options, 1e-3 * F)));
        // smallestEig factors E + εI (without forming it); the same shift here (ε is tiny against the diagonal).
        const double shift = 1e-12 * std::abs(E.coeff(0, 0));
        SparseFactor<Complex> factor;
        factor.buildShifted(E, shift);
        const DenseMatrix<Complex> x = ConformalParameterization::startingVector(mesh.nVertices());
        const Timing solveTime = measure([&] { keep(std::abs(factor.solve(x)(1, 0))); }, 1, repetitionsFor(options, expected / 20));
        report.result("scp.factor", F,
                      measure([&] { SparseFactor<Complex> fresh; fresh.buildShifted(E, shift); keep(fresh.size()); }, warmup,
                              repetitionsFor(options, expected)),
                      {{"backend", backendName(factor.backend())}});
        report.result("scp.backsolve", F, solveTime);

        // smallestEig whole, and its iterations: everything it does besides factoring (the solves,
        // the mean removals, the residuals), measured inside each call as its CPU time minus the
        // CPU time SparseFactor spent factoring during it.
        const int reps = repetitionsFor(options, 1.5 * expected);
        std::vector<Timing> eigRuns;
        std::vector<double> iterationRuns;
        const long solvesBefore = SparseFactor<Complex>::solveCount();
        const long factorizationsBefore = SparseFactor<Complex>::factorizationCount();
        for (int i = 0; i < reps + warmup; ++i) {
            const double factoringBefore = SparseFactor<Complex>::factorizationCpuMs();
            const Timing e = measure([&] { keep(std::abs(smallestEig<Complex>(E, x)(0, 0))); }, 0, 1);
            const double factoring = SparseFactor<Complex>::factorizationCpuMs() - factoringBefore;
            if (i < warmup) continue;
            eigRuns.push_back(e);
            iterationRuns.push_back(e.medianMs - factoring);
        }
        const long runs = reps + warmup;
        const double perRunSolves = static_cast<double>(SparseFactor<Complex>::solveCount() - solvesBefore) / runs;
        const double perRunFactorizations =
            static_cast<double>(SparseFactor<Complex>::factorizationCount() - factorizationsBefore) / runs;
        report.result("scp.smallest_eig", F, summarize(eigRuns), {{"iterations", perRunSolves}, {"factorizations", perRunFactorizations}});
        std::sort(iterationRuns.begin(), iterationRuns.end());
        const double iterationsMs = iterationRuns[iterationRuns.size() / 2];
        report.note("scp.smallest_eig_without_factoring", iterationsMs, "ms", F);
        report.result("scp.update", F, measure([&] { scp.update(); keep(mesh.texcoord[1].x()); }, warmup,
                                                repetitionsFor(options, 1.5 * expected)));
        iterationsTotalMs = iterationsMs;
        solveMs = solveTime.medianMs;
        iterations = perRunSolves;
        factorizations = perRunFactorizations;
        targetFaces = F;
    }
    if (targetFaces > 0) {
        const std::string at = " (" + std::to_string(targetFaces) + " faces)";
        report.target("scp.factorizations_per_eig", factorizations, 1.0, "factorizations per smallestEig call" + at);
        report.target("scp.iteration / backsolve", iterationsTotalMs / (iterations * solveMs), 1.5,
                      "cost of one inverse power iteration (smallestEig's CPU time minus its factoring, per backsolve it "
                      "made) against one backsolve; " + std::to_string(iterations) + " iterations" + at);
    }
    return 0;
}

int main(int argc, char** argv) { return runBenchmark(argc, argv, run); }
