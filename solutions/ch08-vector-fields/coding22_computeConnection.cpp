#include <dec/Connection.h>

#include <Eigen/LU>

namespace dec {

void Connection::compute(const VertexData<int>& singularity, DenseVector<double>& angles) const
{
    DenseVector<double> u(mesh.nVertices());
    for (Vertex v : mesh.vertices()) u[v.index()] = -gaussCurvature[v] + 2.0 * PI * singularity[v];
    const DenseVector<double> betaTilde = backsolvePositiveDefinite<double>(harmonicBases.laplacian, u);
    angles = harmonicBases.star1 * (harmonicBases.d0 * betaTilde);

    const auto n = static_cast<Eigen::Index>(generators().size());
    if (n == 0) return;
    DenseVector<double> rhs(n);
    for (Eigen::Index i = 0; i < n; ++i)
        rhs[i] = generatorTargets[static_cast<std::size_t>(i)] -
                 integrate(generators()[static_cast<std::size_t>(i)], angles);
    const DenseVector<double> z = periodMatrix.partialPivLu().solve(rhs);
    for (Eigen::Index j = 0; j < n; ++j) angles += z[j] * dualBases[static_cast<std::size_t>(j)];
}

}  // namespace dec
