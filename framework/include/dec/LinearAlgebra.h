#pragma once
// Sparse and dense linear algebra over Eigen, for T = double and T = std::complex<double>,
// under the names the exercises use. Sparse Cholesky runs on CHOLMOD when the build found it
// (and the system is large enough for it to pay off), on Eigen's SimplicialLDLT otherwise; sparse
// LU likewise on UMFPACK or on Eigen's SparseLU.

#include <dec/BlockCache.h>
#include <dec/Types.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dec {

template <class T> using SparseMatrix = Eigen::SparseMatrix<T>;        // column-major, int indices
template <class T> using DenseMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T> using DenseVector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <class T> using Triplet = Eigen::Triplet<T>;

// Keeps T from being deduced from a right-hand side, so a DenseVector can be passed where a
// DenseMatrix is expected.
template <class T> struct NoDeduce { using type = T; };
template <class T> using RightHandSide = typename NoDeduce<DenseMatrix<T>>::type;

// Thrown when a factorization or solve fails (singular or indefinite matrix, size mismatch).
class LinearAlgebraError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class CholeskyBackend { Automatic, EigenLDLT, Cholmod };

// Which backend the build has, and which one Automatic picks for a system of n unknowns (CHOLMOD
// from a size that is smaller where malloc hands out transparent huge pages).
bool cholmodAvailable();
CholeskyBackend chooseCholeskyBackend(long n);
std::string backendName(CholeskyBackend backend);

// Whether CHOLMOD's OpenMP regions that would get a single thread run inline on the calling thread
// rather than through the OpenMP runtime, which gives each a team and a system call to end it
// (framework/src/CholmodThreads.cpp). True in any program that links the framework with CHOLMOD.
bool cholmodRegionsRunInline();

// The memory of released CHOLMOD and UMFPACK factorizations: their blocks from 4 MiB (a factor's
// values and indices, the larger workspaces) are kept for the next factorization instead of going
// back to the kernel, which would fault them in and zero them again (BlockCache.h; at 1M faces a
// Poisson factor + solve took 1.5 s instead of 2.6, bench/README.md). At most DEC_FACTOR_MEMORY_MB
// MiB (environment; default 1024, 0 keeps none) are kept. releaseFactorMemory() frees what is
// kept and returns how many bytes that was.
BlockCache::Statistics factorMemory();
std::size_t releaseFactorMemory();

// Sparse LU (partial pivoting): Eigen's SparseLU (COLAMD) or UMFPACK. Automatic first tries a
// Cholesky factorization when A is Hermitian with a positive diagonal, and keeps it only when every
// pivot comes out positive (A is then positive definite and needs no pivoting; the factor reports
// CholeskyOfPositiveDefinite); otherwise, and on request, LU on chooseLUBackend(n).
enum class LUBackend { Automatic, EigenSparseLU, Umfpack, CholeskyOfPositiveDefinite };

// Which LU backend the build has, and which one an LU of n unknowns uses when A is not positive definite.
bool umfpackAvailable();
LUBackend chooseLUBackend(long n);
std::string backendName(LUBackend backend);

// x = A⁻¹ b for a general square A (sparse LU); the notes' generic solve.
template <class T> DenseMatrix<T> solve(const SparseMatrix<T>& A, const RightHandSide<T>& b);
// x = A⁻¹ b for symmetric (Hermitian) positive definite A: sparse Cholesky.
template <class T> DenseMatrix<T> solvePositiveDefinite(const SparseMatrix<T>& A, const RightHandSide<T>& b);
// x = A⁻¹ b for a square, possibly indefinite or nonsymmetric A: sparse LU.
template <class T> DenseMatrix<T> solveSquare(const SparseMatrix<T>& A, const RightHandSide<T>& b);

// A factorization computed once and reused for many right-hand sides.
template <class T>
class SparseFactor {
public:
    enum class Kind { Cholesky, LU };

    SparseFactor();
    ~SparseFactor();
    SparseFactor(SparseFactor&&) noexcept;
    SparseFactor& operator=(SparseFactor&&) noexcept;

    // Factor A: Cholesky (A symmetric/Hermitian positive definite) or LU (any square A).
    void build(const SparseMatrix<T>& A, Kind kind = Kind::Cholesky,
               CholeskyBackend backend = CholeskyBackend::Automatic);
    // Factor any square A as an LU (counted as one) on the given backend; build(A, Kind::LU) is
    // buildLU(A, Automatic); asking for CholeskyOfPositiveDefinite is asking for Automatic.
    void buildLU(const SparseMatrix<T>& A, LUBackend backend = LUBackend::Automatic);
    // Cholesky of A + shift·I without forming that matrix (both backends shift the diagonal as
    // they factor), as an inverse iteration wants it: no copy of A, no fresh memory.
    void buildShifted(const SparseMatrix<T>& A, double shift, CholeskyBackend backend = CholeskyBackend::Automatic);
    bool empty() const;
    long size() const;
    Kind kind() const;
    CholeskyBackend backend() const;  // the Cholesky backend in use (EigenLDLT for an LU that pivots)
    LUBackend luBackend() const;      // the LU backend in use (EigenSparseLU for Kind::Cholesky)

    DenseMatrix<T> solve(const RightHandSide<T>& b) const;

    // Bytes held by the factor (its values and index arrays); 0 when empty.
    std::size_t factorBytes() const;

    // Number of factorizations performed by all SparseFactor<T> objects so far, and of one kind.
    static long factorizationCount();
    static long factorizationCount(Kind kind);
    // Number of solves (one per call of solve(), whatever the number of columns) so far.
    static long solveCount();
    // Process CPU milliseconds spent factoring by all SparseFactor<T> objects so far (the
    // benchmarks separate an algorithm's factorization from the rest of its work with it).
    static double factorizationCpuMs();

private:
    // Both build()s: counts the factorization, then factors on the chosen backend.
    void compute(const SparseMatrix<T>& A, Kind kind, CholeskyBackend backend, LUBackend luBackend, double shift = 0.0);
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The notes' names for solving with a prefactored matrix.
template <class T> DenseMatrix<T> backsolve(const SparseFactor<T>& factor, const RightHandSide<T>& b);
template <class T> DenseMatrix<T> backsolvePositiveDefinite(const SparseFactor<T>& factor, const RightHandSide<T>& b);

// Identity, diagonal and sparse-from-triplets helpers.
template <class T> SparseMatrix<T> identity(long n);
template <class T> SparseMatrix<T> diagonal(const DenseVector<T>& d);
template <class T> SparseMatrix<T> fromTriplets(long rows, long cols, const std::vector<Triplet<T>>& t);

// A rows x cols matrix written column by column into its compressed arrays, without triplets:
// entries(j, add) calls add(row, value) once per entry of column j (distinct rows, any order).
// It is called twice per column, to count and then to fill; each column is then sorted by row.
// For operators with a few entries per column (d0, d1 of a mesh) this costs one pass over the
// elements and the result's own memory, where triplets cost three times that memory.
template <class T, class Entries>
SparseMatrix<T> fromColumns(long rows, long cols, const Entries& entries)
{
    SparseMatrix<T> A(rows, cols);
    int* outer = A.outerIndexPtr();
    for (long j = 0; j < cols; ++j) {
        int count = 0;
        entries(j, [&count](long, const T&) { ++count; });
        outer[j + 1] = outer[j] + count;
    }
    A.resizeNonZeros(outer[cols]);
    int* inner = A.innerIndexPtr();
    T* value = A.valuePtr();
    for (long j = 0; j < cols; ++j) {
        int k = outer[j];
        entries(j, [&](long row, const T& v) {
            inner[k] = static_cast<int>(row);
            value[k] = v;
            ++k;
        });
        for (int a = outer[j] + 1; a < outer[j + 1]; ++a)  // insertion sort: columns are short
            for (int b = a; b > outer[j] && inner[b - 1] > inner[b]; --b) {
                std::swap(inner[b - 1], inner[b]);
                std::swap(value[b - 1], value[b]);
            }
    }
    return A;
}

// Weighted Gram matrices of a real sparse D with diagonal weights w, both triangles, columns sorted:
// Dᵀ diag(w) D (w one weight per row of D; d0ᵀ ⋆1 d0 with D = d0, w = ⋆1) and D diag(w) Dᵀ (w one
// weight per column; d1 ⋆1⁻¹ d1ᵀ). Computed straight into the result's arrays, with no scaled copy
// of D and no temporary product; LinearAlgebraError when w has the wrong size.
SparseMatrix<double> gramOfColumns(const SparseMatrix<double>& D, const DenseVector<double>& w);
SparseMatrix<double> gramOfRows(const SparseMatrix<double>& D, const DenseVector<double>& w);

// Frobenius norm of a sparse matrix, and the largest absolute entry (0 for an empty matrix).
template <class T> double frobeniusNorm(const SparseMatrix<T>& A);
template <class T> double maxAbs(const SparseMatrix<T>& A);

// ⟨u, v⟩ = Σ conj(uᵢ) vᵢ and the 2-norm, for vectors stored as n×1 matrices.
template <class T> T inner(const DenseMatrix<T>& u, const DenseMatrix<T>& v);
template <class T> double norm(const DenseMatrix<T>& u);

// Coding 10 (ch07): the eigen-residual r = A x − (xᴴ A x) x of a unit vector x (an n×1 matrix);
// r = 0 exactly when x is an eigenvector. Defined for T = double and T = Complex.
template <class T> DenseMatrix<T> residual(const SparseMatrix<T>& A, const DenseMatrix<T>& x);

// Coding 9, 11, 13 (ch07): for a Hermitian positive semidefinite A that maps the constant vector
// to a multiple of itself (the conformal energy, a Laplacian), the unit eigenvector of the
// smallest eigenvalue among those orthogonal to the constant vector, by inverse power iteration
// started from x (mean removed every step, A factored once). Stops when ‖residual(A, y)‖ ≤
// tolerance · maxAbs(A) (relative to the size of A's entries, so scaling A changes nothing);
// throws LinearAlgebraError when that has not happened after maxIterations steps.
template <class T>
DenseMatrix<T> smallestEig(const SparseMatrix<T>& A, const DenseMatrix<T>& x, double tolerance = 1e-12,
                           int maxIterations = 1000);

}  // namespace dec
