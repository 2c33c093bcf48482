#include <dec/BlockCache.h>

#include <malloc.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace dec {

BlockCache::~BlockCache() { releaseKept(); }

void BlockCache::freeOldestBeyond(std::size_t capacity)
{
    while (keptBytes_ > capacity) {
        std::free(kept_.front().block);
        keptBytes_ -= kept_.front().bytes;
        kept_.erase(kept_.begin());
    }
}

void* BlockCache::take(std::size_t bytes, bool zeroed)
{
    void* block = nullptr;
    {
        const std::lock_guard<std::mutex> hold(lock_);
        auto best = kept_.end();
        for (auto k = kept_.begin(); k != kept_.end(); ++k)
            if (k->bytes >= bytes && k->bytes - bytes <= bytes + minBlock_ && (best == kept_.end() || k->bytes < best->bytes))
                best = k;
        if (best != kept_.end()) {
            block = best->block;
            handedOut_[block] = best->bytes;
            keptBytes_ -= best->bytes;
            kept_.erase(best);
            ++reused_;
        } else {
            // Kept blocks too small for this request would only add to its peak.
            for (auto k = kept_.begin(); k != kept_.end();) {
                if (k->bytes < bytes) {
                    std::free(k->block);
                    keptBytes_ -= k->bytes;
                    k = kept_.erase(k);
                } else {
                    ++k;
                }
            }
            ++fresh_;
        }
    }
    if (block) {
        if (zeroed) std::memset(block, 0, bytes);
        return block;
    }
    block = zeroed ? std::calloc(1, bytes) : std::malloc(bytes);
    if (!block && releaseKept() > 0) block = zeroed ? std::calloc(1, bytes) : std::malloc(bytes);
    if (block) {
        const std::lock_guard<std::mutex> hold(lock_);
        handedOut_[block] = bytes;
    }
    return block;
}

void* BlockCache::allocate(std::size_t bytes)
{
    return bytes >= minBlock_ ? take(bytes, false) : std::malloc(bytes);
}

void* BlockCache::allocateZeroed(std::size_t count, std::size_t size)
{
    if (size != 0 && count > std::numeric_limits<std::size_t>::max() / size) return nullptr;
    const std::size_t bytes = count * size;
    return bytes >= minBlock_ ? take(bytes, true) : std::calloc(count, size);
}

void* BlockCache::reallocate(void* block, std::size_t bytes)
{
    if (!block) return allocate(bytes);
    std::size_t held = 0;
    {
        const std::lock_guard<std::mutex> hold(lock_);
        const auto found = handedOut_.find(block);
        if (found != handedOut_.end()) held = found->second;
    }
    if (held >= bytes) return block;  // a large block already holds it
    if (held == 0 && bytes < minBlock_) return std::realloc(block, bytes);
    void* grown = take(bytes, false);
    if (!grown) return nullptr;
    std::memcpy(grown, block, held > 0 ? held : std::min(malloc_usable_size(block), bytes));
    release(block);
    return grown;
}

void BlockCache::release(void* block)
{
    if (!block) return;
    {
        const std::lock_guard<std::mutex> hold(lock_);
        const auto found = handedOut_.find(block);
        if (found != handedOut_.end()) {
            const std::size_t bytes = found->second;
            handedOut_.erase(found);
            if (bytes <= capacity_) {
                kept_.push_back({block, bytes});
                keptBytes_ += bytes;
                freeOldestBeyond(capacity_);
                return;
            }
        }
    }
    std::free(block);
}

std::size_t BlockCache::releaseKept()
{
    const std::lock_guard<std::mutex> hold(lock_);
    const std::size_t bytes = keptBytes_;
    freeOldestBeyond(0);
    return bytes;
}

void BlockCache::setCapacity(std::size_t capacity)
{
    const std::lock_guard<std::mutex> hold(lock_);
    capacity_ = capacity;
    freeOldestBeyond(capacity_);
}

BlockCache::Statistics BlockCache::statistics() const
{
    const std::lock_guard<std::mutex> hold(lock_);
    return {keptBytes_, kept_.size(), reused_, fresh_, capacity_};
}

}  // namespace dec
