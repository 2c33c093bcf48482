// genusSurface: a polycube with g tunnels, smoothed by Loop subdivision.

#include <dec/MeshGenerators.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace dec::generate {
namespace {

using Triangles = std::vector<std::array<int, 3>>;

struct TriangleSoup {
    std::vector<Vector3> positions;
    Triangles triangles;
};

// The boundary of a block of (2g+1) × 3 × 1 unit cubes with the cubes at (2i+1, 1) removed,
// i = 0 .. g−1: a slab with g square tunnels through it. Each boundary square becomes four
// triangles around its centre, oriented outwards.
TriangleSoup tunnelledBlock(int genus)
{
    const int width = 2 * genus + 1, height = 3;
    auto filled = [&](int i, int j) {
        if (i < 0 || j < 0 || i >= width || j >= height) return false;
        return !(j == 1 && i % 2 == 1);
    };
    TriangleSoup soup;
    std::unordered_map<int, int> cornerIndex;
    auto corner = [&](const Eigen::Vector3i& p) {
        const int key = (p.z() * (height + 1) + p.y()) * (width + 1) + p.x();
        auto [it, inserted] = cornerIndex.emplace(key, static_cast<int>(soup.positions.size()));
        if (inserted) soup.positions.push_back(p.cast<double>());
        return it->second;
    };
    // The square with corners o, o+a, o+a+b, o+b, whose outward normal is a × b.
    auto square = [&](const Eigen::Vector3i& o, const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
        const std::array<int, 4> c = {corner(o), corner(o + a), corner(o + a + b), corner(o + b)};
        const int centre = static_cast<int>(soup.positions.size());
        soup.positions.push_back(o.cast<double>() + 0.5 * (a + b).cast<double>());
        for (int k = 0; k < 4; ++k) soup.triangles.push_back({centre, c[static_cast<std::size_t>(k)], c[static_cast<std::size_t>((k + 1) % 4)]});
    };
    const Eigen::Vector3i x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    for (int j = 0; j < height; ++j) {
        for (int i = 0; i < width; ++i) {
            if (!filled(i, j)) continue;
            const Eigen::Vector3i o(i, j, 0);
            square(o + z, x, y);                                // top
            square(o, y, x);                                    // bottom
            if (!filled(i + 1, j)) square(o + x, y, z);         // +x wall
            if (!filled(i - 1, j)) square(o, z, y);             // −x wall
            if (!filled(i, j + 1)) square(o + y, z, x);         // +y wall
            if (!filled(i, j - 1)) square(o, x, z);             // −y wall
        }
    }
    const Vector3 middle(width / 2.0, height / 2.0, 0.5);
    for (Vector3& p : soup.positions) p -= middle;
    return soup;
}

// Loop's weight β for the neighbours of an old vertex of valence n.
double loopBeta(int n)
{
    const double c = 3.0 / 8.0 + std::cos(2.0 * PI / n) / 4.0;
    return (5.0 / 8.0 - c * c) / n;
}

// Per vertex: valence and the sum of its neighbours' positions, over a closed triangle mesh.
struct OneRingSums {
    std::vector<int> valence;
    std::vector<Vector3> sum;
};

// The edges of a closed triangle mesh, numbered in order of first appearance, each with the
// two vertices opposite it.
struct EdgeTable {
    std::vector<std::array<int, 4>> edges;  // endpoints a, b, then the two opposite vertices
    std::vector<std::array<int, 3>> ofTriangle;  // edge of each triangle side k (from vertex k)
};

EdgeTable edgeTable(const TriangleSoup& soup)
{
    EdgeTable table;
    const std::uint64_t nv = soup.positions.size();
    std::unordered_map<std::uint64_t, int> index;
    index.reserve(soup.triangles.size() * 3 / 2);
    table.edges.reserve(soup.triangles.size() * 3 / 2);
    table.ofTriangle.resize(soup.triangles.size());
    for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
        const auto& tri = soup.triangles[t];
        for (int k = 0; k < 3; ++k) {
            const int a = tri[static_cast<std::size_t>(k)], b = tri[static_cast<std::size_t>((k + 1) % 3)];
            const int opposite = tri[static_cast<std::size_t>((k + 2) % 3)];
            const std::uint64_t key = static_cast<std::uint64_t>(std::min(a, b)) * nv + static_cast<std::uint64_t>(std::max(a, b));
            auto [it, inserted] = index.emplace(key, static_cast<int>(table.edges.size()));
            if (inserted) table.edges.push_back({a, b, opposite, -1});
            else table.edges[static_cast<std::size_t>(it->second)][3] = opposite;
            table.ofTriangle[t][static_cast<std::size_t>(k)] = it->second;
        }
    }
    return table;
}

OneRingSums oneRingSums(const TriangleSoup& soup, const EdgeTable& table)
{
    OneRingSums s;
    s.valence.assign(soup.positions.size(), 0);
    s.sum.assign(soup.positions.size(), Vector3::Zero());
    for (const auto& e : table.edges) {
        s.sum[static_cast<std::size_t>(e[0])] += soup.positions[static_cast<std::size_t>(e[1])];
        s.sum[static_cast<std::size_t>(e[1])] += soup.positions[static_cast<std::size_t>(e[0])];
        ++s.valence[static_cast<std::size_t>(e[0])];
        ++s.valence[static_cast<std::size_t>(e[1])];
    }
    return s;
}

// One round of Loop subdivision of a closed mesh: every triangle becomes four, old vertices
// keep their indices, the vertex on edge e gets index V + e.
TriangleSoup loopSubdivide(const TriangleSoup& soup)
{
    const EdgeTable table = edgeTable(soup);
    const OneRingSums ring = oneRingSums(soup, table);
    const int nv = static_cast<int>(soup.positions.size());
    TriangleSoup fine;
    fine.positions.reserve(soup.positions.size() + table.edges.size());
    for (int v = 0; v < nv; ++v) {
        const int n = ring.valence[static_cast<std::size_t>(v)];
        const double beta = loopBeta(n);
        fine.positions.push_back((1.0 - n * beta) * soup.positions[static_cast<std::size_t>(v)] + beta * ring.sum[static_cast<std::size_t>(v)]);
    }
    for (const auto& e : table.edges) {
        auto p = [&](int k) { return soup.positions[static_cast<std::size_t>(e[static_cast<std::size_t>(k)])]; };
        fine.positions.push_back(3.0 / 8.0 * (p(0) + p(1)) + 1.0 / 8.0 * (p(2) + p(3)));
    }
    fine.triangles.reserve(soup.triangles.size() * 4);
    for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
        const auto& c = soup.triangles[t];
        const auto& e = table.ofTriangle[t];
        const int m01 = nv + e[0], m12 = nv + e[1], m20 = nv + e[2];
        fine.triangles.push_back({c[0], m01, m20});
        fine.triangles.push_back({c[1], m12, m01});
        fine.triangles.push_back({c[2], m20, m12});
        fine.triangles.push_back({m01, m12, m20});
    }
    return fine;
}

// Moves every vertex to the point of the Loop limit surface it converges to: the average of
// the vertex, with weight 3/(8β), and its neighbours, with weight 1.
void moveToLimit(TriangleSoup& soup)
{
    const OneRingSums ring = oneRingSums(soup, edgeTable(soup));
    for (std::size_t v = 0; v < soup.positions.size(); ++v) {
        const int n = ring.valence[v];
        const double self = 3.0 / (8.0 * loopBeta(n));
        soup.positions[v] = (self * soup.positions[v] + ring.sum[v]) / (self + n);
    }
}

}  // namespace

Mesh genusSurface(int genus, int resolution)
{
    if (genus < 0 || genus > 64) throw std::invalid_argument("genus surface: genus must be from 0 to 64, not " + std::to_string(genus));
    if (resolution < 0 || resolution > 7)
        throw std::invalid_argument("genus surface: resolution must be from 0 to 7, not " + std::to_string(resolution));
    TriangleSoup soup = tunnelledBlock(genus);
    for (int round = 0; round < resolution; ++round) soup = loopSubdivide(soup);
    moveToLimit(soup);
    return Mesh(std::move(soup.positions), soup.triangles);
}

}  // namespace dec::generate
