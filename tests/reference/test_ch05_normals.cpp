// Chapter 5: vertex normals.

#include "TestSupport.h"

#include <dec/MeshGenerators.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

using namespace dec;

namespace {

using NormalMethod = Vector3 (Vertex::*)() const;
struct Method {
    const char* name;
    NormalMethod normal;
};
const std::vector<Method> allMethods = {{"equal", &Vertex::normalEquallyWeighted},
                                        {"area", &Vertex::normalAreaWeighted},
                                        {"angle", &Vertex::normalAngleWeighted},
                                        {"mean", &Vertex::normalMeanCurvature},
                                        {"sphere", &Vertex::normalSphereInscribed}};

double angleBetween(const Vector3& a, const Vector3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// A fan around vertex 0 (at the origin) made of three faces: two coplanar ones in the plane
// z = 0 (tip angles 45° and 45°, areas ½ and ½) and one tilted with unit normal (1, 0, 1)/√2
// (tip angle 90°, area √2/2). Vertex 0 lies on the boundary of the fan.
Mesh threeFaceFan()
{
    return Mesh({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(1, 1, 0), Vector3(0, 1, 0), Vector3(-1, 0, 1)},
                {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}});
}

// The icosphere with its vertices slid along the sphere by a deterministic irregular amount:
// still inscribed in the unit sphere, but with no symmetry left.
Mesh jitteredInscribedSphere()
{
    Mesh m = generate::icosphere(6);
    for (Vertex v : m.vertices()) {
        const double k = v.index();
        const Vector3 shift(std::sin(12.9898 * k), std::sin(78.233 * k + 1.0), std::sin(37.719 * k + 2.0));
        m.position[v] = (m.position[v] + 0.03 * shift).normalized();
    }
    return m;
}

// Central difference of a function of one vertex position.
Vector3 gradient(Mesh& m, Vertex v, const std::function<double(const Mesh&)>& f, double step)
{
    Vector3 g;
    const Vector3 p = m.position[v];
    for (int k = 0; k < 3; ++k) {
        m.position[v] = p + step * Vector3::Unit(k);
        const double plus = f(m);
        m.position[v] = p - step * Vector3::Unit(k);
        const double minus = f(m);
        g[k] = (plus - minus) / (2.0 * step);
    }
    m.position[v] = p;
    return g;
}

double enclosedVolume(const Mesh& m)
{
    double sixVolume = 0.0;
    for (Face f : m.faces()) {
        const HalfEdge h = f.halfedge();
        sixVolume += h.vertex().position().dot(h.next().vertex().position().cross(h.next().next().vertex().position()));
    }
    return sixVolume / 6.0;
}

}  // namespace

TEST_CASE("Chapter 5: every normal has unit length, on closed meshes and on boundaries", "[ch05]")
{
    for (const Mesh& m : {generate::icosphere(4), generate::noisySphere(6, 0.1, 3), generate::torus(2.0, 0.5, 16, 8),
                          generate::hemisphere(5), generate::disk(4), generate::curvedPatch(5, 0.8), threeFaceFan()}) {
        for (const Method& method : allMethods)
            for (Vertex v : m.vertices()) {
                INFO(method.name << " normal of vertex " << v.index());
                CHECK((v.*method.normal)().norm() == Approx(1.0).epsilon(1e-12));
            }
    }
}

TEST_CASE("Chapter 5: the weights of N_U, N_V, N_theta and N_S on a fan with known faces", "[ch05]")
{
    const Mesh m = threeFaceFan();
    const Vertex v = m.vertex(0);
    const Vector3 flat(0, 0, 1), tilted = Vector3(1, 0, 1).normalized();
    // Two flat faces and one tilted face, weighted by count, area, tip angle and Max's weights
    // |ea × eb| / (|ea|² |eb|²) = sin θ / (|ea| |eb|).
    CHECK((v.normalEquallyWeighted() - (2.0 * flat + tilted).normalized()).norm() < 1e-12);
    CHECK((v.normalAreaWeighted() - (1.0 * flat + (std::sqrt(2.0) / 2.0) * tilted).normalized()).norm() < 1e-12);
    CHECK((v.normalAngleWeighted() - ((PI / 2.0) * flat + (PI / 2.0) * tilted).normalized()).norm() < 1e-12);
    const double maxFlat = 2.0 * (std::sin(PI / 4.0) / (1.0 * std::sqrt(2.0)));
    const double maxTilted = std::sin(PI / 2.0) / (1.0 * std::sqrt(2.0));
    CHECK((v.normalSphereInscribed() - (maxFlat * flat + maxTilted * tilted).normalized()).norm() < 1e-12);
}

TEST_CASE("Chapter 5: splitting a face changes N_U but not N_V or N_theta", "[ch05]")
{
    // The flat quadrant of the fan as one face (0,1,3) or as two faces (0,1,2), (0,2,3) with
    // vertex 2 on the edge 1-3.
    const std::vector<Vector3> p = {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0.5, 0.5, 0), Vector3(0, 1, 0),
                                    Vector3(-1, 0, 1)};
    const Mesh whole(p, {{0, 1, 3}, {0, 3, 4}, {1, 2, 3}});  // vertex 2 kept in the mesh by a sliver-free face
    const Mesh split(p, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}});
    const Vertex a = whole.vertex(0), b = split.vertex(0);
    CHECK((a.normalAreaWeighted() - b.normalAreaWeighted()).norm() < 1e-12);
    CHECK((a.normalAngleWeighted() - b.normalAngleWeighted()).norm() < 1e-12);
    CHECK(angleBetween(a.normalEquallyWeighted(), b.normalEquallyWeighted()) > 0.1);
}

TEST_CASE("Chapter 5: N_S is exactly radial on sphere-inscribed meshes, the others only nearly", "[ch05]")
{
    for (const Mesh& m : {generate::icosphere(5), jitteredInscribedSphere()}) {
        double worstSphere = 0.0, worstEqual = 0.0;
        for (Vertex v : m.vertices()) {
            worstSphere = std::max(worstSphere, angleBetween(v.normalSphereInscribed(), v.position()));
            worstEqual = std::max(worstEqual, angleBetween(v.normalEquallyWeighted(), v.position()));
        }
        CHECK(worstSphere < 1e-12);
        CHECK(worstEqual > 1e-4);  // so the check above can tell the weightings apart
    }
}

TEST_CASE("Chapter 5: all five converge to the radial direction and agree on a fine sphere", "[ch05]")
{
    // Worst and mean angle to the radius at frequencies 16 and 32 (edge length halved).
    const Mesh coarse = generate::icosphere(16), fine = generate::icosphere(32);
    auto angles = [](const Mesh& m, NormalMethod normal) {
        double worst = 0.0, sum = 0.0;
        for (Vertex v : m.vertices()) {
            const double a = angleBetween((v.*normal)(), v.position());
            worst = std::max(worst, a);
            sum += a;
        }
        return std::pair<double, double>(worst, sum / m.nVertices());
    };
    for (const Method& method : allMethods) {
        const auto [worstCoarse, meanCoarse] = angles(coarse, method.normal);
        const auto [worstFine, meanFine] = angles(fine, method.normal);
        INFO(method.name << ": angle to the radius, worst " << worstCoarse << " -> " << worstFine << ", mean " << meanCoarse
                         << " -> " << meanFine);
        CHECK(worstFine < 2e-3);
        CHECK(meanFine < 5e-4);
        if (method.normal != &Vertex::normalSphereInscribed) CHECK(worstFine < 0.7 * worstCoarse);
    }
    double disagreement = 0.0;
    for (Vertex v : fine.vertices())
        for (const Method& a : allMethods)
            for (const Method& b : allMethods) disagreement = std::max(disagreement, angleBetween((v.*a.normal)(), (v.*b.normal)()));
    CHECK(disagreement < 3e-3);
}

TEST_CASE("Chapter 5: N_V is the volume gradient and the mean curvature normal the area gradient", "[ch05]")
{
    Mesh m = generate::noisySphere(6, 0.15, 17);
    for (int i : {0, 5, 77, 200, 311}) {
        const Vertex v = m.vertex(i);
        const Vector3 volumeGradient = gradient(m, v, enclosedVolume, 1e-6);
        const Vector3 areaGradient = gradient(m, v, [](const Mesh& mesh) { return mesh.totalArea(); }, 1e-6);
        INFO("vertex " << i);
        CHECK(angleBetween(v.normalAreaWeighted(), volumeGradient) < 1e-6);
        CHECK(angleBetween(v.normalMeanCurvature(), areaGradient) < 1e-6);
    }
}

TEST_CASE("Chapter 5: the mean curvature normal follows the curvature, and falls back where it vanishes", "[ch05]")
{
    // A fat torus (tube radius 0.6 around a circle of radius 1): on the inner equator the tube
    // bends one way with curvature 1/0.6 and the hole the other way with 1/0.4, so the mean
    // curvature changes sign there and the cotan vector points away from the outward normal.
    const double R = 1.0, r = 0.6;
    const Mesh t = generate::torus(R, r, 48, 24);
    int inner = 0, outer = 0;
    for (Vertex v : t.vertices()) {
        const Vector3 p = v.position();
        if (std::abs(p.z()) > 1e-9) continue;
        const Vector3 axis = Vector3(p.x(), p.y(), 0.0).normalized();
        const Vector3 outward = (p - R * axis).normalized();
        const double along = v.normalMeanCurvature().dot(outward);
        if ((p - R * axis).dot(axis) > 0.0) {
            CHECK(along > 0.99);
            ++outer;
        } else {
            CHECK(along < -0.99);
            ++inner;
        }
    }
    CHECK(inner == 48);
    CHECK(outer == 48);
    // Inside a flat disk the cotan vector is 0: the area-weighted normal stands in.
    const Mesh d = generate::disk(4);
    for (Vertex v : d.vertices())
        if (!v.onBoundary()) CHECK((v.normalMeanCurvature() - Vector3(0, 0, 1)).norm() < 1e-12);
}
