#pragma once
// Small closed test surfaces for chapter 8: any genus, and a tetrahedron with hand-checkable
// Hodge stars.

#include <dec/Mesh.h>

#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

namespace dec::test {

// The surface of a one-voxel-thick plate (2g+1) x 3 x 1 with g square holes, a closed surface of
// genus g. Each unit square of the surface is cut into subdivisions^2 little squares and each of
// those into four triangles around a centre raised off the surface, so every angle is acute and
// every cotan weight positive.
inline Mesh holedPlate(int genus, int subdivisions = 1)
{
    const int nx = 2 * genus + 1, ny = 3;
    auto filled = [&](int i, int j, int k) {
        if (i < 0 || j < 0 || k != 0 || i >= nx || j >= ny) return false;
        return !(j == 1 && i % 2 == 1);
    };
    const int s = subdivisions;
    std::vector<Vector3> positions;
    std::map<std::tuple<int, int, int>, int> lattice;  // corner points, in units of 1/s
    auto corner = [&](const std::array<int, 3>& p) {
        auto [it, inserted] = lattice.emplace(std::make_tuple(p[0], p[1], p[2]), static_cast<int>(positions.size()));
        if (inserted) positions.emplace_back(p[0] / double(s), p[1] / double(s), p[2] / double(s));
        return it->second;
    };
    std::vector<std::array<int, 3>> triangles;
    // Outward normal axis and sign, with tangent axes (u, v) such that u x v = normal.
    const int normalAxis[6] = {0, 0, 1, 1, 2, 2};
    const int normalSign[6] = {1, -1, 1, -1, 1, -1};
    const int uAxis[6] = {1, 2, 2, 0, 0, 1};
    const int vAxis[6] = {2, 1, 0, 2, 1, 0};
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            if (!filled(i, j, 0)) continue;
            const std::array<int, 3> cell = {i, j, 0};
            for (int d = 0; d < 6; ++d) {
                std::array<int, 3> neighbour = cell;
                neighbour[static_cast<std::size_t>(normalAxis[d])] += normalSign[d];
                if (filled(neighbour[0], neighbour[1], neighbour[2])) continue;
                std::array<int, 3> origin = {i * s, j * s, 0};
                if (normalSign[d] > 0) origin[static_cast<std::size_t>(normalAxis[d])] += s;
                for (int a = 0; a < s; ++a)
                    for (int b = 0; b < s; ++b) {
                        auto at = [&](int da, int db) {
                            std::array<int, 3> p = origin;
                            p[static_cast<std::size_t>(uAxis[d])] += a + da;
                            p[static_cast<std::size_t>(vAxis[d])] += b + db;
                            return corner(p);
                        };
                        const int q[4] = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};
                        Vector3 centre = Vector3::Zero();
                        for (int c : q) centre += positions[static_cast<std::size_t>(c)] / 4.0;
                        centre[normalAxis[d]] += normalSign[d] * 0.25 / s;
                        const int m = static_cast<int>(positions.size());
                        positions.push_back(centre);
                        for (int c = 0; c < 4; ++c) triangles.push_back({q[c], q[(c + 1) % 4], m});
                    }
            }
        }
    return Mesh(std::move(positions), triangles);
}

// A torus like generate::torus, but with ring j turned by half a step per ring, so the quads are
// not isosceles trapezoids (those are cyclic: their diagonals get star1 = 0, which the Hodge
// decomposition cannot invert). nv must be even.
inline Mesh twistedTorus(double R, double r, int nu, int nv)
{
    std::vector<Vector3> positions;
    for (int j = 0; j < nv; ++j) {
        const double v = 2.0 * PI * j / nv;
        for (int i = 0; i < nu; ++i) {
            const double u = 2.0 * PI * (i + 0.5 * j) / nu;
            positions.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                                   r * std::sin(v));
        }
    }
    // Going once around the tube (j -> j + nv) turns by nv/2 steps.
    auto id = [&](int i, int j) {
        const int wraps = j / nv;
        return (j % nv) * nu + ((i + wraps * (nv / 2)) % nu + nu) % nu;
    };
    std::vector<std::array<int, 3>> triangles;
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
            triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return Mesh(std::move(positions), triangles);
}

// The corner tetrahedron O = (0,0,0), A = (1,0,0), B = (0,1,0), C = (0,0,1): three right isosceles
// faces at O (legs 1) and one equilateral face ABC (side sqrt 2). Vertex i is O, A, B, C.
inline Mesh cornerTetrahedron()
{
    return Mesh({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1)},
                {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
}

// A single 3-4-5 right triangle: P0 = (0,0,0) (right angle), P1 = (3,0,0), P2 = (0,4,0).
inline Mesh triangle345() { return Mesh({Vector3(0, 0, 0), Vector3(3, 0, 0), Vector3(0, 4, 0)}, {{0, 1, 2}}); }

}  // namespace dec::test
