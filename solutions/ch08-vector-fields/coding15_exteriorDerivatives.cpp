#include <dec/DiscreteExteriorCalculus.h>
#include <dec/OneForms.h>

#include <vector>

namespace dec {

template <class T>
void ExteriorDerivative0Form<T>::build(const Mesh& mesh, SparseMatrix<T>& d0)
{
    std::vector<Triplet<T>> entries;
    entries.reserve(2 * static_cast<std::size_t>(mesh.nEdges()));
    for (Edge e : mesh.edges()) {
        const HalfEdge h = e.halfedge();
        entries.emplace_back(e.index(), h.vertex().index(), T(-1.0));
        entries.emplace_back(e.index(), h.tipVertex().index(), T(1.0));
    }
    d0 = fromTriplets<T>(mesh.nEdges(), mesh.nVertices(), entries);
}

template <class T>
void ExteriorDerivative1Form<T>::build(const Mesh& mesh, SparseMatrix<T>& d1)
{
    std::vector<Triplet<T>> entries;
    entries.reserve(3 * static_cast<std::size_t>(mesh.nFaces()));
    for (Face f : mesh.faces())
        for (HalfEdge h : f.halfedges()) entries.emplace_back(f.index(), h.edge().index(), T(orientationSign(h)));
    d1 = fromTriplets<T>(mesh.nFaces(), mesh.nEdges(), entries);
}

template class ExteriorDerivative0Form<double>;
template class ExteriorDerivative0Form<Complex>;
template class ExteriorDerivative1Form<double>;
template class ExteriorDerivative1Form<Complex>;

}  // namespace dec
