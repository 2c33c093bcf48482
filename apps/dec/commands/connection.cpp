// dec connection MESH --singularity VERTEX:INDEX ... -o OUT.json: a direction field from a trivial
// connection with prescribed singularities.

#include "../Command.h"
#include "../../common/LoadMesh.h"

#include <dec/Connection.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>

namespace {

// "VERTEX:INDEX" -> singularity[VERTEX] = INDEX, with one-line errors for anything else.
void parseSingularity(const std::string& text, const dec::Mesh& mesh, dec::VertexData<int>& singularity,
                      std::vector<char>& given)
{
    const auto colon = text.find(':');
    if (colon == std::string::npos)
        throw dec::cli::UsageError("--singularity '" + text + "': expected VERTEX:INDEX, e.g. 12:1");
    const long vertex = dec::cli::parseInteger(text.substr(0, colon), "--singularity vertex");
    const long index = dec::cli::parseInteger(text.substr(colon + 1), "--singularity index");
    if (vertex < 0 || vertex >= mesh.nVertices())
        throw dec::cli::UsageError("--singularity " + text + ": vertex " + std::to_string(vertex) +
                                   " does not exist (the mesh has vertices 0.." + std::to_string(mesh.nVertices() - 1) +
                                   ")");
    if (given[static_cast<std::size_t>(vertex)])
        throw dec::cli::UsageError("--singularity " + text + ": vertex " + std::to_string(vertex) + " is given twice");
    given[static_cast<std::size_t>(vertex)] = 1;
    singularity[static_cast<std::size_t>(vertex)] = static_cast<int>(index);
}

double seconds(std::chrono::steady_clock::time_point since)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

int run(const std::vector<std::string>& argv)
{
    const dec::cli::Arguments args(argv, {"--singularity", "-o"}, {});
    args.requirePositionalCount(1, 1);
    const std::string path = args.positional(0, "MESH");
    const std::string out = args.value("-o");
    const dec::Mesh mesh = dec::cli::loadMeshVerbose(path);
    if (!mesh.isClosed())
        throw std::runtime_error(path + ": has " + std::to_string(mesh.nBoundaryLoops()) +
                                 " boundary loop(s); trivial connections are computed on closed surfaces");
    dec::cli::requireConnected(mesh, path, "the connection is computed");

    dec::VertexData<int> singularity(static_cast<std::size_t>(mesh.nVertices()), 0);
    std::vector<char> given(static_cast<std::size_t>(mesh.nVertices()), 0);
    for (const std::string& s : args.values("--singularity")) parseSingularity(s, mesh, singularity, given);
    try {
        dec::requireValidSingularities(mesh, singularity);
    } catch (const std::invalid_argument& e) {
        throw dec::cli::UsageError(e.what());
    }

    auto start = std::chrono::steady_clock::now();
    const dec::Connection connection(mesh);
    const double setup = seconds(start);
    start = std::chrono::steady_clock::now();
    dec::DenseVector<double> angles;
    connection.compute(singularity, angles);
    const double solve = seconds(start);
    const dec::FaceData<dec::Vector3> directions = dec::connectionToFaceVectors(mesh, angles);

    // How well the result does what it should: d0^T angles = -K + 2 pi k, generator integrals.
    const dec::DenseVector<double> curvature = connection.harmonicBases.d0.transpose() * angles;
    double cellError = 0.0;
    for (dec::Vertex v : mesh.vertices())
        cellError = std::max(
            cellError, std::abs(curvature[v.index()] + connection.gaussCurvature[v] - 2.0 * dec::PI * singularity[v]));
    double generatorError = 0.0;
    for (std::size_t i = 0; i < connection.generators().size(); ++i)
        generatorError = std::max(generatorError, std::abs(dec::integrate(connection.generators()[i], angles) -
                                                           connection.generatorTargets[i]));

    nlohmann::json singular = nlohmann::json::array();
    for (dec::Vertex v : mesh.vertices())
        if (singularity[v] != 0) singular.push_back({{"vertex", v.index()}, {"index", singularity[v]}});
    nlohmann::json faceVectors = nlohmann::json::array();
    for (dec::Face f : mesh.faces()) faceVectors.push_back({directions[f].x(), directions[f].y(), directions[f].z()});
    const std::vector<double> angleList(angles.data(), angles.data() + angles.size());
    const nlohmann::json document = {
        {"mesh", path}, {"singularities", singular}, {"directions", faceVectors}, {"angles", angleList}};
    std::ofstream file(out);
    if (!file) throw std::runtime_error(out + ": cannot open for writing");
    file << document.dump() << '\n';
    if (!file) throw std::runtime_error(out + ": write failed");

    std::cout << "wrote " << out << ": " << mesh.nFaces() << " unit vectors, " << mesh.nEdges() << " angles\n"
              << "genus " << mesh.genus() << ", " << connection.generators().size() << " generators, "
              << singular.size() << " singular vertices\n"
              << "max |d0^T phi + K - 2 pi k| = " << cellError << ", max generator error = " << generatorError << '\n'
              << "setup " << setup << " s, solve " << solve << " s\n";
    return 0;
}

}  // namespace

DEC_COMMAND("connection", "a unit direction field from a trivial connection with given singularities",
            "usage: dec connection MESH [--singularity VERTEX:INDEX]... -o OUT.json [--reference]\n"
            "Computes the smoothest trivial connection (Coding 20-22, Trivial-Connection++) with integer index\n"
            "INDEX at each listed vertex (0 elsewhere) on a closed connected mesh. The indices must sum to the\n"
            "Euler characteristic (2 on a sphere: e.g. --singularity 0:1 --singularity 5:1; none on a torus).\n"
            "Writes JSON: \"directions\" (one unit vector [x,y,z] per face, transported from face 0),\n"
            "\"angles\" (the connection angle of each edge's dual edge) and \"singularities\".\n",
            run);
