// dec hodge MESH [--field SPEC|FILE] -o OUT: Helmholtz-Hodge decomposition of a 1-form.

#include "../Command.h"
#include "../../common/LoadMesh.h"

#include <dec/HodgeDecomposition.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace {

using dec::DenseVector;
using dec::Vector3;

// The 1-form of an ambient vector field X: its integral along each edge, by the midpoint rule.
template <class Field>
DenseVector<double> integrateAlongEdges(const dec::Mesh& mesh, Field X)
{
    DenseVector<double> omega(mesh.nEdges());
    for (dec::Edge e : mesh.edges()) {
        const dec::HalfEdge h = e.halfedge();
        const Vector3 mid = 0.5 * (h.vertex().position() + h.tipVertex().position());
        omega[e.index()] = X(mid).dot(h.vector());
    }
    return omega;
}

// A field with all three parts: the gradient of a function, the codifferential of a 2-form and the
// integral of a rotation about the z axis (which circulates around the holes of a torus).
DenseVector<double> testField(const dec::Mesh& mesh, const dec::HodgeDecomposition& hodge)
{
    DenseVector<double> f(mesh.nVertices());
    for (dec::Vertex v : mesh.vertices()) {
        const Vector3& p = v.position();
        f[v.index()] = std::sin(2.0 * p.x()) + p.y() * p.z();
    }
    DenseVector<double> g(mesh.nFaces());
    for (dec::Face face : mesh.faces()) {
        const Vector3 c = face.centroid();
        g[face.index()] = face.area() * (std::cos(3.0 * c.z()) + c.x());
    }
    return hodge.exactPart(f) + hodge.coexactPart(g) +
           integrateAlongEdges(mesh, [](const Vector3& p) { return Vector3(-p.y(), p.x(), 0.0); });
}

DenseVector<double> readField(const std::string& path, const dec::Mesh& mesh)
{
    std::ifstream in(path);
    if (!in) throw dec::cli::UsageError("--field: '" + path + "' is neither a known field nor a readable file");
    std::vector<double> values;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream words(line);
        std::string word, extra;
        if (!(words >> word)) continue;
        if (words >> extra)
            throw std::runtime_error(path + ":" + std::to_string(number) + ": expected one number per line, found '" +
                                     line + "'");
        try {
            values.push_back(dec::cli::parseNumber(word, "value"));
        } catch (const dec::cli::UsageError&) {
            throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + word + "' is not a finite number");
        }
    }
    if (static_cast<int>(values.size()) != mesh.nEdges())
        throw std::runtime_error(path + ": " + std::to_string(values.size()) + " values, but the mesh has " +
                                 std::to_string(mesh.nEdges()) + " edges (one value per edge, in edge order)");
    return Eigen::Map<const DenseVector<double>>(values.data(), static_cast<Eigen::Index>(values.size()));
}

DenseVector<double> fieldFromSpec(const std::string& spec, const dec::Mesh& mesh, const dec::HodgeDecomposition& hodge)
{
    if (spec == "test") return testField(mesh, hodge);
    const std::string axes = "xyz";
    for (int a = 0; a < 3; ++a) {
        const Vector3 axis = Vector3::Unit(a);
        if (spec == std::string("rotation-") + axes[static_cast<std::size_t>(a)])
            return integrateAlongEdges(mesh, [axis](const Vector3& p) { return axis.cross(p); });
        if (spec == std::string("gradient-") + axes[static_cast<std::size_t>(a)])
            return integrateAlongEdges(mesh, [axis](const Vector3&) { return axis; });
    }
    return readField(spec, mesh);
}

// a^T star1 a: the squared norm where star1 is positive (it may not be on obtuse meshes).
double energy(const dec::HodgeDecomposition& h, const DenseVector<double>& a) { return a.dot(h.star1 * a); }

int run(const std::vector<std::string>& argv)
{
    const dec::cli::Arguments args(argv, {"--field", "-o"}, {});
    args.requirePositionalCount(1, 1);
    const std::string path = args.positional(0, "MESH");
    const std::string out = args.value("-o");
    const dec::Mesh mesh = dec::cli::loadMeshVerbose(path);
    const dec::HodgeDecomposition hodge(mesh);
    const DenseVector<double> omega = fieldFromSpec(args.value("--field", "test"), mesh, hodge);

    const DenseVector<double> alpha = hodge.computeZeroFormPotential(omega);
    const DenseVector<double> beta = hodge.computeTwoFormPotential(omega);
    const DenseVector<double> gamma = hodge.extractHarmonicPart(omega, alpha, beta);
    const DenseVector<double> exact = hodge.exactPart(alpha), coexact = hodge.coexactPart(beta);

    std::ofstream file(out);
    if (!file) throw std::runtime_error(out + ": cannot open for writing");
    file << "edge,tail,tip,omega,exact,coexact,harmonic\n" << std::setprecision(17);
    for (dec::Edge e : mesh.edges()) {
        const int i = e.index();
        file << i << ',' << e.halfedge().vertex().index() << ',' << e.halfedge().tipVertex().index() << ',' << omega[i]
             << ',' << exact[i] << ',' << coexact[i] << ',' << gamma[i] << '\n';
    }
    if (!file) throw std::runtime_error(out + ": write failed");

    const double scale = std::max(std::abs(energy(hodge, omega)), 1e-300);
    std::cout << std::setprecision(6) << "wrote " << out << " (" << mesh.nEdges() << " edges)\n"
              << "energies a^T star1 a: omega " << energy(hodge, omega) << ", exact " << energy(hodge, exact)
              << ", coexact " << energy(hodge, coexact) << ", harmonic " << energy(hodge, gamma) << '\n'
              << "reconstruction max |omega - parts| = " << (omega - exact - coexact - gamma).cwiseAbs().maxCoeff()
              << '\n'
              << "star1 inner products / omega's energy: <exact,coexact> " << exact.dot(hodge.star1 * coexact) / scale
              << ", <exact,harmonic> " << exact.dot(hodge.star1 * gamma) / scale << ", <coexact,harmonic> "
              << coexact.dot(hodge.star1 * gamma) / scale << '\n';
    return 0;
}

}  // namespace

DEC_COMMAND("hodge", "Helmholtz-Hodge decomposition of a 1-form into exact, coexact and harmonic parts",
            "usage: dec hodge MESH [--field SPEC|FILE] -o OUT.csv [--reference]\n"
            "Decomposes a primal 1-form omega = d alpha + delta beta + gamma (Coding 16) and writes one CSV\n"
            "row per edge: edge,tail,tip,omega,exact,coexact,harmonic (values integrated along the edge,\n"
            "from tail to tip). Prints the parts' energies a^T star1 a and their star1 inner products.\n"
            "--field chooses omega:\n"
            "  test (default)        a gradient plus a codifferential plus a rotation about z: all three\n"
            "                        parts on a torus (the harmonic part vanishes on a sphere)\n"
            "  rotation-x|y|z        the ambient rotation field axis x p, integrated along the edges\n"
            "  gradient-x|y|z        the ambient constant field along an axis (an exact form)\n"
            "  FILE                  one number per edge, one per line in edge order ('#' starts a comment)\n",
            run);
