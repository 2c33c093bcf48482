#pragma once
// A malloc-compatible allocator that keeps large freed blocks for the next large request instead
// of handing them back to the kernel. glibc returns every block over its mmap threshold (at most
// 32 MiB) to the kernel on free, so the next factorization of the same size faults in and zeroes
// all of its memory again: on the virtual machines measured in bench/README.md that cost 2-11 µs
// per 4 KiB page, up to a second for the 330 MiB factor of a 500k-vertex Laplacian, more than the
// arithmetic. SparseFactor routes CHOLMOD's and UMFPACK's allocations through one of these
// (factorMemory() in LinearAlgebra.h).
//
// Blocks from minBlock bytes are tracked; smaller ones go straight to malloc. A request takes the
// smallest kept block that holds it and is at most twice its size (plus minBlock), so that a
// small request does not tie up a factor-sized block. On a miss, kept blocks too small for the
// request are freed before a new one is allocated, so a working set that grows does not sit on
// top of its own smaller copies; when malloc fails everything kept is freed and malloc tried again.
// At most `capacity` bytes are kept, the oldest freed first. Thread-safe.

#include <cstddef>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace dec {

class BlockCache {
public:
    struct Statistics {
        std::size_t keptBytes = 0;  // freed blocks held for reuse
        std::size_t keptBlocks = 0;
        long reused = 0;            // large requests served from a kept block
        long fresh = 0;             // large requests that went to malloc
        std::size_t capacity = 0;   // how much may be kept
    };

    BlockCache(std::size_t minBlock, std::size_t capacity) : minBlock_(minBlock > 0 ? minBlock : 1), capacity_(capacity) {}
    ~BlockCache();
    BlockCache(const BlockCache&) = delete;
    BlockCache& operator=(const BlockCache&) = delete;

    // malloc, calloc (zeroed, nullptr when count * size overflows), realloc (the old block is left
    // alone when it fails) and free, for blocks of this cache or of malloc.
    void* allocate(std::size_t bytes);
    void* allocateZeroed(std::size_t count, std::size_t size);
    void* reallocate(void* block, std::size_t bytes);
    void release(void* block);

    // Frees every kept block; returns how many bytes that gave back.
    std::size_t releaseKept();
    // Changes how much may be kept (0 keeps nothing), freeing the oldest blocks beyond it.
    void setCapacity(std::size_t capacity);
    Statistics statistics() const;

private:
    struct Kept {
        void* block;
        std::size_t bytes;
    };
    void* take(std::size_t bytes, bool zeroed);
    void freeOldestBeyond(std::size_t capacity);

    const std::size_t minBlock_;
    std::size_t capacity_;
    mutable std::mutex lock_;
    std::unordered_map<void*, std::size_t> handedOut_;  // large blocks in use: their size
    std::vector<Kept> kept_;                            // oldest first
    std::size_t keptBytes_ = 0;
    long reused_ = 0, fresh_ = 0;
};

}  // namespace dec
