#include <dec/DiscreteExteriorCalculus.h>

namespace dec {

// Each star is diagonal: one ratio of dual to primal volume per element, written straight into
// a diagonal matrix.

template <class T>
void HodgeStar0Form<T>::build(const Mesh& mesh, SparseMatrix<T>& star0)
{
    DenseVector<T> d(mesh.nVertices());
    for (Vertex v : mesh.vertices()) d[v.index()] = T(v.dualArea());
    star0 = diagonal<T>(d);
}

template <class T>
void HodgeStar1Form<T>::build(const Mesh& mesh, SparseMatrix<T>& star1)
{
    DenseVector<T> d(mesh.nEdges());
    for (Edge e : mesh.edges()) {
        const HalfEdge h = e.halfedge();
        d[e.index()] = T(0.5 * (h.cotan() + h.flip().cotan()));
    }
    star1 = diagonal<T>(d);
}

template <class T>
void HodgeStar2Form<T>::build(const Mesh& mesh, SparseMatrix<T>& star2)
{
    DenseVector<T> d(mesh.nFaces());
    for (Face f : mesh.faces()) d[f.index()] = T(1.0 / f.area());
    star2 = diagonal<T>(d);
}

template class HodgeStar0Form<double>;
template class HodgeStar0Form<Complex>;
template class HodgeStar1Form<double>;
template class HodgeStar1Form<Complex>;
template class HodgeStar2Form<double>;
template class HodgeStar2Form<Complex>;

}  // namespace dec
