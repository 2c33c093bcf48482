#include <dec/Connection.h>

namespace dec {

void Connection::buildPeriodMatrix()
{
    const auto n = static_cast<Eigen::Index>(generators().size());
    periodMatrix = DenseMatrix<double>::Zero(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
            periodMatrix(i, j) =
                integrate(generators()[static_cast<std::size_t>(i)], dualBases[static_cast<std::size_t>(j)]);
}

}  // namespace dec
