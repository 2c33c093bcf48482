// Sparse Cholesky on the Poisson matrix of the cotan Laplacian (one vertex grounded, as in
// Mesh::solveScalarPoissonProblem): Eigen's SimplicialLDLT, CHOLMOD supernodal, and the backend
// SparseFactor picks by itself, at each size; one backsolve; the memory of Laplacian + factor
// against the factor's own size; and the whole Poisson solve of chapter 6.

#include "BenchSupport.h"

#include <dec/MeshGenerators.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>

using namespace dec;
using namespace dec::bench;

namespace {

// The grounded Laplacian of solveScalarPoissonProblem: positive definite.
SparseMatrix<double> poissonMatrix(const Mesh& mesh)
{
    SparseMatrix<double> L;
    mesh.buildLaplacian(L);
    L.coeffRef(0, 0) *= 2.0;
    return L;
}

// The BLAS library this process loaded (CHOLMOD's supernodal factorization runs on it).
std::string loadedBlas()
{
    std::ifstream maps("/proc/self/maps");
    for (std::string line; std::getline(maps, line);) {
        const auto at = line.find('/');
        if (at == std::string::npos) continue;
        const std::string path = line.substr(at);
        if (path.find("libblas") != std::string::npos || path.find("libopenblas") != std::string::npos) return path;
    }
    return "none";
}

// Eigen LDLT against CHOLMOD over a range of icosphere sizes, to place chooseCholeskyBackend's
// threshold: prints "faces  unknowns  ldlt_ms  cholmod_ms" (medians of 5) for the given icosphere
// frequencies (a default range when none) and exits.
int crossover(std::vector<int> frequencies)
{
    if (frequencies.empty()) frequencies = {16, 22, 28, 36, 45, 56, 71, 90, 112, 141};
    std::printf("blas: %s\n%9s %9s %12s %12s\n", loadedBlas().c_str(), "faces", "unknowns", "ldlt ms", "cholmod ms");
    for (int frequency : frequencies) {
        Mesh mesh = generate::icosphere(frequency);
        mesh.indexVertices();
        const SparseMatrix<double> A = poissonMatrix(mesh);
        double ms[2];
        int i = 0;
        for (CholeskyBackend backend : {CholeskyBackend::EigenLDLT, CholeskyBackend::Cholmod}) {
            SparseFactor<double> factor;
            ms[i++] = measure([&] { factor.build(A, SparseFactor<double>::Kind::Cholesky, backend); }, 1, 5).medianMs;
        }
        std::printf("%9d %9ld %12.2f %12.2f\n", mesh.nFaces(), static_cast<long>(A.rows()), ms[0], ms[1]);
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace

int run(const Options& options)
{
    Report report(options);
    struct Row {
        long faces;
        double ldlt, cholmod, automatic, chosen, solve;
        std::string chosenName;
    };
    std::vector<Row> rows;
    for (const std::string& size : options.sizes) {
        Mesh mesh = generate::icosphere(icosphereFrequency(size));
        mesh.indexVertices();
        const long F = mesh.nFaces();
        std::cerr << "sparse Cholesky, icosphere " << size << ": " << F << " faces, " << mesh.nVertices() << " unknowns\n";
        const SparseMatrix<double> A = poissonMatrix(mesh);
        const double expected = 1e-2 * static_cast<double>(F);  // about 10 s at 1M faces for Eigen's LDLT
        const int warmup = expected > 2000 ? 0 : options.warmup;

        Row row{F, 0, 0, 0, 0, 0, ""};
        // The backends factor in turns, so that the ratio of their medians is not a drift of the machine.
        std::vector<CholeskyBackend> backends{CholeskyBackend::EigenLDLT};
        if (cholmodAvailable()) backends.push_back(CholeskyBackend::Cholmod);
        backends.push_back(CholeskyBackend::Automatic);
        std::vector<SparseFactor<double>> factors(backends.size());
        std::vector<std::function<void()>> steps;
        for (std::size_t i = 0; i < backends.size(); ++i)
            steps.push_back([&, i] { factors[i].build(A, SparseFactor<double>::Kind::Cholesky, backends[i]); });
        const std::vector<Timing> timings = measureInterleaved(steps, warmup, repetitionsFor(options, expected));
        std::map<CholeskyBackend, double> factorMs;
        for (std::size_t i = 0; i < backends.size(); ++i) {
            const SparseFactor<double>& factor = factors[i];
            const std::string name = backends[i] == CholeskyBackend::Automatic ? "automatic" : backendName(backends[i]);
            report.result("cholesky.factor." + name, F, timings[i],
                          {{"backend", backendName(factor.backend())}, {"factor_mb", factor.factorBytes() / 1048576.0}});
            factorMs[backends[i]] = timings[i].medianMs;
            if (backends[i] == CholeskyBackend::Automatic) {
                row.chosenName = backendName(factor.backend());
                const DenseVector<double> b = DenseVector<double>::Ones(A.rows()) - DenseVector<double>::Unit(A.rows(), 0) * A.rows();
                const Timing s = measure([&] { keep(factor.solve(b)(1, 0)); }, 1, repetitionsFor(options, expected / 50));
                report.result("cholesky.solve.automatic", F, s, {{"backend", row.chosenName}});
                row.solve = s.medianMs;
            }
        }
        row.ldlt = factorMs[CholeskyBackend::EigenLDLT];
        row.cholmod = factorMs.count(CholeskyBackend::Cholmod) ? factorMs[CholeskyBackend::Cholmod] : row.ldlt;
        row.automatic = factorMs[CholeskyBackend::Automatic];
        row.chosen = factorMs.count(factors.back().backend()) ? factorMs[factors.back().backend()] : row.automatic;

        // Peak memory of building the Laplacian and factoring it, against the factor's size: from
        // nothing, so without the memory earlier factors left for reuse (factorMemory()).
        {
            Mesh fresh = generate::icosphere(icosphereFrequency(size));
            fresh.indexVertices();
            releaseFactorMemory();
            resetPeakRss();
            const double before = currentRssMb();
            SparseFactor<double> factor;
            factor.build(poissonMatrix(fresh));
            const double peak = peakRssMb() - before;
            report.note("cholesky.peak_rss_laplacian_plus_factor_mb", peak, "MiB", F);
            report.note("cholesky.factor_mb", factor.factorBytes() / 1048576.0, "MiB", F);
            report.note("cholesky.peak_rss_over_factor", peak / (factor.factorBytes() / 1048576.0), "x", F);
        }

        VertexData<double> rho(static_cast<std::size_t>(mesh.nVertices()), 0.0), phi;
        for (Vertex v : mesh.vertices()) rho[v] = v.position().z();
        report.result("poisson.solve", F, measure([&] { mesh.solveScalarPoissonProblem(rho, phi); keep(phi[3]); }, warmup,
                                                  repetitionsFor(options, expected / 2)));
        rows.push_back(row);
    }
    report.info("blas", loadedBlas());
    for (const Row& r : rows) {
        const double best = std::min(r.ldlt, r.cholmod);
        // The target is about the choice: the chosen backend's own median against the faster one's.
        // (Two medians of the very same CHOLMOD factorization differed by up to 1.4x at 1M faces
        // with huge pages, which says nothing about the choice.) The automatic step, timed in
        // the same rounds, shows that choosing adds nothing; its median goes into the description.
        report.target("cholesky.automatic / best (" + std::to_string(r.faces) + " faces)", r.chosen / best, 1.2,
                      "the factorization the automatic choice uses (" + r.chosenName + ") against the faster of Eigen LDLT (" +
                          std::to_string(r.ldlt) + " ms) and CHOLMOD supernodal (" + std::to_string(r.cholmod) +
                          " ms); the automatic step itself took " + std::to_string(r.automatic) + " ms");
    }
    if (!rows.empty()) {
        const Row& r = rows.back();
        report.target("cholesky.solve / factor", r.solve / r.automatic, 0.03,
                      "one backsolve against the factorization, automatic backend (" + std::to_string(r.faces) + " faces)");
    }
    return 0;
}

int main(int argc, char** argv)
{
    if (argc >= 2 && std::string(argv[1]) == "--crossover") {
        std::vector<int> frequencies;
        for (int i = 2; i < argc; ++i) frequencies.push_back(std::atoi(argv[i]));
        return cholmodAvailable() ? crossover(frequencies) : 1;
    }
    return runBenchmark(argc, argv, run);
}
