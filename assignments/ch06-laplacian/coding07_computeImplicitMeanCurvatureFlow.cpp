#include <dec/Mesh.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 7 (notes §6.6). Move the vertices by `steps` backward Euler steps of mean curvature
// flow ∂f/∂t = Δf with time step h: each step solves (M + hL) f_next = M f for the positions f,
// with A = M + hL from buildFlowOperator at the current positions. Treat x, y and z as three
// right-hand sides of one system: factor A once per step (SparseFactor<double>) and solve
// all three with it. Writes the result into `position`.
void Mesh::computeImplicitMeanCurvatureFlow(double h, int steps)
{
    // TODO(Coding 7)
    throw NotImplemented("Coding 7: Mesh::computeImplicitMeanCurvatureFlow");
}

}  // namespace dec
