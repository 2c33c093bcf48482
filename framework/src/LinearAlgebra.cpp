#include <dec/LinearAlgebra.h>
#include <dec/NestedDissection.h>
#include <dec/SupernodalSolve.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#ifdef DEC_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif
#ifdef DEC_HAVE_UMFPACK
#include <Eigen/UmfPackSupport>
#endif

#ifdef DEC_HAVE_CHOLMOD
#include "CholmodThreads.h"
#endif
#include "FactorMemory.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <time.h>

namespace dec {

bool cholmodAvailable()
{
#ifdef DEC_HAVE_CHOLMOD
    return true;
#else
    return false;
#endif
}

// Unknowns from which CHOLMOD's supernodal factorization (on OpenBLAS, AMD ordering, one thread)
// beats Eigen's simplicial LDLT on mesh Laplacians, measured with `bench_cholesky --crossover`
// and in the benchmark's alternating rounds (bench/README.md), since CHOLMOD's one-thread OpenMP
// regions run inline (CholmodThreads.cpp). With 4 KiB pages LDLT is 1.6-2x faster at 1.4k-2.6k
// unknowns and CHOLMOD 2x faster at 4.8k; where malloc hands out huge pages, CHOLMOD's fresh
// allocations fault 512 times less and it is 1.2-1.4x faster from 1k unknowns.
namespace {

constexpr long kCholmodFromUnknowns = 4000;
constexpr long kCholmodFromUnknownsWithHugePages = 1000;

// Unknowns from which CHOLMOD is offered nested dissection beside AMD. Icosphere Laplacians,
// ordering + analysis + factorization, medians of 7 (plain / huge pages): 4 842 unknowns 15% /
// 10% slower with both orders (AMD kept), 16 002 1-3% slower, 50 412 9% / 14% faster.
constexpr long kNestedDissectionFromUnknowns = 20000;

// Whether large malloc'd blocks come in transparent huge pages: the kernel gives them to every
// mapping ("always"), or glibc asks for them (GLIBC_TUNABLES glibc.malloc.hugetlb=1 or 2).
bool mallocUsesHugePages()
{
    static const bool huge = [] {
        std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
        std::string modes;
        std::getline(thp, modes);
        if (modes.find("[always]") != std::string::npos) return true;
        const char* tunables = std::getenv("GLIBC_TUNABLES");
        if (!tunables) return false;
        const std::string t = tunables;
        const std::string key = "glibc.malloc.hugetlb=";
        const std::size_t at = t.find(key);
        return at != std::string::npos && at + key.size() < t.size() && (t[at + key.size()] == '1' || t[at + key.size()] == '2');
    }();
    return huge;
}

long cholmodThreshold() { return mallocUsesHugePages() ? kCholmodFromUnknownsWithHugePages : kCholmodFromUnknowns; }

}  // namespace

CholeskyBackend chooseCholeskyBackend(long n)
{
    return cholmodAvailable() && n >= cholmodThreshold() ? CholeskyBackend::Cholmod : CholeskyBackend::EigenLDLT;
}

std::string backendName(CholeskyBackend backend)
{
    switch (backend) {
    case CholeskyBackend::EigenLDLT: return "eigen-ldlt";
    case CholeskyBackend::Cholmod: return "cholmod-supernodal";
    case CholeskyBackend::Automatic: break;
    }
    return cholmodAvailable() ? "automatic (eigen-ldlt below " + std::to_string(cholmodThreshold()) +
                                    " unknowns, cholmod-supernodal from there)"
                              : "eigen-ldlt";
}

bool umfpackAvailable()
{
#ifdef DEC_HAVE_UMFPACK
    return true;
#else
    return false;
#endif
}

// UMFPACK beat Eigen's SparseLU (COLAMD) at every size measured with `bench_lu` on the Hodge
// decomposition's 2-form system d1 star1⁻¹ d1ᵀ, from 320 to 1M unknowns (bench/README.md).
LUBackend chooseLUBackend(long) { return umfpackAvailable() ? LUBackend::Umfpack : LUBackend::EigenSparseLU; }

std::string backendName(LUBackend backend)
{
    switch (backend) {
    case LUBackend::EigenSparseLU: return "eigen-sparselu";
    case LUBackend::Umfpack: return "umfpack";
    case LUBackend::CholeskyOfPositiveDefinite: return "cholesky (positive definite)";
    case LUBackend::Automatic: break;
    }
    return "automatic (cholesky when positive definite, else " + backendName(chooseLUBackend(0)) + ")";
}

namespace {

template <class T> std::atomic<long>& factorizationCounter()
{
    static std::atomic<long> count{0};
    return count;
}

// Per kind: index 0 Cholesky, 1 LU.
template <class T> std::atomic<long>& factorizationCounter(int kind)
{
    static std::atomic<long> count[2] = {{0}, {0}};
    return count[kind];
}

template <class T> std::atomic<long>& solveCounter()
{
    static std::atomic<long> count{0};
    return count;
}

// Process CPU time spent factoring, in nanoseconds.
template <class T> std::atomic<long long>& factorizationCpuNs()
{
    static std::atomic<long long> total{0};
    return total;
}

long long processCpuNs()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

// Adds the CPU time of its lifetime to the factorization total, however the scope is left.
template <class T> struct FactorizationClock {
    long long start = processCpuNs();
    ~FactorizationClock() { factorizationCpuNs<T>() += processCpuNs() - start; }
};

void requireSquare(long rows, long cols, const char* what)
{
    if (rows != cols)
        throw LinearAlgebraError(std::string(what) + ": the matrix is " + std::to_string(rows) + "x" + std::to_string(cols) +
                                 ", not square");
}

void requireRows(long matrixRows, long rhsRows, const char* what)
{
    if (matrixRows != rhsRows)
        throw LinearAlgebraError(std::string(what) + ": the right-hand side has " + std::to_string(rhsRows) +
                                 " rows, the matrix " + std::to_string(matrixRows));
}

// Hermitian with a real positive diagonal: the matrices a Cholesky attempt can succeed on.
// Entry (i, j) is looked up in column i (sorted rows) instead of forming Aᴴ and A − Aᴴ, which at
// 1M unknowns is two matrices of fresh memory.
template <class T> bool hermitianWithPositiveDiagonal(const SparseMatrix<T>& matrix)
{
    SparseMatrix<T> copy;
    const SparseMatrix<T>* compressed = &matrix;
    if (!matrix.isCompressed()) {
        copy = matrix;
        copy.makeCompressed();
        compressed = &copy;
    }
    const SparseMatrix<T>& A = *compressed;
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    const T* value = A.valuePtr();
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
        bool diagonalSeen = false;
        for (int k = outer[j]; k < outer[j + 1]; ++k) {
            const int i = inner[k];
            if (i == j) {
                if (!(std::real(value[k]) > 0.0) || std::imag(value[k]) != 0.0) return false;
                diagonalSeen = true;
                continue;
            }
            const int* begin = inner + outer[i];
            const int* end = inner + outer[i + 1];
            const int* mirror = std::lower_bound(begin, end, static_cast<int>(j));
            const T transposed = mirror != end && *mirror == j ? value[mirror - inner] : T(0);
            if (value[k] != Eigen::numext::conj(transposed)) return false;
        }
        if (!diagonalSeen) return false;  // a zero diagonal entry
    }
    return true;
}

template <class T> void requireFinite(const DenseMatrix<T>& x, const char* what)
{
    if (!x.allFinite()) throw LinearAlgebraError(std::string(what) + ": the solution is not finite (singular matrix?)");
}

}  // namespace

template <class T>
struct SparseFactor<T>::Impl {
    Kind kind = Kind::Cholesky;
    CholeskyBackend backend = CholeskyBackend::EigenLDLT;
    LUBackend luBackend = LUBackend::EigenSparseLU;
    long n = 0;
    Eigen::SimplicialLDLT<SparseMatrix<T>> ldlt;
    Eigen::SparseLU<SparseMatrix<T>, Eigen::COLAMDOrdering<int>> lu;
#ifdef DEC_HAVE_CHOLMOD
    // Eigen's CHOLMOD wrapper, opened up to read the size of the factor and to repack its values for
    // the sweeps (SupernodalSolve.h).
    struct Cholmod : Eigen::CholmodSupernodalLLT<SparseMatrix<T>> {
        // AMD unless analyzeAndFactor offers nested dissection too. Not CHOLMOD's default, which
        // also runs METIS on large systems: on a 500k-vertex mesh Laplacian that made the analysis
        // 3.1 s instead of 0.28 s, for 44% fewer flops but only 6% less factorization time (our
        // dissection comes within 4-6% of METIS's flops in 0.15-0.3 s). Supernodes amalgamated as
        // CHOLMOD does by default: twice as far paid while every supernode cost a system call
        // (CholmodThreads.cpp), but with those regions inline it keeps 23-32% more entries, and a
        // Poisson factor + solve takes 3-13% and one solve 10-22% longer, at 100k and 1M faces
        // (bench/README.md).
        Cholmod()
        {
            keepCholmodWithinOpenMPThreads();
            cholmod_common& c = this->cholmod();
            c.nmethods = 1;
            c.method[0].ordering = CHOLMOD_AMD;
        }
        // Analysis on the better of two orderings, nested dissection (NestedDissection.h) and AMD:
        // CHOLMOD computes both and keeps the one with the fewer entries in L (the dissection on
        // closed surfaces, AMD on disks). AMD alone where the dissection gives up, and below
        // kNestedDissectionFromUnknowns.
        void analyzeAndFactor(const SparseMatrix<T>& A)
        {
            cholmod_common& c = this->cholmod();
            panelStart.clear();
            std::vector<int> order;
            if (A.rows() >= kNestedDissectionFromUnknowns) order = nestedDissection(A);
            if (order.empty() || static_cast<long>(order.size()) != A.rows()) {
                this->analyzePattern(A);  // AMD
            } else {
                c.nmethods = 2;
                c.method[0].ordering = CHOLMOD_GIVEN;
                c.method[1].ordering = CHOLMOD_AMD;
                if (this->m_cholmodFactor) cholmod_free_factor(&this->m_cholmodFactor, &c);
                cholmod_sparse pattern = Eigen::viewAsCholmod(A.template selfadjointView<Eigen::Lower>());
                this->m_cholmodFactor = cholmod_analyze_p(&pattern, order.data(), nullptr, 0, &c);
                if (!this->m_cholmodFactor) throw LinearAlgebraError("Cholesky factorization: CHOLMOD's analysis ran out of memory");
                this->m_isInitialized = true;
                this->m_info = Eigen::Success;
                this->m_analysisIsOk = true;
                this->m_factorizationIsOk = false;
            }
            this->factorize(A);
            if (this->info() == Eigen::Success) packForSweeps();  // CHOLMOD's own solve cannot read the values after this
        }
        // Where the values were rewritten for the sweeps (SupernodalSolve.h) after factoring,
        // supernode s's panels start at values[panelStart[s]]; empty when they were not (complex
        // factors, which CHOLMOD solves).
        std::vector<int> panelStart;
        void packForSweeps()
        {
            cholmod_factor* L = this->m_cholmodFactor;
            if (!L || !L->is_super || !L->is_ll || L->xtype != CHOLMOD_REAL || L->dtype != CHOLMOD_DOUBLE ||
                L->itype != CHOLMOD_INT || !L->Perm)
                return;
            supernodal::CholmodBlocks blocks;
            blocks.structure = structure();
            blocks.blockStart = static_cast<const int*>(L->px);
            blocks.values = static_cast<double*>(L->x);
            panelStart = supernodal::packInPlace(blocks);
        }
        supernodal::Structure structure() const
        {
            const cholmod_factor* L = this->m_cholmodFactor;
            return {static_cast<int>(L->n),
                    static_cast<int>(L->nsuper),
                    static_cast<const int*>(L->super),
                    static_cast<const int*>(L->pi),
                    static_cast<const int*>(L->s),
                    static_cast<const int*>(L->Perm)};
        }
        // The factor as the sweeps read it, once packed.
        std::optional<supernodal::Factor> sweepsFactor() const
        {
            if (panelStart.empty()) return std::nullopt;
            return supernodal::Factor{structure(), panelStart.data(), static_cast<const double*>(this->m_cholmodFactor->x)};
        }
        std::size_t bytes() const
        {
            const cholmod_factor* L = this->m_cholmodFactor;
            if (!L) return 0;
            const std::size_t values = L->is_super ? L->xsize : L->nzmax;
            const std::size_t indices = L->is_super ? L->ssize + 3 * (L->nsuper + 1) : L->nzmax + 2 * (L->n + 1);
            return values * sizeof(T) + indices * sizeof(int) + 2 * L->n * sizeof(int);
        }
    };
    std::optional<Cholmod> cholmod;  // constructed when used
    // The supernodal sweeps' workspace (n + a supernode's rows), kept so that repeated solves do
    // not fault in fresh pages (~11 µs per 4 KiB here); a solve running while another holds it
    // uses its own.
    mutable std::mutex workspaceInUse;
    mutable std::vector<double> workspace;

    DenseMatrix<T> cholmodSolve(const DenseMatrix<T>& b) const
    {
        if constexpr (std::is_same_v<T, double>) {
            if (const std::optional<supernodal::Factor> factor = cholmod->sweepsFactor()) {
                DenseMatrix<T> x(b.rows(), b.cols());
                std::unique_lock<std::mutex> lock(workspaceInUse, std::try_to_lock);
                std::vector<double> own;
                std::vector<double>& w = lock.owns_lock() ? workspace : own;
                for (Eigen::Index c = 0; c < b.cols(); ++c) supernodal::solve(*factor, b.col(c).data(), x.col(c).data(), w);
                return x;
            }
        }
        return cholmod->solve(b);
    }
#endif
#ifdef DEC_HAVE_UMFPACK
    // Eigen's UMFPACK wrapper, opened up to read the size of the factor. It keeps pointers to the
    // matrix it factored (UMFPACK's solve refines iteratively with A), so the factor owns a copy.
    struct Umfpack : Eigen::UmfPackLU<SparseMatrix<T>> {
        std::size_t bytes() const
        {
            const auto& info = this->m_umfpackInfo;
            return static_cast<std::size_t>(info[UMFPACK_NUMERIC_SIZE] * info[UMFPACK_SIZE_OF_UNIT]);
        }
    };
    SparseMatrix<T> umfpackMatrix;
    Umfpack umfpack;
#endif

    // Cholesky on the automatic backend, kept only when every pivot is positive (A is then positive
    // definite: no pivoting needed). Returns false, with nothing kept, otherwise.
    bool factorPositiveDefinite(const SparseMatrix<T>& A)
    {
        backend = chooseCholeskyBackend(A.rows());
#ifdef DEC_HAVE_CHOLMOD
        if (backend == CholeskyBackend::Cholmod) {
            cholmod.emplace().analyzeAndFactor(A);  // LLᵀ: NumericalIssue at the first nonpositive pivot
            if (cholmod->info() == Eigen::Success) return true;
            cholmod.reset();
            return false;
        }
#endif
        backend = CholeskyBackend::EigenLDLT;
        ldlt.compute(A);  // LDLᵀ without pivoting: D > 0 throughout exactly when A is positive definite
        if (ldlt.info() == Eigen::Success && (ldlt.vectorD().real().array() > 0.0).all() &&
            (ldlt.vectorD().imag().array() == 0.0).all())
            return true;
        return false;  // the failed factor (under the CHOLMOD threshold, so small) is freed with the rest
    }
};

template <class T> SparseFactor<T>::SparseFactor() = default;
template <class T> SparseFactor<T>::~SparseFactor() = default;
template <class T> SparseFactor<T>::SparseFactor(SparseFactor&&) noexcept = default;
template <class T> SparseFactor<T>& SparseFactor<T>::operator=(SparseFactor&&) noexcept = default;

template <class T>
void SparseFactor<T>::build(const SparseMatrix<T>& A, Kind kind, CholeskyBackend backend)
{
    compute(A, kind, backend, LUBackend::Automatic);
}

template <class T> void SparseFactor<T>::buildLU(const SparseMatrix<T>& A, LUBackend backend)
{
    compute(A, Kind::LU, CholeskyBackend::Automatic, backend);
}

template <class T> void SparseFactor<T>::buildShifted(const SparseMatrix<T>& A, double shift, CholeskyBackend backend)
{
    compute(A, Kind::Cholesky, backend, LUBackend::Automatic, shift);
}

template <class T>
void SparseFactor<T>::compute(const SparseMatrix<T>& A, Kind kind, CholeskyBackend backend, LUBackend luBackend,
                              double shift)
{
    const FactorizationClock<T> clock;
    requireSquare(A.rows(), A.cols(), "SparseFactor::build");
    routeFactorMemoryThroughCache();
    auto impl = std::make_unique<Impl>();
    impl->kind = kind;
    impl->n = A.rows();
    ++factorizationCounter<T>();
    ++factorizationCounter<T>(kind == Kind::LU ? 1 : 0);
    if (kind == Kind::LU && (luBackend == LUBackend::Automatic || luBackend == LUBackend::CholeskyOfPositiveDefinite) &&
        hermitianWithPositiveDiagonal(A) && impl->factorPositiveDefinite(A)) {
        impl->luBackend = LUBackend::CholeskyOfPositiveDefinite;
    } else if (kind == Kind::LU) {
        impl->backend = CholeskyBackend::EigenLDLT;
        impl->luBackend = luBackend == LUBackend::Umfpack || luBackend == LUBackend::EigenSparseLU ? luBackend
                                                                                                   : chooseLUBackend(A.rows());
#ifdef DEC_HAVE_UMFPACK
        if (impl->luBackend == LUBackend::Umfpack) {
            impl->umfpackMatrix = A;
            impl->umfpackMatrix.makeCompressed();
            impl->umfpack.compute(impl->umfpackMatrix);
            if (impl->umfpack.info() != Eigen::Success)
                throw LinearAlgebraError("LU factorization failed: the matrix is singular (UMFPACK status " +
                                         std::to_string(impl->umfpack.umfpackFactorizeReturncode()) + ")");
        }
#else
        if (impl->luBackend == LUBackend::Umfpack) impl->luBackend = LUBackend::EigenSparseLU;
#endif
        if (impl->luBackend == LUBackend::EigenSparseLU) {
            impl->lu.compute(A);
            if (impl->lu.info() != Eigen::Success)
                throw LinearAlgebraError("LU factorization failed: the matrix is singular (" + impl->lu.lastErrorMessage() + ")");
        }
    } else {
        impl->backend = backend == CholeskyBackend::Automatic ? chooseCholeskyBackend(A.rows()) : backend;
#ifdef DEC_HAVE_CHOLMOD
        if (impl->backend == CholeskyBackend::Cholmod) {
            impl->cholmod.emplace().setShift(shift);
            impl->cholmod->analyzeAndFactor(A);
            if (impl->cholmod->info() != Eigen::Success)
                throw LinearAlgebraError("Cholesky factorization failed: the matrix is not positive definite");
        }
#else
        if (impl->backend == CholeskyBackend::Cholmod) impl->backend = CholeskyBackend::EigenLDLT;
#endif
        if (impl->backend == CholeskyBackend::EigenLDLT) {
            impl->ldlt.setShift(shift);
            impl->ldlt.compute(A);
            if (impl->ldlt.info() != Eigen::Success)
                throw LinearAlgebraError("Cholesky factorization failed: the matrix is not positive definite");
        }
    }
    impl_ = std::move(impl);
}

template <class T> bool SparseFactor<T>::empty() const { return !impl_; }
template <class T> long SparseFactor<T>::size() const { return impl_ ? impl_->n : 0; }
template <class T> typename SparseFactor<T>::Kind SparseFactor<T>::kind() const { return impl_ ? impl_->kind : Kind::Cholesky; }
template <class T> CholeskyBackend SparseFactor<T>::backend() const { return impl_ ? impl_->backend : CholeskyBackend::EigenLDLT; }
template <class T> LUBackend SparseFactor<T>::luBackend() const { return impl_ ? impl_->luBackend : LUBackend::EigenSparseLU; }
template <class T> long SparseFactor<T>::factorizationCount() { return factorizationCounter<T>().load(); }
template <class T> long SparseFactor<T>::solveCount() { return solveCounter<T>().load(); }
template <class T> double SparseFactor<T>::factorizationCpuMs() { return 1e-6 * static_cast<double>(factorizationCpuNs<T>().load()); }

template <class T> std::size_t SparseFactor<T>::factorBytes() const
{
    if (!impl_) return 0;
#ifdef DEC_HAVE_UMFPACK
    if (impl_->kind == Kind::LU && impl_->luBackend == LUBackend::Umfpack) return impl_->umfpack.bytes();
#endif
    if (impl_->kind == Kind::LU && impl_->luBackend == LUBackend::EigenSparseLU) {
        // Eigen's SparseLU keeps L in supernodal blocks and U as a sparse matrix.
        return static_cast<std::size_t>(impl_->lu.nnzL() + impl_->lu.nnzU()) * (sizeof(T) + sizeof(int));
    }
#ifdef DEC_HAVE_CHOLMOD
    if (impl_->backend == CholeskyBackend::Cholmod) return impl_->cholmod->bytes();
#endif
    const auto& L = impl_->ldlt.matrixL().nestedExpression();
    return static_cast<std::size_t>(L.nonZeros()) * (sizeof(T) + sizeof(int)) +
           static_cast<std::size_t>(impl_->n) * (sizeof(T) + 3 * sizeof(int));  // D, column pointers, permutation
}

template <class T> long SparseFactor<T>::factorizationCount(Kind kind)
{
    return factorizationCounter<T>(kind == Kind::LU ? 1 : 0).load();
}

template <class T>
DenseMatrix<T> SparseFactor<T>::solve(const RightHandSide<T>& b) const
{
    if (!impl_) throw LinearAlgebraError("backsolve: the factor has not been built");
    requireRows(impl_->n, b.rows(), "backsolve");
    ++solveCounter<T>();
    DenseMatrix<T> x;
    if (impl_->kind == Kind::LU && impl_->luBackend != LUBackend::CholeskyOfPositiveDefinite) {
#ifdef DEC_HAVE_UMFPACK
        if (impl_->luBackend == LUBackend::Umfpack) x = impl_->umfpack.solve(b);
        else
#endif
            x = impl_->lu.solve(b);
    } else {
#ifdef DEC_HAVE_CHOLMOD
        if (impl_->backend == CholeskyBackend::Cholmod) x = impl_->cholmodSolve(b);
        else
#endif
            x = impl_->ldlt.solve(b);
    }
    requireFinite(x, "backsolve");
    return x;
}

template <class T> DenseMatrix<T> backsolve(const SparseFactor<T>& factor, const RightHandSide<T>& b) { return factor.solve(b); }
template <class T> DenseMatrix<T> backsolvePositiveDefinite(const SparseFactor<T>& factor, const RightHandSide<T>& b)
{
    return factor.solve(b);
}

template <class T> DenseMatrix<T> solveSquare(const SparseMatrix<T>& A, const RightHandSide<T>& b)
{
    SparseFactor<T> f;
    f.build(A, SparseFactor<T>::Kind::LU);
    return f.solve(b);
}
template <class T> DenseMatrix<T> solve(const SparseMatrix<T>& A, const RightHandSide<T>& b) { return solveSquare<T>(A, b); }
template <class T> DenseMatrix<T> solvePositiveDefinite(const SparseMatrix<T>& A, const RightHandSide<T>& b)
{
    SparseFactor<T> f;
    f.build(A, SparseFactor<T>::Kind::Cholesky);
    return f.solve(b);
}

template <class T> SparseMatrix<T> identity(long n)
{
    SparseMatrix<T> I(n, n);
    I.setIdentity();
    return I;
}

template <class T> SparseMatrix<T> diagonal(const DenseVector<T>& d)
{
    SparseMatrix<T> D(d.size(), d.size());
    D.resizeNonZeros(d.size());
    for (Eigen::Index i = 0; i < d.size(); ++i) {
        D.outerIndexPtr()[i + 1] = static_cast<int>(i + 1);
        D.innerIndexPtr()[i] = static_cast<int>(i);
        D.valuePtr()[i] = d[i];
    }
    return D;
}

template <class T> SparseMatrix<T> fromTriplets(long rows, long cols, const std::vector<Triplet<T>>& t)
{
    SparseMatrix<T> A(rows, cols);
    A.setFromTriplets(t.begin(), t.end());
    return A;
}

template <class T> double frobeniusNorm(const SparseMatrix<T>& A) { return A.norm(); }

template <class T> double maxAbs(const SparseMatrix<T>& A)
{
    double m = 0.0;
    for (int k = 0; k < A.outerSize(); ++k)
        for (typename SparseMatrix<T>::InnerIterator it(A, k); it; ++it) m = std::max(m, static_cast<double>(std::abs(it.value())));
    return m;
}

template <class T> T inner(const DenseMatrix<T>& u, const DenseMatrix<T>& v) { return (u.adjoint() * v)(0, 0); }
template <class T> double norm(const DenseMatrix<T>& u) { return u.norm(); }

#define DEC_INSTANTIATE(T)                                                                               \
    template class SparseFactor<T>;                                                                      \
    template DenseMatrix<T> backsolve<T>(const SparseFactor<T>&, const RightHandSide<T>&);               \
    template DenseMatrix<T> backsolvePositiveDefinite<T>(const SparseFactor<T>&, const RightHandSide<T>&); \
    template DenseMatrix<T> solve<T>(const SparseMatrix<T>&, const RightHandSide<T>&);                   \
    template DenseMatrix<T> solveSquare<T>(const SparseMatrix<T>&, const RightHandSide<T>&);             \
    template DenseMatrix<T> solvePositiveDefinite<T>(const SparseMatrix<T>&, const RightHandSide<T>&);   \
    template SparseMatrix<T> identity<T>(long);                                                          \
    template SparseMatrix<T> diagonal<T>(const DenseVector<T>&);                                         \
    template SparseMatrix<T> fromTriplets<T>(long, long, const std::vector<Triplet<T>>&);                \
    template double frobeniusNorm<T>(const SparseMatrix<T>&);                                            \
    template double maxAbs<T>(const SparseMatrix<T>&);                                                   \
    template T inner<T>(const DenseMatrix<T>&, const DenseMatrix<T>&);                                   \
    template double norm<T>(const DenseMatrix<T>&);

DEC_INSTANTIATE(double)
DEC_INSTANTIATE(Complex)
#undef DEC_INSTANTIATE

}  // namespace dec
