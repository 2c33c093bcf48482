// The framework's distortion measures (Distortion.h), which the chapter 7 tests and the grader
// rely on. Framework code only.

#include "TestSupport.h"

#include <dec/Distortion.h>

#include <catch2/catch.hpp>

using namespace dec;

TEST_CASE("triangleStretch: singular values and orientation of affine maps", "[ch07][distortion]")
{
    // A tilted right triangle in 3D (legs √2 and 2) and a planar copy of it.
    const Vector3 p0(0, 0, 1), p1(1, 0, 2), p2(0, 2, 1);
    const Vector2 q0(0, 0), q1(std::sqrt(2.0), 0), q2(0, 2);
    const TriangleStretch isometry = triangleStretch(p0, p1, p2, q0, q1, q2);
    CHECK(isometry.sigmaMax == Approx(1.0));
    CHECK(isometry.sigmaMin == Approx(1.0));
    CHECK(isometry.distortion() == Approx(1.0));
    CHECK_FALSE(isometry.flipped());

    // Scaled by 3 and rotated: still conformal.
    const Eigen::Rotation2Dd R(0.9);
    const TriangleStretch similar = triangleStretch(p0, p1, p2, 3.0 * (R * q0), 3.0 * (R * q1), 3.0 * (R * q2));
    CHECK(similar.sigmaMax == Approx(3.0));
    CHECK(similar.distortion() == Approx(1.0));

    // Stretched by 2 along one axis: singular values 2 and 1.
    const Eigen::Matrix2d S = Eigen::Vector2d(2.0, 1.0).asDiagonal();
    const TriangleStretch stretched = triangleStretch(p0, p1, p2, S * q0, S * q1, S * q2);
    CHECK(stretched.sigmaMax == Approx(2.0));
    CHECK(stretched.sigmaMin == Approx(1.0));
    CHECK(stretched.determinant == Approx(2.0));

    // Mirrored: flipped, with distortion 1 all the same.
    const Eigen::Matrix2d M = Eigen::Vector2d(-1.0, 1.0).asDiagonal();
    const TriangleStretch mirrored = triangleStretch(p0, p1, p2, M * q0, M * q1, M * q2);
    CHECK(mirrored.flipped());
    CHECK(mirrored.distortion() == Approx(1.0));

    // Collapsed onto a line.
    const TriangleStretch collapsed = triangleStretch(p0, p1, p2, Vector2(0, 0), Vector2(1, 0), Vector2(2, 0));
    CHECK(collapsed.flipped());
    CHECK(std::isinf(collapsed.distortion()));
}

TEST_CASE("summarizeDistortion counts flips and weights by area", "[ch07][distortion]")
{
    // Two triangles of a unit square, the second one's image folded over the diagonal.
    const Mesh m({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(1, 1, 0), Vector3(0, 1, 0)}, {{0, 1, 2}, {0, 2, 3}});
    VertexData<Vector2> uv(4, Vector2::Zero());
    uv.raw() = {Vector2(0, 0), Vector2(1, 0), Vector2(1, 1), Vector2(1, 0.5)};
    const DistortionSummary s = summarizeDistortion(m, uv);
    CHECK(s.flippedFaces == 1);
    CHECK(s.firstFlippedFace == 1);
    CHECK(s.meanDistortion == Approx(1.0));
    // Unfolded: the second triangle's map is J = [[1, 0], [−1, 2]], whose singular values have
    // squares 3 ± √5, so its distortion is (3 + √5)/2.
    uv[3] = Vector2(0, 2);
    const DistortionSummary t = summarizeDistortion(m, uv);
    const double golden = (3.0 + std::sqrt(5.0)) / 2.0;
    CHECK(t.flippedFaces == 0);
    CHECK(t.maxDistortion == Approx(golden));
    CHECK(t.worstFace == 1);
    CHECK(t.meanDistortion == Approx((1.0 + golden) / 2.0));
}

TEST_CASE("fitSimilarity recovers a rotation, scale and translation and rejects a mirror image", "[ch07][distortion]")
{
    std::vector<Vector2> from, to, mirrored;
    const std::complex<double> a(1.2, -0.5), b(3.0, 4.0);
    for (int k = 0; k < 20; ++k) {
        const Vector2 p(std::cos(1.7 * k) + 0.1 * k, std::sin(0.3 * k * k));
        from.push_back(p);
        const std::complex<double> w = a * std::complex<double>(p.x(), p.y()) + b;
        to.emplace_back(w.real(), w.imag());
        mirrored.emplace_back(w.real(), -w.imag());
    }
    const SimilarityFit fit = fitSimilarity(from, to);
    CHECK(std::abs(fit.a - a) <= 1e-12);
    CHECK(std::abs(fit.b - b) <= 1e-12);
    CHECK(fit.maxError <= 1e-12);
    CHECK(fitSimilarity(from, mirrored).relativeMaxError() > 0.1);
}
