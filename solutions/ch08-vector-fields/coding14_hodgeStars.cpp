#include <dec/DiscreteExteriorCalculus.h>

#include <vector>

namespace dec {

template <class T>
void HodgeStar0Form<T>::build(const Mesh& mesh, SparseMatrix<T>& star0)
{
    std::vector<Triplet<T>> entries;
    entries.reserve(static_cast<std::size_t>(mesh.nVertices()));
    for (Vertex v : mesh.vertices()) entries.emplace_back(v.index(), v.index(), T(v.dualArea()));
    star0 = fromTriplets<T>(mesh.nVertices(), mesh.nVertices(), entries);
}

template <class T>
void HodgeStar1Form<T>::build(const Mesh& mesh, SparseMatrix<T>& star1)
{
    std::vector<Triplet<T>> entries;
    entries.reserve(static_cast<std::size_t>(mesh.nEdges()));
    for (Edge e : mesh.edges()) {
        const HalfEdge h = e.halfedge();
        entries.emplace_back(e.index(), e.index(), T(0.5 * (h.cotan() + h.flip().cotan())));
    }
    star1 = fromTriplets<T>(mesh.nEdges(), mesh.nEdges(), entries);
}

template <class T>
void HodgeStar2Form<T>::build(const Mesh& mesh, SparseMatrix<T>& star2)
{
    std::vector<Triplet<T>> entries;
    entries.reserve(static_cast<std::size_t>(mesh.nFaces()));
    for (Face f : mesh.faces()) entries.emplace_back(f.index(), f.index(), T(1.0 / f.area()));
    star2 = fromTriplets<T>(mesh.nFaces(), mesh.nFaces(), entries);
}

template class HodgeStar0Form<double>;
template class HodgeStar0Form<Complex>;
template class HodgeStar1Form<double>;
template class HodgeStar1Form<Complex>;
template class HodgeStar2Form<double>;
template class HodgeStar2Form<Complex>;

}  // namespace dec
