#include <dec/LaplacianPattern.h>
#include <dec/Mesh.h>
#include <dec/MeshBuilder.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace dec {

Mesh::Mesh(std::vector<Vector3> positions, const std::vector<std::array<int, 3>>& triangles)
{
    MeshBuilder::build(*this, std::move(positions), triangles);
}

// Union-find over the edges, the smaller root kept, so that each component's root is its first
// vertex; no walk around the vertices is needed.
std::vector<int> Mesh::vertexComponents(int& count) const
{
    const int n = nVertices();
    std::vector<int> parent(static_cast<std::size_t>(n));
    std::iota(parent.begin(), parent.end(), 0);
    const auto up = [&parent](int v) -> int& { return parent[static_cast<std::size_t>(v)]; };
    const auto root = [&up](int v) {
        while (up(v) != v) v = up(v) = up(up(v));  // path halving
        return v;
    };
    for (Edge e : edges()) {
        const int a = root(e.halfedge().vertex().index()), b = root(e.halfedge().flip().vertex().index());
        if (a != b) up(std::max(a, b)) = std::min(a, b);
    }
    std::vector<int> label(static_cast<std::size_t>(n));
    count = 0;
    for (int v = 0; v < n; ++v) {
        const int r = root(v);  // r <= v, so r is already labelled
        label[static_cast<std::size_t>(v)] = r == v ? count++ : label[static_cast<std::size_t>(r)];
    }
    return label;
}

int Mesh::connectedComponents() const
{
    int count = 0;
    vertexComponents(count);
    return count;
}

int Mesh::genus() const
{
    int count = 0;
    const std::vector<int> label = vertexComponents(count);
    // Per component: 2 − 2g − b = V − E + F.
    std::vector<long> chi(static_cast<std::size_t>(count), 0), loops(static_cast<std::size_t>(count), 0);
    for (Vertex v : vertices()) chi[static_cast<std::size_t>(label[static_cast<std::size_t>(v.index())])] += 1;
    for (Edge e : edges()) chi[static_cast<std::size_t>(label[static_cast<std::size_t>(e.halfedge().vertex().index())])] -= 1;
    for (Face f : faces()) chi[static_cast<std::size_t>(label[static_cast<std::size_t>(f.halfedge().vertex().index())])] += 1;
    for (Face b : boundaries()) loops[static_cast<std::size_t>(label[static_cast<std::size_t>(b.halfedge().vertex().index())])] += 1;
    long g = 0;
    for (int c = 0; c < count; ++c) g += (2 - chi[static_cast<std::size_t>(c)] - loops[static_cast<std::size_t>(c)]) / 2;
    return static_cast<int>(g);
}

double Mesh::totalArea() const
{
    double sum = 0.0;
    for (Face f : faces()) {
        const HalfEdge h = f.halfedge();
        sum += 0.5 * h.vector().cross(h.next().vector()).norm();
    }
    return sum;
}

double Mesh::meanEdgeLength() const
{
    double sum = 0.0;
    for (Edge e : edges()) sum += e.length();
    return nEdges() > 0 ? sum / nEdges() : 0.0;
}

Vector3 Mesh::boundingBoxMin() const
{
    Vector3 m = Vector3::Constant(std::numeric_limits<double>::infinity());
    for (const Vector3& p : position) m = m.cwiseMin(p);
    return m;
}

Vector3 Mesh::boundingBoxMax() const
{
    Vector3 m = Vector3::Constant(-std::numeric_limits<double>::infinity());
    for (const Vector3& p : position) m = m.cwiseMax(p);
    return m;
}

std::size_t Mesh::connectivityBytes() const
{
    return sizeof(int) * (halfedgeNext_.capacity() + halfedgeVertex_.capacity() + halfedgeFace_.capacity() +
                          vertexHalfedge_.capacity() + faceHalfedge_.capacity());
}

std::shared_ptr<const LaplacianPattern> Mesh::laplacianPattern() const
{
    // Atomic loads and stores keep concurrent callers safe: at worst two of them build it.
    std::shared_ptr<const LaplacianPattern> cached = std::atomic_load(&laplacianPattern_);
    if (!cached || !cached->matches(vertexIndex)) {
        cached = std::make_shared<const LaplacianPattern>(*this);
        std::atomic_store(&laplacianPattern_, cached);
    }
    return cached;
}

// ---- element geometry that every chapter may use ------------------------------------------

bool Vertex::onBoundary() const { return halfedge().onBoundary(); }

int Vertex::degree() const
{
    int n = 0;
    for (HalfEdge h : outgoing()) {
        (void)h;
        ++n;
    }
    return n;
}

int Face::degree() const
{
    int n = 0;
    for (HalfEdge h : halfedges()) {
        (void)h;
        ++n;
    }
    return n;
}

Vector3 Face::normal() const
{
    const HalfEdge h = halfedge();
    return h.vector().cross(h.next().vector()).normalized();
}

Vector3 Face::centroid() const
{
    Vector3 c = Vector3::Zero();
    int n = 0;
    for (Vertex v : vertices()) {
        c += v.position();
        ++n;
    }
    return c / n;
}

}  // namespace dec
