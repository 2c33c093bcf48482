#pragma once
// Forward and back substitution with a supernodal Cholesky factor A = Pᵀ L Lᵀ P, for one
// right-hand side at a time. L is stored as CHOLMOD stores it: each supernode is a run of columns
// with one row pattern, kept as a dense column-major block whose first rows are the supernode's
// own columns (a lower triangle; the entries above it are never read) and whose other rows are
// the pattern below it.
//
// CHOLMOD's own solve calls the BLAS twice per supernode; a mesh Laplacian at 1M faces has ~22k
// supernodes of ~23 columns and ~57 rows, where the calls cost more than the arithmetic. These
// sweeps instead go through each supernode eight columns at a time in one pass with short
// vectors, prefetching ahead of the blocks they read. On that Laplacian's factor: 46-51 ms with
// AVX2 and FMA (used where the processor has them), 50-57 ms without, CHOLMOD 76-82 ms
// (bench/README.md).

#include <vector>

namespace dec::supernodal {

struct Factor {
    int n = 0;                        // unknowns
    int supernodes = 0;
    const int* firstColumn = nullptr;  // supernode s holds columns firstColumn[s] .. firstColumn[s+1]-1
    const int* rowStart = nullptr;     // its row pattern is rows[rowStart[s]] .. rows[rowStart[s+1]-1]
    const int* rows = nullptr;         // (beginning with its own columns, in order)
    const int* valueStart = nullptr;   // its block starts at values[valueStart[s]], leading dimension = its row count
    const double* values = nullptr;
    const int* permutation = nullptr;  // P: row k of P b is b[permutation[k]]
};

enum class Kernel { Automatic, Portable, Avx2 };

// Whether this processor runs the AVX2 + FMA sweeps; Automatic uses them when it does.
bool avx2Available();

// x = A⁻¹ b (b and x have factor.n entries and may be the same array). The workspace is resized
// as needed and can be reused across calls to spare fresh memory. Asking for Avx2 where it is not
// available throws LinearAlgebraError.
void solve(const Factor& factor, const double* b, double* x, std::vector<double>& workspace,
           Kernel kernel = Kernel::Automatic);

}  // namespace dec::supernodal
