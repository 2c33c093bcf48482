#pragma once
// Structural checks of a halfedge mesh, written against the raw arrays and the element API
// independently of MeshBuilder, for use on any mesh a test makes or loads:
//   CHECK_MESH_SOUND(mesh);            // every halfedge invariant, with the first violations shown
//   Topology t = topologyOf(mesh);     // V, E, F, b, χ, genus, components, boundary loop lengths

#include <dec/Mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace dec::test {

// Every violated invariant, one line each, at most `limit` of them; empty for a sound mesh.
inline std::vector<std::string> halfedgeViolations(const Mesh& m, std::size_t limit = 12)
{
    std::vector<std::string> out;
    auto report = [&](const std::string& what) {
        if (out.size() < limit) out.push_back(what);
    };
    const int nH = m.nHalfEdges(), nV = m.nVertices(), nF = m.nFaces(), nB = m.nBoundaryLoops();
    const int nAllFaces = nF + nB;
    if (nH != 2 * m.nEdges()) report("halfedge count is not twice the edge count");
    if (nF <= 0) report("no real faces");
    if (nH == 0) return out;

    // Halfedge level: flip, next, tails and faces in range and consistent.
    std::vector<int> previousCount(static_cast<std::size_t>(nH), 0);
    for (int h = 0; h < nH; ++h) {
        const std::string name = "halfedge " + std::to_string(h);
        const int n = m.next(h), t = m.tail(h), f = m.faceOf(h);
        if (n < 0 || n >= nH || t < 0 || t >= nV || f < 0 || f >= nAllFaces) {
            report(name + " has next, tail or face out of range");
            continue;
        }
        ++previousCount[static_cast<std::size_t>(n)];
        const HalfEdge he = m.halfedge(h);
        if (he.flip().flip() != he) report(name + ": flip(flip(h)) != h");
        if (he.flip() == he) report(name + ": flip(h) == h");
        if (he.edge() != he.flip().edge()) report(name + ": h and flip(h) lie on different edges");
        if (m.tail(Mesh::flip(h)) == t) report(name + " is a loop (tail == tip)");
        if (m.tail(n) != m.tail(Mesh::flip(h))) report(name + ": next(h) does not start where h ends");
        if (m.faceOf(n) != f) report(name + ": next(h) lies in another face");
        if (he.onBoundary() != (f >= nF)) report(name + ": onBoundary() disagrees with its face index");
        if (he.onBoundary() && he.flip().onBoundary()) report(name + ": both sides of an edge are boundary");
    }
    for (int h = 0; h < nH; ++h)
        if (previousCount[static_cast<std::size_t>(h)] != 1) report("halfedge " + std::to_string(h) + " is next of " +
                                                                   std::to_string(previousCount[static_cast<std::size_t>(h)]) + " halfedges");
    if (!out.empty()) return out;  // the walks below assume next() is a permutation

    // Face level: real faces are 3-cycles, boundary loops closed cycles, each holding exactly
    // the halfedges that name it.
    std::vector<int> halfedgesOfFace(static_cast<std::size_t>(nAllFaces), 0);
    for (int h = 0; h < nH; ++h) ++halfedgesOfFace[static_cast<std::size_t>(m.faceOf(h))];
    for (int f = 0; f < nAllFaces; ++f) {
        const std::string name = (f < nF ? "face " : "boundary loop ") + std::to_string(f);
        const int start = m.faceHalfedge(f);
        if (start < 0 || start >= nH || m.faceOf(start) != f) {
            report(name + ": its halfedge does not point back to it");
            continue;
        }
        int length = 0;
        int h = start;
        do {
            ++length;
            h = m.next(h);
        } while (h != start && length <= nH);
        if (h != start) report(name + ": next-cycle does not close");
        if (length != halfedgesOfFace[static_cast<std::size_t>(f)]) report(name + ": next-cycle misses some of its halfedges");
        if (f < nF && length != 3) report(name + ": next-cycle has length " + std::to_string(length) + ", not 3");
        if (f >= nF && length < 3) report(name + ": boundary loop shorter than 3");
        if (m.face(f).degree() != length) report(name + ": Face::degree() disagrees with its cycle");
    }

    // Vertex level: one fan per vertex (the outgoing cycle holds every halfedge leaving it) and a
    // boundary vertex is represented by its one outgoing boundary halfedge.
    std::vector<int> leaving(static_cast<std::size_t>(nV), 0), leavingBoundary(static_cast<std::size_t>(nV), 0);
    for (int h = 0; h < nH; ++h) {
        ++leaving[static_cast<std::size_t>(m.tail(h))];
        if (m.faceOf(h) >= nF) ++leavingBoundary[static_cast<std::size_t>(m.tail(h))];
    }
    for (Vertex v : m.vertices()) {
        const std::string name = "vertex " + std::to_string(v.index());
        const int count = leaving[static_cast<std::size_t>(v.index())];
        if (count == 0) {
            report(name + " is isolated");
            continue;
        }
        if (v.halfedge().vertex() != v) report(name + ": its halfedge does not leave it");
        int around = 0;
        std::vector<int> seen;
        for (HalfEdge h : v.outgoing()) {
            if (h.vertex() != v || ++around > count) break;
            seen.push_back(h.tipVertex().index());
        }
        if (around != count) report(name + ": its outgoing halfedges form more than one fan");
        std::sort(seen.begin(), seen.end());
        if (std::adjacent_find(seen.begin(), seen.end()) != seen.end()) report(name + ": two edges to the same neighbour");
        if (v.degree() != count) report(name + ": Vertex::degree() disagrees with its halfedges");
        if (leavingBoundary[static_cast<std::size_t>(v.index())] > 1) report(name + " has two boundary halfedges leaving it");
        if (v.onBoundary() != (leavingBoundary[static_cast<std::size_t>(v.index())] == 1))
            report(name + ": onBoundary() is wrong (a boundary vertex must keep its boundary halfedge)");
    }

    // Element API agrees with the arrays.
    for (Face f : m.faces()) {
        int k = 0;
        for (HalfEdge h : f.halfedges()) {
            if (h.face() != f) report("face " + std::to_string(f.index()) + ": a halfedge of its cycle names another face");
            ++k;
        }
        int corners = 0;
        for (Vertex v : f.vertices()) corners += v.index() >= 0;
        if (k != 3 || corners != 3) report("face " + std::to_string(f.index()) + ": range-for does not give 3 halfedges and 3 vertices");
    }
    return out;
}

// The numbers that describe a surface, each computed by its own count.
struct Topology {
    int vertices = 0, edges = 0, faces = 0, boundaryLoops = 0;
    int euler = 0, genus = 0, components = 0;
    std::vector<int> boundaryLengths;  // sorted

    std::string str() const
    {
        std::ostringstream s;
        s << "V=" << vertices << " E=" << edges << " F=" << faces << " b=" << boundaryLoops << " chi=" << euler
          << " g=" << genus << " components=" << components;
        return s.str();
    }
};

inline Topology topologyOf(const Mesh& m)
{
    Topology t;
    t.vertices = m.nVertices();
    t.edges = m.nEdges();
    t.faces = m.nFaces();
    t.boundaryLoops = m.nBoundaryLoops();
    t.euler = m.eulerCharacteristic();
    t.genus = m.genus();
    t.components = m.connectedComponents();
    for (Face b : m.boundaries()) t.boundaryLengths.push_back(b.degree());
    std::sort(t.boundaryLengths.begin(), t.boundaryLengths.end());
    return t;
}

// Signed volume enclosed by a closed mesh (divergence theorem): positive when faces point outwards.
inline double signedVolume(const Mesh& m)
{
    double sum = 0.0;
    for (Face f : m.faces()) {
        const HalfEdge h = f.halfedge();
        sum += h.vertex().position().dot(h.next().vertex().position().cross(h.next().next().vertex().position()));
    }
    return sum / 6.0;
}

inline std::string joinLines(const std::vector<std::string>& lines)
{
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

}  // namespace dec::test

// Asserts that `mesh` satisfies every halfedge invariant, listing the first violations otherwise.
#define CHECK_MESH_SOUND(mesh)                                                          \
    do {                                                                                \
        const std::vector<std::string> violations_ = ::dec::test::halfedgeViolations(mesh); \
        INFO(::dec::test::joinLines(violations_));                                      \
        CHECK(violations_.empty());                                                     \
    } while (false)
