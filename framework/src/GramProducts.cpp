#include <dec/LinearAlgebra.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace dec {
namespace {

// The entries of a compressed column-major matrix listed by row: those of row r are
// start[r] .. start[r + 1] - 1, each with its column and its position in D's value array.
struct RowIndex {
    std::vector<int> start, column, position;
};

RowIndex indexRows(const SparseMatrix<double>& D)
{
    const int rows = static_cast<int>(D.rows()), cols = static_cast<int>(D.cols());
    const int* outer = D.outerIndexPtr();
    const int* inner = D.innerIndexPtr();
    RowIndex index;
    index.start.assign(static_cast<std::size_t>(rows) + 1, 0);
    index.column.resize(static_cast<std::size_t>(outer[cols]));
    index.position.resize(static_cast<std::size_t>(outer[cols]));
    for (int k = 0; k < outer[cols]; ++k) ++index.start[static_cast<std::size_t>(inner[k]) + 1];
    for (int r = 0; r < rows; ++r) index.start[r + 1] += index.start[r];
    std::vector<int> next(index.start.begin(), index.start.end() - 1);
    for (int c = 0; c < cols; ++c)
        for (int k = outer[c]; k < outer[c + 1]; ++k) {
            const int slot = next[static_cast<std::size_t>(inner[k])]++;
            index.column[static_cast<std::size_t>(slot)] = c;
            index.position[static_cast<std::size_t>(slot)] = k;
        }
    return index;
}

// The n x n matrix G with G(i, j) = Σ_k a_jk w_k b_ki, where first(j, f) calls f(k, a_jk) and
// second(k, f) calls f(i, b_ki). Two passes, as fromColumns: one counts each column's distinct
// rows (a marker per row), the other sums into the slots the first pass sized.
template <class First, class Second>
SparseMatrix<double> symmetricProduct(int n, const double* w, First first, Second second)
{
    SparseMatrix<double> G(n, n);
    int* outer = G.outerIndexPtr();
    std::vector<int> marker(static_cast<std::size_t>(n), -1);
    for (int j = 0; j < n; ++j) {
        int count = 0;
        first(j, [&](int k, double) {
            second(k, [&](int i, double) {
                if (marker[static_cast<std::size_t>(i)] != j) {
                    marker[static_cast<std::size_t>(i)] = j;
                    ++count;
                }
            });
        });
        outer[j + 1] = outer[j] + count;
    }
    G.resizeNonZeros(outer[n]);
    int* inner = G.innerIndexPtr();
    double* value = G.valuePtr();
    std::fill(marker.begin(), marker.end(), -1);  // now: where row i sits in the current column
    for (int j = 0; j < n; ++j) {
        int end = outer[j];
        first(j, [&](int k, double a) {
            const double aw = a * w[k];
            second(k, [&](int i, double b) {
                int& slot = marker[static_cast<std::size_t>(i)];
                if (slot < outer[j]) {
                    slot = end++;
                    inner[slot] = i;
                    value[slot] = aw * b;
                } else {
                    value[slot] += aw * b;
                }
            });
        });
        for (int a = outer[j] + 1; a < outer[j + 1]; ++a)  // insertion sort: columns are short
            for (int b = a; b > outer[j] && inner[b - 1] > inner[b]; --b) {
                std::swap(inner[b - 1], inner[b]);
                std::swap(value[b - 1], value[b]);
            }
    }
    return G;
}

void requireWeights(const DenseVector<double>& w, long expected, const char* what, const char* per)
{
    if (w.size() != expected)
        throw LinearAlgebraError(std::string(what) + ": " + std::to_string(w.size()) + " weights for a matrix with " +
                                 std::to_string(expected) + " " + per);
}

// Dᵀ diag(w) D when ofRows is false (result columns walk D's columns, then the rows they meet),
// D diag(w) Dᵀ when it is true (the same two walks in the other order).
SparseMatrix<double> gramProduct(const SparseMatrix<double>& D, const DenseVector<double>& w, bool ofRows)
{
    const char* name = ofRows ? "gramOfRows" : "gramOfColumns";
    requireWeights(w, ofRows ? D.cols() : D.rows(), name, ofRows ? "columns" : "rows");
    if (!D.isCompressed()) {
        SparseMatrix<double> compressed = D;
        compressed.makeCompressed();
        return gramProduct(compressed, w, ofRows);
    }
    const RowIndex rows = indexRows(D);
    const int* outer = D.outerIndexPtr();
    const int* inner = D.innerIndexPtr();
    const double* value = D.valuePtr();
    const auto alongColumn = [&](int c, auto&& f) {
        for (int k = outer[c]; k < outer[c + 1]; ++k) f(inner[k], value[k]);
    };
    const auto alongRow = [&](int r, auto&& f) {
        for (int s = rows.start[r]; s < rows.start[r + 1]; ++s) f(rows.column[s], value[rows.position[s]]);
    };
    if (ofRows) return symmetricProduct(static_cast<int>(D.rows()), w.data(), alongRow, alongColumn);
    return symmetricProduct(static_cast<int>(D.cols()), w.data(), alongColumn, alongRow);
}

}  // namespace

SparseMatrix<double> gramOfColumns(const SparseMatrix<double>& D, const DenseVector<double>& w)
{
    return gramProduct(D, w, false);
}

SparseMatrix<double> gramOfRows(const SparseMatrix<double>& D, const DenseVector<double>& w)
{
    return gramProduct(D, w, true);
}

}  // namespace dec
