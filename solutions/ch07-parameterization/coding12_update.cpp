#include <dec/ConformalParameterization.h>

namespace dec {

void ConformalParameterization::update()
{
    SparseMatrix<Complex> E;
    buildEnergy(E);
    const DenseMatrix<Complex> z = smallestEig<Complex>(E, startingVector(mesh_.nVertices()));
    for (Vertex v : mesh_.vertices()) {
        const Complex zv = z(v.index(), 0);
        mesh_.texcoord[v] = Vector2(zv.real(), zv.imag());
    }
    mesh_.hasTexcoords = true;
}

}  // namespace dec
