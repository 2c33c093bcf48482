// Chapter 6 benchmarks: the arithmetic floor of the cotan Laplacian (three cotangents per face
// into a preallocated array), a straightforward triplet assembly as the baseline, the reference
// Mesh::buildLaplacian (from the mesh, and its first call, which builds the pattern), the flow
// operator refilled in place after the positions moved, and one mean curvature flow step.

#include "BenchSupport.h"

#include <dec/LaplacianPattern.h>
#include <dec/MeshGenerators.h>

#include <array>
#include <cmath>
#include <iostream>

using namespace dec;
using namespace dec::bench;

namespace {

// The floor: per face, the cotangents of its three angles, written to cot[3f + k] (the angle
// opposite the face's k-th halfedge), reading the corners from a flat array of triangles: the
// arithmetic and the unavoidable memory traffic, nothing else.
void cotanFloor(const std::vector<std::array<int, 3>>& triangles, const std::vector<Vector3>& p, std::vector<double>& cot)
{
    for (std::size_t f = 0; f < triangles.size(); ++f) {
        const auto [ia, ib, ic] = triangles[f];
        const Vector3& a = p[static_cast<std::size_t>(ia)];
        const Vector3& b = p[static_cast<std::size_t>(ib)];
        const Vector3& c = p[static_cast<std::size_t>(ic)];
        const Vector3 ab = b - a, bc = c - b, ca = a - c;
        const double twiceArea = ab.cross(bc).norm();
        cot[3 * f] = -ca.dot(bc) / twiceArea;      // at c, opposite a→b
        cot[3 * f + 1] = -ab.dot(ca) / twiceArea;  // at a, opposite b→c
        cot[3 * f + 2] = -bc.dot(ab) / twiceArea;  // at b, opposite c→a
    }
}

// The baseline: four triplets per interior halfedge, then setFromTriplets, as most code does it.
void laplacianFromTriplets(const Mesh& mesh, SparseMatrix<double>& L)
{
    std::vector<Triplet<double>> t;
    for (HalfEdge h : mesh.halfedges()) {
        if (h.onBoundary()) continue;
        const int i = mesh.vertexIndex[h.vertex()], j = mesh.vertexIndex[h.tipVertex()];
        const double w = 0.5 * h.cotan();
        t.emplace_back(i, j, -w);
        t.emplace_back(j, i, -w);
        t.emplace_back(i, i, w);
        t.emplace_back(j, j, w);
    }
    L = SparseMatrix<double>(mesh.nVertices(), mesh.nVertices());
    L.setFromTriplets(t.begin(), t.end());
}

double sum(const SparseMatrix<double>& A) { return A.sum(); }

}  // namespace

int run(const Options& options)
{
    Report report(options);
    double floorMs = 0, buildMs = 0, refillMs = 0;
    long targetFaces = 0;
    for (const std::string& size : options.sizes) {
        Mesh mesh = generate::icosphere(icosphereFrequency(size));
        mesh.indexVertices();
        const long F = mesh.nFaces();
        std::cerr << "chapter 6, icosphere " << size << ": " << F << " faces\n";

        // Mean curvature flow steps move the positions and refill L (and M + hL) in place. The
        // floor, a fresh build and the refill all run on freshly moved positions, in turns, so
        // that their ratios compare like with like.
        const std::vector<Vector3> original = mesh.position.raw();
        int moves = 0;
        const auto movePositions = [&] {
            const double s = 1.0 + 1e-3 * (++moves % 7);
            for (int v = 0; v < mesh.nVertices(); ++v)
                mesh.position[static_cast<std::size_t>(v)] = s * original[static_cast<std::size_t>(v)];
        };
        const std::vector<std::array<int, 3>> triangles = triangleList(mesh);
        std::vector<double> cot(3 * static_cast<std::size_t>(F));
        SparseMatrix<double> L;
        mesh.buildLaplacian(L);
        const std::vector<Timing> timings = measureInterleaved(
            {[&] { cotanFloor(triangles, mesh.position.raw(), cot); keep(cot[5]); },
             [&] { SparseMatrix<double> fresh; mesh.buildLaplacian(fresh); keep(fresh.valuePtr()[7]); },
             [&] { mesh.buildLaplacian(L); keep(L.valuePtr()[7]); }},
            options.warmup, repetitionsFor(options, 5e-6 * F), movePositions);
        const Timing& floor = timings[0];
        const Timing& build = timings[1];
        const Timing& refill = timings[2];
        report.result("cotan.floor", F, floor);
        report.result("laplacian.build", F, build);
        report.result("laplacian.refill", F, refill);

        report.result("laplacian.triplets", F,
                      measure([&] { laplacianFromTriplets(mesh, L); keep(sum(L)); }, options.warmup,
                              repetitionsFor(options, 1e-3 * F)));

        // The first call on a numbering builds the pattern: alternate two numberings to see it.
        const VertexData<int> identity = mesh.vertexIndex;
        VertexData<int> reversed = identity;
        for (int& i : reversed) i = mesh.nVertices() - 1 - i;
        bool flipNumbering = false;
        report.result("laplacian.first_call", F,
                      measure([&] { SparseMatrix<double> fresh; mesh.buildLaplacian(fresh); keep(fresh.valuePtr()[7]); },
                              options.warmup, repetitionsFor(options, 3e-5 * F),
                              [&] { mesh.vertexIndex = (flipNumbering = !flipNumbering) ? reversed : identity; }));
        mesh.vertexIndex = identity;
        report.result("laplacian.pattern", F,
                      measure([&] { LaplacianPattern p(mesh); keep(p.nonZeros()); }, options.warmup,
                              repetitionsFor(options, 3e-5 * F)));

        SparseMatrix<double> A;
        mesh.buildFlowOperator(A, 1e-3);
        report.result("flow_operator.refill", F,
                      measure([&] { mesh.buildFlowOperator(A, 1e-3); keep(A.valuePtr()[7]); }, options.warmup,
                              repetitionsFor(options, 1e-5 * F), movePositions));
        mesh.position.raw() = original;

        report.result("flow.step", F,
                      measure([&] { mesh.computeImplicitMeanCurvatureFlow(1e-3, 1); }, 0,
                              repetitionsFor(options, 3e-3 * F), [&] { mesh.position.raw() = original; }));

        report.note("connectivity.bytes_per_face", static_cast<double>(mesh.connectivityBytes()) / F, "B", F);
        report.note("laplacian_pattern.bytes_per_face", static_cast<double>(mesh.laplacianPattern()->bytes()) / F, "B", F);
        floorMs = floor.medianMs;
        buildMs = build.medianMs;
        refillMs = refill.medianMs;
        targetFaces = F;
    }
    if (targetFaces > 0) {
        report.target("laplacian.build / cotan.floor", buildMs / floorMs, 3.0,
                      "cotan Laplacian assembled from the mesh, in units of the arithmetic floor (" +
                          std::to_string(targetFaces) + " faces)");
        report.target("laplacian.refill / cotan.floor", refillMs / floorMs, 2.0,
                      "Laplacian refilled in place after the positions moved (a flow step), in units of the floor (" +
                          std::to_string(targetFaces) + " faces)");
    }
    return 0;
}

int main(int argc, char** argv) { return runBenchmark(argc, argv, run); }
