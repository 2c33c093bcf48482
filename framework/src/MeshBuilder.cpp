#include <dec/MeshBuilder.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <sstream>

namespace dec {
namespace {

[[noreturn]] void fail(MeshProblemKind kind, int face, int vertex, const std::string& message)
{
    throw MeshError(MeshProblem{kind, face, vertex, message}, message);
}

std::string faceName(int f) { return "face " + std::to_string(f); }

int cornerTail(const std::vector<std::array<int, 3>>& tris, int c) { return tris[static_cast<std::size_t>(c / 3)][c % 3]; }
int cornerTip(const std::vector<std::array<int, 3>>& tris, int c) { return tris[static_cast<std::size_t>(c / 3)][(c % 3 + 1) % 3]; }
int cornerOpposite(const std::vector<std::array<int, 3>>& tris, int c) { return tris[static_cast<std::size_t>(c / 3)][(c % 3 + 2) % 3]; }

// Calls visit(corners, n) once per undirected edge with the n corners lying on it, sorted by
// corner id; corner c = 3f + k runs from triangle f's vertex k to vertex k+1. Edges come in the
// order of (lower endpoint, upper endpoint), which numbers them deterministically. `scratch`
// holds the corners sorted that way afterwards (3 per triangle); callers may reuse its memory.
//
// A counting sort on the lower endpoint puts the corners into one bucket per vertex, each in
// increasing corner id; sorting a bucket by (upper endpoint, corner id), packed into one integer,
// then makes every edge's corners adjacent. Buckets hold about six corners; std::sort takes over
// at the hub of a large fan and keeps it O(n log n).
template <class Visit>
void forEachEdge(const std::vector<std::array<int, 3>>& tris, int nVertices, std::vector<int>& scratch, Visit visit)
{
    const int nCorners = static_cast<int>(tris.size()) * 3;
    std::vector<int> bucketEnd(static_cast<std::size_t>(nVertices), 0);
    for (const auto& t : tris)
        for (int k = 0; k < 3; ++k) ++bucketEnd[static_cast<std::size_t>(std::min(t[k], t[(k + 1) % 3]))];
    int sum = 0;
    for (int& end : bucketEnd) {
        sum += end;
        end = sum - end;  // for now the bucket's first free slot; its end once filled
    }
    scratch.resize(static_cast<std::size_t>(nCorners));
    for (int c = 0; c < nCorners; ++c) {
        const auto& t = tris[static_cast<std::size_t>(c / 3)];
        scratch[static_cast<std::size_t>(bucketEnd[static_cast<std::size_t>(std::min(t[c % 3], t[(c % 3 + 1) % 3]))]++)] = c;
    }

    std::vector<std::uint64_t> keys, sorted;
    int begin = 0;
    for (int v = 0; v < nVertices; ++v) {
        const int end = bucketEnd[static_cast<std::size_t>(v)];
        const std::size_t m = static_cast<std::size_t>(end - begin);
        keys.resize(m);
        sorted.resize(m);
        int* bucket = scratch.data() + begin;
        for (std::size_t i = 0; i < m; ++i) {
            const int c = bucket[i];
            const auto& t = tris[static_cast<std::size_t>(c / 3)];
            const int upper = std::max(t[c % 3], t[(c % 3 + 1) % 3]);
            keys[i] = static_cast<std::uint64_t>(upper) << 32 | static_cast<std::uint32_t>(c);
        }
        if (m > 16) {
            sorted = keys;
            std::sort(sorted.begin(), sorted.end());
        } else {
            // The keys are distinct, so each one's place is the number of smaller keys: no
            // branches to mispredict, unlike an insertion sort.
            for (std::size_t i = 0; i < m; ++i) {
                std::size_t rank = 0;
                for (std::size_t j = 0; j < m; ++j) rank += keys[j] < keys[i];
                sorted[rank] = keys[i];
            }
        }
        for (std::size_t i = 0; i < m; ++i) bucket[i] = static_cast<int>(sorted[i] & 0xffffffffu);
        for (std::size_t i = 0; i < m;) {
            std::size_t j = i + 1;
            while (j < m && sorted[j] >> 32 == sorted[i] >> 32) ++j;
            visit(bucket + i, static_cast<int>(j - i));
            i = j;
        }
        begin = end;
    }
}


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
[[noreturn]] void reportOrientation(const std::vector<std::array<int, 3>>& tris, int nVertices, int conflictFaceA,
                                    int conflictFaceB, int edgeU, int edgeV)
{
    const int nFaces = static_cast<int>(tris.size());
    // neighbour[c]: the face across corner c's edge and whether it runs the same way (needs a flip).
    std::vector<int> neighbour(static_cast<std::size_t>(nFaces) * 3, -1);
    std::vector<char> sameDirection(static_cast<std::size_t>(nFaces) * 3, 0);
    std::vector<int> scratch;
    forEachEdge(tris, nVertices, scratch, [&](const int* c, int n) {
        if (n != 2) return;
        const int a = c[0], b = c[1];
        const char same = cornerTail(tris, a) == cornerTail(tris, b);
        neighbour[static_cast<std::size_t>(a)] = b / 3;
        neighbour[static_cast<std::size_t>(b)] = a / 3;
        sameDirection[static_cast<std::size_t>(a)] = sameDirection[static_cast<std::size_t>(b)] = same;
    });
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

// Checks every edge for duplicate faces, more than two faces and disagreeing orientation, one edge
// at a time (see forEachEdge), and reports the first problem at the end. Of each kind, the problem
// reported is the one a reader of the input meets first: the one whose completing face (the
// later face of the pair, the third face on the edge) comes earliest.
class EdgeChecker {
public:
    explicit EdgeChecker(const std::vector<std::array<int, 3>>& tris) : tris_(tris) {}

    // The corners on one edge, sorted by corner id (hence by face).
    void check(const int* c, int n)
    {
        if (n == 1) return;
        if (n == 2) {
            // Two faces on an edge with the same third vertex are the same triangle.
            if (cornerOpposite(tris_, c[0]) == cornerOpposite(tris_, c[1])) duplicate(c[0], c[1]);
            if (cornerTail(tris_, c[0]) == cornerTail(tris_, c[1]) && (orientationB_ < 0 || c[1] / 3 < orientationB_)) {
                orientationA_ = c[0] / 3;
                orientationB_ = c[1] / 3;
                orientU_ = cornerTail(tris_, c[0]);
                orientV_ = cornerTip(tris_, c[0]);
            }
            return;
        }
        // Sorting by the third vertex finds duplicates in O(n log n) even when an edge carries
        // very many faces.
        byOpposite_.assign(c, c + n);
        std::sort(byOpposite_.begin(), byOpposite_.end(), [&](int x, int y) {
            const int ox = cornerOpposite(tris_, x), oy = cornerOpposite(tris_, y);
            return ox != oy ? ox < oy : x < y;
        });
        for (int i = 0; i + 1 < n; ++i) {
            const int x = byOpposite_[static_cast<std::size_t>(i)], y = byOpposite_[static_cast<std::size_t>(i) + 1];
            if (cornerOpposite(tris_, x) == cornerOpposite(tris_, y)) duplicate(x, y);
        }
        if (nonManifoldFace_ < 0 || c[2] / 3 < nonManifoldFace_) {
            nonManifoldFace_ = c[2] / 3;
            nonManifoldCorners_.assign(c, c + n);
        }
    }

    // Throws the first problem found, if any (duplicates, then non-manifold edges, then orientation).
    void report(int nVertices) const
    {
        if (duplicateB_ >= 0) {
            fail(MeshProblemKind::DuplicateFace, duplicateB_, -1,
                 faceName(duplicateB_) + " has the same three vertices as " + faceName(duplicateA_) + " (duplicate face)");
        }
        if (nonManifoldFace_ >= 0) {
            const std::vector<int>& c = nonManifoldCorners_;
            const int n = static_cast<int>(c.size());
            const int shown = std::min(n, 4);
            std::ostringstream msg;
            msg << "non-manifold edge between vertex " << cornerTail(tris_, c[0]) << " and vertex " << cornerTip(tris_, c[0])
                << " is shared by " << n << " faces (at most two are allowed):";
            for (int i = 0; i < shown; ++i) msg << (i ? ", " : " ") << faceName(c[static_cast<std::size_t>(i)] / 3);
            if (n > shown) msg << " and " << n - shown << " more";
            fail(MeshProblemKind::NonManifoldEdge, nonManifoldFace_, -1, msg.str());
        }
        if (orientationA_ >= 0) reportOrientation(tris_, nVertices, orientationA_, orientationB_, orientU_, orientV_);
    }

private:
    void duplicate(int x, int y)
    {
        if (duplicateB_ >= 0 && y / 3 >= duplicateB_) return;
        duplicateA_ = x / 3;
        duplicateB_ = y / 3;
    }

    const std::vector<std::array<int, 3>>& tris_;
    int duplicateA_ = -1, duplicateB_ = -1;
    int nonManifoldFace_ = -1;
    std::vector<int> nonManifoldCorners_;
    int orientationA_ = -1, orientationB_ = -1, orientU_ = -1, orientV_ = -1;
    std::vector<int> byOpposite_;
};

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

    // One pass over the edges checks them and numbers their halfedges: halfedge 2e is the first
    // corner on edge e, 2e+1 the second, or a boundary halfedge (stored as −1 − its tail vertex)
    // when the edge has one face only.
    EdgeChecker checker(tris);
    std::vector<int> halfedgeCorner;
    halfedgeCorner.reserve(static_cast<std::size_t>(nFaces) * 3 + 64);
    std::vector<int> cornerHalfedge;  // the corners sorted by edge first, then (same memory) what its name says
    forEachEdge(tris, nInput, cornerHalfedge, [&](const int* c, int n) {
        checker.check(c, n);
        halfedgeCorner.push_back(c[0]);
        halfedgeCorner.push_back(n >= 2 ? c[1] : -1 - cornerTip(tris, c[0]));
    });
    checker.report(nInput);

    const int nHalfedges = static_cast<int>(halfedgeCorner.size());
    Mesh mesh;  // moved into `out` only when everything succeeded, so a failure leaves `out` as it was
    mesh.nRealFaces_ = nFaces;
    mesh.halfedgeVertex_.assign(static_cast<std::size_t>(nHalfedges), -1);
    mesh.halfedgeFace_.assign(static_cast<std::size_t>(nHalfedges), -1);
    mesh.vertexHalfedge_.assign(static_cast<std::size_t>(nInput), -1);
    mesh.faceHalfedge_.assign(static_cast<std::size_t>(nFaces), -1);
    std::vector<int> boundaryHalfedges;
    for (int h = 0; h < nHalfedges; ++h) {
        const int c = halfedgeCorner[static_cast<std::size_t>(h)];
        if (c >= 0) {
            cornerHalfedge[static_cast<std::size_t>(c)] = h;
        } else {
            mesh.halfedgeVertex_[static_cast<std::size_t>(h)] = -1 - c;
            boundaryHalfedges.push_back(h);
        }
    }
    mesh.halfedgeNext_ = std::move(halfedgeCorner);  // overwritten below: real ones now, boundary ones later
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
    for (int b : boundaryHalfedges) mesh.halfedgeNext_[static_cast<std::size_t>(b)] = -1;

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
    std::vector<int> outgoingCount = std::move(cornerHalfedge);  // done with; its memory is warm
    outgoingCount.assign(static_cast<std::size_t>(nInput), 0);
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
    mesh.position.raw() = std::move(positions);  // the mesh is new: no position array to replace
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
