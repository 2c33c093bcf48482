#include <dec/LinearAlgebra.h>
#include <dec/SupernodalSolve.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

// The vector types below are only passed between always-inlined functions; GCC's note that their
// calling convention differs with and without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace dec::supernodal {

namespace {

// How far ahead of the block being read (in the direction of the sweep) its own size in bytes is
// prefetched. The blocks are a few KB, too short for the hardware prefetchers to get going: out of
// cache the sweeps took 2.4x the time per entry they take in it, and 0.8-0.87x with 4-16 KB ahead
// (1M-face Laplacian, A/B in one process).
constexpr long kPrefetchBytes = 8192;

// Asks for the cache lines of bytes [from, from + bytes) counted from block, which may lie outside
// the factor (a prefetch never faults; the addresses are formed as integers).
inline __attribute__((always_inline)) void prefetch(const double* block, long from, long bytes)
{
    const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(block) + from;
    for (std::uintptr_t a = begin; a < begin + bytes; a += 64) __builtin_prefetch(reinterpret_cast<const void*>(a));
}

// Lanes doubles as one GCC vector: 2 for SSE2 (any x86-64), 4 for AVX2.
template <int Lanes> struct VectorOf;
template <> struct VectorOf<2> { typedef double type __attribute__((vector_size(16))); };
template <> struct VectorOf<4> { typedef double type __attribute__((vector_size(32))); };

template <int Lanes> struct Pack {
    using type = typename VectorOf<Lanes>::type;
    static inline __attribute__((always_inline)) type load(const double* p)
    {
        type v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    static inline __attribute__((always_inline)) void store(double* p, type v) { std::memcpy(p, &v, sizeof v); }
    static inline __attribute__((always_inline)) type broadcast(double a)
    {
        type v;
        for (int k = 0; k < Lanes; ++k) v[k] = a;
        return v;
    }
    static inline __attribute__((always_inline)) double sum(type v)
    {
        double s = 0.0;
        for (int k = 0; k < Lanes; ++k) s += v[k];
        return s;
    }
};

// One supernode's block: nrows x ncols, column-major, leading dimension nrows. t holds the
// supernode's entries of the solution, row by row of its pattern.
struct Block {
    const double* L;
    int nrows;
    const double* column(int j) const { return L + static_cast<long>(j) * nrows; }
};

// Supernode s: its first column, its column count, its row pattern and its block.
struct Supernode {
    int first;
    int ncols;
    const int* rows;
    Block block;
};

inline Supernode supernode(const Factor& f, int s)
{
    return {f.firstColumn[s], f.firstColumn[s + 1] - f.firstColumn[s], f.rows + f.rowStart[s],
            Block{f.values + f.valueStart[s], f.rowStart[s + 1] - f.rowStart[s]}};
}

// Forward step for columns j .. j+W-1: solve their W x W triangle in t, then subtract their
// multiples from every row below (which the caller scatters to the rows' unknowns).
template <int W, int Lanes> inline __attribute__((always_inline)) void forwardColumns(const Block& B, int j, double* t)
{
    using P = Pack<Lanes>;
    prefetch(B.column(j), kPrefetchBytes, static_cast<long>(W) * B.nrows * sizeof(double));
    double y[W];
    for (int c = 0; c < W; ++c) {
        const double* col = B.column(j + c);
        y[c] = t[j + c] / col[j + c];
        t[j + c] = y[c];
        for (int r = c + 1; r < W; ++r) t[j + r] -= col[j + r] * y[c];
    }
    typename P::type yy[W];
    for (int c = 0; c < W; ++c) yy[c] = P::broadcast(y[c]);
    const double* first = B.column(j);
    int i = j + W;
    for (; i + Lanes <= B.nrows; i += Lanes) {
        typename P::type s = P::load(t + i);
        for (int c = 0; c < W; ++c) s -= P::load(first + static_cast<long>(c) * B.nrows + i) * yy[c];
        P::store(t + i, s);
    }
    for (; i < B.nrows; ++i) {
        double s = t[i];
        for (int c = 0; c < W; ++c) s -= first[static_cast<long>(c) * B.nrows + i] * y[c];
        t[i] = s;
    }
}

// Back step for columns j .. j+W-1 (Lᵀ): their dot products with the rows below (already solved,
// gathered by the caller), then their W x W triangle transposed, last column first.
template <int W, int Lanes> inline __attribute__((always_inline)) void backwardColumns(const Block& B, int j, double* t)
{
    using P = Pack<Lanes>;
    prefetch(B.column(j), -kPrefetchBytes, static_cast<long>(W) * B.nrows * sizeof(double));
    typename P::type acc[W];
    for (int c = 0; c < W; ++c) acc[c] = P::broadcast(0.0);
    const double* first = B.column(j);
    int i = j + W;
    for (; i + Lanes <= B.nrows; i += Lanes) {
        const typename P::type ti = P::load(t + i);
        for (int c = 0; c < W; ++c) acc[c] += P::load(first + static_cast<long>(c) * B.nrows + i) * ti;
    }
    double dot[W];
    for (int c = 0; c < W; ++c) dot[c] = P::sum(acc[c]);
    for (; i < B.nrows; ++i)
        for (int c = 0; c < W; ++c) dot[c] += first[static_cast<long>(c) * B.nrows + i] * t[i];
    for (int c = W - 1; c >= 0; --c) {
        const double* col = B.column(j + c);
        double v = t[j + c] - dot[c];
        for (int r = c + 1; r < W; ++r) v -= col[j + r] * t[j + r];
        t[j + c] = v / col[j + c];
    }
}

// y ← L⁻¹ y, supernode by supernode in order.
template <int Lanes> inline __attribute__((always_inline)) void forwardSweep(const Factor& f, double* y, double* t)
{
    for (int s = 0; s < f.supernodes; ++s) {
        const auto [k, ncols, rows, B] = supernode(f, s);
        std::copy(y + k, y + k + ncols, t);
        std::fill(t + ncols, t + B.nrows, 0.0);
        int j = 0;
        for (; j + 8 <= ncols; j += 8) forwardColumns<8, Lanes>(B, j, t);
        if (j + 4 <= ncols) forwardColumns<4, Lanes>(B, j, t), j += 4;
        if (j + 2 <= ncols) forwardColumns<2, Lanes>(B, j, t), j += 2;
        if (j < ncols) forwardColumns<1, Lanes>(B, j, t);
        std::copy(t, t + ncols, y + k);
        for (int i = ncols; i < B.nrows; ++i) y[rows[i]] += t[i];
    }
}

// y ← L⁻ᵀ y, supernode by supernode backwards; within one, the blocks of eight columns from the
// last, then the leftover first columns in blocks of four, two and one.
template <int Lanes> inline __attribute__((always_inline)) void backwardSweep(const Factor& f, double* y, double* t)
{
    for (int s = f.supernodes - 1; s >= 0; --s) {
        const auto [k, ncols, rows, B] = supernode(f, s);
        std::copy(y + k, y + k + ncols, t);
        for (int i = ncols; i < B.nrows; ++i) t[i] = y[rows[i]];
        int leftover = ncols % 8;
        for (int j = ncols - 8; j >= leftover; j -= 8) backwardColumns<8, Lanes>(B, j, t);
        if (leftover >= 4) leftover -= 4, backwardColumns<4, Lanes>(B, leftover, t);
        if (leftover >= 2) leftover -= 2, backwardColumns<2, Lanes>(B, leftover, t);
        if (leftover == 1) backwardColumns<1, Lanes>(B, 0, t);
        std::copy(t, t + ncols, y + k);
    }
}

template <int Lanes> inline __attribute__((always_inline)) void sweeps(const Factor& f, double* y, double* t)
{
    forwardSweep<Lanes>(f, y, t);
    backwardSweep<Lanes>(f, y, t);
}

void sweepsPortable(const Factor& f, double* y, double* t) { sweeps<2>(f, y, t); }

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define DEC_SUPERNODAL_AVX2 1
__attribute__((target("avx2,fma"))) void sweepsAvx2(const Factor& f, double* y, double* t) { sweeps<4>(f, y, t); }
#endif

}  // namespace

bool avx2Available()
{
#ifdef DEC_SUPERNODAL_AVX2
    static const bool available = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return available;
#else
    return false;
#endif
}

void solve(const Factor& f, const double* b, double* x, std::vector<double>& workspace, Kernel kernel)
{
    if (kernel == Kernel::Avx2 && !avx2Available())
        throw LinearAlgebraError("supernodal solve: this processor has no AVX2 and FMA");
    int widest = 0;
    for (int s = 0; s < f.supernodes; ++s) widest = std::max(widest, f.rowStart[s + 1] - f.rowStart[s]);
    workspace.resize(static_cast<std::size_t>(f.n) + widest);
    double* y = workspace.data();
    double* t = y + f.n;
    for (int k = 0; k < f.n; ++k) y[k] = b[f.permutation[k]];
#ifdef DEC_SUPERNODAL_AVX2
    if (kernel == Kernel::Avx2 || (kernel == Kernel::Automatic && avx2Available())) sweepsAvx2(f, y, t);
    else
#endif
        sweepsPortable(f, y, t);
    for (int k = 0; k < f.n; ++k) x[f.permutation[k]] = y[k];
}

}  // namespace dec::supernodal
