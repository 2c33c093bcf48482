// dec generate KIND [--PARAMETER VALUE ...] -o OUT.obj: writes one of the framework's
// deterministic meshes (the same bytes on every run).

#include "../Command.h"

#include <dec/MeshGenerators.h>
#include <dec/MeshIO.h>

#include <algorithm>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace {

std::string usageText()
{
    std::ostringstream out;
    out << "usage: dec generate KIND [--PARAMETER VALUE ...] -o OUT.obj\n"
           "Writes a generated mesh as OBJ (17 significant digits, identical bytes on every run) and prints\n"
           "its counts. Parameters left out take the default shown. Kinds:\n";
    for (const auto& kind : dec::generate::generatorKinds()) {
        out << "\n  " << kind.name << ": " << kind.summary << '\n';
        for (const auto& p : kind.parameters) {
            std::string option = "--" + p.name;
            option.resize(std::max<std::size_t>(option.size() + 1, 14), ' ');
            out << "      " << option << p.help << " (default " << p.fallback << ")\n";
        }
    }
    out << "\nexample: dec generate torus --R 2 --r 0.7 --nu 48 --nv 24 -o torus.obj\n";
    return out.str();
}

int run(const std::vector<std::string>& argv)
{
    std::vector<std::string> words;
    std::string output;
    for (std::size_t i = 0; i < argv.size(); ++i) {
        if (argv[i] == "-o" || argv[i] == "--output") {
            if (i + 1 >= argv.size()) throw dec::cli::UsageError("option " + argv[i] + " needs a value");
            if (!output.empty()) throw dec::cli::UsageError("option -o given more than once");
            output = argv[++i];
        } else {
            words.push_back(argv[i]);
        }
    }
    if (words.empty()) throw dec::cli::UsageError("name a mesh kind");
    if (output.empty()) throw dec::cli::UsageError("name the output file with -o OUT.obj");
    dec::Mesh mesh;
    try {
        mesh = dec::generate::fromWords(words);
    } catch (const std::invalid_argument& e) {
        throw dec::cli::UsageError(e.what());
    }
    dec::writeOBJ(mesh, output);
    std::cout << output << ": " << mesh.nVertices() << " vertices, " << mesh.nEdges() << " edges, " << mesh.nFaces()
              << " faces, " << mesh.nBoundaryLoops() << " boundary loops, genus " << mesh.genus() << '\n';
    return 0;
}

}  // namespace

DEC_COMMAND("generate", "write a deterministic mesh (icosphere, torus, genus-g surface, disks ...)", usageText(), run);
