// dec info MESH... [--json]: counts and topology of meshes.

#include "../Command.h"

#include <dec/MeshIO.h>

#include <nlohmann/json.hpp>

#include <iostream>

namespace {

nlohmann::json describe(const std::string& path, bool triangulate)
{
    dec::ReadOptions options;
    options.triangulate = triangulate;
    const dec::ReadResult r = dec::readOBJ(path, options);
    const dec::Mesh& m = r.mesh;
    return {{"file", path},
            {"vertices", m.nVertices()},
            {"edges", m.nEdges()},
            {"faces", m.nFaces()},
            {"boundary_loops", m.nBoundaryLoops()},
            {"euler_characteristic", m.eulerCharacteristic()},
            {"genus", m.genus()},
            {"components", m.connectedComponents()},
            {"warnings", r.warnings}};
}

int run(const std::vector<std::string>& argv)
{
    const dec::cli::Arguments args(argv, {}, {"--json", "--triangulate"});
    if (args.positional().empty()) throw dec::cli::UsageError("name at least one mesh");
    nlohmann::json all = nlohmann::json::array();
    for (const std::string& path : args.positional()) {
        const nlohmann::json d = describe(path, args.flag("--triangulate"));
        if (args.flag("--json")) {
            all.push_back(d);
            continue;
        }
        std::cout << path << '\n'
                  << "  vertices             " << d["vertices"] << '\n'
                  << "  edges                " << d["edges"] << '\n'
                  << "  faces                " << d["faces"] << '\n'
                  << "  boundary loops       " << d["boundary_loops"] << '\n'
                  << "  Euler characteristic " << d["euler_characteristic"] << '\n'
                  << "  genus                " << d["genus"] << '\n'
                  << "  components           " << d["components"] << '\n';
        if (d["warnings"].empty()) std::cout << "  warnings             none\n";
        for (const auto& w : d["warnings"]) std::cout << "  " << w.get<std::string>() << '\n';
    }
    if (args.flag("--json")) std::cout << (all.size() == 1 ? all[0] : all).dump(2) << '\n';
    return 0;
}

}  // namespace

DEC_COMMAND("info", "counts, Euler characteristic, genus and warnings of meshes",
            "usage: dec info MESH... [--json] [--triangulate]\n"
            "Prints V, E, F, boundary loops, Euler characteristic V-E+F, genus (from V-E+F = 2-2g-b per\n"
            "component), connected components and the loader's warnings. --json prints one JSON object\n"
            "(an array for several meshes). --triangulate accepts polygons by splitting them into fans.\n",
            run);
