// Chapter 7: spectral conformal parameterization of a curved disk-like patch. The energy matrix,
// its factorization (shifted, as smallestEig factors it), one backsolve, the inverse power
// iteration (smallestEig) and the whole update(). smallestEig must factor once, and each of
// its iterations (backsolve, mean removal, residual) should cost little more than the backsolve.

#include "BenchSupport.h"

#include <dec/ConformalParameterization.h>
#include <dec/MeshGenerators.h>

#include <algorithm>
#include <iostream>

using namespace dec;
using namespace dec::bench;

int main(int argc, char** argv)
{
    const Options options = parseOptions(argc, argv);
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
        // smallestEig factors E + εI; the same shift here (ε is tiny against the diagonal).
        const SparseMatrix<Complex> shifted = E + Complex(1e-12 * std::abs(E.coeff(0, 0))) * identity<Complex>(E.rows());
        SparseFactor<Complex> factor;
        factor.build(shifted);
        const DenseMatrix<Complex> x = ConformalParameterization::startingVector(mesh.nVertices());
        const Timing solveTime = measure([&] { keep(std::abs(factor.solve(x)(1, 0))); }, 1, repetitionsFor(options, expected / 20));

        // Paired repetitions: forming E + εI and factoring it, as smallestEig does, then smallestEig itself;
        // the iterations' cost is the median of the differences, so drifts in machine load cancel.
        const int reps = repetitionsFor(options, 2.5 * expected);
        std::vector<Timing> factorRuns, eigRuns;
        std::vector<double> differences;
        const long solvesBefore = SparseFactor<Complex>::solveCount();
        const long factorizationsBefore = SparseFactor<Complex>::factorizationCount();
        for (int i = 0; i < reps + warmup; ++i) {
            const Timing f = measure([&] {
                SparseFactor<Complex> fresh;
                fresh.build(E + Complex(1e-12 * std::abs(E.coeff(0, 0))) * identity<Complex>(E.rows()));
                keep(fresh.size());
            }, 0, 1);
            const Timing e = measure([&] { keep(std::abs(smallestEig<Complex>(E, x)(0, 0))); }, 0, 1);
            if (i < warmup) continue;
            factorRuns.push_back(f);
            eigRuns.push_back(e);
            differences.push_back(e.medianMs - f.medianMs);
        }
        const long runs = reps + warmup;
        const double perRunSolves = static_cast<double>(SparseFactor<Complex>::solveCount() - solvesBefore) / runs;
        const double perRunFactorizations =
            static_cast<double>(SparseFactor<Complex>::factorizationCount() - factorizationsBefore - runs) / runs;
        const Timing factorTime = summarize(factorRuns), eig = summarize(eigRuns);
        report.result("scp.factor", F, factorTime, {{"backend", backendName(factor.backend())}});
        report.result("scp.backsolve", F, solveTime);
        report.result("scp.smallest_eig", F, eig, {{"iterations", perRunSolves}, {"factorizations", perRunFactorizations}});
        std::sort(differences.begin(), differences.end());
        const double iterationsMs = differences[differences.size() / 2];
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
                      "cost of one inverse power iteration (smallestEig minus a factorization, median of paired runs, per "
                      "iteration) "
                      "against one backsolve; " + std::to_string(iterations) + " iterations" + at);
    }
    return 0;
}
