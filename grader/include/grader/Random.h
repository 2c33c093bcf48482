#pragma once
// A portable pseudo-random sequence (splitmix64) shared by runner tasks and checks, so the judge
// can regenerate exactly the random inputs (densities, 1-forms, singularity sets) a runner was
// given from the test's seed. std:: distributions differ between standard libraries; this
// does not.

#include <cstdint>

namespace dec::grader {

class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}

    std::uint64_t next()
    {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) / 9007199254740992.0; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }  // [0, n)

private:
    std::uint64_t state_;
};

}  // namespace dec::grader
