#include <dec/DiscreteExteriorCalculus.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 14 (notes §3.6.4, §8.1.3). The diagonal Hodge star on 0-forms: a |V|x|V| matrix whose
// entry (i, i) is the area of vertex i's dual cell, Vertex::dualArea() (Coding 3). Row i is
// vertex index i. T may be double or Complex; the entries are real either way (T(value)).
// Fill star0 from triplets (fromTriplets in LinearAlgebra.h) so it has exactly |V| entries.
template <class T>
void HodgeStar0Form<T>::build(const Mesh& /*mesh*/, SparseMatrix<T>& /*star0*/)
{
    // TODO(Coding 14)
    throw NotImplemented("Coding 14: HodgeStar0Form<T>::build");
}

// Coding 14 (notes §3.6.4, §6.3). The diagonal Hodge star on 1-forms: |E|x|E|, entry (e, e) the
// ratio of dual to primal edge length, which for the circumcentric dual is the cotan weight
// (cot a + cot b) / 2 of the two angles opposite edge e. HalfEdge::cotan() (Coding 2) gives each
// angle from its halfedge, and 0 for a halfedge on the boundary, so a boundary edge gets cot a / 2.
template <class T>
void HodgeStar1Form<T>::build(const Mesh& /*mesh*/, SparseMatrix<T>& /*star1*/)
{
    // TODO(Coding 14)
    throw NotImplemented("Coding 14: HodgeStar1Form<T>::build");
}

// Coding 14 (notes §3.6.4). The diagonal Hodge star on 2-forms: |F|x|F| (real faces only),
// entry (f, f) = 1 / area of face f: a dual vertex has "volume" 1, the face its area.
template <class T>
void HodgeStar2Form<T>::build(const Mesh& /*mesh*/, SparseMatrix<T>& /*star2*/)
{
    // TODO(Coding 14)
    throw NotImplemented("Coding 14: HodgeStar2Form<T>::build");
}

// The programs use these two scalar types; keep the lines when you implement the builders.
template class HodgeStar0Form<double>;
template class HodgeStar0Form<Complex>;
template class HodgeStar1Form<double>;
template class HodgeStar1Form<Complex>;
template class HodgeStar2Form<double>;
template class HodgeStar2Form<Complex>;

}  // namespace dec
