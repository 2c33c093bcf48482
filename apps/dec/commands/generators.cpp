// dec generators MESH -o OUT.json: homology generators by tree-cotree, as dual loops.

#include "../Command.h"
#include "../../common/LoadMesh.h"

#include <dec/TreeCotree.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

namespace {

int run(const std::vector<std::string>& argv)
{
    const dec::cli::Arguments args(argv, {"-o"}, {});
    args.requirePositionalCount(1, 1);
    const std::string path = args.positional(0, "MESH");
    const std::string out = args.value("-o");
    const dec::Mesh mesh = dec::cli::loadMeshVerbose(path);
    dec::cli::requireConnected(mesh, path, "generators are computed");
    dec::TreeCotree treeCotree(mesh);
    treeCotree.build();

    nlohmann::json loops = nlohmann::json::array();
    for (const dec::DualLoop& loop : treeCotree.generators) {
        std::vector<int> halfedges;
        for (dec::HalfEdge h : loop) halfedges.push_back(h.index());
        loops.push_back({{"faces", dec::loopFaces(loop)}, {"halfedges", halfedges}});
    }
    const nlohmann::json document = {{"mesh", path},
                                     {"genus", mesh.genus()},
                                     {"euler_characteristic", mesh.eulerCharacteristic()},
                                     {"generators", loops}};
    std::ofstream file(out);
    if (!file) throw std::runtime_error(out + ": cannot open for writing");
    file << document.dump(1) << '\n';
    if (!file) throw std::runtime_error(out + ": write failed");
    std::cout << "genus " << mesh.genus() << ": " << treeCotree.generators.size()
              << " generators (2g = " << 2 * mesh.genus() << ") written to " << out << '\n';
    for (std::size_t i = 0; i < treeCotree.generators.size(); ++i)
        std::cout << "  generator " << i << ": " << treeCotree.generators[i].size() << " faces\n";
    return 0;
}

}  // namespace

DEC_COMMAND("generators", "homology generators of a closed surface (tree-cotree), as loops of faces",
            "usage: dec generators MESH -o OUT.json [--reference]\n"
            "Runs tree-cotree (Coding 17) on a closed connected mesh and writes its 2g generators as JSON:\n"
            "  {\"genus\": g, \"generators\": [{\"faces\": [f0, f1, ...], \"halfedges\": [h0, h1, ...]}, ...]}\n"
            "Step i of a loop crosses edge h_i / 2 from the face of halfedge h_i xor 1 into face f_i (the face\n"
            "of h_i); the last face is the one the first step leaves, so the faces form a closed walk.\n",
            run);
