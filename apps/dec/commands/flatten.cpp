// dec flatten MESH -o OUT.obj: spectral conformal parameterization (chapter 7) written as vt.

#include "../Command.h"
#include "../../common/LoadMesh.h"

#include <dec/ConformalParameterization.h>
#include <dec/Distortion.h>
#include <dec/MeshIO.h>

#include <chrono>
#include <iomanip>
#include <iostream>

namespace {

int run(const std::vector<std::string>& argv)
{
    const dec::cli::Arguments args(argv, {"-o", "--output"}, {"--triangulate", "--quiet"});
    args.requirePositionalCount(1, 1);
    const std::string input = args.positional(0, "the input mesh");
    if (args.has("-o") && args.has("--output")) throw dec::cli::UsageError("give -o or --output, not both");
    if (!args.has("-o") && !args.has("--output")) throw dec::cli::UsageError("name the output file with -o OUT.obj");
    const std::string output = args.has("-o") ? args.value("-o") : args.value("--output");

    dec::Mesh mesh = dec::cli::loadMeshVerbose(input, args.flag("--triangulate"));
    const std::string problem = dec::diskTopologyProblem(mesh);
    if (!problem.empty()) throw dec::MeshError(input + ": " + problem);

    const auto start = std::chrono::steady_clock::now();
    const long factorizationsBefore = dec::SparseFactor<dec::Complex>::factorizationCount();
    dec::ConformalParameterization flattening(mesh);
    flattening.update();
    const long factorizations = dec::SparseFactor<dec::Complex>::factorizationCount() - factorizationsBefore;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    dec::normalizeTexcoords(mesh);
    const dec::DistortionSummary d = dec::summarizeDistortion(mesh, mesh.texcoord);
    dec::writeOBJ(mesh, output);

    if (!args.flag("--quiet")) {
        std::cout << std::setprecision(6) << "flattened " << input << " (" << mesh.nVertices() << " vertices, "
                  << mesh.nFaces() << " faces) in " << seconds << " s, " << factorizations << " factorization"
                  << (factorizations == 1 ? "" : "s") << '\n'
                  << "  quasi-conformal distortion  mean " << d.meanDistortion << " (area-weighted), max "
                  << d.maxDistortion << " (face " << d.worstFace << ")\n"
                  << "  flipped triangles           " << d.flippedFaces;
        if (d.flippedFaces > 0) std::cout << " (first: face " << d.firstFlippedFace << ")";
        std::cout << "\n  wrote " << output << " (texcoords centred at 0, farthest vertex at distance 1)\n";
    }
    return 0;
}

}  // namespace

DEC_COMMAND("flatten", "conformal flattening of a disk-like mesh, written as OBJ texture coordinates",
            "usage: dec flatten MESH -o OUT.obj [--triangulate] [--quiet] [--reference]\n"
            "Computes the spectral conformal parameterization of chapter 7 (Coding 8-13): the smallest\n"
            "nontrivial eigenvector z of the conformal energy E_C = E_D - A, and writes MESH with one vt per\n"
            "vertex, vt = (Re z, Im z) normalized: translated so the texcoords have mean 0, then scaled\n"
            "uniformly so the farthest vertex is at distance 1 (the map keeps its rotation). MESH must be\n"
            "a topological disk (connected, genus 0, one boundary loop); a closed mesh or one with several\n"
            "boundary loops is refused. Prints the area-weighted mean and the maximum quasi-conformal\n"
            "distortion (ratio of the singular values of each triangle's map; 1 is conformal) and the\n"
            "number of flipped triangles.\n",
            run);
