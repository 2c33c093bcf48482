// Chapter 7 checks: the conformal energy E_C (Coding 8), residual (Coding 10), smallestEig
// (Coding 9, 11, 13) and the flattening (Coding 12). Everything expected is computed here from
// the mesh and the seed with framework code; the runner's data is only what the student's code
// returned.

#include "ch07_inputs.h"

#include "MessageText.h"

#include <grader/Check.h>

#include <dec/Distortion.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <sstream>

namespace dec::grader {
namespace {

// ---- Coding 8: the conformal energy ----------------------------------------------------

// Cotangent of the corner opposite interior halfedge h, from the positions alone.
double oppositeCotangent(const Mesh& mesh, HalfEdge h)
{
    const Vector3& corner = mesh.position[h.next().tipVertex()];
    const Vector3 u = mesh.position[h.vertex()] - corner, v = mesh.position[h.tipVertex()] - corner;
    return u.dot(v) / u.cross(v).norm();
}

double edgeCotanSum(const Mesh& mesh, Edge e)
{
    double sum = 0.0;
    for (HalfEdge h : {e.halfedge(), e.halfedge().flip()})
        if (!h.onBoundary()) sum += oppositeCotangent(mesh, h);
    return sum;
}

const SparseMatrix<Complex>& energyFrom(const MeshRun& run)
{
    const SparseMatrix<Complex>& E = run.data.sparseComplex("E_C");
    const long n = run.mesh->nVertices();
    if (E.rows() != n || E.cols() != n)
        throw std::invalid_argument("E_C is " + std::to_string(E.rows()) + "x" + std::to_string(E.cols()) +
                                    "; it must be |V|x|V| = " + std::to_string(n) + "x" + std::to_string(n));
    return E;
}

// "twice", "half", "minus" ... when got/expected is a telling ratio.
std::string ratioHint(double got, double expected)
{
    if (std::abs(expected) < 1e-12) return {};
    const double r = got / expected;
    if (std::abs(r - 2.0) < 1e-6)
        return " It is twice the right value: E_D(z) = ½ zᴴ L z takes half of the cotan Laplacian, ¼ (cot α + cot β) "
               "per edge.";
    if (std::abs(r - 0.5) < 1e-6)
        return " It is half the right value: the two halfedges of the edge together give ¼ (cot α + cot β).";
    if (std::abs(r + 1.0) < 1e-6)
        return " It has the wrong sign: off-diagonal entries are minus the edge weight, the diagonal plus the sum.";
    if (std::abs(r) < 1e-12) return " It is zero: every edge with a real face on either side gets a weight.";
    return {};
}

CheckOutcome energyDirichlet(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const SparseMatrix<Complex>& E = energyFrom(run);
    std::vector<double> diagonal(static_cast<std::size_t>(mesh.nVertices()), 0.0);
    double scale = 1.0;
    for (Edge e : mesh.edges()) scale = std::max(scale, 0.25 * std::abs(edgeCotanSum(mesh, e)));
    const double tol = in.tolerance * scale;
    for (Edge e : mesh.edges()) {
        const int i = e.halfedge().vertex().index(), j = e.halfedge().tipVertex().index();
        const double w = 0.25 * edgeCotanSum(mesh, e);
        diagonal[static_cast<std::size_t>(i)] += w;
        diagonal[static_cast<std::size_t>(j)] += w;
        for (auto [r, c] : {std::pair<int, int>{i, j}, std::pair<int, int>{j, i}}) {
            const double got = E.coeff(r, c).real();
            if (std::abs(got + w) > tol)
                return CheckOutcome::fail("E_C(" + std::to_string(r) + ", " + std::to_string(c) + ") for edge " +
                                          std::to_string(e.index()) + " has real part " + fmt(got) +
                                          ", but the Dirichlet energy ½ zᴴ L z puts −¼ (cot α + cot β) = " + fmt(-w) +
                                          " there." + ratioHint(got, -w));
        }
    }
    for (Vertex v : mesh.vertices()) {
        const int i = v.index();
        const double got = E.coeff(i, i).real(), want = diagonal[static_cast<std::size_t>(i)];
        if (std::abs(got - want) > tol)
            return CheckOutcome::fail("E_C(" + std::to_string(i) + ", " + std::to_string(i) + ") has real part " +
                                      fmt(got) +
                                      ", but the Dirichlet part needs ¼ Σ (cot α + cot β) over the edges at vertex " +
                                      std::to_string(i) + " = " + fmt(want) + "." + ratioHint(got, want));
    }
    return CheckOutcome::pass("real part equals half the cotan Laplacian");
}

CheckOutcome energyArea(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const SparseMatrix<Complex>& E = energyFrom(run);
    const double tol = in.tolerance;
    // Boundary edges a→b as the interior sees them (counter-clockwise): Im E(a, b) = +¼.
    for (Face loop : mesh.boundaries()) {
        for (HalfEdge h : loop.halfedges()) {
            const int a = h.tipVertex().index(), b = h.vertex().index();
            const double got = E.coeff(a, b).imag();
            if (std::abs(got - 0.25) <= tol && std::abs(E.coeff(b, a).imag() + 0.25) <= tol) continue;
            std::string why;
            if (std::abs(got) <= tol)
                why = " The area term is missing: subtract A(z) = −(ı/4) Σ (z̄_a z_b − z̄_b z_a) over the boundary "
                      "edges.";
            else if (std::abs(got + 0.25) <= tol)
                why = " The area term has the wrong sign, or runs the boundary the wrong way: E_C = E_D − A, and the "
                      "halfedges of a boundary face (mesh.boundaries()) run clockwise, so the counter-clockwise edge "
                      "a→b is their flip.";
            else if (std::abs(std::abs(got) - 0.25) > tol)
                why = " The area term has the wrong factor: each boundary edge contributes ±ı/4, here it is " +
                      fmt(got) + "ı.";
            return CheckOutcome::fail(
                "boundary edge " + std::to_string(h.edge().index()) + " from vertex " + std::to_string(a) + " to " +
                std::to_string(b) + " (counter-clockwise): E_C(" + std::to_string(a) + ", " + std::to_string(b) +
                ") = " + fmt(E.coeff(a, b)) + " and E_C(" + std::to_string(b) + ", " + std::to_string(a) +
                ") = " + fmt(E.coeff(b, a)) + "; their imaginary parts must be +1/4 and −1/4." + why);
        }
    }
    for (Edge e : mesh.edges()) {
        if (e.onBoundary()) continue;
        const int i = e.halfedge().vertex().index(), j = e.halfedge().tipVertex().index();
        if (std::abs(E.coeff(i, j).imag()) > tol)
            return CheckOutcome::fail(
                "E_C(" + std::to_string(i) + ", " + std::to_string(j) + ") = " + fmt(E.coeff(i, j)) +
                " for interior edge " + std::to_string(e.index()) +
                ": only boundary edges carry the signed-area term, so its imaginary part must be 0.");
    }
    for (Vertex v : mesh.vertices())
        if (std::abs(E.coeff(v.index(), v.index()).imag()) > tol)
            return CheckOutcome::fail("E_C(" + std::to_string(v.index()) + ", " + std::to_string(v.index()) +
                                      ") = " + fmt(E.coeff(v.index(), v.index())) +
                                      ": the diagonal of a Hermitian matrix is real (z̄_a z_a − z̄_a z_a = 0).");
    return CheckOutcome::pass("±ı/4 on the boundary edges, real elsewhere");
}

// Throws when the mesh does not lie in a plane z = const (a spec error, not the student's).
void requireFlat(const Mesh& mesh, const std::string& name)
{
    const double z0 = mesh.position[mesh.vertex(0)].z();
    const double size = (mesh.boundingBoxMax() - mesh.boundingBoxMin()).norm();
    for (const Vector3& p : mesh.position)
        if (std::abs(p.z() - z0) > 1e-12 * size)
            throw std::invalid_argument(name + " is not flat (z varies); this check needs a planar disk");
}

double planarArea(const Mesh& mesh)
{
    double area = 0.0;
    for (Face f : mesh.faces()) {
        const HalfEdge h = f.halfedge();
        area += 0.5 * h.vector().cross(h.next().vector()).norm();
    }
    return area;
}

CheckOutcome energyFlatIdentity(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    requireFlat(mesh, run.name);
    const SparseMatrix<Complex>& E = energyFrom(run);
    DenseVector<Complex> z(mesh.nVertices());
    for (Vertex v : mesh.vertices()) z[v.index()] = Complex(mesh.position[v].x(), mesh.position[v].y());
    const DenseVector<Complex> Ez = E * z;
    Eigen::Index worst = 0;
    const double largest = Ez.cwiseAbs().maxCoeff(&worst);
    if (largest > in.tolerance * z.cwiseAbs().maxCoeff())
        return CheckOutcome::fail(
            "for the identity map z = x + iy of this flat disk, (E_C z) at vertex " + std::to_string(worst) +
            (mesh.vertex(static_cast<int>(worst)).onBoundary() ? " (on the boundary)" : " (interior)") + " is " +
            fmt(Ez[worst]) + ", but a conformal map has zero conformal energy, so E_C z = 0 everywhere.");
    const double area = planarArea(mesh);
    const double mirrored = (z.conjugate().adjoint() * E * z.conjugate())(0, 0).real();
    if (std::abs(mirrored - 2.0 * area) > in.tolerance * area)
        return CheckOutcome::fail("for the mirror image z̄ = x − iy, z̄ᴴ E_C z̄ = " + fmt(mirrored) +
                                  ", but E_D − A = area − (−area) = " + fmt(2.0 * area) +
                                  ": the energy is off by the factor " + fmt(mirrored / (2.0 * area)) + ".");
    return CheckOutcome::pass("E_C z = 0 for z = x + iy, and 2·area for its mirror image");
}

nlohmann::json energyOperator(const nlohmann::json&) { return {{"operators", {"E_C"}}}; }

// ---- Coding 10: residual ---------------------------------------------------------------

std::string vectorName(std::size_t k)
{
    return k < 2 ? "seeded random unit vector #" + std::to_string(k + 1)
                 : "unit constant vector (an exact eigenvector, so r must be 0)";
}

template <class T>
const DenseMatrix<T>& denseOf(const RunnerData& data, const std::string& name);
template <>
const DenseMatrix<double>& denseOf<double>(const RunnerData& data, const std::string& name)
{
    return data.dense(name);
}
template <>
const DenseMatrix<Complex>& denseOf<Complex>(const RunnerData& data, const std::string& name)
{
    return data.denseComplex(name);
}

template <class T>
CheckOutcome residualValues(const CheckInput& in, const MeshRun& run, const std::string& kind)
{
    const SparseMatrix<T> A = ch07::testMatrix<T>(*run.mesh, kind, in.seed);
    const std::vector<DenseMatrix<T>> xs = ch07::residualVectors<T>(A.rows(), in.seed);
    const double tol = in.tolerance * std::max(1.0, maxAbs(A));
    for (std::size_t k = 0; k < xs.size(); ++k) {
        const DenseMatrix<T>& r = denseOf<T>(run.data, "r" + std::to_string(k));
        const DenseMatrix<T>& x = xs[k];
        if (r.rows() != A.rows() || r.cols() != 1)
            return CheckOutcome::fail("residual returned a " + std::to_string(r.rows()) + "x" +
                                      std::to_string(r.cols()) + " matrix; it must be " + std::to_string(A.rows()) +
                                      "x1 like x");
        const DenseMatrix<T> Ax = A * x;
        const T rayleigh = (x.adjoint() * Ax)(0, 0);
        const DenseMatrix<T> expected = Ax - rayleigh * x;
        Eigen::Index i = 0, j = 0;
        const double off = (r - expected).cwiseAbs().maxCoeff(&i, &j);
        if (off <= tol) continue;
        std::string why;
        auto matches = [&](const DenseMatrix<T>& candidate) { return (r - candidate).cwiseAbs().maxCoeff() <= tol; };
        if (matches(Ax - x))
            why = " It equals A x − x: multiply x by the Rayleigh quotient xᴴ A x, the eigenvalue estimate.";
        else if (matches(Ax))
            why = " It equals A x: subtract (xᴴ A x) x.";
        else if (matches(DenseMatrix<T>(-expected)))
            why = " It has the wrong sign: r = A x − (xᴴ A x) x.";
        else if (matches(DenseMatrix<T>(Ax - (x.transpose() * Ax)(0, 0) * x)))
            why =
                " It uses xᵀ A x; for complex vectors the Rayleigh quotient needs the conjugate transpose xᴴ A x "
                "(x.adjoint()).";
        return CheckOutcome::fail("for the " + vectorName(k) + ", entry " + std::to_string(i) +
                                  " of residual(A, x) is " + fmt(r(i, 0)) + ", but A x − (xᴴ A x) x has " +
                                  fmt(expected(i, 0)) + " there (matrix " + kind + ")." + why);
    }
    return CheckOutcome::pass();
}

CheckOutcome residualCheck(const CheckInput& in, const MeshRun& run)
{
    const std::string kind = in.params.at("matrix").get<std::string>();
    return ch07::isComplexMatrix(kind) ? residualValues<Complex>(in, run, kind) : residualValues<double>(in, run, kind);
}

// ---- Coding 9, 11, 13: smallestEig -----------------------------------------------------

struct EigenFacts {
    double norm = 0.0, meanTimesRootN = 0.0, residual = 0.0, threshold = 0.0, rayleigh = 0.0;
    std::vector<double> spectrum;  // ascending, of the test matrix
    int factorizations = -1;
};

template <class T>
EigenFacts eigenFacts(const CheckInput& in, const MeshRun& run, const std::string& kind, bool needSpectrum)
{
    const SparseMatrix<T> A = ch07::testMatrix<T>(*run.mesh, kind, in.seed);
    const DenseMatrix<T>& y = denseOf<T>(run.data, "y");
    if (y.rows() != A.rows() || y.cols() != 1)
        throw std::invalid_argument("smallestEig returned a " + std::to_string(y.rows()) + "x" +
                                    std::to_string(y.cols()) +
                                    " matrix; it must be an n×1 vector, n = " + std::to_string(A.rows()));
    EigenFacts f;
    f.norm = y.norm();
    f.meanTimesRootN = std::abs(y.sum()) / std::sqrt(static_cast<double>(y.rows()));
    const DenseMatrix<T> Ay = A * y;
    const T mu = (y.adjoint() * Ay)(0, 0) / y.squaredNorm();
    f.rayleigh = std::real(mu);
    f.residual = (Ay - mu * y).norm() / std::max(f.norm, 1e-300);
    f.threshold = in.tolerance * maxAbs(A);
    if (needSpectrum) {
        if (kind.rfind("known", 0) == 0 || kind == "near_degenerate") {
            f.spectrum = ch07::knownSpectrum(kind, in.seed).eigenvalues;
        } else {
            const DenseMatrix<T> dense(A);
            Eigen::SelfAdjointEigenSolver<DenseMatrix<T>> eig(dense, Eigen::EigenvaluesOnly);
            for (Eigen::Index k = 0; k < eig.eigenvalues().size(); ++k) f.spectrum.push_back(eig.eigenvalues()[k]);
        }
    }
    if (run.data.has("factorizations")) {
        const std::vector<int>& c = run.data.ints("factorizations");
        if (!c.empty()) f.factorizations = c[0];
    }
    return f;
}

EigenFacts factsFor(const CheckInput& in, const MeshRun& run, bool needSpectrum)
{
    const std::string kind = in.params.at("matrix").get<std::string>();
    return ch07::isComplexMatrix(kind) ? eigenFacts<Complex>(in, run, kind, needSpectrum)
                                       : eigenFacts<double>(in, run, kind, needSpectrum);
}

// The Coding 9 part: a unit vector that is an eigenvector. Empty when fine.
std::string eigenvectorProblem(const EigenFacts& f)
{
    if (std::abs(f.norm - 1.0) > 1e-6)
        return "the result has norm " + fmt(f.norm) +
               "; smallestEig returns a unit vector (normalize y after every solve, y ← y / |y|).";
    if (!(f.residual <= f.threshold))
        return "the result is not an eigenvector: ‖A y − (yᴴ A y) y‖ = " + fmt(f.residual) +
               ", more than the tolerance " + fmt(f.threshold) +
               " (relative to the largest entry of A). Iterate until the residual is below the tolerance.";
    return {};
}

CheckOutcome smallestEigEigenvector(const CheckInput& in, const MeshRun& run)
{
    const EigenFacts f = factsFor(in, run, false);
    const std::string problem = eigenvectorProblem(f);
    if (!problem.empty()) return CheckOutcome::fail(problem);
    return CheckOutcome::pass("unit eigenvector, yᴴAy = " + fmt(f.rayleigh) + ", residual " + fmt(f.residual));
}

CheckOutcome smallestEigNontrivial(const CheckInput& in, const MeshRun& run)
{
    const EigenFacts f = factsFor(in, run, true);
    std::string problem = eigenvectorProblem(f);
    if (!problem.empty()) return CheckOutcome::fail(problem);
    if (f.meanTimesRootN > 1e-8) {
        const double cosine = f.meanTimesRootN / f.norm;
        return CheckOutcome::fail(
            "⟨y, 1⟩ / √n = " + fmt(f.meanTimesRootN) +
            (cosine > 0.99 ? " (y is the constant vector, eigenvalue 0)" : "") +
            ": the result must be orthogonal to the constants. Subtract the mean of y after every solve (Coding 11).");
    }
    const double lambda1 = f.spectrum.at(1);
    if (std::abs(f.rayleigh - lambda1) > 1e-6 * std::abs(lambda1) + f.threshold) {
        int rank = 0;
        while (rank + 1 < static_cast<int>(f.spectrum.size()) &&
               f.spectrum[static_cast<std::size_t>(rank)] < f.rayleigh - 1e-9 * std::abs(lambda1))
            ++rank;
        return CheckOutcome::fail(
            "the result is an eigenvector of eigenvalue yᴴ A y = " + fmt(f.rayleigh) + " (number " +
            std::to_string(rank) +
            " in ascending order), but the smallest eigenvalue on vectors orthogonal to the constants is " +
            fmt(lambda1) +
            ". The inverse power method converges to the smallest one: solve with A, do not multiply by it.");
    }
    return CheckOutcome::pass("yᴴAy = " + fmt(f.rayleigh) + " = λ₁, ⟨y, 1⟩ ≈ 0");
}

CheckOutcome smallestEigFactorOnce(const CheckInput& in, const MeshRun& run)
{
    const EigenFacts f = factsFor(in, run, false);
    const std::string problem = eigenvectorProblem(f);
    if (!problem.empty()) return CheckOutcome::fail(problem);
    if (f.factorizations == 1) return CheckOutcome::pass("one factorization");
    if (f.factorizations == 0)
        return CheckOutcome::fail(
            "smallestEig built no SparseFactor: prefactor A (shifted) with SparseFactor<T>::build and solve with "
            "backsolve.");
    return CheckOutcome::fail(
        "smallestEig factored its matrix " + std::to_string(f.factorizations) +
        " times; factor once with SparseFactor<T>::build before the loop and call backsolve in it (Coding 13).");
}

CheckOutcome smallestEigGivesUp(const CheckInput& in, const MeshRun& run)
{
    const std::string& outcome = run.data.text("outcome");
    if (outcome.rfind("threw", 0) == 0) return CheckOutcome::pass(outcome);
    const EigenFacts f = factsFor(in, run, false);
    const int maxIterations = in.params.value("max_iterations", 2);
    return CheckOutcome::fail(
        "with maxIterations = " + std::to_string(maxIterations) +
        " on a matrix whose two smallest nontrivial eigenvalues differ by 1e-6, smallestEig returned a vector with "
        "residual " + fmt(f.residual) + " (tolerance " + fmt(f.threshold) +
        ") instead of throwing LinearAlgebraError: a result that is not an eigenvector must not be returned.");
}

// ---- Coding 12: the flattening ---------------------------------------------------------

std::vector<Vector2> flattenedTexcoords(const MeshRun& run)
{
    const DenseMatrix<double>& uv = run.data.dense("texcoords");
    if (uv.rows() != run.mesh->nVertices() || uv.cols() != 2)
        throw std::invalid_argument("the texcoords are " + std::to_string(uv.rows()) + "x" + std::to_string(uv.cols()));
    std::vector<Vector2> out;
    for (Eigen::Index i = 0; i < uv.rows(); ++i) out.emplace_back(uv(i, 0), uv(i, 1));
    return out;
}

// Empty when update() set hasTexcoords and the map is not a single point.
std::string flatteningProblem(const MeshRun& run, const std::vector<Vector2>& uv)
{
    const std::vector<int>& has = run.data.ints("has_texcoords");
    if (has.empty() || has[0] != 1) return "update() did not set mesh().hasTexcoords = true.";
    double spread = 0.0;
    for (const Vector2& t : uv) spread = std::max(spread, (t - uv[0]).norm());
    if (!(spread > 0.0))
        return "every vertex got the same texture coordinate " + fmt(uv[0].x()) + ", " + fmt(uv[0].y()) +
               ": the map collapsed to a point.";
    return {};
}

// True when all points lie on one line (up to rounding): the map has collapsed the surface.
bool collinear(const std::vector<Vector2>& uv)
{
    Vector2 mean = Vector2::Zero();
    for (const Vector2& t : uv) mean += t / static_cast<double>(uv.size());
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
    for (const Vector2& t : uv) covariance += (t - mean) * (t - mean).transpose();
    const Eigen::Vector2d spread = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance).eigenvalues();
    return spread[0] <= 1e-20 * spread[1];
}

const char* kCollinearWhy =
    " All texture coordinates lie on one line: both coordinates must come from the complex eigenvector, (Re z, Im z), "
    "and a real eigenvector (up to a phase) means the energy has no imaginary part: is the area term missing?";

CheckOutcome flatteningSimilarity(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    requireFlat(mesh, run.name);
    const std::vector<Vector2> uv = flattenedTexcoords(run);
    const std::string problem = flatteningProblem(run, uv);
    if (!problem.empty()) return CheckOutcome::fail(problem);
    std::vector<Vector2> xy;
    for (const Vector3& p : mesh.position) xy.emplace_back(p.x(), p.y());
    const SimilarityFit fit = fitSimilarity(xy, uv);
    if (fit.relativeMaxError() <= in.tolerance)
        return CheckOutcome::pass("a similarity with scale " + fmt(std::abs(fit.a)) + " and rotation " +
                                  fmt(std::arg(fit.a)) + " rad, relative error " + fmt(fit.relativeMaxError()));
    std::vector<Vector2> mirrored;
    for (const Vector2& t : uv) mirrored.emplace_back(t.x(), -t.y());
    std::string why;
    if (fitSimilarity(xy, mirrored).relativeMaxError() <= in.tolerance)
        why =
            " The map is the mirror image of the disk: texcoords must be (Re z, Im z), in that order, of the "
            "eigenvector z.";
    else if (collinear(uv))
        why = kCollinearWhy;
    return CheckOutcome::fail(
        "a flat disk must be flattened to itself up to rotation, uniform scale and translation, but vertex " +
        std::to_string(fit.worstPoint) + " lands " + fmt(fit.maxError) +
        " away from where the best such map puts it (" + fmt(fit.relativeMaxError()) +
        " of the map's size; tolerance " + fmt(in.tolerance) + ")." + why);
}

CheckOutcome flatteningOrientation(const CheckInput&, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const std::vector<Vector2> uv = flattenedTexcoords(run);
    const std::string problem = flatteningProblem(run, uv);
    if (!problem.empty()) return CheckOutcome::fail(problem);
    if (collinear(uv))
        return CheckOutcome::fail(std::string("every triangle is collapsed to a segment.") + kCollinearWhy);
    int reversed = 0, collapsed = 0, first = -1;
    for (Face f : mesh.faces()) {
        const HalfEdge h = f.halfedge();
        const Vector2 a = uv[static_cast<std::size_t>(h.vertex().index())];
        const Vector2 b = uv[static_cast<std::size_t>(h.next().vertex().index())];
        const Vector2 c = uv[static_cast<std::size_t>(h.next().next().vertex().index())];
        const double signedArea = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
        if (signedArea > 0.0) continue;
        if (first < 0) first = f.index();
        ++(signedArea < 0.0 ? reversed : collapsed);
    }
    if (first < 0) return CheckOutcome::pass("every triangle keeps its orientation");
    const HalfEdge h = mesh.face(first).halfedge();
    const std::string corners = std::to_string(h.vertex().index()) + ", " + std::to_string(h.next().vertex().index()) +
                                ", " + std::to_string(h.next().next().vertex().index());
    std::string why;
    if (reversed == mesh.nFaces())
        why = " Every triangle is mirrored: the map reverses orientation. Texcoords (Im z, Re z) do that, and so does "
              "an energy whose area term is missing or has the wrong sign (then the anti-conformal z̄ is as good as z "
              "or better).";
    return CheckOutcome::fail(std::to_string(reversed) + " of " + std::to_string(mesh.nFaces()) +
                              " triangles are flipped and " + std::to_string(collapsed) +
                              " collapsed; the first is face " + std::to_string(first) + " (vertices " + corners +
                              "). A conformal map keeps every triangle counter-clockwise." + why);
}

CheckOutcome flatteningDistortion(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const std::vector<Vector2> uv = flattenedTexcoords(run);
    const std::string problem = flatteningProblem(run, uv);
    if (!problem.empty()) return CheckOutcome::fail(problem);
    VertexData<Vector2> map(uv.size(), Vector2::Zero());
    map.raw() = uv;
    const DistortionSummary d = summarizeDistortion(mesh, map);
    const double maxMean = in.params.at("max_mean").get<double>();
    const double maxWorst = in.params.value("max", std::numeric_limits<double>::infinity());
    const std::string figures = "mean quasi-conformal distortion " + fmt(d.meanDistortion) +
                                " (area-weighted; 1 is conformal), worst " + fmt(d.maxDistortion) + " at face " +
                                std::to_string(d.worstFace);
    if (d.flippedFaces > 0)
        return CheckOutcome::fail(std::to_string(d.flippedFaces) + " triangles are flipped or collapsed (first: face " +
                                  std::to_string(d.firstFlippedFace) + "), so the map is not conformal there.");
    if (d.meanDistortion > maxMean)
        return CheckOutcome::fail(figures + "; a conformal flattening of this mesh stays below " + fmt(maxMean) +
                                  " (the ratio of the singular values of each triangle's map).");
    if (d.maxDistortion > maxWorst)
        return CheckOutcome::fail(figures + "; no triangle of a conformal flattening of this mesh exceeds " +
                                  fmt(maxWorst) + ".");
    return CheckOutcome::pass(figures);
}

CheckOutcome flatteningFactorOnce(const CheckInput&, const MeshRun& run)
{
    const std::vector<int>& c = run.data.ints("factorizations");
    const int count = c.empty() ? -1 : c[0];
    if (count == 1) return CheckOutcome::pass("one factorization");
    return CheckOutcome::fail("flattening factored a matrix " + std::to_string(count) +
                              " times; the inverse power method needs one factorization of the energy, reused by every "
                              "backsolve (Coding 13).");
}

const std::vector<ParamSpec> kMatrixParam = {
    {"matrix", ParamType::String, true,
     "graph_laplacian | random_hermitian | known_real | known_complex | near_degenerate"},
    {"max_iterations", ParamType::Integer, false, "passed to smallestEig (default 1000)"},
    {"expect_failure", ParamType::Boolean, false, "record whether smallestEig threw instead of failing the test"}};

nlohmann::json matrixTaskParams(const nlohmann::json& params)
{
    ch07::isComplexMatrix(params.at("matrix").get<std::string>());  // validates the name
    return params;
}

}  // namespace

DEC_CHECK({"conformal_energy_dirichlet",
           "operators",
           "Re E_C is half the cotan Laplacian: −¼ (cot α + cot β) per edge, the row sums on the diagonal",
           {},
           MeshRequirement::DiskTopology,
           energyOperator,
           energyDirichlet,
           nullptr});
DEC_CHECK({"conformal_energy_area",
           "operators",
           "Im E_C is the signed-area term: +1/4 at (a, b) and −1/4 at (b, a) for each counter-clockwise boundary edge "
           "a→b, 0 elsewhere",
           {},
           MeshRequirement::DiskTopology,
           energyOperator,
           energyArea,
           nullptr});
DEC_CHECK({"conformal_energy_flat_identity",
           "operators",
           "on a flat disk E_C z = 0 for the identity z = x + iy (zero conformal energy), and z̄ᴴ E_C z̄ = 2·area",
           {},
           MeshRequirement::DiskTopology,
           energyOperator,
           energyFlatIdentity,
           nullptr});
DEC_CHECK({"residual_values",
           "ch07.residual",
           "residual(A, x) = A x − (xᴴ A x) x for seeded unit vectors and an exact eigenvector",
           {{"matrix", ParamType::String, true, "graph_laplacian | random_hermitian | known_real | known_complex"}},
           MeshRequirement::Any,
           matrixTaskParams,
           residualCheck,
           nullptr});
DEC_CHECK({"smallest_eig_eigenvector", "ch07.smallest_eig",
           "smallestEig returns a unit eigenvector (relative residual below the tolerance)", kMatrixParam,
           MeshRequirement::Any, matrixTaskParams, smallestEigEigenvector, nullptr});
DEC_CHECK({"smallest_eig_nontrivial", "ch07.smallest_eig",
           "smallestEig returns the eigenvector of the smallest eigenvalue orthogonal to the constants", kMatrixParam,
           MeshRequirement::Any, matrixTaskParams, smallestEigNontrivial, nullptr});
DEC_CHECK({"smallest_eig_factor_once", "ch07.smallest_eig",
           "smallestEig factors its matrix exactly once (and still returns an eigenvector)", kMatrixParam,
           MeshRequirement::Any, matrixTaskParams, smallestEigFactorOnce, nullptr});
DEC_CHECK({"smallest_eig_gives_up", "ch07.smallest_eig",
           "smallestEig throws when maxIterations runs out before convergence (run with expect_failure and a "
           "near_degenerate matrix)",
           kMatrixParam, MeshRequirement::Any, matrixTaskParams, smallestEigGivesUp, nullptr});
DEC_CHECK({"flattening_similarity",
           "ch07.flatten",
           "a flat disk is flattened to itself up to rotation, uniform scale and translation",
           {},
           MeshRequirement::DiskTopology,
           nullptr,
           flatteningSimilarity,
           nullptr});
DEC_CHECK({"flattening_orientation",
           "ch07.flatten",
           "no triangle of the flattening is flipped or collapsed",
           {},
           MeshRequirement::DiskTopology,
           nullptr,
           flatteningOrientation,
           nullptr});
DEC_CHECK({"flattening_distortion",
           "ch07.flatten",
           "the area-weighted mean quasi-conformal distortion (σ_max/σ_min per triangle) stays below params.max_mean",
           {{"max_mean", ParamType::Number, true, "bound on the area-weighted mean of σ_max/σ_min"},
            {"max", ParamType::Number, false, "bound on the worst triangle"}},
           MeshRequirement::DiskTopology,
           nullptr,
           flatteningDistortion,
           nullptr});
DEC_CHECK({"flattening_factor_once",
           "ch07.flatten",
           "the flattening factors one matrix, once",
           {},
           MeshRequirement::DiskTopology,
           nullptr,
           flatteningFactorOnce,
           nullptr});

}  // namespace dec::grader
