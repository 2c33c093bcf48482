#include <dec/LinearAlgebra.h>
#include <dec/SupernodalSolve.h>

#include <algorithm>
#include <cstring>
#include <type_traits>

// The vector types below are only passed between always-inlined functions; GCC's note that their
// calling convention differs with and without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace dec::supernodal {

namespace {

// The sweeps' layout. A supernode's columns go in panels: runs of eight, then one run each of
// four, two and one as its width leaves. A panel of W columns starting at column j of a supernode
// with nrows rows is stored as
//   1. its W x W triangle column by column: 1 / L(j+c, j+c), then L(j+r, j+c) for r = c+1 .. W-1;
//   2. the rows below it in groups of kGroup: for each column, its kGroup entries;
//   3. the last (nrows - j - W) % kGroup rows one by one: each row's W entries.
// The panels of a supernode follow one another, and the supernodes too, so the forward sweep reads
// the values from first to last, and the back sweep, which walks the groups of a panel from the
// last, from last to first.
constexpr int kGroup = 4;

inline int triangleEntries(int W) { return W * (W + 1) / 2; }
inline long panelEntries(int W, int j, int nrows) { return triangleEntries(W) + static_cast<long>(W) * (nrows - j - W); }
// Where column c's part of a W-column triangle begins.
inline int triangleColumn(int W, int c) { return c * W - c * (c - 1) / 2; }

// Panel widths as compile-time constants, so that each width gets its own kernel.
template <int W> using Width = std::integral_constant<int, W>;

// visit(W, j) for the panels of a supernode of ncols columns, in order (W a Width).
template <class Visit> inline __attribute__((always_inline)) void forEachPanel(int ncols, Visit visit)
{
    int j = 0;
    for (; j + 8 <= ncols; j += 8) visit(Width<8>{}, j);
    if (j + 4 <= ncols) visit(Width<4>{}, j), j += 4;
    if (j + 2 <= ncols) visit(Width<2>{}, j), j += 2;
    if (j < ncols) visit(Width<1>{}, j);
}

// The same panels, last first.
template <class Visit> inline __attribute__((always_inline)) void forEachPanelBackwards(int ncols, Visit visit)
{
    const int rest = ncols % 8;
    int j = ncols;
    if (rest & 1) visit(Width<1>{}, j -= 1);
    if (rest & 2) visit(Width<2>{}, j -= 2);
    if (rest & 4) visit(Width<4>{}, j -= 4);
    while (j > 0) visit(Width<8>{}, j -= 8);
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

// The loops over a panel's columns are unrolled in full (W is a constant): left to GCC, the
// triangles' loops kept their branches, and the sweeps took 5-11% longer at 1M faces and 25-45%
// at 100k and 10k (bench/README.md).

// Forward step for the panel at p (columns j .. j+W-1): solve its triangle in t, the supernode's
// entries of the solution row by row of its pattern, then subtract its columns' multiples from
// every row below (which the caller scatters to the rows' unknowns).
template <int W, int Lanes> inline __attribute__((always_inline)) void forwardPanel(const double* p, int j, int nrows, double* t)
{
    using P = Pack<Lanes>;
    double y[W];
#pragma GCC unroll 8
    for (int c = 0; c < W; ++c) {
        y[c] = t[j + c] * p[0];
        t[j + c] = y[c];
#pragma GCC unroll 8
        for (int r = c + 1; r < W; ++r) t[j + r] -= p[r - c] * y[c];
        p += W - c;
    }
    typename P::type yy[W];
    for (int c = 0; c < W; ++c) yy[c] = P::broadcast(y[c]);
    int i = j + W;
    for (; i + kGroup <= nrows; i += kGroup, p += kGroup * W)
        for (int h = 0; h < kGroup; h += Lanes) {
            typename P::type s = P::load(t + i + h);
#pragma GCC unroll 8
            for (int c = 0; c < W; ++c) s -= P::load(p + kGroup * c + h) * yy[c];
            P::store(t + i + h, s);
        }
    for (; i < nrows; ++i, p += W) {
        double s = t[i];
#pragma GCC unroll 8
        for (int c = 0; c < W; ++c) s -= p[c] * y[c];
        t[i] = s;
    }
}

// Back step (Lᵀ) for the panel at p: its columns' dot products with the rows below (already
// solved, gathered by the caller), last row first, then its triangle transposed, last column first.
template <int W, int Lanes> inline __attribute__((always_inline)) void backwardPanel(const double* p, int j, int nrows, double* t)
{
    using P = Pack<Lanes>;
    const int below = j + W, groups = (nrows - below) / kGroup, firstLoose = below + kGroup * groups;
    const double* group0 = p + triangleEntries(W);
    const double* loose = group0 + static_cast<long>(kGroup) * W * groups;
    double dot[W];
    for (int c = 0; c < W; ++c) dot[c] = 0.0;
    for (int i = nrows - 1; i >= firstLoose; --i) {
        const double* row = loose + static_cast<long>(i - firstLoose) * W;
#pragma GCC unroll 8
        for (int c = 0; c < W; ++c) dot[c] += row[c] * t[i];
    }
    typename P::type acc[W];
    for (int c = 0; c < W; ++c) acc[c] = P::broadcast(0.0);
    for (int g = groups - 1; g >= 0; --g) {
        const double* q = group0 + static_cast<long>(kGroup) * W * g;
        const int i = below + kGroup * g;
        for (int h = 0; h < kGroup; h += Lanes) {
            const typename P::type ti = P::load(t + i + h);
            for (int c = 0; c < W; ++c) acc[c] += P::load(q + kGroup * c + h) * ti;
        }
    }
    for (int c = 0; c < W; ++c) dot[c] += P::sum(acc[c]);
#pragma GCC unroll 8
    for (int c = W - 1; c >= 0; --c) {
        const double* column = p + triangleColumn(W, c);
        double v = t[j + c] - dot[c];
        // t[j + c + 1] was solved last: subtracting it last lets the other terms go first.
#pragma GCC unroll 8
        for (int r = W - 1; r > c; --r) v -= column[r - c] * t[j + r];
        t[j + c] = v * column[0];
    }
}

// Supernode s: its first column, its column and row counts, and its row pattern.
struct Supernode {
    int first;
    int ncols;
    int nrows;
    const int* rows;
};

inline Supernode supernode(const Structure& f, int s)
{
    return {f.firstColumn[s], f.firstColumn[s + 1] - f.firstColumn[s], f.rowStart[s + 1] - f.rowStart[s], f.rows + f.rowStart[s]};
}

// y ← L⁻¹ y, supernode by supernode in order.
template <int Lanes> inline __attribute__((always_inline)) void forwardSweep(const Factor& f, double* y, double* t)
{
    for (int s = 0; s < f.structure.supernodes; ++s) {
        const auto [k, ncols, nrows, rows] = supernode(f.structure, s);
        std::copy(y + k, y + k + ncols, t);
        std::fill(t + ncols, t + nrows, 0.0);
        const double* p = f.values + f.panelStart[s];
        forEachPanel(ncols, [&](auto W, int j) {
            forwardPanel<decltype(W)::value, Lanes>(p, j, nrows, t);
            p += panelEntries(W, j, nrows);
        });
        std::copy(t, t + ncols, y + k);
        for (int i = ncols; i < nrows; ++i) y[rows[i]] += t[i];
    }
}

// y ← L⁻ᵀ y, supernode by supernode backwards, each one's panels from the last.
template <int Lanes> inline __attribute__((always_inline)) void backwardSweep(const Factor& f, double* y, double* t)
{
    for (int s = f.structure.supernodes - 1; s >= 0; --s) {
        const auto [k, ncols, nrows, rows] = supernode(f.structure, s);
        std::copy(y + k, y + k + ncols, t);
        for (int i = ncols; i < nrows; ++i) t[i] = y[rows[i]];
        const double* p = f.values + f.panelStart[s + 1];
        forEachPanelBackwards(ncols, [&](auto W, int j) {
            p -= panelEntries(W, j, nrows);
            backwardPanel<decltype(W)::value, Lanes>(p, j, nrows, t);
        });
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

std::vector<int> packInPlace(const CholmodBlocks& blocks)
{
    const Structure& f = blocks.structure;
    std::vector<int> panelStart(static_cast<std::size_t>(f.supernodes) + 1);
    std::vector<double> panel;  // one panel's columns from its first row down, copied out of the block
    double* const values = blocks.values;
    long out = 0;
    for (int s = 0; s < f.supernodes; ++s) {
        panelStart[static_cast<std::size_t>(s)] = static_cast<int>(out);
        const Supernode node = supernode(f, s);
        const double* block = values + blocks.blockStart[s];
        forEachPanel(node.ncols, [&](int W, int j) {
            // Writing stays behind what is still to be read: a panel takes fewer entries than
            // its W columns of the block, and every earlier one no more than its own.
            const int m = node.nrows - j;
            panel.resize(static_cast<std::size_t>(W) * m);
            for (int c = 0; c < W; ++c)
                std::copy_n(block + static_cast<long>(j + c) * node.nrows + j, m, panel.data() + static_cast<long>(c) * m);
            const auto at = [&](int row, int c) { return panel[static_cast<std::size_t>(c) * m + row]; };
            double* p = values + out;
            for (int c = 0; c < W; ++c) {
                *p++ = 1.0 / at(c, c);
                for (int r = c + 1; r < W; ++r) *p++ = at(r, c);
            }
            int i = W;
            for (; i + kGroup <= m; i += kGroup)
                for (int c = 0; c < W; ++c, p += kGroup) std::memcpy(p, &panel[static_cast<std::size_t>(c) * m + i], kGroup * sizeof(double));
            for (; i < m; ++i)
                for (int c = 0; c < W; ++c) *p++ = at(i, c);
            out = p - values;
        });
    }
    panelStart[static_cast<std::size_t>(f.supernodes)] = static_cast<int>(out);
    return panelStart;
}

void solve(const Factor& f, const double* b, double* x, std::vector<double>& workspace, Kernel kernel)
{
    if (kernel == Kernel::Avx2 && !avx2Available())
        throw LinearAlgebraError("supernodal solve: this processor has no AVX2 and FMA");
    const Structure& st = f.structure;
    int widest = 0;
    for (int s = 0; s < st.supernodes; ++s) widest = std::max(widest, st.rowStart[s + 1] - st.rowStart[s]);
    workspace.resize(static_cast<std::size_t>(st.n) + widest);
    double* y = workspace.data();
    double* t = y + st.n;
    for (int k = 0; k < st.n; ++k) y[k] = b[st.permutation[k]];
#ifdef DEC_SUPERNODAL_AVX2
    if (kernel == Kernel::Avx2 || (kernel == Kernel::Automatic && avx2Available())) sweepsAvx2(f, y, t);
    else
#endif
        sweepsPortable(f, y, t);
    for (int k = 0; k < st.n; ++k) x[st.permutation[k]] = y[k];
}

}  // namespace dec::supernodal
