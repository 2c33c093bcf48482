#include <dec/Distortion.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dec {

double TriangleStretch::distortion() const
{
    if (sigmaMin > 0.0) return sigmaMax / sigmaMin;
    return std::numeric_limits<double>::infinity();
}

TriangleStretch triangleStretch(const Vector3& p0, const Vector3& p1, const Vector3& p2, const Vector2& q0,
                                const Vector2& q1, const Vector2& q2)
{
    // An orthonormal frame (e1, e2) of the source triangle's plane, oriented by its normal.
    const Vector3 u = p1 - p0, v = p2 - p0;
    const Vector3 n = u.cross(v);
    if (!(u.norm() > 0.0) || !(n.norm() > 0.0)) return {};
    const Vector3 e1 = u.normalized();
    const Vector3 e2 = n.normalized().cross(e1);
    Eigen::Matrix2d P;  // source edge vectors in the frame, as columns
    P << u.dot(e1), v.dot(e1), u.dot(e2), v.dot(e2);
    Eigen::Matrix2d Q;  // image edge vectors, as columns
    Q << (q1 - q0).x(), (q2 - q0).x(), (q1 - q0).y(), (q2 - q0).y();
    const Eigen::Matrix2d J = Q * P.inverse();
    // Split J into its conformal and anticonformal parts, J w = f_z w + f_z̄ w̄ in complex form;
    // then σ_max = |f_z| + |f_z̄|, σ_min = ||f_z| − |f_z̄||, det J = |f_z|² − |f_z̄|².
    const double conformal = 0.5 * std::hypot(J(0, 0) + J(1, 1), J(1, 0) - J(0, 1));
    const double anticonformal = 0.5 * std::hypot(J(0, 0) - J(1, 1), J(1, 0) + J(0, 1));
    TriangleStretch s;
    s.sigmaMax = conformal + anticonformal;
    s.sigmaMin = std::abs(conformal - anticonformal);
    s.determinant = J.determinant();
    return s;
}

FaceData<TriangleStretch> faceStretches(const Mesh& mesh, const VertexData<Vector2>& uv)
{
    if (uv.size() != static_cast<std::size_t>(mesh.nVertices()))
        throw std::invalid_argument("faceStretches: " + std::to_string(uv.size()) + " texcoords for " +
                                    std::to_string(mesh.nVertices()) + " vertices");
    FaceData<TriangleStretch> out(static_cast<std::size_t>(mesh.nFaces()));
    for (Face f : mesh.faces()) {
        const HalfEdge h = f.halfedge();
        const Vertex a = h.vertex(), b = h.next().vertex(), c = h.next().next().vertex();
        out[f] = triangleStretch(mesh.position[a], mesh.position[b], mesh.position[c], uv[a], uv[b], uv[c]);
    }
    return out;
}

DistortionSummary summarizeDistortion(const Mesh& mesh, const VertexData<Vector2>& uv)
{
    const FaceData<TriangleStretch> stretch = faceStretches(mesh, uv);
    DistortionSummary s;
    double weighted = 0.0, totalArea = 0.0;
    for (Face f : mesh.faces()) {
        const TriangleStretch& t = stretch[f];
        const double q = t.distortion();
        if (s.worstFace < 0 || q > s.maxDistortion || std::isnan(q)) {
            s.maxDistortion = q;
            s.worstFace = f.index();
        }
        if (t.flipped()) {
            if (s.flippedFaces++ == 0) s.firstFlippedFace = f.index();
            continue;
        }
        const HalfEdge h = f.halfedge();
        const double area = 0.5 * h.vector().cross(h.next().vector()).norm();
        weighted += area * q;
        totalArea += area;
    }
    s.meanDistortion = totalArea > 0.0 ? weighted / totalArea : std::numeric_limits<double>::infinity();
    return s;
}

SimilarityFit fitSimilarity(const std::vector<Vector2>& from, const std::vector<Vector2>& to)
{
    using C = std::complex<double>;
    if (from.size() != to.size() || from.empty())
        throw std::invalid_argument("fitSimilarity: needs two equally long, non-empty point lists");
    const double n = static_cast<double>(from.size());
    C meanFrom = 0.0, meanTo = 0.0;
    for (std::size_t k = 0; k < from.size(); ++k) {
        meanFrom += C(from[k].x(), from[k].y());
        meanTo += C(to[k].x(), to[k].y());
    }
    meanFrom /= n;
    meanTo /= n;
    // Least squares over centred points: a = Σ conj(w̃) ũ / Σ |w̃|².
    C cross = 0.0;
    double fromSquared = 0.0, toSquared = 0.0;
    for (std::size_t k = 0; k < from.size(); ++k) {
        const C w = C(from[k].x(), from[k].y()) - meanFrom;
        const C u = C(to[k].x(), to[k].y()) - meanTo;
        cross += std::conj(w) * u;
        fromSquared += std::norm(w);
        toSquared += std::norm(u);
    }
    SimilarityFit fit;
    fit.a = fromSquared > 0.0 ? cross / fromSquared : C(0.0);
    fit.b = meanTo - fit.a * meanFrom;
    fit.toRadius = std::sqrt(toSquared / n);
    for (std::size_t k = 0; k < from.size(); ++k) {
        const double e = std::abs(fit.a * C(from[k].x(), from[k].y()) + fit.b - C(to[k].x(), to[k].y()));
        if (fit.worstPoint < 0 || e > fit.maxError || std::isnan(e)) {
            fit.maxError = e;
            fit.worstPoint = static_cast<int>(k);
        }
    }
    return fit;
}

}  // namespace dec
