// dec operators MESH --out-dir DIR: the DEC operators d0, d1, star0, star1, star2 in Matrix Market files.

#include "../Command.h"
#include "../../common/LoadMesh.h"
#include "../../common/MatrixMarket.h"

#include <dec/DiscreteExteriorCalculus.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

int run(const std::vector<std::string>& argv)
{
    const dec::cli::Arguments args(argv, {"--out-dir"}, {});
    args.requirePositionalCount(1, 1);
    const std::string path = args.positional(0, "MESH");
    const std::string dir = args.value("--out-dir");
    const dec::Mesh mesh = dec::cli::loadMeshVerbose(path);

    dec::SparseMatrix<double> d0, d1, star0, star1, star2;
    dec::ExteriorDerivative0Form<double>::build(mesh, d0);
    dec::ExteriorDerivative1Form<double>::build(mesh, d1);
    dec::HodgeStar0Form<double>::build(mesh, star0);
    dec::HodgeStar1Form<double>::build(mesh, star1);
    dec::HodgeStar2Form<double>::build(mesh, star2);

    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir + ": cannot create the directory (" + ec.message() + ")");
    const struct {
        const char* name;
        const dec::SparseMatrix<double>& matrix;
        const char* what;
    } outputs[] = {
        {"d0", d0, "d0: |E|x|V| exterior derivative on 0-forms (row e: -1 at the tail, +1 at the tip of edge e)"},
        {"d1", d1, "d1: |F|x|E| exterior derivative on 1-forms (row f: +1/-1 as halfedge 2e/2e+1 lies in f)"},
        {"star0", star0, "star0: |V|x|V| diagonal, barycentric dual areas"},
        {"star1", star1, "star1: |E|x|E| diagonal, cotan weights (cot a + cot b)/2"},
        {"star2", star2, "star2: |F|x|F| diagonal, 1/face area"}};
    for (const auto& o : outputs) {
        const std::string file = dir + "/" + o.name + ".mtx";
        dec::cli::writeMatrixMarket(o.matrix, file, std::string(o.what) + "; mesh " + path);
        std::cout << file << ": " << o.matrix.rows() << "x" << o.matrix.cols() << ", " << o.matrix.nonZeros()
                  << " entries\n";
    }
    const std::string edges = dir + "/edges.csv";
    std::ofstream table(edges);
    table << "edge,tail,tip\n";
    for (dec::Edge e : mesh.edges())
        table << e.index() << ',' << e.halfedge().vertex().index() << ',' << e.halfedge().tipVertex().index() << '\n';
    if (!table) throw std::runtime_error(edges + ": cannot write");
    std::cout << edges << ": the tail and tip vertex of each edge (0-based)\n";
    const dec::SparseMatrix<double> dd = d1 * d0;
    std::cout << "max |d1 d0| = " << dec::maxAbs(dd) << '\n';
    return 0;
}

}  // namespace

DEC_COMMAND("operators", "the DEC operators d0, d1, star0, star1, star2 as Matrix Market files",
            "usage: dec operators MESH --out-dir DIR [--reference]\n"
            "Builds the exterior derivatives and diagonal Hodge stars (Coding 14-15) and writes\n"
            "DIR/d0.mtx, d1.mtx, star0.mtx, star1.mtx, star2.mtx (Matrix Market coordinate, 1-based) and\n"
            "DIR/edges.csv (the tail and tip vertex of each edge).\n"
            "Rows and columns are vertex, edge and face indices as in the OBJ file; edge e runs like its\n"
            "halfedge 2e, and only real faces are 2-cells (boundary loops have no row in d1 or star2).\n"
            "Prints the sizes and max |d1 d0|, which must be 0.\n",
            run);
