#pragma once
// Forward and back substitution with a supernodal Cholesky factor A = Pᵀ L Lᵀ P, for one
// right-hand side at a time. CHOLMOD stores each supernode (a run of columns with one row pattern)
// as a dense column-major block whose first rows are the supernode's own columns (a lower
// triangle, with unused entries above it) and whose other rows are the pattern below it.
//
// CHOLMOD's own solve calls the BLAS twice per supernode; a mesh Laplacian at 1M faces has ~22k
// supernodes of ~23 columns and ~57 rows, where the calls cost more than the arithmetic. These
// sweeps instead go through each supernode in panels of eight columns (then four, two, one) with
// short vectors. What sets their time is the order they read memory in: packInPlace first rewrites
// CHOLMOD's blocks, in place, so that the forward sweep reads the whole factor as one ascending
// stream and the back sweep as one descending stream, which the hardware prefetchers follow, and
// drops the unused entries above the triangles (a fifth of the values on mesh Laplacians).
// bench/README.md has the measurements.

#include <vector>

namespace dec::supernodal {

// What both layouts share: the supernodes, their row patterns and the permutation.
struct Structure {
    int n = 0;                         // unknowns
    int supernodes = 0;
    const int* firstColumn = nullptr;  // supernode s holds columns firstColumn[s] .. firstColumn[s+1]-1
    const int* rowStart = nullptr;     // its row pattern is rows[rowStart[s]] .. rows[rowStart[s+1]-1]
    const int* rows = nullptr;         // (beginning with its own columns, in order)
    const int* permutation = nullptr;  // P: row k of P b is b[permutation[k]]
};

// The values as CHOLMOD stores them: supernode s's block at values[blockStart[s]], leading
// dimension its row count. The entries above each block's triangle are never read.
struct CholmodBlocks {
    Structure structure;
    const int* blockStart = nullptr;
    double* values = nullptr;
};

// The values as the sweeps read them (written by packInPlace): supernode s's panels from
// values[panelStart[s]].
struct Factor {
    Structure structure;
    const int* panelStart = nullptr;
    const double* values = nullptr;
};

// Rewrites blocks.values in place into the sweeps' layout and returns panelStart (one entry per
// supernode and one past the last, the number of values used). The values are no longer a
// CHOLMOD factor afterwards: only solve() can use them.
std::vector<int> packInPlace(const CholmodBlocks& blocks);

enum class Kernel { Automatic, Portable, Avx2 };

// Whether this processor runs the AVX2 + FMA sweeps; Automatic uses them when it does.
bool avx2Available();

// x = A⁻¹ b (b and x have factor.structure.n entries and may be the same array). The workspace
// is resized as needed and can be reused across calls to spare fresh memory. Asking for Avx2
// where it is not available throws LinearAlgebraError.
void solve(const Factor& factor, const double* b, double* x, std::vector<double>& workspace,
           Kernel kernel = Kernel::Automatic);

}  // namespace dec::supernodal
