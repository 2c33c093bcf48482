#pragma once
// Triangle soups for topology tests, built from scratch: boundaries of unions of unit cubes
// (closed surfaces of any genus), flat grids with square holes (several boundary loops) or glued
// into cylinders, plus roughening, squashing and concatenation.

#include <dec/Mesh.h>

#include <array>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace dec::test {

using Triangles = std::vector<std::array<int, 3>>;
using Cell = std::array<int, 3>;

struct Soup {
    std::vector<Vector3> positions;
    Triangles triangles;
};

// The boundary of a union of unit cubes: every cube face without a filled neighbour becomes two
// triangles, counter-clockwise seen from outside; lattice points are shared.
inline Soup voxelSurface(const std::set<Cell>& cells)
{
    Soup s;
    std::map<Cell, int> index;
    auto vertex = [&](const Cell& p) {
        auto [it, inserted] = index.emplace(p, static_cast<int>(s.positions.size()));
        if (inserted) s.positions.emplace_back(p[0], p[1], p[2]);
        return it->second;
    };
    for (const Cell& c : cells) {
        for (int axis = 0; axis < 3; ++axis) {
            for (int side : {-1, 1}) {
                Cell neighbour = c;
                neighbour[static_cast<std::size_t>(axis)] += side;
                if (cells.count(neighbour)) continue;
                // The square lies in the plane at c[axis] (+1 on the positive side), spanned by the
                // two other axes b, c in cyclic order, so that e_b × e_c = e_axis.
                const std::size_t a = static_cast<std::size_t>(axis), b = (a + 1) % 3, d = (a + 2) % 3;
                std::array<int, 4> q{};
                const int corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
                for (int k = 0; k < 4; ++k) {
                    Cell p = c;
                    p[a] += side > 0 ? 1 : 0;
                    p[b] += corners[k][0];
                    p[d] += corners[k][1];
                    q[static_cast<std::size_t>(side > 0 ? k : 3 - k)] = vertex(p);
                }
                s.triangles.push_back({q[0], q[1], q[2]});
                s.triangles.push_back({q[0], q[2], q[3]});
            }
        }
    }
    return s;
}

// A one-cell-thick slab nx × ny with the given single cells left out (holes through it).
inline std::set<Cell> slab(int nx, int ny, const std::set<std::pair<int, int>>& holes)
{
    std::set<Cell> cells;
    for (int x = 0; x < nx; ++x)
        for (int y = 0; y < ny; ++y)
            if (!holes.count({x, y})) cells.insert({x, y, 0});
    return cells;
}

// A flat n × m grid of unit squares in z = 0, each split into two counter-clockwise triangles,
// with the listed squares left out. `wrapX` glues the last column to the first (a cylinder when
// the grid is then bent; topology only cares about the identification).
inline Soup grid(int n, int m, const std::set<std::pair<int, int>>& holes, bool wrapX = false)
{
    Soup s;
    const int columns = wrapX ? n : n + 1;
    for (int j = 0; j <= m; ++j)
        for (int i = 0; i < columns; ++i) s.positions.emplace_back(i, j, 0.0);
    auto id = [&](int i, int j) { return j * columns + (wrapX ? i % n : i); };
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < m; ++j) {
            if (holes.count({i, j})) continue;
            s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    }
    return s;
}

// Moves every vertex by a pseudo-random offset in [−amplitude, amplitude]³ (a rough surface).
inline void jitter(Soup& s, double amplitude, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> offset(-amplitude, amplitude);
    for (Vector3& p : s.positions) p += Vector3(offset(rng), offset(rng), offset(rng));
}

// Scales one axis (skinny triangles when the factor is tiny).
inline void squash(Soup& s, int axis, double factor)
{
    for (Vector3& p : s.positions) p[axis] *= factor;
}

inline Soup concatenate(const Soup& a, const Soup& b)
{
    Soup s = a;
    const int offset = static_cast<int>(a.positions.size());
    s.positions.insert(s.positions.end(), b.positions.begin(), b.positions.end());
    for (auto t : b.triangles) s.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    return s;
}

// The faces of a mesh as a soup, vertex order kept.
inline Soup soupOf(const Mesh& m)
{
    Soup s;
    s.positions = m.position.raw();
    for (Face f : m.faces()) {
        std::array<int, 3> t{};
        int k = 0;
        for (Vertex v : f.vertices()) t[static_cast<std::size_t>(k++)] = v.index();
        s.triangles.push_back(t);
    }
    return s;
}

// Holes at (1, 1), (3, 1), ... : `count` single cells, none touching another or the border of a
// (2·count + 1) × 3 slab or grid.
inline std::set<std::pair<int, int>> holesAlongMiddle(int count)
{
    std::set<std::pair<int, int>> holes;
    for (int k = 0; k < count; ++k) holes.insert({2 * k + 1, 1});
    return holes;
}

}  // namespace dec::test
