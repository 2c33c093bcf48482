#include <dec/HarmonicBases.h>

namespace dec {

DenseVector<double> HarmonicBases::buildClosedPrimalOneForm(const DualLoop& generator) const
{
    DenseVector<double> omega = DenseVector<double>::Zero(mesh.nEdges());
    for (HalfEdge h : generator) omega[h.edge().index()] += orientationSign(h);
    return omega;
}

}  // namespace dec
