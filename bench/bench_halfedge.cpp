// Halfedge construction: MeshBuilder (validation included) against a straightforward
// construction that pairs halfedges through a hash map (the baseline) and against
// tinyobjloader's parse of the same mesh written as an OBJ file; the full OBJ reader; and the
// memory the connectivity takes.

#include "BenchSupport.h"

#include <dec/MeshBuilder.h>
#include <dec/MeshGenerators.h>
#include <dec/MeshIO.h>

#include <tiny_obj_loader.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <iostream>
#include <malloc.h>
#include <stdexcept>
#include <unistd.h>
#include <unordered_map>

using namespace dec;
using namespace dec::bench;

namespace {

// The baseline: halfedge 3f + k runs from corner k to corner k+1 of face f; its twin is found
// by looking the reversed vertex pair up in an unordered_map. No validation beyond refusing a
// directed edge seen twice.
struct MapHalfedges {
    std::vector<int> next, twin, vertex, face, vertexHalfedge;
};

void buildWithMap(const std::vector<std::array<int, 3>>& tris, int nVertices, MapHalfedges& out)
{
    const std::size_t nh = 3 * tris.size();
    MapHalfedges m;
    m.next.resize(nh);
    m.twin.assign(nh, -1);
    m.vertex.resize(nh);
    m.face.resize(nh);
    m.vertexHalfedge.assign(static_cast<std::size_t>(nVertices), -1);
    std::unordered_map<std::uint64_t, int> directed;
    auto key = [](int u, int v) { return (static_cast<std::uint64_t>(u) << 32) | static_cast<std::uint32_t>(v); };
    for (std::size_t f = 0; f < tris.size(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int h = static_cast<int>(3 * f) + k, u = tris[f][k], v = tris[f][(k + 1) % 3];
            m.next[h] = static_cast<int>(3 * f) + (k + 1) % 3;
            m.vertex[h] = u;
            m.face[h] = static_cast<int>(f);
            m.vertexHalfedge[u] = h;
            if (!directed.emplace(key(u, v), h).second) throw std::runtime_error("baseline: directed edge repeated");
            const auto t = directed.find(key(v, u));
            if (t != directed.end()) {
                m.twin[h] = t->second;
                m.twin[t->second] = h;
            }
        }
    }
    out = std::move(m);
}

}  // namespace

int run(const Options& options)
{
    Report report(options);
    double builderMs = 0, mapMs = 0, tinyMs = 0, connectivityMb = 0;
    long targetFaces = 0;
    for (const std::string& size : options.sizes) {
        const Mesh generated = generate::icosphere(icosphereFrequency(size));
        const long F = generated.nFaces();
        std::cerr << "halfedge construction, icosphere " << size << ": " << F << " faces\n";
        const std::vector<Vector3> positions = generated.position.raw();
        const std::vector<std::array<int, 3>> tris = triangleList(generated);

        const std::string path = "/tmp/dec-bench-" + std::to_string(getpid()) + "-" + size + ".obj";
        writeOBJ(generated, path);
        // The three run in turns, so that their ratios are not a drift of the machine, and each
        // from a heap handed back to the kernel (malloc_trim): otherwise a step would run in the
        // memory the step before it freed, without its page faults, depending on the order. The
        // builder is handed its own copy of the positions, made before the clock starts (as
        // readOBJ hands over the positions it parsed): what is timed is the construction, which
        // the baseline does without positions.
        std::vector<Vector3> positionsToMove;
        const std::vector<std::function<void()>> steps{
            [&] {
                Mesh m;
                MeshBuilder::build(m, std::move(positionsToMove), tris);
                keep(m.nEdges());
            },
            [&] {
                MapHalfedges m;
                buildWithMap(tris, static_cast<int>(positions.size()), m);
                keep(m.twin[7]);
            },
            [&] {
                tinyobj::attrib_t attrib;
                std::vector<tinyobj::shape_t> shapes;
                std::vector<tinyobj::material_t> materials;
                std::string warn, err;
                if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str()))
                    throw std::runtime_error("tinyobjloader: " + err);
                keep(static_cast<double>(attrib.vertices.size()));
            }};
        const std::vector<Timing> timings = measureInterleaved(steps, options.warmup, repetitionsFor(options, 4e-4 * F),
                                                               [&] {
                                                                   positionsToMove = positions;
                                                                   malloc_trim(0);
                                                               });
        const Timing& builder = timings[0];
        const Timing& map = timings[1];
        const Timing& tiny = timings[2];
        report.result("halfedge.build", F, builder);
        report.result("halfedge.map_baseline", F, map);
        report.result("obj.parse_tinyobjloader", F, tiny);
        report.result("obj.read", F, measure([&] { keep(readOBJ(path).mesh.nEdges()); }, options.warmup,
                                             repetitionsFor(options, 1e-3 * F)));
        std::remove(path.c_str());

        const double bytes = static_cast<double>(generated.connectivityBytes());
        report.note("connectivity.bytes_per_face", bytes / F, "B", F);
        report.note("connectivity.mb", bytes / (1024.0 * 1024.0), "MiB", F);
        builderMs = builder.medianMs;
        mapMs = map.medianMs;
        tinyMs = tiny.medianMs;
        connectivityMb = bytes / 1e6;
        targetFaces = F;
    }
    if (targetFaces > 0) {
        const std::string at = " (" + std::to_string(targetFaces) + " faces)";
        report.target("halfedge.build / halfedge.map_baseline", builderMs / mapMs, 0.2,
                      "MeshBuilder, validation included, against the hash-map construction" + at);
        report.target("halfedge.build / obj.parse_tinyobjloader", builderMs / tinyMs, 0.5,
                      "MeshBuilder against tinyobjloader parsing the same mesh as OBJ" + at);
        report.target("connectivity.mb", connectivityMb, 48.0 * static_cast<double>(targetFaces) / 1e6,
                      "connectivity arrays in MB, limit 48 MB per million faces" + at);
    }
    return 0;
}

int main(int argc, char** argv) { return runBenchmark(argc, argv, run); }
