#include "CholmodThreads.h"

#include <dec/LinearAlgebra.h>

#include <dlfcn.h>

namespace dec {
namespace {

using Region = void (*)(void*);
using Parallel = void (*)(Region, void*, unsigned, unsigned);

// A function of the OpenMP runtime CHOLMOD brought (the framework does not link one itself).
template <class F> F openMP(const char* name)
{
    return reinterpret_cast<F>(dlsym(RTLD_DEFAULT, name));
}

}  // namespace

// At 1M faces on two cores, CHOLMOD's four threads handing loops to each other took a third of the
// CPU time with OMP_NUM_THREADS=1; with nothing set (two OpenMP and two OpenBLAS threads) the
// 2-form system's factorization took 3.3 s of wall against 2.0 s with parallelism off.
void keepCholmodWithinOpenMPThreads()
{
    constexpr int cholmodThreads = 4;
    static const auto maxThreads = openMP<int (*)()>("omp_get_max_threads");
    static const auto setMaxActiveLevels = openMP<void (*)(int)>("omp_set_max_active_levels");
    if (maxThreads && setMaxActiveLevels && maxThreads() < cholmodThreads) setMaxActiveLevels(0);
}

}  // namespace dec

#ifdef DEC_HAVE_CHOLMOD
// The entry point GCC's code calls for `#pragma omp parallel`. Defined in the framework, it is
// exported from every program that links CHOLMOD, and the dynamic linker binds CHOLMOD's calls to
// it (a program's own definitions come first). It runs inline the regions that would get one thread
// anyway: a failed `if` clause or num_threads(1) (GCC passes 1 for both), no number asked for where
// the default is one (OMP_NUM_THREADS=1), or no active level left (how
// keepCholmodWithinOpenMPThreads serializes CHOLMOD). libgomp gives such a region a one-thread team
// and ends it with a futex wake-up, a system call; CHOLMOD enters a region per supernode and per
// update, and at 1M faces the 2-form system's factorization made 600k such calls: 1.75 s of CPU
// time against 0.74 s inline (the 0-form system: 1.15 against 0.60 s). Inline,
// omp_get_num_threads() and omp_get_thread_num() answer 1 and 0 as in a one-thread team, so
// CHOLMOD's loops (all statically scheduled) still cover their whole range; only omp_get_level()
// differs (0 rather than 1). Every other region goes to the runtime's entry point.
extern "C" void GOMP_parallel(dec::Region region, void* data, unsigned numThreads, unsigned flags)
{
    using dec::openMP;
    static const auto runtimeParallel = reinterpret_cast<dec::Parallel>(dlsym(RTLD_NEXT, "GOMP_parallel"));
    static const auto maxThreads = openMP<int (*)()>("omp_get_max_threads");
    static const auto activeLevel = openMP<int (*)()>("omp_get_active_level");
    static const auto maxActiveLevels = openMP<int (*)()>("omp_get_max_active_levels");
    const bool oneThread = numThreads == 1 || (numThreads == 0 && maxThreads && maxThreads() == 1) ||
                           (activeLevel && maxActiveLevels && activeLevel() >= maxActiveLevels());
    if (oneThread || !runtimeParallel) {
        region(data);
        return;
    }
    runtimeParallel(region, data, numThreads, flags);
}

#endif  // DEC_HAVE_CHOLMOD

bool dec::cholmodRegionsRunInline()
{
#ifdef DEC_HAVE_CHOLMOD
    return dlsym(RTLD_DEFAULT, "GOMP_parallel") == reinterpret_cast<void*>(&GOMP_parallel);
#else
    return false;
#endif
}
