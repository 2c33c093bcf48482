#include <dec/DiscreteExteriorCalculus.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 15 (notes §3.6.3, §8.1.3). The exterior derivative on 0-forms, d0: |E|x|V|. Applied to a
// function f (one value per vertex) it gives the 1-form (d0 f)_e = f(tip) - f(tail), with edge e
// oriented like its halfedge e.halfedge() (tail h.vertex(), tip h.tipVertex()). So row e has exactly
// two entries: -1 in the tail's column and +1 in the tip's.
template <class T>
void ExteriorDerivative0Form<T>::build(const Mesh& /*mesh*/, SparseMatrix<T>& /*d0*/)
{
    // TODO(Coding 15)
    throw NotImplemented("Coding 15: ExteriorDerivative0Form<T>::build");
}

// Coding 15 (notes §3.6.3, §8.1.3). The exterior derivative on 1-forms, d1: |F|x|E| (real faces
// only). (d1 w)_f is the circulation of w around face f, counter-clockwise: for each halfedge h of
// the face, +w_e when h is the edge's own halfedge (e.halfedge() == h) and -w_e when it is the
// other one. Check your two builders together: d1 * d0 must be exactly zero.
template <class T>
void ExteriorDerivative1Form<T>::build(const Mesh& /*mesh*/, SparseMatrix<T>& /*d1*/)
{
    // TODO(Coding 15)
    throw NotImplemented("Coding 15: ExteriorDerivative1Form<T>::build");
}

// The programs use these two scalar types; keep the lines when you implement the builders.
template class ExteriorDerivative0Form<double>;
template class ExteriorDerivative0Form<Complex>;
template class ExteriorDerivative1Form<double>;
template class ExteriorDerivative1Form<Complex>;

}  // namespace dec
