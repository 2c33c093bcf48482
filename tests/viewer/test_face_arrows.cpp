#include <catch2/catch.hpp>

#include <dec/MeshGenerators.h>
#include <dec/viewer/FaceArrows.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace dec;
using namespace dec::viewer;

TEST_CASE("spread faces: about the number asked for, sorted, covering the whole surface", "[viewer][arrows]")
{
    const Mesh sphere = generate::icosphere(16);  // 5120 faces
    const FaceSample sample = spreadFaces(sphere, 300);
    CHECK(sample.faces.size() > 150);
    CHECK(sample.faces.size() < 600);
    CHECK(std::is_sorted(sample.faces.begin(), sample.faces.end()));
    CHECK(std::adjacent_find(sample.faces.begin(), sample.faces.end()) == sample.faces.end());
    CHECK(sample.spacing == Approx(std::sqrt(1.5 * sphere.totalArea() / 300)));
    // No face lies far from a sampled one: the sample has no holes.
    double worst = 0.0;
    for (Face f : sphere.faces()) {
        double nearest = std::numeric_limits<double>::infinity();
        for (int s : sample.faces) nearest = std::min(nearest, (sphere.face(s).centroid() - f.centroid()).norm());
        worst = std::max(worst, nearest);
    }
    CHECK(worst < 1.8 * sample.spacing);

    const FaceSample all = spreadFaces(sphere, sphere.nFaces());
    REQUIRE(all.faces.size() == static_cast<std::size_t>(sphere.nFaces()));
    for (int i = 0; i < sphere.nFaces(); ++i) CHECK(all.faces[static_cast<std::size_t>(i)] == i);
}

TEST_CASE("face arrows: centred on the centroid, in the face plane, scaled to the reference", "[viewer][arrows]")
{
    const Mesh sphere = generate::icosphere(4);
    const FaceSample sample = spreadFaces(sphere, sphere.nFaces());
    FaceData<Vector3> vectors(static_cast<std::size_t>(sphere.nFaces()), Vector3::Zero());
    for (Face f : sphere.faces()) {
        const Vector3 along = (f.halfedge().tipVertex().position() - f.halfedge().vertex().position()).normalized();
        vectors[f] = (f.index() % 2 ? 10.0 : 0.5) * along;  // odd faces far beyond the reference
    }
    vectors[0] = Vector3(NAN, 0, 0);
    vectors[2] = Vector3::Zero();
    LineSet lines;
    ArrowStyle style;
    style.referenceMagnitude = 1.0;
    style.lengthShare = 0.5;
    const int drawn = addFaceArrows(lines, sphere, vectors, sample, style);
    CHECK(drawn == sphere.nFaces() - 2);  // the NaN and the zero vector are left out
    REQUIRE(lines.points.size() == static_cast<std::size_t>(6 * drawn));
    int arrow = 0;
    for (Face f : sphere.faces()) {
        if (f.index() == 0 || f.index() == 2) continue;
        const Vector3 tail = lines.points[static_cast<std::size_t>(6 * arrow)];
        const Vector3 tip = lines.points[static_cast<std::size_t>(6 * arrow + 1)];
        ++arrow;
        CHECK((0.5 * (tail + tip) - f.centroid()).norm() < 1e-12);
        CHECK(std::abs((tip - tail).dot(f.normal())) < 1e-12);
        const double expected = 0.5 * sample.spacing * (f.index() % 2 ? 1.0 : 0.5);  // long ones clamped
        CHECK((tip - tail).norm() == Approx(expected));
    }
}
