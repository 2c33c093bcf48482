// dec poisson MESH [--rho FILE|SPEC] [-o OUT.csv]: the potential φ with Δφ = ρ (Chapter 6).

#include "../Command.h"
#include "../../common/LoadMesh.h"
#include "../../common/Output.h"
#include "../../common/ReadValues.h"
#include "../../common/VertexIndexCheck.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {

using dec::cli::UsageError;

// Legendre polynomial P_l(t) by the three-term recurrence.
double legendre(int l, double t)
{
    double previous = 1.0, current = t;
    if (l == 0) return previous;
    for (int k = 1; k < l; ++k) {
        const double next = ((2 * k + 1) * t * current - k * previous) / (k + 1);
        previous = current;
        current = next;
    }
    return current;
}

// "charges:I=Q,I=Q,...": a charge Q concentrated at vertex I, i.e. ρ = Q / (dual area of I).
dec::VertexData<double> pointCharges(const dec::Mesh& mesh, const std::string& list)
{
    dec::VertexData<double> rho(static_cast<std::size_t>(mesh.nVertices()), 0.0);
    std::stringstream items(list);
    std::string item;
    while (std::getline(items, item, ',')) {
        const auto eq = item.find('=');
        if (eq == std::string::npos) throw UsageError("--rho charges: expected I=Q, found '" + item + "'");
        const long i = dec::cli::parseInteger(item.substr(0, eq), "--rho charges: the vertex index");
        const double q = dec::cli::parseNumber(item.substr(eq + 1), "--rho charges: the charge");
        if (i < 0 || i >= mesh.nVertices())
            throw UsageError("--rho charges: vertex " + std::to_string(i) + " is outside 0.." + std::to_string(mesh.nVertices() - 1));
        const dec::Vertex v = mesh.vertex(static_cast<int>(i));
        rho[v] += q / v.dualArea();
    }
    return rho;
}

// The default: +1 at vertex 0 and −1 at the vertex farthest from it.
std::string defaultSpec(const dec::Mesh& mesh)
{
    int farthest = 0;
    for (dec::Vertex v : mesh.vertices())
        if ((v.position() - mesh.position[0]).norm() > (mesh.position[farthest] - mesh.position[0]).norm()) farthest = v.index();
    return "charges:0=1," + std::to_string(farthest) + "=-1";
}

dec::VertexData<double> density(const dec::Mesh& mesh, const std::string& source)
{
    if (source.rfind("charges:", 0) == 0) return pointCharges(mesh, source.substr(8));
    if (source.rfind("harmonic:", 0) == 0) {
        const long l = dec::cli::parseInteger(source.substr(9), "--rho harmonic: the degree");
        if (l < 1 || l > 100) throw UsageError("--rho harmonic: the degree must be in 1..100");
        dec::VertexData<double> rho(static_cast<std::size_t>(mesh.nVertices()));
        for (dec::Vertex v : mesh.vertices()) {
            const double r = v.position().norm();
            rho[v] = legendre(static_cast<int>(l), r > 0.0 ? v.position().z() / r : 0.0);
        }
        return rho;
    }
    if (!std::ifstream(source))
        throw UsageError("--rho '" + source + "' is neither a readable file nor a spec (charges:I=Q,... or harmonic:L)");
    const std::vector<double> values = dec::cli::readValueColumn(source);
    if (static_cast<int>(values.size()) != mesh.nVertices())
        throw std::runtime_error(source + ": " + std::to_string(values.size()) + " values for a mesh of " +
                                 std::to_string(mesh.nVertices()) + " vertices (one per vertex expected)");
    dec::VertexData<double> rho(values.size());
    rho.raw() = values;
    return rho;
}

int run(const std::vector<std::string>& argv)
{
    const dec::cli::Arguments args(argv, {"--rho", "-o"}, {"--triangulate"});
    args.requirePositionalCount(1, 1);
    dec::Mesh mesh = dec::cli::loadMeshVerbose(args.positional(0, "MESH"), args.flag("--triangulate"));

    mesh.indexVertices();
    dec::cli::requireVertexPermutation(mesh);
    const std::string spec = args.value("--rho", defaultSpec(mesh));
    const dec::VertexData<double> rho = density(mesh, spec);
    dec::VertexData<double> phi;
    mesh.solveScalarPoissonProblem(rho, phi);
    if (static_cast<int>(phi.size()) != mesh.nVertices())
        throw std::runtime_error("solveScalarPoissonProblem (Coding 5) returned " + std::to_string(phi.size()) + " values for " +
                                 std::to_string(mesh.nVertices()) + " vertices");

    dec::cli::OutputFile out(args.value("-o", "-"));
    dec::cli::writeCsvHeader(out.stream(), {"vertex", "rho", "phi"});
    for (dec::Vertex v : mesh.vertices()) dec::cli::writeCsvRow(out.stream(), v.index(), {rho[v], phi[v]});
    out.close();
    const auto [lo, hi] = std::minmax_element(phi.begin(), phi.end());
    std::cerr << "rho: " << spec << "\nphi in [" << *lo << ", " << *hi << "]\n";
    return 0;
}

}  // namespace

DEC_COMMAND("poisson", "solve the Poisson equation Delta phi = rho on the vertices (chapter 6)",
            "usage: dec poisson MESH [--rho FILE|SPEC] [-o OUT.csv] [--triangulate]\n"
            "Solves Delta phi = rho with Mesh::solveScalarPoissonProblem, i.e. L phi = -M (rho - mean rho)\n"
            "with L the positive semidefinite cotan-Laplace matrix (Delta = -M^-1 L), M the dual areas and\n"
            "the mean area-weighted (a closed surface admits no constant source, so it is removed).\n"
            "phi is returned with area-weighted mean 0.\n"
            "--rho gives the density:\n"
            "  FILE                  one value per vertex, one per line ('#' comments and one header line allowed)\n"
            "  charges:I=Q[,I=Q...]  point charges: Q at vertex I, spread over its dual area (rho = Q / A_I)\n"
            "  harmonic:L            rho = P_L(z/|p|), the zonal spherical harmonic of degree L; on the unit\n"
            "                        sphere the exact solution is phi = -rho / (L (L+1))\n"
            "  (default: charges:0=1,K=-1 with K the vertex farthest from vertex 0)\n"
            "Output: CSV with the header `vertex,rho,phi`, one row per vertex of the loaded mesh (the file's\n"
            "order), 17 significant digits. -o - or no -o writes to standard output.\n",
            run);
