#include <catch2/catch.hpp>

#include "TestSupport.h"

#include <dec/viewer/MeshBuffers.h>
#include <dec/viewer/Scene.h>

#include <cmath>

using namespace dec;
using namespace dec::viewer;

TEST_CASE("the viewer's own normals of a symmetric solid point straight out", "[viewer][scene]")
{
    const Mesh octahedron = test::octahedron();
    const std::vector<Vector3> normals = shadingNormals(octahedron);
    REQUIRE(normals.size() == 6);
    for (Vertex v : octahedron.vertices()) CHECK((normals[v.index()] - octahedron.position[v]).norm() < 1e-12);
    // Two faces meeting at vertex 0 with different tip angles: the normal is Σ θ_f N_f, normalized.
    const std::vector<Vector3> p = {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(-1, 0.3, 0.8)};
    const Mesh roof(p, {{0, 1, 2}, {0, 2, 3}});
    auto angle = [](const Vector3& a, const Vector3& b) { return std::acos(a.dot(b) / (a.norm() * b.norm())); };
    const Vector3 expected = (angle(p[1], p[2]) * p[1].cross(p[2]).normalized() + angle(p[2], p[3]) * p[2].cross(p[3]).normalized()).normalized();
    CHECK((shadingNormals(roof)[0] - expected).norm() < 1e-12);
}

TEST_CASE("surface geometry shares vertices unless values are per face", "[viewer][buffers]")
{
    const Mesh octahedron = test::octahedron();
    SurfaceColoring coloring;
    coloring.source = SurfaceColoring::Source::VertexScalar;
    coloring.values = {0, 1, 2, 3, 4};  // one value short: the last vertex gets NaN
    const SurfaceGeometry shared = surfaceGeometry(octahedron, shadingNormals(octahedron), coloring);
    REQUIRE(shared.vertexCount() == 6);
    CHECK(shared.triangles.size() == 3 * 8);
    CHECK(shared.edges.size() == 2 * 12);
    for (Vertex v : octahedron.vertices()) {
        const float* p = &shared.vertices[static_cast<std::size_t>(v.index() * kSurfaceVertexFloats)];
        CHECK(p[0] == float(octahedron.position[v].x()));
        CHECK(p[2] == float(octahedron.position[v].z()));
        CHECK(p[5] == Approx(octahedron.position[v].z()));  // the normal of a vertex ±e_i is ±e_i
        if (v.index() < 5) CHECK(p[6] == float(v.index()));
        else CHECK(std::isnan(p[6]));
    }
    // The triangles list each face's vertices in order, the edges each edge's two ends.
    std::size_t k = 0;
    for (Face f : octahedron.faces())
        for (Vertex v : f.vertices()) CHECK(shared.triangles[k++] == static_cast<unsigned>(v.index()));
    for (Edge e : octahedron.edges()) {
        CHECK(shared.edges[2 * static_cast<std::size_t>(e.index())] == static_cast<unsigned>(e.halfedge().vertex().index()));
        CHECK(shared.edges[2 * static_cast<std::size_t>(e.index()) + 1] == static_cast<unsigned>(e.halfedge().tipVertex().index()));
    }

    // Per-face values: three vertices per face, each carrying its face's value.
    coloring.source = SurfaceColoring::Source::FaceScalar;
    coloring.values = {10, 11, 12, 13, 14, 15, 16, 17};
    const SurfaceGeometry split = surfaceGeometry(octahedron, {}, coloring);
    REQUIRE(split.vertexCount() == 3 * 8);
    CHECK(split.edges.size() == 2 * 3 * 8);
    for (int corner = 0; corner < 24; ++corner)
        CHECK(split.vertices[static_cast<std::size_t>(corner * kSurfaceVertexFloats + 6)] == float(10 + corner / 3));
}

TEST_CASE("the flat view puts vertices at their plane positions", "[viewer][buffers]")
{
    const Mesh triangle = test::singleTriangle();
    const std::vector<Vector2> plane = {Vector2(5, 6), Vector2(7, 8), Vector2(9, 10)};
    const SurfaceGeometry flat = planeGeometry(triangle, plane, SurfaceColoring{});
    REQUIRE(flat.vertexCount() == 3);
    for (int v = 0; v < 3; ++v) {
        const float* p = &flat.vertices[static_cast<std::size_t>(v * kSurfaceVertexFloats)];
        CHECK(p[0] == float(plane[static_cast<std::size_t>(v)].x()));
        CHECK(p[1] == float(plane[static_cast<std::size_t>(v)].y()));
        CHECK(p[2] == 0.0f);
        CHECK(p[5] == 1.0f);
        CHECK(std::isnan(p[6]));  // a uniform coloring has no values
    }
}

TEST_CASE("arrows have a shaft and two head strokes in the surface's plane", "[viewer][scene]")
{
    LineSet lines;
    const Vector3 base(1, 2, 3), vector(0, 2, 0), normal(0, 0, 1);
    lines.addArrow(base, vector, normal, colors::normals);
    REQUIRE(lines.points.size() == 6);
    CHECK((lines.points[1] - (base + vector)).norm() < 1e-15);
    for (std::size_t i = 0; i < 6; ++i) CHECK(std::abs((lines.points[i] - base).dot(normal)) < 1e-12);
    // The head strokes go back from the tip on either side of the shaft.
    CHECK((lines.points[3] - lines.points[2]).dot(vector) < 0);
    CHECK((lines.points[3] - base).x() * (lines.points[5] - base).x() < 0);
    lines.addArrow(base, Vector3::Zero(), normal, colors::normals);  // nothing to draw
    CHECK(lines.points.size() == 6);

    const std::vector<float> v = lineVertices(lines);
    REQUIRE(v.size() == 6 * kColoredPointFloats);
    CHECK(v[3] == colors::normals.r);
    CHECK(v[kColoredPointFloats] == float(base.x() + vector.x()));

    LineSet loop;
    loop.addPolyline({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0)}, true, colors::loops);
    CHECK(loop.points.size() == 6);
    CHECK(loop.points.back() == Vector3(0, 0, 0));
}
