#include <dec/TreeCotree.h>

#include <queue>
#include <vector>

namespace dec {

void TreeCotree::buildPrimalSpanningTree()
{
    primalParent.fill(HalfEdge());
    if (mesh.nVertices() == 0) return;
    std::vector<char> reached(static_cast<std::size_t>(mesh.nVertices()), 0);
    std::queue<Vertex> bag;
    reached[0] = 1;
    bag.push(mesh.vertex(0));
    while (!bag.empty()) {
        const Vertex v = bag.front();
        bag.pop();
        for (HalfEdge h : v.outgoing()) {
            const Vertex w = h.tipVertex();
            if (reached[static_cast<std::size_t>(w.index())]) continue;
            reached[static_cast<std::size_t>(w.index())] = 1;
            primalParent[w] = h;
            bag.push(w);
        }
    }
}

void TreeCotree::buildDualSpanningCoTree()
{
    dualParent.fill(HalfEdge());
    if (mesh.nFaces() == 0) return;
    std::vector<char> reached(static_cast<std::size_t>(mesh.nFaces()), 0);
    std::queue<Face> bag;
    reached[0] = 1;
    bag.push(mesh.face(0));
    while (!bag.empty()) {
        const Face f = bag.front();
        bag.pop();
        for (HalfEdge h : f.halfedges()) {
            const HalfEdge into = h.flip();
            const Face g = into.face();
            if (g.isBoundary() || reached[static_cast<std::size_t>(g.index())] || inPrimalTree(h.edge())) continue;
            reached[static_cast<std::size_t>(g.index())] = 1;
            dualParent[g] = into;
            bag.push(g);
        }
    }
}

void TreeCotree::buildCycles()
{
    generators.clear();
    // Depth of every face in the cotree, to meet the two climbs at their first common face.
    std::vector<int> depth(static_cast<std::size_t>(mesh.nFaces()), -1);
    auto depthOf = [&](Face f) {
        std::vector<Face> path;
        while (depth[static_cast<std::size_t>(f.index())] < 0 && dualParent[f].isValid()) {
            path.push_back(f);
            f = dualParent[f].flip().face();
        }
        int d = dualParent[f].isValid() ? depth[static_cast<std::size_t>(f.index())] : 0;
        depth[static_cast<std::size_t>(f.index())] = d;
        for (auto it = path.rbegin(); it != path.rend(); ++it) depth[static_cast<std::size_t>(it->index())] = ++d;
        return depth[static_cast<std::size_t>(path.empty() ? f.index() : path.front().index())];
    };
    for (Edge e : mesh.edges()) {
        if (inPrimalTree(e) || inDualTree(e)) continue;
        const HalfEdge cross = e.halfedge();
        Face up = cross.face(), down = cross.flip().face();
        DualLoop climb{cross};          // from `down` into `up`, then up the tree
        std::vector<HalfEdge> descent;  // steps into `down` from above, collected bottom-up
        int du = depthOf(up), dd = depthOf(down);
        while (up != down) {
            if (du >= dd) {
                climb.push_back(dualParent[up].flip());
                up = dualParent[up].flip().face();
                --du;
            } else {
                descent.push_back(dualParent[down]);
                down = dualParent[down].flip().face();
                --dd;
            }
        }
        climb.insert(climb.end(), descent.rbegin(), descent.rend());
        generators.push_back(std::move(climb));
    }
}

}  // namespace dec
