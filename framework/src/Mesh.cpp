#include <dec/LaplacianPattern.h>
#include <dec/Mesh.h>
#include <dec/MeshBuilder.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace dec {

Mesh::Mesh(std::vector<Vector3> positions, const std::vector<std::array<int, 3>>& triangles)
{
    MeshBuilder::build(*this, std::move(positions), triangles);
}

namespace {

// Component label of every vertex (labels 0 .. count-1), by flood fill over edges.
std::vector<int> vertexComponents(const Mesh& mesh, int& count)
{
    std::vector<int> label(static_cast<std::size_t>(mesh.nVertices()), -1);
    std::vector<int> stack;
    count = 0;
    for (Vertex root : mesh.vertices()) {
        if (label[static_cast<std::size_t>(root.index())] >= 0) continue;
        label[static_cast<std::size_t>(root.index())] = count;
        stack.push_back(root.index());
        while (!stack.empty()) {
            Vertex v = mesh.vertex(stack.back());
            stack.pop_back();
            for (Vertex w : v.adjacentVertices()) {
                if (label[static_cast<std::size_t>(w.index())] < 0) {
                    label[static_cast<std::size_t>(w.index())] = count;
                    stack.push_back(w.index());
                }
            }
        }
        ++count;
    }
    return label;
}

}  // namespace

int Mesh::connectedComponents() const
{
    int count = 0;
    vertexComponents(*this, count);
    return count;
}

int Mesh::genus() const
{
    int count = 0;
    const std::vector<int> label = vertexComponents(*this, count);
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
