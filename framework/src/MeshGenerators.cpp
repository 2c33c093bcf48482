#include <dec/MeshGenerators.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace dec::generate {
namespace {

using Triangles = std::vector<std::array<int, 3>>;

void requireAtLeast(int value, int minimum, const char* what)
{
    if (value < minimum)
        throw std::invalid_argument(std::string(what) + " must be at least " + std::to_string(minimum) + ", not " +
                                    std::to_string(value));
}

// A point of a subdivided icosahedron face: the integer barycentric weights on its corners,
// in a form shared by every face that contains the point.
std::uint64_t latticeKey(std::array<std::pair<int, int>, 3> cornerWeights)
{
    std::sort(cornerWeights.begin(), cornerWeights.end());
    std::uint64_t key = 0;
    for (const auto& [corner, weight] : cornerWeights) {
        if (weight == 0) continue;
        key = key * 16 + static_cast<std::uint64_t>(corner + 1);
        key = key * 65536 + static_cast<std::uint64_t>(weight);
    }
    return key;
}

}  // namespace

Mesh icosphere(int frequency)
{
    requireAtLeast(frequency, 1, "icosphere frequency");
    if (frequency > 4096) throw std::invalid_argument("icosphere frequency must be at most 4096");
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    const std::vector<Vector3> corners = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    const Triangles faces = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                             {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                             {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    const int n = frequency;
    std::vector<Vector3> positions;
    positions.reserve(static_cast<std::size_t>(10 * n * n + 2));
    std::unordered_map<std::uint64_t, int> index;
    index.reserve(static_cast<std::size_t>(10 * n * n + 2));
    Triangles triangles;
    triangles.reserve(static_cast<std::size_t>(20 * n * n));
    std::vector<int> local(static_cast<std::size_t>((n + 1) * (n + 2) / 2));
    for (const auto& f : faces) {
        // Point (i, j) has weights (n−i−j, i, j) on the face's corners; row-major in i.
        auto slot = [n](int i, int j) { return i * (n + 1) - i * (i - 1) / 2 + j; };
        for (int i = 0; i <= n; ++i) {
            for (int j = 0; i + j <= n; ++j) {
                const std::uint64_t key = latticeKey({{{f[0], n - i - j}, {f[1], i}, {f[2], j}}});
                auto [it, inserted] = index.emplace(key, static_cast<int>(positions.size()));
                if (inserted) {
                    const Vector3 p = (corners[static_cast<std::size_t>(f[0])] * (n - i - j) +
                                       corners[static_cast<std::size_t>(f[1])] * i + corners[static_cast<std::size_t>(f[2])] * j) /
                                      n;
                    positions.push_back(p.normalized());
                }
                local[static_cast<std::size_t>(slot(i, j))] = it->second;
            }
        }
        for (int i = 0; i < n; ++i) {
            for (int j = 0; i + j < n; ++j) {
                const int a = local[static_cast<std::size_t>(slot(i, j))];
                const int b = local[static_cast<std::size_t>(slot(i + 1, j))];
                const int c = local[static_cast<std::size_t>(slot(i, j + 1))];
                triangles.push_back({a, b, c});
                if (i + j + 1 < n) triangles.push_back({b, local[static_cast<std::size_t>(slot(i + 1, j + 1))], c});
            }
        }
    }
    return Mesh(std::move(positions), triangles);
}

Mesh torus(double R, double r, int nu, int nv, bool staggered)
{
    requireAtLeast(nu, 3, "torus nu");
    requireAtLeast(nv, 3, "torus nv");
    if (staggered && nu % 2 != 0) throw std::invalid_argument("torus: a staggered torus needs an even nu, not " + std::to_string(nu));
    // Ring i sits at offset shift(i) steps around the tube.
    auto shift = [&](int i) { return staggered ? 0.5 * (i % 2) : 0.0; };
    std::vector<Vector3> positions;
    Triangles triangles;
    for (int i = 0; i < nu; ++i) {
        const double u = 2.0 * PI * i / nu;
        for (int j = 0; j < nv; ++j) {
            const double v = 2.0 * PI * (j + shift(i)) / nv;
            positions.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
        }
    }
    auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
    for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) {
            if (!staggered || i % 2 == 1) {
                // Ring i+1's vertex j is level with ring i's (or half a step below it): split
                // the cell along (i, j)–(i+1, j+1).
                triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
                triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
            } else {
                // Ring i+1's vertex j lies half a step above ring i's: split along (i+1, j)–(i, j+1).
                triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
                triangles.push_back({id(i, j + 1), id(i + 1, j), id(i + 1, j + 1)});
            }
        }
    }
    return Mesh(std::move(positions), triangles);
}

namespace {

// Vertices of the ring disk: the centre, then ring k = 1..rings with 6k points at radius k/rings.
struct RingDisk {
    std::vector<Vector2> points;  // in the unit disk
    Triangles triangles;
};

RingDisk ringDisk(int rings)
{
    requireAtLeast(rings, 1, "disk rings");
    RingDisk d;
    d.points.emplace_back(0.0, 0.0);
    std::vector<int> previous = {0};
    for (int k = 1; k <= rings; ++k) {
        std::vector<int> ring;
        for (int j = 0; j < 6 * k; ++j) {
            const double theta = 2.0 * PI * j / (6 * k);
            const double radius = static_cast<double>(k) / rings;
            ring.push_back(static_cast<int>(d.points.size()));
            d.points.emplace_back(radius * std::cos(theta), radius * std::sin(theta));
        }
        if (k == 1) {
            for (int j = 0; j < 6; ++j) d.triangles.push_back({0, ring[static_cast<std::size_t>(j)], ring[static_cast<std::size_t>((j + 1) % 6)]});
        } else {
            // Merge the two rings by angle: ring k has 6k points, ring k−1 has 6(k−1).
            const int outer = 6 * k, inner = 6 * (k - 1);
            int a = 0, b = 0;
            while (a < outer || b < inner) {
                const double nextOuter = static_cast<double>(a + 1) / outer;
                const double nextInner = static_cast<double>(b + 1) / inner;
                const int o = ring[static_cast<std::size_t>(a % outer)], i = previous[static_cast<std::size_t>(b % inner)];
                if (b >= inner || (a < outer && nextOuter <= nextInner)) {
                    d.triangles.push_back({i, o, ring[static_cast<std::size_t>((a + 1) % outer)]});
                    ++a;
                } else {
                    d.triangles.push_back({i, o, previous[static_cast<std::size_t>((b + 1) % inner)]});
                    ++b;
                }
            }
        }
        previous = ring;
    }
    return d;
}

template <class Lift>
Mesh liftedDisk(int rings, Lift lift)
{
    RingDisk d = ringDisk(rings);
    std::vector<Vector3> positions;
    positions.reserve(d.points.size());
    for (const Vector2& p : d.points) positions.push_back(lift(p));
    return Mesh(std::move(positions), d.triangles);
}

}  // namespace

Mesh disk(int rings)
{
    return liftedDisk(rings, [](const Vector2& p) { return Vector3(p.x(), p.y(), 0.0); });
}

Mesh hemisphere(int rings)
{
    return liftedDisk(rings, [](const Vector2& p) {
        const double polar = p.norm() * PI / 2.0;
        const double azimuth = std::atan2(p.y(), p.x());
        return Vector3(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
    });
}

Mesh curvedPatch(int rings, double curvature)
{
    return liftedDisk(rings, [curvature](const Vector2& p) {
        return Vector3(p.x(), p.y(), curvature * (p.x() * p.x() - 2.0 * p.y() * p.y()) / 2.0);
    });
}

Mesh noisySphere(int frequency, double amplitude, unsigned seed)
{
    Mesh m = icosphere(frequency);
    std::uint64_t state = 0x9E3779B97F4A7C15ull ^ seed;
    for (Vertex v : m.vertices()) {
        // splitmix64: a fixed, portable sequence (std:: distributions differ between libraries).
        state += 0x9E3779B97F4A7C15ull;
        std::uint64_t z = state;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        const double unit = static_cast<double>(z >> 11) / static_cast<double>(1ull << 53);  // [0, 1)
        m.position[v] *= 1.0 + amplitude * (2.0 * unit - 1.0);
    }
    return m;
}

}  // namespace dec::generate
