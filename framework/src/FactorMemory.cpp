#include "FactorMemory.h"

#include <dec/LinearAlgebra.h>

#if defined(DEC_HAVE_CHOLMOD) || defined(DEC_HAVE_UMFPACK)
#include <SuiteSparse_config.h>
#endif

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace dec {
namespace {

// Blocks from 4 MiB: a factor's values, its row indices and CHOLMOD's larger workspaces from about
// 50k unknowns on; smaller ones stay in malloc's heap, which reuses them anyway.
constexpr std::size_t kMinBlock = std::size_t(4) << 20;
constexpr std::size_t kDefaultCapacityMiB = 1024;

// DEC_FACTOR_MEMORY_MB: how much freed factor memory may be kept, in MiB (0: none). A value that
// is not a whole number of MiB is reported once and the default used.
std::size_t capacityFromEnvironment()
{
    const char* text = std::getenv("DEC_FACTOR_MEMORY_MB");
    if (!text || !*text) return kDefaultCapacityMiB << 20;
    char* end = nullptr;
    errno = 0;
    const unsigned long long mib = std::strtoull(text, &end, 10);
    if (errno != 0 || *end != '\0' || text[0] < '0' || text[0] > '9' || mib > (std::size_t(-1) >> 20)) {
        std::fprintf(stderr, "dec: DEC_FACTOR_MEMORY_MB=%s is not a whole number of MiB; keeping up to %zu MiB\n", text,
                     kDefaultCapacityMiB);
        return kDefaultCapacityMiB << 20;
    }
    return static_cast<std::size_t>(mib) << 20;
}

// Never destroyed: factors held by static objects may be freed after every destructor has run.
BlockCache& cache()
{
    static BlockCache* const instance = new BlockCache(kMinBlock, capacityFromEnvironment());
    return *instance;
}

#if defined(DEC_HAVE_CHOLMOD) || defined(DEC_HAVE_UMFPACK)
void* allocate(std::size_t bytes) { return cache().allocate(bytes); }
void* allocateZeroed(std::size_t count, std::size_t size) { return cache().allocateZeroed(count, size); }
void* reallocate(void* block, std::size_t bytes) { return cache().reallocate(block, bytes); }
void release(void* block) { cache().release(block); }
#endif

}  // namespace

void routeFactorMemoryThroughCache()
{
#if defined(DEC_HAVE_CHOLMOD) || defined(DEC_HAVE_UMFPACK)
    // Blocks SuiteSparse allocated before this (none of the framework's) are not the cache's, and
    // its release hands them to free().
    static std::once_flag routed;
    std::call_once(routed, [] {
        SuiteSparse_config.malloc_func = allocate;
        SuiteSparse_config.calloc_func = allocateZeroed;
        SuiteSparse_config.realloc_func = reallocate;
        SuiteSparse_config.free_func = release;
    });
#endif
}

BlockCache::Statistics factorMemory() { return cache().statistics(); }
std::size_t releaseFactorMemory() { return cache().releaseKept(); }

}  // namespace dec
