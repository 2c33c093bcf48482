// BlockCache (framework/include/dec/BlockCache.h) with small sizes: which requests a freed block
// serves again, what a miss frees, calloc's zeros on a reused block, realloc's copies and the
// capacity; then the cache behind SparseFactor, where a second factorization of the same size
// reuses the first one's memory and gives the same solution to the last bit.

#include <dec/BlockCache.h>
#include <dec/LinearAlgebra.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <limits>
#include <thread>
#include <vector>

using namespace dec;

namespace {

constexpr std::size_t kMin = 4096;

void fill(void* block, std::size_t bytes, unsigned char value) { std::memset(block, value, bytes); }

bool allEqual(const void* block, std::size_t bytes, unsigned char value)
{
    const auto* p = static_cast<const unsigned char*>(block);
    for (std::size_t i = 0; i < bytes; ++i)
        if (p[i] != value) return false;
    return true;
}

// The five-point Laplacian of an m x m grid plus the identity: symmetric positive definite.
SparseMatrix<double> gridLaplacian(int m)
{
    std::vector<Triplet<double>> entries;
    const auto at = [m](int i, int j) { return i * m + j; };
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
            entries.emplace_back(at(i, j), at(i, j), 5.0);
            if (i + 1 < m) {
                entries.emplace_back(at(i, j), at(i + 1, j), -1.0);
                entries.emplace_back(at(i + 1, j), at(i, j), -1.0);
            }
            if (j + 1 < m) {
                entries.emplace_back(at(i, j), at(i, j + 1), -1.0);
                entries.emplace_back(at(i, j + 1), at(i, j), -1.0);
            }
        }
    SparseMatrix<double> L(m * m, m * m);
    L.setFromTriplets(entries.begin(), entries.end());
    return L;
}

}  // namespace

TEST_CASE("a freed large block is kept and serves the next request it holds", "[linalg][memory]")
{
    BlockCache cache(kMin, 1 << 20);
    void* small = cache.allocate(100);
    REQUIRE(small != nullptr);
    cache.release(small);
    CHECK(cache.statistics().keptBlocks == 0);  // below minBlock: plain malloc
    CHECK(cache.statistics().fresh == 0);

    void* block = cache.allocate(10000);
    REQUIRE(block != nullptr);
    CHECK(cache.statistics().fresh == 1);
    cache.release(block);
    CHECK(cache.statistics().keptBytes == 10000);
    CHECK(cache.statistics().keptBlocks == 1);

    void* again = cache.allocate(8000);
    CHECK(again == block);
    CHECK(cache.statistics().reused == 1);
    CHECK(cache.statistics().keptBytes == 0);
    cache.release(again);
    CHECK(cache.statistics().keptBytes == 10000);  // its whole size, not the 8000 asked for
}

TEST_CASE("a kept block does not serve a request less than half its size, and a miss frees the kept blocks too small for it", "[linalg][memory]")
{
    BlockCache cache(kMin, 1 << 20);
    void* large = cache.allocate(40000);
    void* small = cache.allocate(5000);
    cache.release(large);
    cache.release(small);
    REQUIRE(cache.statistics().keptBlocks == 2);

    void* modest = cache.allocate(9000);  // 5000 is too small, 40000 more than 2 * 9000 + kMin
    CHECK(modest != large);
    CHECK(modest != small);
    CHECK(cache.statistics().fresh == 3);
    CHECK(cache.statistics().keptBlocks == 1);  // the 5000 was freed, the 40000 kept
    CHECK(cache.statistics().keptBytes == 40000);

    void* big = cache.allocate(30000);
    CHECK(big == large);
    cache.release(big);
    cache.release(modest);
}

TEST_CASE("the smallest kept block that fits is the one handed out", "[linalg][memory]")
{
    BlockCache cache(kMin, 1 << 20);
    void* a = cache.allocate(30000);
    void* b = cache.allocate(20000);
    void* c = cache.allocate(25000);
    cache.release(a);
    cache.release(b);
    cache.release(c);
    void* d = cache.allocate(21000);
    CHECK(d == c);
    void* e = cache.allocate(19000);
    CHECK(e == b);
    cache.release(d);
    cache.release(e);
}

TEST_CASE("a zeroed request served by a reused block is zero however the block was left", "[linalg][memory]")
{
    BlockCache cache(kMin, 1 << 20);
    void* block = cache.allocate(10000);
    fill(block, 10000, 0xAB);
    cache.release(block);
    void* zeroed = cache.allocateZeroed(10, 900);
    REQUIRE(zeroed == block);
    CHECK(allEqual(zeroed, 9000, 0));
    cache.release(zeroed);

    void* fresh = cache.allocateZeroed(3, 4000);
    REQUIRE(fresh != nullptr);
    CHECK(allEqual(fresh, 12000, 0));
    cache.release(fresh);

    CHECK(cache.allocateZeroed(std::numeric_limits<std::size_t>::max() / 2, 3) == nullptr);
}

TEST_CASE("reallocate keeps the contents, in place while the block holds them", "[linalg][memory]")
{
    BlockCache cache(kMin, 1 << 20);
    void* block = cache.allocate(10000);
    fill(block, 10000, 7);
    void* shrunk = cache.reallocate(block, 6000);
    CHECK(shrunk == block);
    void* grown = cache.reallocate(shrunk, 50000);
    REQUIRE(grown != nullptr);
    CHECK(allEqual(grown, 10000, 7));
    CHECK(cache.statistics().keptBlocks == 1);  // the 10000 went back to the cache
    cache.release(grown);

    void* small = cache.allocate(100);  // from malloc
    fill(small, 100, 9);
    void* large = cache.reallocate(small, 8000);
    REQUIRE(large != nullptr);
    CHECK(allEqual(large, 100, 9));
    cache.release(large);

    void* fromNothing = cache.reallocate(nullptr, 5000);
    CHECK(fromNothing != nullptr);
    cache.release(fromNothing);
    cache.release(nullptr);
}

TEST_CASE("the cache keeps at most its capacity, freeing the oldest blocks first", "[linalg][memory]")
{
    BlockCache cache(kMin, 25000);
    CHECK(cache.statistics().capacity == 25000);
    void* a = cache.allocate(10000);
    void* b = cache.allocate(12000);
    void* c = cache.allocate(8000);
    void* tooLarge = cache.allocate(30000);
    cache.release(a);
    cache.release(b);
    cache.release(c);
    CHECK(cache.statistics().keptBytes == 20000);  // a went when c came
    CHECK(cache.statistics().keptBlocks == 2);
    cache.release(tooLarge);
    CHECK(cache.statistics().keptBytes == 20000);  // larger than the capacity: freed

    void* again = cache.allocate(9000);  // the 12000: the 8000 is too small
    CHECK(again == b);
    cache.release(again);

    cache.setCapacity(0);
    CHECK(cache.statistics().capacity == 0);
    CHECK(cache.statistics().keptBytes == 0);
    void* d = cache.allocate(10000);
    cache.release(d);
    CHECK(cache.statistics().keptBlocks == 0);

    cache.setCapacity(1 << 20);
    void* e = cache.allocate(10000);
    cache.release(e);
    CHECK(cache.releaseKept() == 10000);
    CHECK(cache.statistics().keptBytes == 0);
}

TEST_CASE("two threads allocating and releasing through one cache", "[linalg][memory]")
{
    BlockCache cache(kMin, 1 << 20);
    std::atomic<int> wrong{0};  // Catch2's assertions are not for other threads
    const auto work = [&cache, &wrong](std::size_t bytes, unsigned char value) {
        for (int i = 0; i < 200; ++i) {
            void* block = cache.allocate(bytes);
            if (!block) {
                ++wrong;
                continue;
            }
            fill(block, bytes, value);
            if (!allEqual(block, bytes, value)) ++wrong;
            cache.release(block);
        }
    };
    std::thread first(work, 10000, 1), second(work, 40000, 2);  // too far apart to take each other's
    first.join();
    second.join();
    CHECK(wrong == 0);
    const BlockCache::Statistics s = cache.statistics();
    CHECK(s.reused + s.fresh == 400);
    CHECK(s.reused >= 396);  // a thread misses at most twice: first, and if the other freed its kept block
}

TEST_CASE("a second factorization of the same size reuses the first one's memory and solves to the same bits", "[linalg][memory][factor]")
{
    if (!cholmodAvailable()) {
        WARN("built without CHOLMOD: SparseFactor allocates nothing through the cache");
        return;
    }
    const SparseMatrix<double> L = gridLaplacian(224);  // 50 176 unknowns: a factor of about 20 MiB
    const DenseVector<double> b = DenseVector<double>::LinSpaced(L.rows(), -1.0, 1.0);

    releaseFactorMemory();
    DenseVector<double> first, second;
    {
        SparseFactor<double> factor;
        factor.build(L, SparseFactor<double>::Kind::Cholesky, CholeskyBackend::Cholmod);
        first = factor.solve(b);
    }
    const BlockCache::Statistics afterFirst = factorMemory();
    {
        SparseFactor<double> factor;
        factor.build(L, SparseFactor<double>::Kind::Cholesky, CholeskyBackend::Cholmod);
        second = factor.solve(b);
    }
    const BlockCache::Statistics afterSecond = factorMemory();
    if (afterFirst.capacity >= std::size_t(64) << 20) {
        CHECK(afterFirst.keptBytes >= std::size_t(4) << 20);
        CHECK(afterSecond.fresh == afterFirst.fresh);
        CHECK(afterSecond.reused > afterFirst.reused);
    } else if (afterFirst.capacity == 0) {  // DEC_FACTOR_MEMORY_MB=0: nothing kept, every block fresh
        CHECK(afterFirst.keptBytes == 0);
        CHECK(afterSecond.fresh > afterFirst.fresh);
        CHECK(afterSecond.reused == afterFirst.reused);
    } else {
        WARN("DEC_FACTOR_MEMORY_MB keeps " << (afterFirst.capacity >> 20) << " MiB: too little to check reuse here");
    }
    CHECK((first.array() == second.array()).all());
    CHECK((L * first - b).norm() < 1e-8 * b.norm());

    CHECK(releaseFactorMemory() == afterSecond.keptBytes);
    CHECK(factorMemory().keptBytes == 0);
}
