#include <dec/Connection.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 22 (notes §8.4.1, Algorithm 6: Trivial-Connection++). The connection angles, one per
// edge (the angle of its dual edge), of the smoothest trivial connection with the given indices:
//  1. u_v = -K_v + 2 pi k_v (gaussCurvature, singularity); solve d0^T star1 d0 betaTilde = u with
//     the factor already in harmonicBases.laplacian (backsolvePositiveDefinite, no new factoring);
//     the coexact part is star1 d0 betaTilde (its d0^T is exactly u).
//  2. For each generator i, the right-hand side targets_i - (integral of the coexact part along
//     generator i); solve periodMatrix z = rhs (a small dense system: periodMatrix.lu().solve(rhs)).
//  3. angles = coexact part + sum_j z_j dualBases[j]. On a sphere there are no generators: skip 2.
// The operators are harmonicBases.d0 and harmonicBases.star1.
void Connection::compute(const VertexData<int>& /*singularity*/, DenseVector<double>& /*angles*/) const
{
    // TODO(Coding 22)
    throw NotImplemented("Coding 22: Connection::compute");
}

}  // namespace dec
