// CHOLMOD's OpenMP regions (framework/src/CholmodThreads.cpp): the program's `#pragma omp parallel`
// entry point is the framework's, which runs a region inline on the calling thread when it would
// get one thread anyway and hands every other region to the OpenMP runtime. The regions here are
// entered the way GCC's code enters them, through the entry point the dynamic linker finds.

#include <dec/LinearAlgebra.h>

#include <catch2/catch.hpp>

#include <dlfcn.h>

#include <memory>
#include <mutex>
#include <set>
#include <thread>

namespace {

using Region = void (*)(void*);
using Parallel = void (*)(Region, void*, unsigned, unsigned);

// What the runs of a region saw: how many there were, on which threads, in teams of what size, at
// which nesting levels (0 inline: no team; 1 in a team of the runtime's, even a one-thread one).
struct Runs {
    std::mutex lock;
    int count = 0;
    std::set<std::thread::id> threads;
    std::set<int> teamSizes, levels;
    int (*teamSize)() = nullptr;
    int (*level)() = nullptr;
};

void record(void* data)
{
    Runs& runs = *static_cast<Runs*>(data);
    const std::lock_guard<std::mutex> hold(runs.lock);
    ++runs.count;
    runs.threads.insert(std::this_thread::get_id());
    runs.teamSizes.insert(runs.teamSize());
    runs.levels.insert(runs.level());
}

// Once, on the calling thread, outside any team.
void ranOnceInlineHere(const Runs& runs)
{
    CHECK(runs.count == 1);
    CHECK(runs.threads == std::set<std::thread::id>{std::this_thread::get_id()});
    CHECK(runs.teamSizes == std::set<int>{1});
    CHECK(runs.levels == std::set<int>{0});
}

template <class F> F lookUp(const char* name)
{
    return reinterpret_cast<F>(dlsym(RTLD_DEFAULT, name));
}

}  // namespace

TEST_CASE("one-thread OpenMP regions run inline, the others in the runtime's teams", "[cholmod][openmp]")
{
    if (!dec::cholmodAvailable()) return;
    REQUIRE(dec::cholmodRegionsRunInline());
    const auto parallel = lookUp<Parallel>("GOMP_parallel");
    const auto teamSize = lookUp<int (*)()>("omp_get_num_threads");
    const auto level = lookUp<int (*)()>("omp_get_level");
    const auto maxActiveLevels = lookUp<int (*)()>("omp_get_max_active_levels");
    const auto setMaxActiveLevels = lookUp<void (*)(int)>("omp_set_max_active_levels");
    if (!teamSize || !level || !maxActiveLevels || !setMaxActiveLevels) return;  // CHOLMOD built without OpenMP
    const int levelsBefore = maxActiveLevels();
    const auto run = [&](unsigned numThreads) {
        auto runs = std::make_unique<Runs>();
        runs->teamSize = teamSize;
        runs->level = level;
        parallel(record, runs.get(), numThreads, 0);
        return runs;
    };

    setMaxActiveLevels(1);
    SECTION("num_threads(1), as GCC passes a failed if clause: once, on this thread")
    {
        ranOnceInlineHere(*run(1));
    }
    SECTION("no active level left, as for CHOLMOD's four threads on fewer allowed: once, on this thread")
    {
        setMaxActiveLevels(0);
        ranOnceInlineHere(*run(4));
    }
    SECTION("two threads asked for and allowed: the runtime's team of two")
    {
        const auto runs = run(2);
        CHECK(runs->count == 2);
        CHECK(runs->threads.size() == 2);
        CHECK(runs->teamSizes == std::set<int>{2});
        CHECK(runs->levels == std::set<int>{1});
    }
    setMaxActiveLevels(levelsBefore);
}
