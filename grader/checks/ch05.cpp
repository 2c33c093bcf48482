// Checks of chapter 5: vertex normals. The judge computes each weighting itself: face normals
// from the framework's Face::normal(), areas by Heron's formula, tip angles by atan2, the mean
// curvature normal as the gradient of the area (½ N × (c − b) per face, no cotangents) and the
// sphere-inscribed normal by Max's weights.

#include "MessageText.h"

#include <grader/Check.h>

#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace dec::grader {
namespace {

double angleBetween(const Vector3& a, const Vector3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

double heronArea(const Vector3& a, const Vector3& b, const Vector3& c)
{
    const double x = (b - c).norm(), y = (c - a).norm(), z = (a - b).norm(), s = 0.5 * (x + y + z);
    return std::sqrt(std::max(0.0, s * (s - x) * (s - y) * (s - z)));
}

const std::map<std::string, std::string> kDescription = {
    {"equal", "equally weighted normal (sum of the face normals)"},
    {"area", "area-weighted normal (face normals times face areas)"},
    {"angle", "angle-weighted normal (face normals times tip angles)"},
    {"mean", "mean curvature normal (the direction of the area gradient, the cotan formula)"},
    {"sphere", "sphere-inscribed normal (Max's weights sin(theta) / (|e_a| |e_b|))"}};

// The judge's unit normal of v by `method`; `flat` tells whether the mean curvature normal fell
// back to the area-weighted one.
Vector3 expectedNormal(Vertex v, const std::string& method, bool* flat = nullptr)
{
    Vector3 sum = Vector3::Zero(), areaWeighted = Vector3::Zero();
    double magnitude = 0.0;
    const Vector3 p = v.position();
    for (HalfEdge h : v.outgoing()) {
        if (h.onBoundary()) continue;
        // The face is (p, b, c) counter-clockwise.
        const Vector3 b = h.tipVertex().position(), c = h.next().tipVertex().position();
        const Vector3 n = h.face().normal();
        const double area = heronArea(p, b, c);
        areaWeighted += area * n;
        if (method == "equal") sum += n;
        if (method == "area") sum += area * n;
        if (method == "angle") sum += std::atan2((b - p).cross(c - p).norm(), (b - p).dot(c - p)) * n;
        if (method == "mean") {
            const Vector3 gradient = 0.5 * n.cross(c - b);  // how this face's area grows as p moves
            sum += gradient;
            magnitude += gradient.norm();
        }
        if (method == "sphere") sum += (b - p).cross(c - p) / ((b - p).squaredNorm() * (c - p).squaredNorm());
    }
    if (flat) *flat = false;
    if (method == "mean" && sum.norm() <= 1e-8 * magnitude) {
        if (flat) *flat = true;
        return areaWeighted.normalized();
    }
    return sum.normalized();
}

DenseMatrix<double> normalsOf(const MeshRun& run)
{
    const DenseMatrix<double>& n = run.data.dense("normals");
    if (n.rows() != run.mesh->nVertices() || n.cols() != 3)
        throw RunnerDataError("'normals' is " + std::to_string(n.rows()) + "x" + std::to_string(n.cols()) + ", expected |V|x3");
    return n;
}

std::string method(const CheckInput& in) { return in.params.at("method").get<std::string>(); }

CheckOutcome checkUnit(const CheckInput& in, const MeshRun& run)
{
    const DenseMatrix<double> n = normalsOf(run);
    for (Eigen::Index i = 0; i < n.rows(); ++i) {
        const double length = n.row(i).norm();
        if (std::abs(length - 1.0) > in.tolerance)
            return CheckOutcome::fail("vertex " + std::to_string(i) + ": the " + kDescription.at(method(in)) + " " + fmt(Vector3(n.row(i).transpose())) +
                                      " has length " + fmt(length) + "; return a unit vector (v.normalized())");
    }
    return CheckOutcome::pass();
}

CheckOutcome checkMatch(const CheckInput& in, const MeshRun& run)
{
    const DenseMatrix<double> n = normalsOf(run);
    const std::string m = method(in);
    int flatVertices = 0;
    for (Vertex v : run.mesh->vertices()) {
        bool flat = false;
        const Vector3 expected = expectedNormal(v, m, &flat);
        const Vector3 got = n.row(v.index()).transpose();
        flatVertices += flat;
        const double angle = angleBetween(got, expected);
        if (angle <= in.tolerance) continue;
        std::string why;
        if (angle > PI - 1e-6) why = "; it points the opposite way (check the order of the cross product or the sign of the sum)";
        else if (flat) why = "; the cotan sum vanishes at this flat vertex and has no direction: return normalAreaWeighted() there";
        else
            for (const auto& [other, description] : kDescription)
                if (other != m && angleBetween(got, expectedNormal(v, other)) <= 1e-9) why = "; it is the " + description;
        return CheckOutcome::fail("vertex " + std::to_string(v.index()) + (v.onBoundary() ? " (on the boundary)" : "") + ": your normal " + fmt(got) +
                                  " is " + fmt(angle * 180.0 / PI, 4) + " degrees from the " + kDescription.at(m) + " " + fmt(expected) + why);
    }
    return CheckOutcome::pass(flatVertices ? std::to_string(flatVertices) + " flat vertices" : std::string());
}

CheckOutcome checkRadial(const CheckInput& in, const MeshRun& run)
{
    const DenseMatrix<double> n = normalsOf(run);
    double worst = 0.0;
    int at = 0;
    for (Vertex v : run.mesh->vertices()) {
        if (std::abs(v.position().norm() - 1.0) > 1e-9)
            throw std::invalid_argument(run.name + " is not inscribed in the unit sphere: vertex " + std::to_string(v.index()) + " is at distance " +
                                        fmt(v.position().norm()) + " from the origin");
        const double angle = angleBetween(n.row(v.index()).transpose(), v.position());
        if (angle > worst) {
            worst = angle;
            at = v.index();
        }
    }
    if (worst <= in.tolerance) return CheckOutcome::pass("largest angle to the radius " + fmt(worst, 3) + " rad");
    return CheckOutcome::fail("every vertex lies on the unit sphere, so its normal should be (nearly) its position, but at vertex " + std::to_string(at) +
                              " the " + kDescription.at(method(in)) + " is " + fmt(worst, 4) + " rad from the radial direction (at most " +
                              fmt(in.tolerance, 3) + " allowed)");
}

std::vector<ParamSpec> methodParam()
{
    return {{"method", ParamType::String, true, "equal | area | angle | mean | sphere"}};
}

nlohmann::json validated(const nlohmann::json& params)
{
    const std::string m = params.at("method").get<std::string>();
    if (!kDescription.count(m)) throw std::invalid_argument("unknown method '" + m + "' (equal, area, angle, mean, sphere)");
    return params;
}

}  // namespace

DEC_CHECK({"normals_unit", "ch05.normals", "every vertex normal has length 1 (absolute tolerance)", methodParam(), MeshRequirement::Any, validated,
           checkUnit, nullptr});

DEC_CHECK({"normals_match", "ch05.normals", "each normal is within `tolerance` radians of the judge's own normal by the same weighting",
           methodParam(), MeshRequirement::Any, validated, checkMatch, nullptr});

DEC_CHECK({"normals_radial", "ch05.normals", "on a mesh inscribed in the unit sphere, normals are within `tolerance` radians of the position",
           methodParam(), MeshRequirement::Genus0Closed, validated, checkRadial, nullptr});

}  // namespace dec::grader
