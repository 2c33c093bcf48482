// dec fair MESH [--h H] [--steps N] -o OUT.obj: smooth a surface by implicit mean curvature flow
// (Chapter 6).

#include "../Command.h"
#include "../../common/LoadMesh.h"
#include "../../common/Output.h"
#include "../../common/VertexIndexCheck.h"

#include <iostream>

namespace {

int run(const std::vector<std::string>& argv)
{
    const dec::cli::Arguments args(argv, {"--h", "--steps", "-o"}, {"--triangulate", "--quiet"});
    args.requirePositionalCount(1, 1);
    const std::string outPath = args.value("-o");
    dec::Mesh mesh = dec::cli::loadMeshVerbose(args.positional(0, "MESH"), args.flag("--triangulate"));

    const double edge = mesh.meanEdgeLength();
    const double h = args.number("--h", edge * edge);
    const long steps = args.integer("--steps", 1);
    if (!(h > 0.0)) throw dec::cli::UsageError("--h must be positive");
    if (steps < 0 || steps > 1000000) throw dec::cli::UsageError("--steps must be in 0..1000000");

    mesh.indexVertices();
    dec::cli::requireVertexPermutation(mesh);
    const bool quiet = args.flag("--quiet");
    if (!quiet) std::cerr << "h = " << h << ", area " << mesh.totalArea() << '\n';
    // One exercise call per step, so that long runs show their progress.
    for (long step = 1; step <= steps; ++step) {
        mesh.computeImplicitMeanCurvatureFlow(h, 1);
        for (const dec::Vector3& p : mesh.position)
            if (!p.allFinite()) throw std::runtime_error("step " + std::to_string(step) + ": a vertex position is not finite");
        if (!quiet) std::cerr << "step " << step << "/" << steps << ": area " << mesh.totalArea() << '\n';
    }

    dec::cli::OutputFile out(outPath);
    out.stream() << dec::toOBJ(mesh);
    out.close();
    return 0;
}

}  // namespace

DEC_COMMAND("fair", "smooth a mesh by implicit mean curvature flow (chapter 6)",
            "usage: dec fair MESH [--h H] [--steps N] -o OUT.obj [--quiet] [--triangulate]\n"
            "Runs N backward Euler steps (default 1) of mean curvature flow df/dt = Delta f with\n"
            "Mesh::computeImplicitMeanCurvatureFlow: each step solves (M + h L) f' = M f, L the positive\n"
            "semidefinite cotan-Laplace matrix and M the dual areas, both from the current positions.\n"
            "H is a time, in units of length squared (default: the squared mean edge length); a unit\n"
            "sphere shrinks by about 1/(1 + 2H) per step. Prints the surface area after every step to\n"
            "standard error (--quiet: nothing). Writes the result as OBJ (same connectivity, vertex order\n"
            "of the loaded mesh); -o - writes to standard output.\n",
            run);
