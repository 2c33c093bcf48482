#include <dec/MeshBuilder.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <sstream>

namespace dec {
namespace {

[[noreturn]] void fail(MeshProblemKind kind, int face, int vertex, const std::string& message)
{
    throw MeshError(MeshProblem{kind, face, vertex, message}, message);
}

std::string faceName(int f) { return "face " + std::to_string(f); }

// The corners of all triangles, grouped by the undirected edge they start:
// corner c = 3f + k runs from triangle f's vertex k to vertex k+1.
struct EdgeGroups {
    std::vector<int> corners;  // corner ids, grouped by edge
    std::vector<int> start;    // group g is corners[start[g] .. start[g+1])
};

EdgeGroups groupCornersByEdge(const std::vector<std::array<int, 3>>& tris, int nVertices)
{
    const int nCorners = static_cast<int>(tris.size()) * 3;
    auto lowEnd = [&](int c) {
        const auto& t = tris[static_cast<std::size_t>(c / 3)];
        return std::min(t[c % 3], t[(c % 3 + 1) % 3]);
    };
    auto highEnd = [&](int c) {
        const auto& t = tris[static_cast<std::size_t>(c / 3)];
        return std::max(t[c % 3], t[(c % 3 + 1) % 3]);
    };

    // Counting sort of the corners by their lower endpoint.
    std::vector<int> offset(static_cast<std::size_t>(nVertices) + 1, 0);
    for (int c = 0; c < nCorners; ++c) ++offset[static_cast<std::size_t>(lowEnd(c)) + 1];
    for (int v = 0; v < nVertices; ++v) offset[v + 1] += offset[v];
    EdgeGroups groups;
    groups.corners.resize(static_cast<std::size_t>(nCorners));
    {
        std::vector<int> fill(offset.begin(), offset.end() - 1);
        for (int c = 0; c < nCorners; ++c) groups.corners[static_cast<std::size_t>(fill[lowEnd(c)]++)] = c;
    }

    // Within one bucket (the corners whose lower endpoint is v) sort by the upper endpoint, ties by
    // corner id so that edge numbering is deterministic, and split into runs. std::sort keeps this
    // O(n log n) even for a vertex shared by a huge fan of triangles.
    groups.start.reserve(static_cast<std::size_t>(nCorners) / 2 + 2);
    for (int v = 0; v < nVertices; ++v) {
        int* first = groups.corners.data() + offset[v];
        int* last = groups.corners.data() + offset[v + 1];
        std::sort(first, last, [&](int a, int b) {
            const int ha = highEnd(a), hb = highEnd(b);
            return ha != hb ? ha < hb : a < b;
        });
        for (int* i = first; i < last;) {
            int* j = i + 1;
            while (j < last && highEnd(*j) == highEnd(*i)) ++j;
            groups.start.push_back(static_cast<int>(i - groups.corners.data()));
            i = j;
        }
    }
    groups.start.push_back(nCorners);
    return groups;
}

int cornerTail(const std::vector<std::array<int, 3>>& tris, int c) { return tris[static_cast<std::size_t>(c / 3)][c % 3]; }
int cornerTip(const std::vector<std::array<int, 3>>& tris, int c) { return tris[static_cast<std::size_t>(c / 3)][(c % 3 + 1) % 3]; }
int cornerOpposite(const std::vector<std::array<int, 3>>& tris, int c) { return tris[static_cast<std::size_t>(c / 3)][(c % 3 + 2) % 3]; }

void checkIndices(const std::vector<std::array<int, 3>>& tris, int nVertices)
{
    for (std::size_t f = 0; f < tris.size(); ++f) {
        const auto& t = tris[f];
        for (int k = 0; k < 3; ++k) {
            if (t[k] < 0 || t[k] >= nVertices) {
                fail(MeshProblemKind::IndexOutOfRange, static_cast<int>(f), t[k],
                     faceName(static_cast<int>(f)) + " refers to vertex " + std::to_string(t[k]) +
                         ", but there are only " + std::to_string(nVertices) + " vertices");
            }
        }
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
            fail(MeshProblemKind::RepeatedIndex, static_cast<int>(f), -1,
                 faceName(static_cast<int>(f)) + " uses vertex " + std::to_string(t[0] == t[1] || t[0] == t[2] ? t[0] : t[1]) + " twice");
        }
    }
}

// Decides, when some neighbouring triangles disagree in orientation, whether flipping some of
// them would fix it (an inconsistently oriented mesh) or not (a non-orientable surface).
[[noreturn]] void reportOrientation(const std::vector<std::array<int, 3>>& tris, const EdgeGroups& groups,
                                    int conflictFaceA, int conflictFaceB, int edgeU, int edgeV)
{
    const int nFaces = static_cast<int>(tris.size());
    // neighbour[c]: the face across corner c's edge and whether it runs the same way (needs a flip).
    std::vector<int> neighbour(static_cast<std::size_t>(nFaces) * 3, -1);
    std::vector<char> sameDirection(static_cast<std::size_t>(nFaces) * 3, 0);
    for (std::size_t g = 0; g + 1 < groups.start.size(); ++g) {
        if (groups.start[g + 1] - groups.start[g] != 2) continue;
        const int a = groups.corners[static_cast<std::size_t>(groups.start[g])];
        const int b = groups.corners[static_cast<std::size_t>(groups.start[g]) + 1];
        const char same = cornerTail(tris, a) == cornerTail(tris, b);
        neighbour[static_cast<std::size_t>(a)] = b / 3;
        neighbour[static_cast<std::size_t>(b)] = a / 3;
        sameDirection[static_cast<std::size_t>(a)] = sameDirection[static_cast<std::size_t>(b)] = same;
    }
    std::vector<signed char> flipped(static_cast<std::size_t>(nFaces), -1);
    long toFlip = 0;
    for (int root = 0; root < nFaces; ++root) {
        if (flipped[static_cast<std::size_t>(root)] >= 0) continue;
        long count[2] = {0, 0};
        std::queue<int> queue;
        flipped[static_cast<std::size_t>(root)] = 0;
        queue.push(root);
        while (!queue.empty()) {
            const int f = queue.front();
            queue.pop();
            ++count[flipped[static_cast<std::size_t>(f)]];
            for (int k = 0; k < 3; ++k) {
                const std::size_t c = static_cast<std::size_t>(3 * f + k);
                const int g = neighbour[c];
                if (g < 0) continue;
                const signed char want = static_cast<signed char>(flipped[static_cast<std::size_t>(f)] ^ sameDirection[c]);
                if (flipped[static_cast<std::size_t>(g)] < 0) {
                    flipped[static_cast<std::size_t>(g)] = want;
                    queue.push(g);
                } else if (flipped[static_cast<std::size_t>(g)] != want) {
                    fail(MeshProblemKind::NonOrientable, g, -1,
                         "the surface is non-orientable (like a Moebius band): no consistent orientation exists "
                         "around " + faceName(g));
                }
            }
        }
        toFlip += std::min(count[0], count[1]);
    }
    std::ostringstream msg;
    msg << "inconsistent orientation: " << faceName(conflictFaceB) << " runs from vertex " << edgeU << " to vertex " << edgeV
        << " in the same direction as " << faceName(conflictFaceA) << "; reversing the vertex order of " << toFlip
        << " face(s) would make the mesh consistently oriented";
    fail(MeshProblemKind::InconsistentOrientation, conflictFaceB, -1, msg.str());
}

// Checks every edge for duplicate faces, more than two faces and disagreeing orientation. Of each
// kind, the problem reported is the one a reader of the input meets first: the one whose
// completing face (the later face of the pair, the third face on the edge) comes earliest.
void checkEdgeGroups(const std::vector<std::array<int, 3>>& tris, const EdgeGroups& groups)
{
    int duplicateA = -1, duplicateB = -1;
    int nonManifoldGroup = -1, nonManifoldFace = -1;
    int orientationA = -1, orientationB = -1, orientU = -1, orientV = -1;
    std::vector<int> byOpposite;
    for (std::size_t g = 0; g + 1 < groups.start.size(); ++g) {
        const int first = groups.start[g], last = groups.start[g + 1];
        const int n = last - first;
        if (n == 1) continue;
        const int* c = groups.corners.data() + first;  // sorted by corner id, hence by face
        // Two faces on this edge with the same third vertex are the same triangle. Sorting by
        // that vertex finds them in O(n log n) even when an edge carries very many faces.
        byOpposite.assign(c, c + n);
        std::sort(byOpposite.begin(), byOpposite.end(), [&](int x, int y) {
            const int ox = cornerOpposite(tris, x), oy = cornerOpposite(tris, y);
            return ox != oy ? ox < oy : x < y;
        });
        for (int i = 0; i + 1 < n; ++i) {
            const int x = byOpposite[static_cast<std::size_t>(i)], y = byOpposite[static_cast<std::size_t>(i) + 1];
            if (cornerOpposite(tris, x) == cornerOpposite(tris, y) && (duplicateB < 0 || y / 3 < duplicateB)) {
                duplicateA = x / 3;
                duplicateB = y / 3;
            }
        }
        if (n > 2 && (nonManifoldFace < 0 || c[2] / 3 < nonManifoldFace)) {
            nonManifoldGroup = static_cast<int>(g);
            nonManifoldFace = c[2] / 3;
        }
        if (n == 2 && cornerTail(tris, c[0]) == cornerTail(tris, c[1]) && (orientationB < 0 || c[1] / 3 < orientationB)) {
            orientationA = c[0] / 3;
            orientationB = c[1] / 3;
            orientU = cornerTail(tris, c[0]);
            orientV = cornerTip(tris, c[0]);
        }
    }
    if (duplicateB >= 0) {
        fail(MeshProblemKind::DuplicateFace, duplicateB, -1,
             faceName(duplicateB) + " has the same three vertices as " + faceName(duplicateA) + " (duplicate face)");
    }
    if (nonManifoldFace >= 0) {
        const int first = groups.start[static_cast<std::size_t>(nonManifoldGroup)];
        const int n = groups.start[static_cast<std::size_t>(nonManifoldGroup) + 1] - first;
        const int* c = groups.corners.data() + first;
        const int shown = std::min(n, 4);
        std::ostringstream msg;
        msg << "non-manifold edge between vertex " << cornerTail(tris, c[0]) << " and vertex " << cornerTip(tris, c[0])
            << " is shared by " << n << " faces (at most two are allowed):";
        for (int i = 0; i < shown; ++i) msg << (i ? ", " : " ") << faceName(c[i] / 3);
        if (n > shown) msg << " and " << n - shown << " more";
        fail(MeshProblemKind::NonManifoldEdge, nonManifoldFace, -1, msg.str());
    }
    if (orientationA >= 0) reportOrientation(tris, groups, orientationA, orientationB, orientU, orientV);
}

}  // namespace

void MeshBuilder::build(Mesh& out, std::vector<Vector3> positions, const std::vector<std::array<int, 3>>& trianglesIn,
                        std::vector<MeshProblem>* warnings, std::vector<int>* vertexMap)
{
    const int nInput = static_cast<int>(positions.size());
    const int nFaces = static_cast<int>(trianglesIn.size());
    if (nFaces == 0) fail(MeshProblemKind::NoFaces, -1, -1, "the mesh has no faces");
    checkIndices(trianglesIn, nInput);

    // Vertices no face uses are dropped at the end; until then everything runs on input indices,
    // so that error messages name the vertices as the input numbers them.
    std::vector<int> remap(static_cast<std::size_t>(nInput), -1);
    for (const auto& t : trianglesIn)
        for (int k = 0; k < 3; ++k) remap[static_cast<std::size_t>(t[k])] = 0;
    int nVertices = 0, firstUnused = -1, unused = 0;
    for (int v = 0; v < nInput; ++v) {
        // Checked for every vertex, used or not: a NaN in the input is an error either way.
        const Vector3& p = positions[static_cast<std::size_t>(v)];
        if (!p.allFinite()) {
            fail(MeshProblemKind::NonFiniteCoordinate, -1, v,
                 "vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)");
        }
        if (remap[static_cast<std::size_t>(v)] < 0) {
            if (firstUnused < 0) firstUnused = v;
            ++unused;
            continue;
        }
        positions[static_cast<std::size_t>(nVertices)] = p;
        remap[static_cast<std::size_t>(v)] = nVertices++;
    }
    positions.resize(static_cast<std::size_t>(nVertices));
    if (unused > 0 && warnings) {
        warnings->push_back({MeshProblemKind::UnreferencedVertex, -1, firstUnused,
                             std::to_string(unused) + " vertex(es) used by no face were dropped (the first is vertex " +
                                 std::to_string(firstUnused) + ")"});
    }
    const std::vector<std::array<int, 3>>& tris = trianglesIn;

    const EdgeGroups groups = groupCornersByEdge(tris, nInput);
    checkEdgeGroups(tris, groups);

    const int nEdges = static_cast<int>(groups.start.size()) - 1;
    const int nHalfedges = 2 * nEdges;
    Mesh mesh;  // moved into `out` only when everything succeeded, so a failure leaves `out` as it was
    mesh.nRealFaces_ = nFaces;
    mesh.halfedgeNext_.assign(static_cast<std::size_t>(nHalfedges), -1);
    mesh.halfedgeVertex_.assign(static_cast<std::size_t>(nHalfedges), -1);
    mesh.halfedgeFace_.assign(static_cast<std::size_t>(nHalfedges), -1);
    mesh.vertexHalfedge_.assign(static_cast<std::size_t>(nInput), -1);
    mesh.faceHalfedge_.assign(static_cast<std::size_t>(nFaces), -1);

    // Halfedges 2e (and 2e+1 when the edge is interior) are the corners of group e.
    std::vector<int> cornerHalfedge(static_cast<std::size_t>(nFaces) * 3);
    std::vector<int> boundaryHalfedges;
    for (int e = 0; e < nEdges; ++e) {
        const int first = groups.start[static_cast<std::size_t>(e)];
        const int c0 = groups.corners[static_cast<std::size_t>(first)];
        cornerHalfedge[static_cast<std::size_t>(c0)] = 2 * e;
        if (groups.start[static_cast<std::size_t>(e) + 1] - first == 2) {
            cornerHalfedge[static_cast<std::size_t>(groups.corners[static_cast<std::size_t>(first) + 1])] = 2 * e + 1;
        } else {
            mesh.halfedgeVertex_[static_cast<std::size_t>(2 * e + 1)] = cornerTip(tris, c0);
            boundaryHalfedges.push_back(2 * e + 1);
        }
    }
    for (int f = 0; f < nFaces; ++f) {
        for (int k = 0; k < 3; ++k) {
            const std::size_t h = static_cast<std::size_t>(cornerHalfedge[static_cast<std::size_t>(3 * f + k)]);
            mesh.halfedgeNext_[h] = cornerHalfedge[static_cast<std::size_t>(3 * f + (k + 1) % 3)];
            mesh.halfedgeVertex_[h] = tris[static_cast<std::size_t>(f)][k];
            mesh.halfedgeFace_[h] = f;
            mesh.vertexHalfedge_[static_cast<std::size_t>(tris[static_cast<std::size_t>(f)][k])] = static_cast<int>(h);
        }
        mesh.faceHalfedge_[static_cast<std::size_t>(f)] = cornerHalfedge[static_cast<std::size_t>(3 * f)];
    }

    // Boundary halfedges: each boundary vertex must have exactly one leaving it.
    for (int b : boundaryHalfedges) {
        const std::size_t v = static_cast<std::size_t>(mesh.halfedgeVertex_[static_cast<std::size_t>(b)]);
        const int existing = mesh.vertexHalfedge_[v];
        if (existing >= 0 && mesh.halfedgeFace_[static_cast<std::size_t>(existing)] < 0) {
            fail(MeshProblemKind::NonManifoldVertex, -1, static_cast<int>(v),
                 "non-manifold vertex " + std::to_string(v) +
                     ": two separate fans of faces meet only at this vertex (a bow-tie)");
        }
        mesh.vertexHalfedge_[v] = b;  // boundary vertices keep a boundary halfedge
    }
    for (int b : boundaryHalfedges) {
        const int tip = mesh.halfedgeVertex_[static_cast<std::size_t>(b ^ 1)];
        mesh.halfedgeNext_[static_cast<std::size_t>(b)] = mesh.vertexHalfedge_[static_cast<std::size_t>(tip)];
    }
    for (int b : boundaryHalfedges) {
        if (mesh.halfedgeFace_[static_cast<std::size_t>(b)] >= 0) continue;
        const int loop = static_cast<int>(mesh.faceHalfedge_.size());
        mesh.faceHalfedge_.push_back(b);
        for (int h = b; mesh.halfedgeFace_[static_cast<std::size_t>(h)] < 0; h = mesh.halfedgeNext_[static_cast<std::size_t>(h)])
            mesh.halfedgeFace_[static_cast<std::size_t>(h)] = loop;
    }

    // A vertex whose outgoing halfedges do not form a single cycle is a bow-tie of closed fans.
    std::vector<int> outgoingCount(static_cast<std::size_t>(nInput), 0);
    for (int h = 0; h < nHalfedges; ++h) ++outgoingCount[static_cast<std::size_t>(mesh.halfedgeVertex_[static_cast<std::size_t>(h)])];
    for (int v = 0; v < nInput; ++v) {
        const int start = mesh.vertexHalfedge_[static_cast<std::size_t>(v)];
        if (start < 0) continue;
        int n = 0, h = start;
        do {
            ++n;
            h = mesh.halfedgeNext_[static_cast<std::size_t>(h ^ 1)];
        } while (h != start && n <= outgoingCount[static_cast<std::size_t>(v)]);
        if (n != outgoingCount[static_cast<std::size_t>(v)]) {
            fail(MeshProblemKind::NonManifoldVertex, -1, v,
                 "non-manifold vertex " + std::to_string(v) + ": its faces form more than one fan (a bow-tie)");
        }
    }

    // Renumber vertices densely now that no error can name them any more.
    if (unused > 0) {
        for (int& v : mesh.halfedgeVertex_) v = remap[static_cast<std::size_t>(v)];
        for (int v = 0; v < nInput; ++v) {
            const int w = remap[static_cast<std::size_t>(v)];
            if (w >= 0) mesh.vertexHalfedge_[static_cast<std::size_t>(w)] = mesh.vertexHalfedge_[static_cast<std::size_t>(v)];
        }
        mesh.vertexHalfedge_.resize(static_cast<std::size_t>(nVertices));
    }
    mesh.position = VertexData<Vector3>(static_cast<std::size_t>(nVertices), Vector3::Zero());
    mesh.position.raw() = std::move(positions);
    mesh.texcoord = VertexData<Vector2>(static_cast<std::size_t>(nVertices), Vector2::Zero());
    mesh.vertexIndex = VertexData<int>(static_cast<std::size_t>(nVertices), -1);

    if (warnings) {
        int zeroArea = 0, firstZero = -1;
        for (int f = 0; f < nFaces; ++f) {
            const auto& t = tris[static_cast<std::size_t>(f)];
            const auto at = [&](int k) { return mesh.position[static_cast<std::size_t>(remap[static_cast<std::size_t>(t[k])])]; };
            const Vector3& a = at(0);
            const Vector3 u = at(1) - a;
            const Vector3 w = at(2) - a;
            const double scale = std::max({u.squaredNorm(), w.squaredNorm(), (u - w).squaredNorm()});
            if (u.cross(w).norm() <= 1e-14 * scale) {
                if (firstZero < 0) firstZero = f;
                ++zeroArea;
            }
        }
        if (zeroArea > 0) {
            warnings->push_back({MeshProblemKind::ZeroAreaFace, firstZero, -1,
                                 std::to_string(zeroArea) + " face(s) have zero area (the first is face " +
                                     std::to_string(firstZero) + "); cotangents there are undefined"});
        }
    }
    if (vertexMap) *vertexMap = std::move(remap);
    out = std::move(mesh);
}

}  // namespace dec
