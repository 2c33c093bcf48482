#pragma once
// Writing sparse matrices in Matrix Market coordinate format ("%%MatrixMarket matrix coordinate real
// general", 1-based indices, 17 significant digits so a reader gets the same doubles back).

#include <dec/LinearAlgebra.h>
#include <stdexcept>

#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

namespace dec::cli {

inline std::string toMatrixMarket(const SparseMatrix<double>& A, const std::string& comment = {})
{
    std::ostringstream out;
    out << "%%MatrixMarket matrix coordinate real general\n";
    if (!comment.empty()) out << "% " << comment << '\n';
    out << A.rows() << ' ' << A.cols() << ' ' << A.nonZeros() << '\n' << std::setprecision(17);
    for (int k = 0; k < A.outerSize(); ++k)
        for (SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
            out << it.row() + 1 << ' ' << it.col() + 1 << ' ' << it.value() << '\n';
    return out.str();
}

// Throws std::runtime_error (one line naming the file) when the file cannot be written.
inline void writeMatrixMarket(const SparseMatrix<double>& A, const std::string& path, const std::string& comment = {})
{
    std::ofstream file(path);
    if (!file) throw std::runtime_error(path + ": cannot open for writing");
    file << toMatrixMarket(A, comment);
    if (!file) throw std::runtime_error(path + ": write failed");
}

}  // namespace dec::cli
