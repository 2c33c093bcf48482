#include <dec/HarmonicBases.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 18 (notes §8.2.2). A closed primal 1-form that is not exact, made from one generator: a
// vector with one value per edge, zero except on the edges the loop crosses. For a step h of the
// loop (it crosses edge h.edge() from h.flip().face() into h.face()) add +1 when the crossing goes
// along the edge's dual edge (h is the edge's own halfedge, orientationSign(h) = +1) and -1
// otherwise. Be careful about orientation: in every face the loop passes through, the two crossed
// edges then cancel in d1, so d1 of the result is zero.
DenseVector<double> HarmonicBases::buildClosedPrimalOneForm(const DualLoop& /*generator*/) const
{
    // TODO(Coding 18)
    throw NotImplemented("Coding 18: HarmonicBases::buildClosedPrimalOneForm");
}

}  // namespace dec
