#pragma once
// Chapter 8's randomized grading inputs, generated from a test's seed. The runner tasks use them to
// feed the exercise code; the checks regenerate them from the same seed instead of trusting what a
// runner reports, so both sides include this one definition.

#include <grader/Random.h>

#include <dec/LinearAlgebra.h>
#include <dec/Mesh.h>

#include <cstdint>
#include <vector>

namespace dec::grader::ch08 {

// A 1-form with independent values in [-1, 1] on the edges: it has exact, coexact and (on a
// surface with handles or holes) harmonic parts.
inline DenseVector<double> randomOneForm(const Mesh& mesh, std::uint64_t seed)
{
    Random random(seed ^ 0x6f6e65666f726dull);
    DenseVector<double> omega(mesh.nEdges());
    for (Eigen::Index e = 0; e < omega.size(); ++e) omega[e] = random.uniform(-1.0, 1.0);
    return omega;
}

// Integer singularity indices summing to the Euler characteristic: a few +-1 at random vertices,
// then +-1 at further random vertices until the sum is chi. No vertex gets |k| > 2.
inline VertexData<int> randomSingularities(const Mesh& mesh, std::uint64_t seed)
{
    Random random(seed ^ 0x73696e67756c6172ull);
    VertexData<int> k(static_cast<std::size_t>(mesh.nVertices()), 0);
    if (mesh.nVertices() == 0) return k;
    int sum = 0;
    auto place = [&](int s) {
        for (;;) {
            const int v = random.below(mesh.nVertices());
            if (std::abs(k[static_cast<std::size_t>(v)] + s) > 2) continue;
            k[static_cast<std::size_t>(v)] += s;
            sum += s;
            return;
        }
    };
    const int pairs = 1 + random.below(2);
    for (int i = 0; i < pairs; ++i) {
        place(1);
        place(-1);
    }
    while (sum != mesh.eulerCharacteristic()) place(sum < mesh.eulerCharacteristic() ? 1 : -1);
    return k;
}

// Whole turns in {-1, 0, 1} added to each generator's Levi-Civita holonomy to make its target.
inline std::vector<int> randomGeneratorTurns(std::size_t count, std::uint64_t seed)
{
    Random random(seed ^ 0x7475726e73ull);
    std::vector<int> turns(count);
    for (int& t : turns) t = random.below(3) - 1;
    return turns;
}

}  // namespace dec::grader::ch08
