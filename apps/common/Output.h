#pragma once
// Writing program results in the project's plain formats:
//  - per-element tables as CSV: one header line naming the columns, then one row per element,
//    numbers with 17 significant digits (reading them back gives the same doubles);
//  - sparse matrices in Matrix Market coordinate format (1-based, every stored entry).
// "-" as a path means standard output.

#include <dec/LinearAlgebra.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dec::cli {

// An output file (or standard output for "-") that reports a failure to open or to write as a
// std::runtime_error naming the path.
class OutputFile {
public:
    explicit OutputFile(const std::string& path) : path_(path)
    {
        if (path != "-") {
            file_ = std::make_unique<std::ofstream>(path);
            if (!*file_) throw std::runtime_error("cannot write " + path);
        }
        stream() << std::setprecision(17);
    }
    std::ostream& stream() { return file_ ? *file_ : std::cout; }
    // Flushes; throws when anything could not be written (a full disk, say).
    void close()
    {
        stream().flush();
        if (!stream()) throw std::runtime_error("error while writing " + (path_ == "-" ? std::string("standard output") : path_));
        if (file_) file_->close();
    }

private:
    std::string path_;
    std::unique_ptr<std::ofstream> file_;
};

// One CSV line from the given fields, separated by commas.
inline void writeCsvHeader(std::ostream& out, const std::vector<std::string>& columns)
{
    for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
    out << '\n';
}
inline void writeCsvRow(std::ostream& out, long element, const std::vector<double>& values)
{
    out << element;
    for (double x : values) out << ',' << x;
    out << '\n';
}

// A real sparse matrix in Matrix Market "coordinate real general" form. rowLabel[k] (and
// columnLabel[k]) give the 0-based index written (plus one) for row (column) k of A, so a matrix
// numbered by some internal index can be written in element order; empty means the identity.
// `comments` become "%" lines after the banner.
inline void writeMatrixMarket(std::ostream& out, const SparseMatrix<double>& A, const std::vector<std::string>& comments,
                              const std::vector<int>& rowLabel = {}, const std::vector<int>& columnLabel = {})
{
    out << "%%MatrixMarket matrix coordinate real general\n";
    for (const std::string& c : comments) out << "% " << c << '\n';
    out << A.rows() << ' ' << A.cols() << ' ' << A.nonZeros() << '\n';
    for (int k = 0; k < A.outerSize(); ++k)
        for (SparseMatrix<double>::InnerIterator it(A, k); it; ++it) {
            const long r = rowLabel.empty() ? it.row() : rowLabel[static_cast<std::size_t>(it.row())];
            const long c = columnLabel.empty() ? it.col() : columnLabel[static_cast<std::size_t>(it.col())];
            out << r + 1 << ' ' << c + 1 << ' ' << it.value() << '\n';
        }
}

}  // namespace dec::cli
