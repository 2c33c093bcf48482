#include <dec/HarmonicBases.h>

namespace dec {

void HarmonicBases::build(const std::vector<DualLoop>& generators, std::vector<DenseVector<double>>& bases)
{
    if (laplacian.empty()) {
        SparseMatrix<double> A = gramOfColumns(d0, star1.diagonal());  // d0ᵀ ⋆1 d0
        pinVertexConstants(mesh, A);
        laplacian.build(A, SparseFactor<double>::Kind::Cholesky);
    }
    bases.clear();
    bases.reserve(generators.size());
    for (const DualLoop& loop : generators) {
        const DenseVector<double> omega = buildClosedPrimalOneForm(loop);
        const DenseVector<double> rhs = d0.transpose() * (star1 * omega);
        const DenseVector<double> alpha = backsolvePositiveDefinite<double>(laplacian, rhs);
        bases.push_back(omega - d0 * alpha);
    }
}

}  // namespace dec
