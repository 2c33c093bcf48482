#pragma once
// Homology found without the code under test, for the chapter 8 checks and the reference tests: a
// basis of primal loops, dual loops read as 1-chains, and intersection numbers. A set of 2g dual
// loops is a basis of the first homology when its intersection matrix with a primal basis has
// determinant +-1.

#include <dec/OneForms.h>

#include <queue>
#include <vector>

namespace dec::grader {

// Closed walks along edges: step h goes from h.vertex() to h.tipVertex().
using PrimalLoop = std::vector<HalfEdge>;

// A dual spanning tree over all dual edges first, then a primal tree avoiding the edges it crosses;
// every edge left over closes one loop through the primal tree.
inline std::vector<PrimalLoop> primalHomologyBasis(const Mesh& m)
{
    std::vector<char> crossedByDualTree(static_cast<std::size_t>(m.nEdges()), 0);
    std::vector<char> faceSeen(static_cast<std::size_t>(m.nFaces()), 0);
    std::queue<Face> faces;
    faceSeen[0] = 1;
    faces.push(m.face(0));
    while (!faces.empty()) {
        const Face f = faces.front();
        faces.pop();
        for (HalfEdge h : f.halfedges()) {
            const Face g = h.flip().face();
            if (g.isBoundary() || faceSeen[static_cast<std::size_t>(g.index())]) continue;
            faceSeen[static_cast<std::size_t>(g.index())] = 1;
            crossedByDualTree[static_cast<std::size_t>(h.edge().index())] = 1;
            faces.push(g);
        }
    }
    std::vector<HalfEdge> parent(static_cast<std::size_t>(m.nVertices()));
    std::vector<int> depth(static_cast<std::size_t>(m.nVertices()), -1);
    std::queue<Vertex> vertices;
    depth[0] = 0;
    vertices.push(m.vertex(0));
    while (!vertices.empty()) {
        const Vertex v = vertices.front();
        vertices.pop();
        for (HalfEdge h : v.outgoing()) {
            const Vertex w = h.tipVertex();
            if (depth[static_cast<std::size_t>(w.index())] >= 0 ||
                crossedByDualTree[static_cast<std::size_t>(h.edge().index())])
                continue;
            depth[static_cast<std::size_t>(w.index())] = depth[static_cast<std::size_t>(v.index())] + 1;
            parent[static_cast<std::size_t>(w.index())] = h;
            vertices.push(w);
        }
    }
    auto inTree = [&](Edge e) {
        const HalfEdge h = e.halfedge();
        return parent[static_cast<std::size_t>(h.tipVertex().index())] == h ||
               parent[static_cast<std::size_t>(h.vertex().index())] == h.flip();
    };
    std::vector<PrimalLoop> loops;
    for (Edge e : m.edges()) {
        if (crossedByDualTree[static_cast<std::size_t>(e.index())] || inTree(e)) continue;
        // e from a to b, then back from b to a through the tree.
        const HalfEdge h = e.halfedge();
        Vertex b = h.tipVertex(), a = h.vertex();
        PrimalLoop loop{h};
        std::vector<HalfEdge> down;
        while (b != a) {
            if (depth[static_cast<std::size_t>(b.index())] >= depth[static_cast<std::size_t>(a.index())]) {
                const HalfEdge up = parent[static_cast<std::size_t>(b.index())].flip();
                loop.push_back(up);
                b = up.tipVertex();
            } else {
                const HalfEdge step = parent[static_cast<std::size_t>(a.index())];
                down.push_back(step);
                a = step.vertex();
            }
        }
        loop.insert(loop.end(), down.rbegin(), down.rend());
        loops.push_back(loop);
    }
    return loops;
}

// A dual loop read as a primal 1-chain: +1 per crossing along a dual edge, -1 against.
inline DenseVector<double> dualLoopChain(const Mesh& m, const DualLoop& loop)
{
    DenseVector<double> chain = DenseVector<double>::Zero(m.nEdges());
    for (HalfEdge h : loop) chain[h.edge().index()] += orientationSign(h);
    return chain;
}

// The integral of a primal 1-form (or 1-chain) along a primal loop.
inline double integratePrimal(const PrimalLoop& loop, const DenseVector<double>& omega)
{
    double sum = 0.0;
    for (HalfEdge h : loop) sum += orientationSign(h) * omega[h.edge().index()];
    return sum;
}

// Entry (i, j): the algebraic intersection number of primal loop i with dual loop j.
inline DenseMatrix<double> intersectionMatrix(const Mesh& m, const std::vector<PrimalLoop>& primal,
                                              const std::vector<DualLoop>& dual)
{
    DenseMatrix<double> M(static_cast<Eigen::Index>(primal.size()), static_cast<Eigen::Index>(dual.size()));
    for (std::size_t j = 0; j < dual.size(); ++j) {
        const DenseVector<double> chain = dualLoopChain(m, dual[j]);
        for (std::size_t i = 0; i < primal.size(); ++i)
            M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = integratePrimal(primal[i], chain);
    }
    return M;
}

}  // namespace dec::grader
