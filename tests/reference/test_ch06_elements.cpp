// Chapter 6, Codings 1-3: vertex indices, cotangents, face and dual areas.

#include "TestSupport.h"
#include "test_ch06_support.h"

#include <dec/MeshGenerators.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace dec;

namespace {

// The halfedge from vertex `from` to vertex `to` inside a real face.
HalfEdge interiorHalfedge(const Mesh& m, int from, int to)
{
    for (HalfEdge h : m.halfedges())
        if (h.vertex().index() == from && h.tipVertex().index() == to && !h.onBoundary()) return h;
    FAIL("no halfedge " << from << " -> " << to);
    return {};
}

}  // namespace

TEST_CASE("Coding 1: indexVertices numbers the vertices 0..|V|-1, each once", "[ch06][coding1]")
{
    for (Mesh m : {generate::icosphere(4), generate::disk(3), generate::torus(2.0, 0.5, 9, 7)}) {
        m.indexVertices();
        REQUIRE(static_cast<int>(m.vertexIndex.size()) == m.nVertices());
        std::vector<int> seen(m.vertexIndex.raw());
        std::sort(seen.begin(), seen.end());
        for (int i = 0; i < m.nVertices(); ++i) REQUIRE(seen[static_cast<std::size_t>(i)] == i);
    }
}

TEST_CASE("Coding 2: cotan of known angles, in any plane and at any edge lengths", "[ch06][coding2]")
{
    // The angle θ sits at vertex 0; the halfedge 1 -> 2 is across from it. The triangle is
    // rotated out of the xy plane so that a planar shortcut would fail.
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()).toRotationMatrix();
    for (double degrees : {15.0, 30.0, 45.0, 60.0, 89.0, 90.0, 91.0, 120.0, 150.0, 175.0}) {
        const double theta = degrees * PI / 180.0;
        const Vector3 corner(0.3, -0.2, 0.5);
        const Vector3 a = corner + rotation * Vector3(1.7, 0, 0);
        const Vector3 b = corner + rotation * (0.6 * Vector3(std::cos(theta), std::sin(theta), 0));
        const Mesh m({corner, a, b}, {{0, 1, 2}});
        INFO("angle " << degrees << " degrees");
        CHECK(interiorHalfedge(m, 1, 2).cotan() == Approx(std::cos(theta) / std::sin(theta)).margin(1e-12));
        // The other two corners, measured independently.
        CHECK(interiorHalfedge(m, 2, 0).cotan() == Approx(1.0 / std::tan(test::cornerAngle(a, b, corner))).margin(1e-12));
        CHECK(interiorHalfedge(m, 0, 1).cotan() == Approx(1.0 / std::tan(test::cornerAngle(b, corner, a))).margin(1e-12));
    }
}

TEST_CASE("Coding 2: boundary halfedges have cotan 0, interior ones match the angle", "[ch06][coding2]")
{
    const Mesh d = generate::disk(3);
    int boundary = 0;
    for (HalfEdge h : d.halfedges()) {
        if (h.onBoundary()) {
            CHECK(h.cotan() == 0.0);
            ++boundary;
            continue;
        }
        const Vector3 corner = h.next().tipVertex().position();
        CHECK(h.cotan() == Approx(1.0 / std::tan(test::cornerAngle(corner, h.vertex().position(), h.tipVertex().position())))
                               .margin(1e-12));
    }
    CHECK(boundary == 18);  // 6 · rings boundary edges
    // Octahedron: every angle is 60°.
    const Mesh octahedron = test::octahedron();
    for (HalfEdge h : octahedron.halfedges()) CHECK(h.cotan() == Approx(1.0 / std::sqrt(3.0)));
}

TEST_CASE("Coding 3: face areas of known triangles, and boundary faces have area 0", "[ch06][coding3]")
{
    CHECK(test::singleTriangle().face(0).area() == Approx(0.5));
    // A 3-4-5 right triangle tilted in space: area 6.
    const Eigen::Matrix3d r = Eigen::AngleAxisd(1.1, Vector3(0.2, -1, 0.4).normalized()).toRotationMatrix();
    const Mesh tilted({r * Vector3(0, 0, 0), r * Vector3(3, 0, 0), r * Vector3(0, 4, 0)}, {{0, 1, 2}});
    CHECK(tilted.face(0).area() == Approx(6.0));
    const Mesh octahedron = test::octahedron();
    for (Face f : octahedron.faces()) CHECK(f.area() == Approx(std::sqrt(3.0) / 2.0));
    const Mesh d = generate::disk(2);
    for (Face b : d.boundaries()) CHECK(b.area() == 0.0);
}

TEST_CASE("Coding 3: icosphere face areas converge to 4π at second order", "[ch06][coding3]")
{
    std::vector<double> error, edge;
    for (int n : {2, 4, 8, 16, 32}) {
        const Mesh m = generate::icosphere(n);
        double sum = 0.0;
        for (Face f : m.faces()) sum += f.area();
        CHECK(sum == Approx(m.totalArea()).epsilon(1e-12));
        CHECK(sum < 4.0 * PI);  // an inscribed polytope has less area than its sphere
        error.push_back(4.0 * PI - sum);
        edge.push_back(m.meanEdgeLength());
    }
    for (std::size_t k = 0; k + 1 < error.size(); ++k) {
        const double order = std::log(error[k] / error[k + 1]) / std::log(edge[k] / edge[k + 1]);
        INFO("frequencies " << (2 << k) << " -> " << (4 << k) << ": area error " << error[k] << " -> " << error[k + 1]);
        CHECK(order == Approx(2.0).margin(0.1));
    }
}

TEST_CASE("Coding 3: dual areas are a third of the incident faces and sum to the total area", "[ch06][coding3]")
{
    const Mesh triangle = test::singleTriangle(), octahedron = test::octahedron();
    for (Vertex v : triangle.vertices()) CHECK(v.dualArea() == Approx(1.0 / 6.0));
    for (Vertex v : octahedron.vertices()) CHECK(v.dualArea() == Approx(4.0 * (std::sqrt(3.0) / 2.0) / 3.0));
    for (const Mesh& m : {generate::icosphere(5), generate::disk(4), generate::hemisphere(5), generate::torus(2.0, 0.7, 10, 6),
                          generate::noisySphere(6, 0.1, 3)}) {
        const DenseVector<double> expected = test::barycentricAreas(m);
        double sum = 0.0;
        for (Vertex v : m.vertices()) {
            CHECK(v.dualArea() == Approx(expected[v.index()]).epsilon(1e-12));
            sum += v.dualArea();
        }
        CHECK(sum == Approx(m.totalArea()).epsilon(1e-12));
    }
}
