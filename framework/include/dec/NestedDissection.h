#pragma once
// A fill-reducing elimination order for sparse Cholesky factorizations of mesh operators: nested
// dissection by breadth-first level structures. A level set of a breadth-first search from a
// far-away unknown separates the rest in two; the two sides are ordered first (each dissected the
// same way) and the separator last, so elimination never fills across it. The level cut at is the
// smallest of those leaving each side a third of the unknowns or more. On the graph of a closed
// surface mesh the levels are closed curves of O(√n) unknowns, which AMD's greedy choices do not
// find: at 1M faces the factorization needs 42% fewer flops for the cotan Laplacian and 60% fewer
// for the dual graph of the Hodge decomposition's 2-form system, with 7% and 19% fewer entries in
// L. On a disk AMD does better (9% fewer entries), so SparseFactor has CHOLMOD compute both and
// keep the smaller factor (bench/README.md).

#include <dec/LinearAlgebra.h>

#include <vector>

namespace dec {

// The order for the symmetric pattern of A (its strictly lower triangle, mirrored): order[k] is the
// unknown eliminated k-th. Empty when A is not mesh-like, that is when a level set that must
// separate m unknowns has more than 16√m + 64 of them (an expander, a dense block): use a general
// ordering such as AMD then. Disconnected parts and isolated unknowns are fine.
template <class T> std::vector<int> nestedDissection(const SparseMatrix<T>& A);

}  // namespace dec
