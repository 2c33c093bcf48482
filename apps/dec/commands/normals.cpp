// dec normals MESH --method equal|area|angle|mean|sphere [-o OUT.csv]: one unit normal per vertex
// (Chapter 5).

#include "../Command.h"
#include "../../common/LoadMesh.h"
#include "../../common/Output.h"

#include <map>

namespace {

using NormalMethod = dec::Vector3 (dec::Vertex::*)() const;

const std::map<std::string, NormalMethod>& methods()
{
    static const std::map<std::string, NormalMethod> all = {
        {"equal", &dec::Vertex::normalEquallyWeighted}, {"area", &dec::Vertex::normalAreaWeighted},
        {"angle", &dec::Vertex::normalAngleWeighted},   {"mean", &dec::Vertex::normalMeanCurvature},
        {"sphere", &dec::Vertex::normalSphereInscribed}};
    return all;
}

int run(const std::vector<std::string>& argv)
{
    const dec::cli::Arguments args(argv, {"--method", "-o"}, {"--triangulate"});
    args.requirePositionalCount(1, 1);
    const std::string name = args.value("--method");
    const auto method = methods().find(name);
    if (method == methods().end())
        throw dec::cli::UsageError("unknown --method '" + name + "' (use equal, area, angle, mean or sphere)");
    const dec::Mesh mesh = dec::cli::loadMeshVerbose(args.positional(0, "MESH"), args.flag("--triangulate"));

    // Compute everything before opening the output, so a failure leaves no partial file.
    std::vector<dec::Vector3> normals;
    normals.reserve(static_cast<std::size_t>(mesh.nVertices()));
    for (dec::Vertex v : mesh.vertices()) normals.push_back((v.*(method->second))());

    dec::cli::OutputFile out(args.value("-o", "-"));
    dec::cli::writeCsvHeader(out.stream(), {"vertex", "nx", "ny", "nz"});
    for (dec::Vertex v : mesh.vertices()) {
        const dec::Vector3& n = normals[static_cast<std::size_t>(v.index())];
        dec::cli::writeCsvRow(out.stream(), v.index(), {n.x(), n.y(), n.z()});
    }
    out.close();
    return 0;
}

}  // namespace

DEC_COMMAND("normals", "unit vertex normals by one of five weightings (chapter 5)",
            "usage: dec normals MESH --method equal|area|angle|mean|sphere [-o OUT.csv] [--triangulate]\n"
            "Writes one unit normal per vertex, computed by\n"
            "  equal   Vertex::normalEquallyWeighted   sum of the incident face normals (N_U)\n"
            "  area    Vertex::normalAreaWeighted      face normals weighted by face area (N_V)\n"
            "  angle   Vertex::normalAngleWeighted     face normals weighted by tip angle (N_theta)\n"
            "  mean    Vertex::normalMeanCurvature     direction of the cotan formula, the area gradient\n"
            "                                          (points out of convex parts, into concave ones)\n"
            "  sphere  Vertex::normalSphereInscribed   Max's weights, exact on sphere-inscribed meshes (N_S)\n"
            "Output: CSV with the header `vertex,nx,ny,nz`, one row per vertex of the loaded mesh (the\n"
            "file's order; unreferenced vertices are dropped with a warning), 17 significant digits.\n"
            "-o - or no -o writes to standard output.\n",
            run);
