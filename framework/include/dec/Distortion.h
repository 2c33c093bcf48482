#pragma once
// How far a map from a surface to the plane (vertex texcoords, say) is from being conformal.
// Per triangle the map is affine; its Jacobian J (2×2, from the triangle's own plane to ℂ) has
// singular values σ_max ≥ σ_min. The quasi-conformal distortion σ_max/σ_min is 1 exactly when
// the triangle is mapped by a similarity, larger otherwise. Framework-only: no exercise code.

#include <dec/Mesh.h>

#include <complex>
#include <vector>

namespace dec {

struct TriangleStretch {
    double sigmaMax = 0.0;    // largest singular value of J
    double sigmaMin = 0.0;    // smallest singular value of J
    double determinant = 0.0; // det J: > 0 orientation kept, < 0 flipped, 0 collapsed
    double distortion() const;  // σ_max/σ_min, +∞ for a collapsed image
    bool flipped() const { return determinant <= 0.0; }  // reversed or collapsed
};

// The stretch of the affine map taking triangle (p0, p1, p2) to (q0, q1, q2). A degenerate source
// triangle gives all zeros.
TriangleStretch triangleStretch(const Vector3& p0, const Vector3& p1, const Vector3& p2, const Vector2& q0,
                                const Vector2& q1, const Vector2& q2);

// The stretch of every real face under the vertex map `uv` (one entry per vertex).
FaceData<TriangleStretch> faceStretches(const Mesh& mesh, const VertexData<Vector2>& uv);

struct DistortionSummary {
    double meanDistortion = 0.0;  // area-weighted mean of σ_max/σ_min over non-flipped faces
    double maxDistortion = 0.0;   // the worst face (+∞ when a face collapses)
    int worstFace = -1;           // the face of maxDistortion
    int flippedFaces = 0;         // faces with det J ≤ 0
    int firstFlippedFace = -1;    // the lowest-numbered one, −1 when none
};
DistortionSummary summarizeDistortion(const Mesh& mesh, const VertexData<Vector2>& uv);

// The orientation-preserving similarity w ↦ a·w + b (a rotation with uniform scale |a|, then a
// translation) that best maps `from` onto `to` in the least-squares sense, and how well it fits.
struct SimilarityFit {
    std::complex<double> a{0.0, 0.0};
    std::complex<double> b{0.0, 0.0};
    double maxError = 0.0;   // max over points of |a·from_k + b − to_k|
    int worstPoint = -1;     // the point of maxError
    double toRadius = 0.0;   // RMS distance of `to` from its mean, the scale errors compare to
    double relativeMaxError() const { return toRadius > 0.0 ? maxError / toRadius : maxError; }
};
SimilarityFit fitSimilarity(const std::vector<Vector2>& from, const std::vector<Vector2>& to);

}  // namespace dec
