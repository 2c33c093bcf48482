// Chapter 8 against the unit of the notes' cost claims, one Poisson factor + solve (Mesh::
// solveScalarPoissonProblem, in the same run): the DEC operators, a Hodge decomposition of a
// 1-form, a trivial connection from scratch (tree-cotree, harmonic bases, factored Laplacian,
// period matrix, field), and the field recomputed after moving a singularity, which reuses the
// factorization and costs about one backsolve. On the icosphere (genus 0) and, for the
// connection, on a genus-3 surface of about the same size (six generators).

#include "BenchSupport.h"

#include <dec/Connection.h>
#include <dec/DiscreteExteriorCalculus.h>
#include <dec/HodgeDecomposition.h>
#include <dec/MeshGenerators.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

using namespace dec;
using namespace dec::bench;

namespace {

// Resolution of the genus-3 surface with about as many faces as the icosphere of that size:
// F = 272 · 4^r (10k: r = 3, 17408; 100k: r = 4, 69632; 1M: r = 6, 1114112 ... r = 5 is 278528).
int genusResolution(const std::string& size) { return size == "10k" ? 3 : size == "100k" ? 4 : 6; }

// A 1-form with all three Hodge parts (on a torus-like surface) and nonzero exact and coexact
// parts on the sphere: a smooth function's differential plus a rotated one, plus noise.
DenseVector<double> testOneForm(const Mesh& mesh)
{
    DenseVector<double> omega(mesh.nEdges());
    for (Edge e : mesh.edges()) {
        const HalfEdge h = e.halfedge();
        const Vector3 a = h.vertex().position(), b = h.tipVertex().position();
        const Vector3 mid = 0.5 * (a + b), along = b - a;
        omega[e.index()] = (b.x() * b.y() - a.x() * a.y()) + mid.cross(Vector3(0, 0, 1)).dot(along) +
                           1e-3 * std::sin(37.0 * e.index());
    }
    return omega;
}

// Two singularities of index +1 (they sum to χ = 2): the lowest vertex, and the highest one moved
// along the vertex numbering by `shift`.
VertexData<int> twoSingularities(const Mesh& mesh, int shift)
{
    VertexData<int> k(static_cast<std::size_t>(mesh.nVertices()), 0);
    int top = 0, bottom = 0;
    for (Vertex v : mesh.vertices()) {
        if (v.position().z() > mesh.vertex(top).position().z()) top = v.index();
        if (v.position().z() < mesh.vertex(bottom).position().z()) bottom = v.index();
    }
    k[static_cast<std::size_t>((top + shift) % mesh.nVertices())] += 1;
    k[static_cast<std::size_t>(bottom)] += 1;
    return k;
}

// χ = −4 on genus 3: four index −1 singularities spread over the vertices.
VertexData<int> genusSingularities(const Mesh& mesh, int shift)
{
    VertexData<int> k(static_cast<std::size_t>(mesh.nVertices()), 0);
    const int chi = mesh.eulerCharacteristic();
    for (int i = 0; i < std::abs(chi); ++i)
        k[static_cast<std::size_t>((i * (mesh.nVertices() / 4) + shift * 97) % mesh.nVertices())] += chi < 0 ? -1 : 1;
    return k;
}

}  // namespace

int run(const Options& options)
{
    Report report(options);
    double poissonMs = 0, hodgeMs = 0, connectionMs = 0, moveMs = 0, backsolveMs = 0;
    long targetFaces = 0;
    for (const std::string& size : options.sizes) {
        Mesh mesh = generate::icosphere(icosphereFrequency(size));
        mesh.indexVertices();
        const long F = mesh.nFaces();
        std::cerr << "chapter 8, icosphere " << size << ": " << F << " faces\n";
        const double expected = 3e-3 * static_cast<double>(F);  // about one Poisson factorization, ms
        const int warmup = expected > 2000 ? 0 : options.warmup;

        VertexData<double> rho(static_cast<std::size_t>(mesh.nVertices()), 0.0), phi;
        for (Vertex v : mesh.vertices()) rho[v] = v.position().z();

        SparseMatrix<double> d0, d1, star1;
        report.result("dec.d0", F, measure([&] { ExteriorDerivative0Form<double>::build(mesh, d0); keep(d0.nonZeros()); },
                                           options.warmup, repetitionsFor(options, 1e-4 * F)));
        report.result("dec.d1", F, measure([&] { ExteriorDerivative1Form<double>::build(mesh, d1); keep(d1.nonZeros()); },
                                           options.warmup, repetitionsFor(options, 1e-4 * F)));
        report.result("dec.star1", F, measure([&] { HodgeStar1Form<double>::build(mesh, star1); keep(star1.nonZeros()); },
                                              options.warmup, repetitionsFor(options, 1e-4 * F)));

        const DenseVector<double> omega = testOneForm(mesh);
        // In each round one Poisson factor + solve, then the decomposition timed piece by piece: the
        // operators (constructor), the 0-form potential (Cholesky, |V| unknowns), the 2-form
        // potential (LU as the notes prescribe, |F| ≈ 2|V| unknowns) and the harmonic rest;
        // hodge.decomposition is their sum; then a trivial connection from scratch. Alternating
        // keeps each ratio's two medians under the same machine conditions.
        std::vector<Timing> poissonRuns, total, zero, two, connectionRuns;
        DenseVector<double> angles;
        const int hodgeReps = repetitionsFor(options, 4 * expected);
        for (int i = 0; i < hodgeReps + (warmup > 0 ? 1 : 0); ++i) {
            const Timing p = measure([&] { mesh.solveScalarPoissonProblem(rho, phi); keep(phi[3]); }, 0, 1);
            std::unique_ptr<HodgeDecomposition> hd;
            DenseVector<double> alpha, beta;
            const Timing build = measure([&] { hd = std::make_unique<HodgeDecomposition>(mesh); }, 0, 1);
            const Timing z = measure([&] { alpha = hd->computeZeroFormPotential(omega); }, 0, 1);
            const Timing t = measure([&] { beta = hd->computeTwoFormPotential(omega); }, 0, 1);
            const Timing h = measure([&] { keep(hd->extractHarmonicPart(omega, alpha, beta).norm()); }, 0, 1);
            hd.reset();
            const Timing connection = measure([&] {
                Connection c(mesh);
                c.compute(twoSingularities(mesh, 0), angles);
                keep(angles[1]);
            }, 0, 1);
            if (i == 0 && warmup > 0) continue;
            Timing sum = build;
            sum.medianMs = build.medianMs + z.medianMs + t.medianMs + h.medianMs;
            sum.wallMedianMs = build.wallMedianMs + z.wallMedianMs + t.wallMedianMs + h.wallMedianMs;
            poissonRuns.push_back(p);
            total.push_back(sum);
            zero.push_back(z);
            two.push_back(t);
            connectionRuns.push_back(connection);
        }
        const Timing poisson = summarize(poissonRuns);
        report.result("poisson.solve", F, poisson);
        const Timing hodge = summarize(total);
        report.result("hodge.decomposition", F, hodge);
        report.result("hodge.zero_form_potential", F, summarize(zero));
        report.result("hodge.two_form_potential", F, summarize(two));

        const Timing connection = summarize(connectionRuns);
        report.result("connection.from_scratch", F, connection);

        Connection c(mesh);
        int moves = 0;
        VertexData<int> k;
        const Timing move = measure([&] { c.compute(k, angles); keep(angles[1]); }, 1, repetitionsFor(options, expected / 30),
                                    [&] { k = twoSingularities(mesh, ++moves); });
        report.result("connection.move_singularity", F, move);
        const DenseVector<double> u = DenseVector<double>::Ones(mesh.nVertices());
        const Timing backsolve = measure([&] { keep(c.harmonicBases.laplacian.solve(u)(1, 0)); }, 1,
                                         repetitionsFor(options, expected / 30));
        report.result("connection.backsolve", F, backsolve);

        // The same on a genus-3 surface: six generators, six harmonic bases.
        {
            Mesh g = generate::genusSurface(3, genusResolution(size));
            const long Fg = g.nFaces();
            report.result("connection.from_scratch_genus3", Fg, measure([&] {
                Connection cg(g);
                cg.compute(genusSingularities(g, 0), angles);
                keep(angles[1]);
            }, warmup, repetitionsFor(options, 1.5 * expected)));
            Connection cg(g);
            int gm = 0;
            report.result("connection.move_singularity_genus3", Fg,
                          measure([&] { cg.compute(k, angles); keep(angles[1]); }, 1, repetitionsFor(options, expected / 30),
                                  [&] { k = genusSingularities(g, ++gm); }));
        }
        poissonMs = poisson.medianMs;
        hodgeMs = hodge.medianMs;
        connectionMs = connection.medianMs;
        moveMs = move.medianMs;
        backsolveMs = backsolve.medianMs;
        targetFaces = F;
    }
    if (targetFaces > 0) {
        const std::string at = " (icosphere, " + std::to_string(targetFaces) + " faces)";
        report.target("hodge.decomposition / poisson.solve", hodgeMs / poissonMs, 3.0,
                      "Hodge decomposition of a 1-form against one Poisson factor + solve" + at);
        report.target("connection.from_scratch / poisson.solve", connectionMs / poissonMs, 1.5,
                      "trivial connection from scratch against one Poisson factor + solve" + at);
        report.target("connection.move_singularity / backsolve", moveMs / backsolveMs, 3.0,
                      "field recomputed after moving a singularity against one backsolve" + at);
    }
    return 0;
}

int main(int argc, char** argv) { return runBenchmark(argc, argv, run); }
