// dec harmonic MESH -o OUT.csv: a basis of harmonic 1-forms, one per homology generator.

#include "../Command.h"
#include "../../common/LoadMesh.h"

#include <dec/HarmonicBases.h>
#include <dec/TreeCotree.h>

#include <fstream>
#include <iomanip>
#include <iostream>

namespace {

int run(const std::vector<std::string>& argv)
{
    const dec::cli::Arguments args(argv, {"-o"}, {});
    args.requirePositionalCount(1, 1);
    const std::string path = args.positional(0, "MESH");
    const std::string out = args.value("-o");
    const dec::Mesh mesh = dec::cli::loadMeshVerbose(path);
    dec::cli::requireConnected(mesh, path, "harmonic bases are computed");
    dec::TreeCotree treeCotree(mesh);
    treeCotree.build();
    dec::HarmonicBases harmonic(mesh);
    std::vector<dec::DenseVector<double>> bases;
    harmonic.build(treeCotree.generators, bases);

    std::ofstream file(out);
    if (!file) throw std::runtime_error(out + ": cannot open for writing");
    file << "edge,tail,tip";
    for (std::size_t j = 0; j < bases.size(); ++j) file << ",gamma" << j;
    file << '\n' << std::setprecision(17);
    for (dec::Edge e : mesh.edges()) {
        file << e.index() << ',' << e.halfedge().vertex().index() << ',' << e.halfedge().tipVertex().index();
        for (const auto& gamma : bases) file << ',' << gamma[e.index()];
        file << '\n';
    }
    if (!file) throw std::runtime_error(out + ": write failed");

    std::cout << "genus " << mesh.genus() << ": " << bases.size() << " harmonic 1-forms written to " << out << '\n'
              << std::setprecision(3);
    for (std::size_t j = 0; j < bases.size(); ++j) {
        std::cout << "  gamma" << j << ": star1 norm " << std::sqrt(bases[j].dot(harmonic.star1 * bases[j]))
                  << ", integral along its generator "
                  << dec::integrate(treeCotree.generators[j], harmonic.star1 * bases[j]) << '\n';
    }
    return 0;
}

}  // namespace

DEC_COMMAND("harmonic", "a basis of harmonic 1-forms of a closed surface, one per generator",
            "usage: dec harmonic MESH -o OUT.csv [--reference]\n"
            "Finds the 2g homology generators (Coding 17) and the harmonic part of each one's closed 1-form\n"
            "(Coding 18-19). Writes one CSV row per edge: edge,tail,tip,gamma0,...,gamma{2g-1}, the primal\n"
            "1-forms' values (integrals from tail to tip).\n",
            run);
