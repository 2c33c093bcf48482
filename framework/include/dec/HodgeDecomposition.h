#pragma once
// Coding 16 (notes §8.1.3): Helmholtz-Hodge decomposition of a primal 1-form,
//   omega = d alpha + delta beta + gamma,
// with alpha a 0-form (one value per vertex), beta a 2-form (one value per real face), d alpha the
// exact part, delta beta = star1^-1 d1^T star2 beta the coexact part and gamma the harmonic part
// (d1 gamma = 0 and d0^T star1 gamma = 0). The three parts are orthogonal in the star1 inner product
// <a, b> = a^T star1 b. On a mesh with boundary the same formulas use the operators of
// DiscreteExteriorCalculus.h (boundary faces are not 2-cells), and the harmonic space has dimension
// 2g + b - 1 (b boundary loops) instead of 2g.

#include <dec/DiscreteExteriorCalculus.h>
#include <dec/LinearAlgebra.h>
#include <dec/Mesh.h>

#include <cmath>
#include <sstream>
#include <string>

namespace dec {

class HodgeDecomposition {
public:
    // Builds d0, d1, star0, star1, star2 with the Coding 14-15 builders. Throws LinearAlgebraError
    // naming the element when star1 or star2 has a zero (or non-finite) entry: the coexact part needs
    // their inverses. (A mesh of planar isosceles trapezoids, like generate::torus, has star1 = 0 on
    // every diagonal.)
    explicit HodgeDecomposition(const Mesh& mesh);

    // Coding 16. The 0-form potential alpha of omega: solves d0^T star1 d0 alpha = d0^T star1 omega by
    // Cholesky. Defined up to a constant per connected component.
    DenseVector<double> computeZeroFormPotential(const DenseVector<double>& omega) const;
    // Coding 16. The 2-form potential beta of omega: solves d1 star1^-1 d1^T betaTilde = d1 omega by LU,
    // then beta = star2^-1 betaTilde. On a closed component defined up to a constant betaTilde.
    DenseVector<double> computeTwoFormPotential(const DenseVector<double>& omega) const;
    // Coding 16. gamma = omega - d alpha - delta beta.
    DenseVector<double> extractHarmonicPart(const DenseVector<double>& omega, const DenseVector<double>& alpha,
                                            const DenseVector<double>& beta) const;

    // The exact part d alpha = d0 alpha.
    DenseVector<double> exactPart(const DenseVector<double>& alpha) const { return d0 * alpha; }
    // The coexact part delta beta = star1^-1 d1^T star2 beta.
    DenseVector<double> coexactPart(const DenseVector<double>& beta) const
    {
        return star1Inverse * (d1.transpose() * (star2 * beta));
    }

    const Mesh& mesh;
    SparseMatrix<double> d0, d1, star0, star1, star2;
    SparseMatrix<double> star1Inverse, star2Inverse;  // diagonal, entry by entry
};

namespace detail {
// The inverse of a diagonal matrix; LinearAlgebraError naming the first zero entry.
inline SparseMatrix<double> invertDiagonal(const SparseMatrix<double>& D, const char* name, const char* element,
                                           const char* why)
{
    DenseVector<double> d = D.diagonal();
    const double largest = d.size() > 0 ? d.cwiseAbs().maxCoeff() : 0.0;
    for (Eigen::Index i = 0; i < d.size(); ++i) {
        if (!(std::abs(d[i]) > 1e-14 * largest) || !std::isfinite(d[i])) {
            std::ostringstream message;
            message << name << " is " << d[i] << " on " << element << ' ' << i << " (" << why
                    << "): the Hodge decomposition needs its inverse";
            throw LinearAlgebraError(message.str());
        }
        d[i] = 1.0 / d[i];
    }
    return diagonal<double>(d);
}
}  // namespace detail

inline HodgeDecomposition::HodgeDecomposition(const Mesh& mesh_) : mesh(mesh_)
{
    ExteriorDerivative0Form<double>::build(mesh, d0);
    ExteriorDerivative1Form<double>::build(mesh, d1);
    HodgeStar0Form<double>::build(mesh, star0);
    HodgeStar1Form<double>::build(mesh, star1);
    HodgeStar2Form<double>::build(mesh, star2);
    star1Inverse =
        detail::invertDiagonal(star1, "star1", "edge", "the angles opposite it sum to pi, or a face is degenerate");
    star2Inverse = detail::invertDiagonal(star2, "star2", "face", "a face has zero area");
}

}  // namespace dec
