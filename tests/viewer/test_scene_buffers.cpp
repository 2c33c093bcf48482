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

TEST_CASE("surface corners carry positions, normals and the coloring's values", "[viewer][buffers]")
{
    const Mesh triangle = test::singleTriangle();
    SurfaceColoring coloring;
    coloring.source = SurfaceColoring::Source::FaceScalar;
    coloring.values = {2.5};
    const std::vector<float> corners = surfaceCorners(triangle, shadingNormals(triangle), coloring);
    REQUIRE(corners.size() == 3 * kSurfaceCornerFloats);
    int k = 0;
    for (Vertex v : triangle.face(0).vertices()) {
        const float* c = &corners[static_cast<std::size_t>(k++ * kSurfaceCornerFloats)];
        CHECK(c[0] == float(triangle.position[v].x()));
        CHECK(c[1] == float(triangle.position[v].y()));
        CHECK(c[5] == Approx(1.0f));  // normal (0, 0, 1)
        CHECK(c[6] == 2.5f);
    }
    // Missing values are NaN, which the shader paints magenta.
    coloring.source = SurfaceColoring::Source::VertexScalar;
    coloring.values = {1.0};
    const std::vector<float> partial = surfaceCorners(triangle, {}, coloring);
    int nan = 0;
    for (int i = 0; i < 3; ++i) nan += std::isnan(partial[static_cast<std::size_t>(i * kSurfaceCornerFloats + 6)]);
    CHECK(nan == 2);

    std::vector<Vector2> plane = {Vector2(5, 6), Vector2(7, 8), Vector2(9, 10)};
    const std::vector<float> flat = planeCorners(triangle, plane, coloring);
    k = 0;
    for (Vertex v : triangle.face(0).vertices()) {
        CHECK(flat[static_cast<std::size_t>(k * kSurfaceCornerFloats)] == float(plane[v.index()].x()));
        CHECK(flat[static_cast<std::size_t>(k++ * kSurfaceCornerFloats + 2)] == 0.0f);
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
