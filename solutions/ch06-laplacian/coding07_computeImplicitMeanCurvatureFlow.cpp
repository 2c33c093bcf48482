#include <dec/Mesh.h>

#include <stdexcept>
#include <string>

namespace dec {

void Mesh::computeImplicitMeanCurvatureFlow(double h, int steps)
{
    if (!(h > 0.0)) throw std::invalid_argument("mean curvature flow: the time step must be positive, not " + std::to_string(h));
    if (steps < 0) throw std::invalid_argument("mean curvature flow: the number of steps must not be negative");
    indexVertices();  // the rows of A and of the right-hand side

    const int n = nVertices();
    SparseMatrix<double> A;  // kept across steps: buildFlowOperator refills it in place
    for (int step = 0; step < steps; ++step) {
        // Both sides from the current positions: A = M + hL, right-hand side M f (one column
        // per coordinate).
        buildFlowOperator(A, h);
        DenseMatrix<double> rhs(n, 3);
        for (Vertex v : vertices()) rhs.row(vertexIndex[v]) = v.dualArea() * position[v].transpose();

        SparseFactor<double> factor;
        factor.build(A, SparseFactor<double>::Kind::Cholesky);  // one factorization for x, y and z
        const DenseMatrix<double> next = factor.solve(rhs);
        for (Vertex v : vertices()) position[v] = next.row(vertexIndex[v]).transpose();
    }
}

}  // namespace dec
