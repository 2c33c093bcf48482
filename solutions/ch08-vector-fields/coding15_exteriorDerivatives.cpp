#include <dec/DiscreteExteriorCalculus.h>
#include <dec/OneForms.h>

namespace dec {

// Both operators are written column by column (fromColumns), which needs no triplets.

// Column v of d0: the edges around v, -1 where v is the edge's tail, +1 where it is its tip. An
// outgoing halfedge h leaves v, so v is the tail of h's edge exactly when h is the edge's own
// halfedge (orientationSign(h) = +1).
template <class T>
void ExteriorDerivative0Form<T>::build(const Mesh& mesh, SparseMatrix<T>& d0)
{
    d0 = fromColumns<T>(mesh.nEdges(), mesh.nVertices(), [&mesh](long v, auto&& add) {
        for (HalfEdge h : mesh.vertex(static_cast<int>(v)).outgoing()) add(h.edge().index(), T(-orientationSign(h)));
    });
}

// Column e of d1: the real faces on either side of e, each with the sign of its halfedge.
template <class T>
void ExteriorDerivative1Form<T>::build(const Mesh& mesh, SparseMatrix<T>& d1)
{
    d1 = fromColumns<T>(mesh.nFaces(), mesh.nEdges(), [&mesh](long e, auto&& add) {
        const HalfEdge h = mesh.edge(static_cast<int>(e)).halfedge();
        for (HalfEdge side : {h, h.flip()})
            if (!side.onBoundary()) add(side.face().index(), T(orientationSign(side)));
    });
}

template class ExteriorDerivative0Form<double>;
template class ExteriorDerivative0Form<Complex>;
template class ExteriorDerivative1Form<double>;
template class ExteriorDerivative1Form<Complex>;

}  // namespace dec
