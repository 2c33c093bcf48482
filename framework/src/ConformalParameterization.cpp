// The framework side of chapter 7: topology check, starting vector and texcoord normalization.
// buildEnergy and update are exercises (assignments/ch07-parameterization/).

#include <dec/ConformalParameterization.h>

#include <cmath>
#include <stdexcept>

namespace dec {

std::string diskTopologyProblem(const Mesh& mesh)
{
    const int components = mesh.connectedComponents();
    if (components != 1)
        return "the mesh has " + std::to_string(components) +
               " connected components; conformal flattening needs one topological disk";
    if (mesh.isClosed())
        return "the mesh is closed (no boundary loop); conformal flattening needs a topological disk: cut it open "
               "first";
    if (mesh.nBoundaryLoops() > 1)
        return "the mesh has " + std::to_string(mesh.nBoundaryLoops()) +
               " boundary loops; conformal flattening needs a topological disk (exactly one boundary loop)";
    if (mesh.genus() != 0)
        return "the mesh has genus " + std::to_string(mesh.genus()) +
               "; conformal flattening needs a topological disk (genus 0, one boundary loop)";
    return {};
}

ConformalParameterization::ConformalParameterization(Mesh& mesh) : mesh_(mesh)
{
    const std::string problem = diskTopologyProblem(mesh);
    if (!problem.empty()) throw std::invalid_argument(problem);
}

DenseMatrix<Complex> ConformalParameterization::startingVector(int n)
{
    // Weyl sequences: equidistributed, far from constant, identical on every platform.
    DenseMatrix<Complex> x(n, 1);
    for (int i = 0; i < n; ++i) {
        const double a = std::fmod(0.6180339887498949 * (i + 1), 1.0);
        const double b = std::fmod(0.4142135623730950 * (i + 1), 1.0);
        x(i, 0) = Complex(a - 0.5, b - 0.5);
    }
    return x;
}

void normalizeTexcoords(Mesh& mesh)
{
    if (mesh.nVertices() == 0) return;
    Vector2 mean = Vector2::Zero();
    for (const Vector2& t : mesh.texcoord) mean += t;
    mean /= static_cast<double>(mesh.nVertices());
    double radius = 0.0;
    for (const Vector2& t : mesh.texcoord) radius = std::max(radius, (t - mean).norm());
    if (!(radius > 0.0) || !std::isfinite(radius))
        throw std::invalid_argument("cannot normalize the texture coordinates: they all coincide or are not finite");
    for (Vector2& t : mesh.texcoord) t = (t - mean) / radius;
}

}  // namespace dec
