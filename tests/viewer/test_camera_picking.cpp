#include <catch2/catch.hpp>

#include "TestSupport.h"

#include <dec/viewer/Camera.h>
#include <dec/viewer/Picking.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace dec;
using namespace dec::viewer;

namespace {

glm::vec2 project(const Camera& camera, float aspect, const glm::vec3& p)
{
    const glm::vec4 clip = camera.projection(aspect) * camera.view() * glm::vec4(p, 1.0f);
    return glm::vec2(clip) / clip.w;
}

// Points on the sphere of the given centre and radius, in many directions.
std::vector<glm::vec3> spherePoints(const glm::vec3& centre, float radius)
{
    std::vector<glm::vec3> points;
    for (int i = 0; i < 24; ++i)
        for (int j = 1; j < 12; ++j) {
            const float theta = 3.14159265f * j / 12, phi = 2 * 3.14159265f * i / 24;
            points.push_back(centre + radius * glm::vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
        }
    return points;
}

}  // namespace

TEST_CASE("a fitted camera shows the whole sphere and fills most of the view", "[viewer][camera]")
{
    for (float aspect : {0.5f, 1.0f, 1.6f, 3.0f}) {
        Camera camera;
        const glm::vec3 centre(2, -1, 5);
        camera.fit(centre, 3.0f, aspect);
        float widest = 0.0f;
        for (const glm::vec3& p : spherePoints(centre, 3.0f)) {
            const glm::vec2 ndc = project(camera, aspect, p);
            CHECK(std::abs(ndc.x) < 1.0f);
            CHECK(std::abs(ndc.y) < 1.0f);
            widest = std::max({widest, std::abs(ndc.x), std::abs(ndc.y)});
        }
        CHECK(widest > 0.75f);
    }
}

TEST_CASE("orbit keeps the distance, zoom scales it, pan moves across the view", "[viewer][camera]")
{
    Camera camera;
    camera.fit(glm::vec3(0), 1.0f, 1.0f);
    const float distance = glm::length(camera.eye());
    camera.orbit(0.7f, -0.3f);
    CHECK(glm::length(camera.eye()) == Approx(distance).epsilon(1e-5));
    camera.zoom(0.5f);
    CHECK(glm::length(camera.eye()) == Approx(0.5f * distance).epsilon(1e-5));

    // A pan moves the eye and the target alike, orthogonally to the viewing direction.
    const glm::vec3 eyeBefore = camera.eye();
    const glm::vec3 toward = glm::normalize(eyeBefore);
    camera.pan(30.0f, -10.0f, 400);
    const glm::vec3 moved = camera.eye() - eyeBefore;
    CHECK(glm::length(moved) > 0.01f);
    CHECK(std::abs(glm::dot(moved, toward)) < 1e-4f);
    // The scene follows the mouse: dragging right brings the old centre to the right of the view.
    CHECK(project(camera, 1.0f, glm::vec3(0)).x > 0.05f);
}

TEST_CASE("the ray through a pixel passes through what is drawn there", "[viewer][camera]")
{
    Camera camera;
    camera.fit(glm::vec3(0.5f, 0, 0), 2.0f, 1.5f);
    camera.orbit(0.4f, 0.2f);
    const glm::vec3 p(1.2f, -0.4f, 0.9f);
    const glm::vec2 ndc = project(camera, 1.5f, p);
    const int width = 600, height = 400;
    const Ray ray = camera.rayThroughPixel((ndc.x + 1) / 2 * width, (1 - ndc.y) / 2 * height, width, height);
    const Vector3 q(p.x, p.y, p.z);
    const Vector3 offset = q - ray.origin;
    CHECK(ray.direction.norm() == Approx(1.0));
    CHECK((offset - offset.dot(ray.direction) * ray.direction).norm() < 1e-4);
    CHECK(offset.dot(ray.direction) > 0.0);
}

TEST_CASE("picking finds the first face along the ray and its nearest corner", "[viewer][picking]")
{
    const Mesh octahedron = test::octahedron();
    // Straight down onto the top vertex (0,0,1), slightly off so one face is hit inside.
    const SurfacePick top = pickSurface(octahedron, {Vector3(0.1, 0.05, 5), Vector3(0, 0, -1)});
    REQUIRE(top.hit);
    CHECK(top.vertex == 4);
    CHECK(top.point.z() == Approx(1 - 0.15));  // on the plane x + y + z = 1
    CHECK(top.distance == Approx(5 - 0.85));
    CHECK(top.barycentric.sum() == Approx(1.0));
    CHECK(top.barycentric.minCoeff() >= 0.0);
    const Face f = octahedron.face(top.face);
    Vector3 fromWeights = Vector3::Zero();
    int k = 0;
    for (Vertex v : f.vertices()) fromWeights += top.barycentric[k++] * octahedron.position[v];
    CHECK((fromWeights - top.point).norm() < 1e-12);

    // From inside, only the faces in front of the origin count.
    const SurfacePick inside = pickSurface(octahedron, {Vector3(0, 0, 0), Vector3(1, 0, 0)});
    REQUIRE(inside.hit);
    CHECK(inside.vertex == 0);
    CHECK(inside.distance == Approx(1.0));

    CHECK_FALSE(pickSurface(octahedron, {Vector3(3, 3, 3), Vector3(1, 0, 0)}).hit);
}
