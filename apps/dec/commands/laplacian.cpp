// dec laplacian MESH -o L.mtx [--mass M.mtx]: the cotan-Laplace matrix and the dual-area mass
// matrix in Matrix Market format (Chapter 6).

#include "../Command.h"
#include "../../common/LoadMesh.h"
#include "../../common/Output.h"
#include "../../common/VertexIndexCheck.h"

#include <iostream>

namespace {

int run(const std::vector<std::string>& argv)
{
    const dec::cli::Arguments args(argv, {"-o", "--mass"}, {"--triangulate"});
    args.requirePositionalCount(1, 1);
    const std::string lPath = args.value("-o");
    dec::Mesh mesh = dec::cli::loadMeshVerbose(args.positional(0, "MESH"), args.flag("--triangulate"));

    mesh.indexVertices();
    dec::cli::requireVertexPermutation(mesh);
    dec::SparseMatrix<double> L;
    mesh.buildLaplacian(L);
    if (L.rows() != mesh.nVertices() || L.cols() != mesh.nVertices())
        throw std::runtime_error("buildLaplacian (Coding 4) made a " + std::to_string(L.rows()) + "x" + std::to_string(L.cols()) +
                                 " matrix for " + std::to_string(mesh.nVertices()) + " vertices");
    // Write rows and columns in vertex order, whatever numbering indexVertices chose.
    const std::vector<int> vertex = dec::cli::vertexOfRow(mesh);

    dec::SparseMatrix<double> M;
    if (args.has("--mass")) {
        dec::DenseVector<double> area(mesh.nVertices());
        for (dec::Vertex v : mesh.vertices()) area[v.index()] = v.dualArea();
        M = dec::diagonal<double>(area);
    }

    dec::cli::OutputFile lFile(lPath);
    dec::cli::writeMatrixMarket(lFile.stream(), L,
                                {"cotan-Laplace matrix L of " + args.positional(0, "MESH") + " (dec laplacian)",
                                 "row/column k = vertex k-1; L_ij = -(cot a + cot b)/2 on edges, L_ii = -sum_{j!=i} L_ij",
                                 "positive semidefinite; Laplace-Beltrami = -M^-1 L"},
                                vertex, vertex);
    lFile.close();
    if (args.has("--mass")) {
        dec::cli::OutputFile mFile(args.value("--mass"));
        dec::cli::writeMatrixMarket(mFile.stream(), M,
                                    {"mass matrix M of " + args.positional(0, "MESH") + " (dec laplacian --mass)",
                                     "diagonal; M_ii = one third of the area of the faces around vertex i-1"});
        mFile.close();
    }
    std::cerr << "L: " << L.rows() << "x" << L.cols() << ", " << L.nonZeros() << " stored entries\n";
    return 0;
}

}  // namespace

DEC_COMMAND("laplacian", "cotan-Laplace and mass matrices in Matrix Market format (chapter 6)",
            "usage: dec laplacian MESH -o L.mtx [--mass M.mtx] [--triangulate]\n"
            "Writes the cotan-Laplace matrix L of Mesh::buildLaplacian (|V| x |V|) and, with --mass,\n"
            "the diagonal matrix M of dual areas (Vertex::dualArea, one third of the incident face areas).\n"
            "Sign and scaling: for an edge ij with opposite angles a and b,\n"
            "  L_ij = -(cot a + cot b)/2,   L_ii = sum over neighbours j of (cot a + cot b)/2,\n"
            "so (L u)_i = sum_j (cot a + cot b)/2 (u_i - u_j): L is symmetric positive semidefinite, its\n"
            "rows sum to 0, and the Laplace-Beltrami operator is Delta = -M^-1 L (negative semidefinite).\n"
            "A boundary edge has one opposite angle. Obtuse angles give negative weights (positive\n"
            "off-diagonal entries); they are kept.\n"
            "Format: Matrix Market `coordinate real general`, 1-based, every stored entry (both triangles);\n"
            "row and column k stand for vertex k-1 of the loaded mesh (the file's order). -o - writes to\n"
            "standard output.\n",
            run);
