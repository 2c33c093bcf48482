// Chapter 8 checks: DEC operators, Hodge decomposition, tree-cotree, harmonic bases, Gauss
// curvature, the period matrix and trivial connections. Everything a check compares against is
// computed here from the mesh (framework code and the conventions of dec/OneForms.h), or
// regenerated from the test's seed (grader/tasks/ch08_inputs.h); nothing a runner reports is
// trusted beyond being the answer under test.

#include "../tasks/ch08_inputs.h"

#include "IndependentHomology.h"
#include "MessageText.h"

#include <grader/Check.h>

#include <dec/OneForms.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>
#include <queue>
#include <sstream>

namespace dec::grader {
namespace {

// ---- small helpers -------------------------------------------------------------------------------

double maxAbs(const DenseVector<double>& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

// The entry of largest magnitude and its index.
Eigen::Index argMaxAbs(const DenseVector<double>& x)
{
    Eigen::Index i = 0;
    if (x.size()) x.cwiseAbs().maxCoeff(&i);
    return i;
}

// A column of values with one entry per element of a kind; RunnerDataError when the size is off.
DenseVector<double> vectorOf(const RunnerData& data, const std::string& name, long size, const char* element)
{
    const DenseMatrix<double>& m = data.dense(name);
    if (m.cols() != 1 || m.rows() != size)
        throw RunnerDataError("'" + name + "' is " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()) +
                              ", expected one value per " + element + " (" + std::to_string(size) + ")");
    return m.col(0);
}

// Columns of an |E| x n matrix as 1-forms.
std::vector<DenseVector<double>> formsOf(const RunnerData& data, const std::string& name, const Mesh& mesh)
{
    const DenseMatrix<double>& m = data.dense(name);
    if (m.rows() != mesh.nEdges() && m.cols() > 0)
        throw RunnerDataError("'" + name + "' has " + std::to_string(m.rows()) + " rows, expected one per edge (" +
                              std::to_string(mesh.nEdges()) + ")");
    std::vector<DenseVector<double>> forms;
    for (Eigen::Index j = 0; j < m.cols(); ++j) forms.emplace_back(m.col(j));
    return forms;
}

// The runner's dual loops, validated: every halfedge exists and each loop is closed.
struct Loops {
    std::vector<DualLoop> loops;
    std::string problem;
};

Loops loopsOf(const RunnerData& data, const Mesh& mesh)
{
    Loops result;
    const std::vector<int>& lengths = data.ints("generator_lengths");
    const std::vector<int>& halfedges = data.ints("generator_halfedges");
    std::size_t at = 0;
    for (std::size_t i = 0; i < lengths.size(); ++i) {
        if (lengths[i] < 0 || at + static_cast<std::size_t>(lengths[i]) > halfedges.size()) {
            result.problem = "the generator list is inconsistent (generator " + std::to_string(i) + ")";
            return result;
        }
        DualLoop loop;
        for (int k = 0; k < lengths[i]; ++k) {
            const int h = halfedges[at++];
            if (h < 0 || h >= mesh.nHalfEdges()) {
                result.problem = "generator " + std::to_string(i) + " names halfedge " + std::to_string(h) +
                                 ", which does not exist";
                return result;
            }
            loop.push_back(mesh.halfedge(h));
        }
        const std::string why = dualLoopProblem(mesh, loop);
        if (!why.empty()) {
            result.problem = "generator " + std::to_string(i) + " is not a closed dual loop: " + why;
            return result;
        }
        result.loops.push_back(std::move(loop));
    }
    if (at != halfedges.size()) result.problem = "the generator list has halfedges left over";
    return result;
}

// The judge's own operators, from the definitions.
double cotanOpposite(HalfEdge h)
{
    if (h.onBoundary()) return 0.0;
    const Vector3& c = h.next().tipVertex().position();
    const Vector3 u = h.vertex().position() - c, w = h.tipVertex().position() - c;
    return u.dot(w) / u.cross(w).norm();
}
double cotanWeight(Edge e) { return 0.5 * (cotanOpposite(e.halfedge()) + cotanOpposite(e.halfedge().flip())); }
double faceArea(Face f)
{
    const HalfEdge h = f.halfedge();
    return 0.5 * h.vector().cross(h.next().vector()).norm();
}
double barycentricDualArea(Vertex v)
{
    double sum = 0.0;
    for (Face f : v.adjacentFaces())
        if (!f.isBoundary()) sum += faceArea(f);
    return sum / 3.0;
}
double angleDefect(Vertex v)
{
    double angles = 0.0;
    for (HalfEdge h : v.outgoing()) {
        if (h.onBoundary()) continue;
        const Vector3 u = h.vector(), w = -h.next().next().vector();
        angles += std::atan2(u.cross(w).norm(), u.dot(w));
    }
    return (v.onBoundary() ? PI : 2.0 * PI) - angles;
}
DenseVector<double> star1Diagonal(const Mesh& m)
{
    DenseVector<double> s(m.nEdges());
    for (Edge e : m.edges()) s[e.index()] = cotanWeight(e);
    return s;
}
// d1 w: circulation around each real face.
DenseVector<double> applyD1(const Mesh& m, const DenseVector<double>& w)
{
    DenseVector<double> out = DenseVector<double>::Zero(m.nFaces());
    for (Face f : m.faces())
        for (HalfEdge h : f.halfedges()) out[f.index()] += orientationSign(h) * w[h.edge().index()];
    return out;
}
// d0 a and d0^T w.
DenseVector<double> applyD0(const Mesh& m, const DenseVector<double>& a)
{
    DenseVector<double> out(m.nEdges());
    for (Edge e : m.edges()) out[e.index()] = a[e.halfedge().tipVertex().index()] - a[e.halfedge().vertex().index()];
    return out;
}
DenseVector<double> applyD0Transpose(const Mesh& m, const DenseVector<double>& w)
{
    DenseVector<double> out = DenseVector<double>::Zero(m.nVertices());
    for (Edge e : m.edges()) {
        out[e.halfedge().tipVertex().index()] += w[e.index()];
        out[e.halfedge().vertex().index()] -= w[e.index()];
    }
    return out;
}
// The codifferential's numerator d0^T star1 w (zero exactly when w is co-closed).
DenseVector<double> coclosedness(const Mesh& m, const DenseVector<double>& w)
{
    return applyD0Transpose(m, star1Diagonal(m).cwiseProduct(w));
}

// Scales for residuals: the largest sum of |terms| that d0^T star1 w (per vertex) or d1 w (per face)
// adds up, so "zero" means small against the numbers that cancelled.
double coclosednessScale(const Mesh& m, const DenseVector<double>& w)
{
    const DenseVector<double> star1 = star1Diagonal(m);
    DenseVector<double> out = DenseVector<double>::Zero(m.nVertices());
    for (Edge e : m.edges()) {
        const double t = std::abs(star1[e.index()] * w[e.index()]);
        out[e.halfedge().tipVertex().index()] += t;
        out[e.halfedge().vertex().index()] += t;
    }
    return std::max(maxAbs(out), 1e-300);
}
double closednessScale(const Mesh& m, const DenseVector<double>& w)
{
    return std::max(maxAbs(applyD1(m, w.cwiseAbs())), 1e-300);
}

// Star1 on |w| and |v|: a positive scale for inner products even where star1 has negative entries.
double absEnergy(const Mesh& m, const DenseVector<double>& w) { return w.cwiseAbs2().dot(star1Diagonal(m).cwiseAbs()); }

// Fails unless there are 2g loops (or forms).
std::string countProblem(const Mesh& m, std::size_t count, const char* what)
{
    const std::size_t want = static_cast<std::size_t>(2 * m.genus());
    if (count == want) return {};
    return "there are " + std::to_string(count) + " " + what + ", but a closed surface of genus " +
           std::to_string(m.genus()) + " has exactly 2g = " + std::to_string(want);
}

// ---- Coding 14-15: operators, entry by entry ----------------------------------------------------

CheckOutcome operatorEntries(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const std::string op = in.params.at("operator").get<std::string>();
    const bool complex = in.params.value("complex", false);
    SparseMatrix<double> A;
    if (complex) {
        const SparseMatrix<Complex>& C = run.data.sparseComplex("A");
        const SparseMatrix<double> imaginary = C.imag();
        for (int k = 0; k < imaginary.outerSize(); ++k)
            for (SparseMatrix<double>::InnerIterator it(imaginary, k); it; ++it)
                if (std::abs(it.value()) > in.tolerance)
                    return CheckOutcome::fail(op + "<Complex>(" + std::to_string(it.row()) + ", " +
                                              std::to_string(it.col()) + ") has imaginary part " + fmt(it.value()) +
                                              ": the operators' entries are real for every T");
        A = C.real();
    } else {
        A = run.data.sparse("A");
    }
    const std::string name = op + (complex ? "<Complex>" : "");
    auto shape = [&](long rows, long cols, const char* text) -> std::string {
        if (A.rows() == rows && A.cols() == cols) return {};
        return name + " is " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()) + "; it must be " + text +
               " = " + std::to_string(rows) + "x" + std::to_string(cols);
    };
    // Every stored nonzero must be an expected entry; the expected ones are compared one by one.
    auto onlyExpected = [&](auto expectedAt) -> std::string {
        for (int k = 0; k < A.outerSize(); ++k)
            for (SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
                if (it.value() != 0.0 && !expectedAt(static_cast<int>(it.row()), static_cast<int>(it.col())))
                    return name + "(" + std::to_string(it.row()) + ", " + std::to_string(it.col()) +
                           ") = " + fmt(it.value()) + " where the matrix must be zero";
        return {};
    };
    std::string problem;
    if (op == "d0") {
        if (!(problem = shape(m.nEdges(), m.nVertices(), "|E|x|V|")).empty()) return CheckOutcome::fail(problem);
        problem = onlyExpected([&](int e, int v) {
            const HalfEdge h = m.edge(e).halfedge();
            return h.vertex().index() == v || h.tipVertex().index() == v;
        });
        if (!problem.empty()) return CheckOutcome::fail(problem);
        for (Edge e : m.edges()) {
            const int tail = e.halfedge().vertex().index(), tip = e.halfedge().tipVertex().index();
            const double a = A.coeff(e.index(), tail), b = A.coeff(e.index(), tip);
            if (a != -1.0 || b != 1.0)
                return CheckOutcome::fail(
                    name + " row " + std::to_string(e.index()) + " has " + fmt(a) + " at the tail and " + fmt(b) +
                    " at the tip of " + edgeName(e) + "; it must be -1 at the tail and +1 at the tip" +
                    (a == 1.0 && b == -1.0 ? " (this edge is oriented backwards: use e.halfedge())" : ""));
        }
        return CheckOutcome::pass();
    }
    if (op == "d1") {
        if (!(problem = shape(m.nFaces(), m.nEdges(), "|F|x|E| (real faces only)")).empty())
            return CheckOutcome::fail(problem);
        problem = onlyExpected([&](int f, int e) {
            for (HalfEdge h : m.face(f).halfedges())
                if (h.edge().index() == e) return true;
            return false;
        });
        if (!problem.empty()) return CheckOutcome::fail(problem);
        for (Face f : m.faces())
            for (HalfEdge h : f.halfedges()) {
                const double want = orientationSign(h), got = A.coeff(f.index(), h.edge().index());
                if (got != want)
                    return CheckOutcome::fail(
                        name + "(" + std::to_string(f.index()) + ", " + std::to_string(h.edge().index()) +
                        ") = " + fmt(got) + " but face " + std::to_string(f.index()) + " runs " +
                        (want > 0 ? "along " : "against ") + edgeName(h.edge()) + ": it must be " + fmt(want));
            }
        return CheckOutcome::pass();
    }
    // Diagonal stars: the expected value of each diagonal entry, and what it is.
    long n = 0;
    std::function<double(int)> expected;
    std::function<std::string(int)> describe;
    if (op == "star0") {
        if (!(problem = shape(m.nVertices(), m.nVertices(), "|V|x|V|")).empty()) return CheckOutcome::fail(problem);
        n = m.nVertices();
        expected = [&](int i) { return barycentricDualArea(m.vertex(i)); };
        describe = [](int i) { return "vertex " + std::to_string(i) + "'s dual area (a third of its faces' areas)"; };
    } else if (op == "star1") {
        if (!(problem = shape(m.nEdges(), m.nEdges(), "|E|x|E|")).empty()) return CheckOutcome::fail(problem);
        n = m.nEdges();
        expected = [&](int i) { return cotanWeight(m.edge(i)); };
        describe = [&](int i) {
            return edgeName(m.edge(i)) + "'s cotan weight (cot a + cot b)/2" +
                   (m.edge(i).onBoundary() ? " (a boundary edge: one angle)" : "");
        };
    } else if (op == "star2") {
        if (!(problem = shape(m.nFaces(), m.nFaces(), "|F|x|F| (real faces only)")).empty())
            return CheckOutcome::fail(problem);
        n = m.nFaces();
        expected = [&](int i) { return 1.0 / faceArea(m.face(i)); };
        describe = [](int i) { return "one over face " + std::to_string(i) + "'s area"; };
    } else {
        throw std::invalid_argument("unknown operator '" + op + "'");
    }
    problem = onlyExpected([](int i, int j) { return i == j; });
    if (!problem.empty())
        return CheckOutcome::fail(problem + " (a diagonal Hodge star has entries on the diagonal only)");
    for (int i = 0; i < n; ++i) {
        const double want = expected(i), got = A.coeff(i, i);
        if (std::abs(got - want) > in.tolerance * std::max(1.0, std::abs(want))) {
            std::string extra;
            if (std::abs(got * want - 1.0) < 1e-6)
                extra = " (you have its reciprocal)";
            else if (std::abs(got - 2.0 * want) < 1e-9 * std::abs(want))
                extra = " (twice the right value: the 1/2?)";
            return CheckOutcome::fail(name + "(" + std::to_string(i) + ", " + std::to_string(i) + ") = " + fmt(got) +
                                      " but " + describe(i) + " is " + fmt(want) + extra);
        }
    }
    return CheckOutcome::pass();
}

// ---- Coding 16: Hodge decomposition --------------------------------------------------------------

struct HodgeResult {
    DenseVector<double> omega, exact, coexact, harmonic;
    double scale;  // max |omega|
};

// The judge's exact and coexact parts of the runner's potentials (delta beta = star1^-1 d1^T star2 beta).
HodgeResult hodgeParts(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    HodgeResult r;
    r.omega = ch08::randomOneForm(m, in.seed);
    const DenseVector<double> alpha = vectorOf(run.data, "alpha", m.nVertices(), "vertex");
    const DenseVector<double> beta = vectorOf(run.data, "beta", m.nFaces(), "face");
    r.harmonic = vectorOf(run.data, "gamma", m.nEdges(), "edge");
    r.exact = applyD0(m, alpha);
    DenseVector<double> star2beta(m.nFaces());
    for (Face f : m.faces()) star2beta[f.index()] = beta[f.index()] / faceArea(f);
    DenseVector<double> d1t = DenseVector<double>::Zero(m.nEdges());
    for (Face f : m.faces())
        for (HalfEdge h : f.halfedges()) d1t[h.edge().index()] += orientationSign(h) * star2beta[f.index()];
    r.coexact = d1t.cwiseQuotient(star1Diagonal(m));
    r.scale = std::max(maxAbs(r.omega), 1e-300);
    return r;
}

CheckOutcome hodgeExact(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const HodgeResult r = hodgeParts(in, run);
    // alpha solves d0^T star1 d0 alpha = d0^T star1 omega exactly when omega - d alpha is co-closed.
    const DenseVector<double> residual = coclosedness(m, r.omega - r.exact);
    const double reference = coclosednessScale(m, r.omega);
    const Eigen::Index v = argMaxAbs(residual);
    if (std::abs(residual[v]) > in.tolerance * reference)
        return CheckOutcome::fail("alpha does not solve d0^T star1 d0 alpha = d0^T star1 omega: at vertex " +
                                  std::to_string(v) + " the two sides differ by " + fmt(residual[v]) +
                                  " (their terms are up to " + fmt(reference) + ")");
    return CheckOutcome::pass("relative residual " + fmt(maxAbs(residual) / reference));
}

CheckOutcome hodgeCoexact(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const HodgeResult r = hodgeParts(in, run);
    // beta is right when d delta beta = d omega, i.e. omega - delta beta is closed.
    const DenseVector<double> residual = applyD1(m, r.omega - r.coexact);
    const double reference = closednessScale(m, r.omega);
    const Eigen::Index f = argMaxAbs(residual);
    if (std::abs(residual[f]) > in.tolerance * reference)
        return CheckOutcome::fail("beta does not solve d1 star1^-1 d1^T star2 beta = d1 omega: on face " +
                                  std::to_string(f) + " d(delta beta) differs from d(omega) by " + fmt(residual[f]) +
                                  " (omega's circulations add terms up to " + fmt(reference) + ")");
    return CheckOutcome::pass("relative residual " + fmt(maxAbs(residual) / reference));
}

CheckOutcome hodgeHarmonic(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const HodgeResult r = hodgeParts(in, run);
    const DenseVector<double> rest = r.omega - r.exact - r.coexact - r.harmonic;
    const Eigen::Index e = argMaxAbs(rest);
    if (std::abs(rest[e]) > in.tolerance * r.scale)
        return CheckOutcome::fail("omega - d alpha - delta beta - gamma is " + fmt(rest[e]) + " on " +
                                  edgeName(m.edge(static_cast<int>(e))) +
                                  ": gamma must be exactly what the exact and coexact parts leave of omega");
    const DenseVector<double> curl = applyD1(m, r.harmonic), div = coclosedness(m, r.harmonic);
    const double divScale = coclosednessScale(m, r.omega), curlScale = closednessScale(m, r.omega);
    if (maxAbs(curl) > in.tolerance * curlScale)
        return CheckOutcome::fail("the harmonic part is not closed: d1 gamma is " + fmt(curl[argMaxAbs(curl)]) +
                                  " on face " + std::to_string(argMaxAbs(curl)));
    if (maxAbs(div) > in.tolerance * divScale)
        return CheckOutcome::fail("the harmonic part is not co-closed: d0^T star1 gamma is " +
                                  fmt(div[argMaxAbs(div)]) + " at vertex " + std::to_string(argMaxAbs(div)));
    // Without handles or holes (2g + b - 1 = 0 on a connected surface) there is no harmonic part.
    const int dimension = m.isClosed() ? 2 * m.genus() : 2 * m.genus() + m.nBoundaryLoops() - 1;
    if (dimension == 0 && maxAbs(r.harmonic) > in.tolerance * r.scale)
        return CheckOutcome::fail("this surface has no harmonic 1-forms, but gamma reaches " + fmt(maxAbs(r.harmonic)) +
                                  " on " + edgeName(m.edge(static_cast<int>(argMaxAbs(r.harmonic)))));
    if (dimension > 0 && absEnergy(m, r.harmonic) < 1e-8 * absEnergy(m, r.omega))
        return CheckOutcome::fail("gamma is zero, but a random 1-form on a surface with " + std::to_string(dimension) +
                                  " independent harmonic forms has a harmonic part");
    return CheckOutcome::pass();
}

CheckOutcome hodgeOrthogonal(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const HodgeResult r = hodgeParts(in, run);
    const DenseVector<double> star1 = star1Diagonal(m);
    const double energy = absEnergy(m, r.omega);
    const struct {
        const char* name;
        const DenseVector<double>& a;
        const DenseVector<double>& b;
    } pairs[] = {{"exact and coexact", r.exact, r.coexact},
                 {"exact and harmonic", r.exact, r.harmonic},
                 {"coexact and harmonic", r.coexact, r.harmonic}};
    for (const auto& p : pairs) {
        const double product = p.a.dot(star1.cwiseProduct(p.b));
        if (std::abs(product) > in.tolerance * energy)
            return CheckOutcome::fail(std::string("the ") + p.name +
                                      " parts are not orthogonal: their star1 inner product is " + fmt(product) +
                                      " (omega's energy " + fmt(energy) + ")");
    }
    return CheckOutcome::pass();
}

CheckOutcome hodgeSolvers(const CheckInput&, const MeshRun& run)
{
    const std::vector<int>& f = run.data.ints("factorizations");
    if (f.size() != 4) throw RunnerDataError("'factorizations' must have 4 counts");
    if (f[0] != 1 || f[1] != 0)
        return CheckOutcome::fail(
            "computeZeroFormPotential made " + std::to_string(f[0]) + " Cholesky and " + std::to_string(f[1]) +
            " LU factorization(s); its system d0^T star1 d0 is symmetric positive (semi)definite: use one Cholesky "
            "(solvePositiveDefinite)");
    if (f[2] != 0 || f[3] != 1)
        return CheckOutcome::fail(
            "computeTwoFormPotential made " + std::to_string(f[2]) + " Cholesky and " + std::to_string(f[3]) +
            " LU factorization(s); its system d1 star1^-1 d1^T can be indefinite: use one LU (solveSquare)");
    return CheckOutcome::pass();
}

// ---- Coding 17: tree-cotree ------------------------------------------------------------------------

std::vector<HalfEdge> parentsOf(const RunnerData& data, const std::string& name, const Mesh& m, int count,
                                std::string& problem)
{
    const std::vector<int>& raw = data.ints(name);
    if (static_cast<int>(raw.size()) != count) {
        problem =
            "'" + name + "' has " + std::to_string(raw.size()) + " entries for " + std::to_string(count) + " elements";
        return {};
    }
    std::vector<HalfEdge> p;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] < -1 || raw[i] >= m.nHalfEdges()) {
            problem = "'" + name + "' entry " + std::to_string(i) + " names halfedge " + std::to_string(raw[i]) +
                      ", which does not exist";
            return {};
        }
        p.push_back(raw[i] < 0 ? HalfEdge() : m.halfedge(raw[i]));
    }
    return p;
}

CheckOutcome primalTree(const CheckInput&, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    std::string problem;
    const std::vector<HalfEdge> parent = parentsOf(run.data, "primal_parent", m, m.nVertices(), problem);
    if (!problem.empty()) return CheckOutcome::fail(problem);
    int edges = 0;
    for (Vertex v : m.vertices()) {
        const HalfEdge h = parent[static_cast<std::size_t>(v.index())];
        if (!h.isValid()) continue;
        ++edges;
        if (h.tipVertex() != v)
            return CheckOutcome::fail("primalParent[" + std::to_string(v.index()) + "] is halfedge " +
                                      std::to_string(h.index()) + ", which points to vertex " +
                                      std::to_string(h.tipVertex().index()) + ", not to the vertex itself");
    }
    if (edges != m.nVertices() - 1)
        return CheckOutcome::fail("the primal tree has " + std::to_string(edges) + " edges; a spanning tree of " +
                                  std::to_string(m.nVertices()) + " vertices has |V| - 1 = " +
                                  std::to_string(m.nVertices() - 1) + " (exactly one vertex, the root, has no parent)");
    // Following parents from every vertex reaches the root: no cycles.
    std::vector<int> state(static_cast<std::size_t>(m.nVertices()), 0);  // 0 unknown, 1 on the path, 2 reaches the root
    for (Vertex start : m.vertices()) {
        std::vector<int> path;
        int v = start.index();
        while (state[static_cast<std::size_t>(v)] == 0) {
            state[static_cast<std::size_t>(v)] = 1;
            path.push_back(v);
            const HalfEdge h = parent[static_cast<std::size_t>(v)];
            if (!h.isValid()) break;
            v = h.vertex().index();
        }
        if (state[static_cast<std::size_t>(v)] == 1 && parent[static_cast<std::size_t>(v)].isValid())
            return CheckOutcome::fail("following primalParent from vertex " + std::to_string(start.index()) +
                                      " goes round a cycle through vertex " + std::to_string(v) + ": it is not a tree");
        for (int p : path) state[static_cast<std::size_t>(p)] = 2;
    }
    return CheckOutcome::pass();
}

CheckOutcome dualCotree(const CheckInput& in, const MeshRun& run)
{
    const CheckOutcome primal = primalTree(in, run);
    if (!primal.passed) return CheckOutcome::fail("the primal tree is wrong: " + primal.message);
    const Mesh& m = *run.mesh;
    std::string problem;
    const std::vector<HalfEdge> vparent = parentsOf(run.data, "primal_parent", m, m.nVertices(), problem);
    const std::vector<HalfEdge> parent = parentsOf(run.data, "dual_parent", m, m.nFaces(), problem);
    if (!problem.empty()) return CheckOutcome::fail(problem);
    auto inPrimal = [&](Edge e) {
        const HalfEdge h = e.halfedge();
        return vparent[static_cast<std::size_t>(h.tipVertex().index())] == h ||
               vparent[static_cast<std::size_t>(h.vertex().index())] == h.flip();
    };
    int edges = 0;
    for (Face f : m.faces()) {
        const HalfEdge h = parent[static_cast<std::size_t>(f.index())];
        if (!h.isValid()) continue;
        ++edges;
        if (h.face() != f)
            return CheckOutcome::fail("dualParent[" + std::to_string(f.index()) + "] is halfedge " +
                                      std::to_string(h.index()) + " of face " + std::to_string(h.face().index()) +
                                      "; it must be a halfedge of face " + std::to_string(f.index()) +
                                      " (its dual runs from the parent into the face)");
        if (h.flip().onBoundary())
            return CheckOutcome::fail("dualParent[" + std::to_string(f.index()) + "] crosses a boundary edge");
        if (inPrimal(h.edge()))
            return CheckOutcome::fail("the cotree edge into face " + std::to_string(f.index()) + " crosses " +
                                      edgeName(h.edge()) + ", which is in the primal tree: the cotree must avoid it");
    }
    if (edges != m.nFaces() - 1)
        return CheckOutcome::fail("the dual cotree has " + std::to_string(edges) + " dual edges; a spanning tree of " +
                                  std::to_string(m.nFaces()) +
                                  " faces has |F| - 1 = " + std::to_string(m.nFaces() - 1));
    std::vector<int> state(static_cast<std::size_t>(m.nFaces()), 0);
    for (Face start : m.faces()) {
        std::vector<int> path;
        int f = start.index();
        while (state[static_cast<std::size_t>(f)] == 0) {
            state[static_cast<std::size_t>(f)] = 1;
            path.push_back(f);
            const HalfEdge h = parent[static_cast<std::size_t>(f)];
            if (!h.isValid()) break;
            f = h.flip().face().index();
        }
        if (state[static_cast<std::size_t>(f)] == 1 && parent[static_cast<std::size_t>(f)].isValid())
            return CheckOutcome::fail("following dualParent from face " + std::to_string(start.index()) +
                                      " goes round a cycle: it is not a tree");
        for (int p : path) state[static_cast<std::size_t>(p)] = 2;
    }
    return CheckOutcome::pass();
}

CheckOutcome generatorsValid(const CheckInput& in, const MeshRun& run)
{
    const CheckOutcome trees = dualCotree(in, run);
    if (!trees.passed) return CheckOutcome::fail("the trees are wrong: " + trees.message);
    const Mesh& m = *run.mesh;
    const Loops g = loopsOf(run.data, m);
    if (!g.problem.empty()) return CheckOutcome::fail(g.problem);
    const std::string count = countProblem(m, g.loops.size(), "generators");
    if (!count.empty()) return CheckOutcome::fail(count + " (one per edge in neither tree)");
    std::string problem;
    const std::vector<HalfEdge> vparent = parentsOf(run.data, "primal_parent", m, m.nVertices(), problem);
    const std::vector<HalfEdge> fparent = parentsOf(run.data, "dual_parent", m, m.nFaces(), problem);
    auto inPrimal = [&](Edge e) {
        const HalfEdge h = e.halfedge();
        return vparent[static_cast<std::size_t>(h.tipVertex().index())] == h ||
               vparent[static_cast<std::size_t>(h.vertex().index())] == h.flip();
    };
    auto inDual = [&](Edge e) {
        const HalfEdge h = e.halfedge();
        return fparent[static_cast<std::size_t>(h.face().index())] == h ||
               fparent[static_cast<std::size_t>(h.flip().face().index())] == h.flip();
    };
    std::vector<int> owner(static_cast<std::size_t>(m.nEdges()), -1);
    for (std::size_t i = 0; i < g.loops.size(); ++i) {
        int outside = -1, count = 0;
        for (HalfEdge h : g.loops[i]) {
            if (inPrimal(h.edge()))
                return CheckOutcome::fail(
                    "generator " + std::to_string(i) + " crosses " + edgeName(h.edge()) +
                    ", an edge of the primal tree: generators close through edges in neither tree");
            if (!inDual(h.edge())) {
                outside = h.edge().index();
                ++count;
            }
        }
        if (count != 1)
            return CheckOutcome::fail(
                "generator " + std::to_string(i) + " crosses " + std::to_string(count) +
                " edges outside both trees; each generator is one such edge closed up through the cotree");
        if (owner[static_cast<std::size_t>(outside)] >= 0)
            return CheckOutcome::fail("generators " + std::to_string(owner[static_cast<std::size_t>(outside)]) +
                                      " and " + std::to_string(i) + " both close through " + edgeName(m.edge(outside)));
        owner[static_cast<std::size_t>(outside)] = static_cast<int>(i);
    }
    return CheckOutcome::pass();
}

CheckOutcome generatorsBasis(const CheckInput&, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const Loops g = loopsOf(run.data, m);
    if (!g.problem.empty()) return CheckOutcome::fail(g.problem);
    const std::string count = countProblem(m, g.loops.size(), "generators");
    if (!count.empty()) return CheckOutcome::fail(count);
    if (g.loops.empty()) return CheckOutcome::pass();
    const auto primal = primalHomologyBasis(m);
    const DenseMatrix<double> M = intersectionMatrix(m, primal, g.loops);
    const double det = M.rows() == M.cols() ? M.determinant() : 0.0;
    if (std::abs(std::abs(det) - 1.0) > 1e-9)
        return CheckOutcome::fail(
            "the generators are not a basis of the homology: their intersection numbers with a basis of primal loops "
            "have determinant " +
            fmt(det) +
            " (a basis gives +-1; 0 means some generator is contractible or "
            "repeats another)");
    return CheckOutcome::pass();
}

// ---- Coding 18-19: closed forms and harmonic bases -----------------------------------------------

CheckOutcome closedForms(const CheckInput&, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const Loops g = loopsOf(run.data, m);
    if (!g.problem.empty()) return CheckOutcome::fail(g.problem);
    const std::vector<DenseVector<double>> forms = formsOf(run.data, "forms", m);
    if (forms.size() != g.loops.size())
        return CheckOutcome::fail(std::to_string(forms.size()) + " forms for " + std::to_string(g.loops.size()) +
                                  " generators");
    for (std::size_t i = 0; i < forms.size(); ++i) {
        const DenseVector<double> curl = applyD1(m, forms[i]);
        if (maxAbs(curl) != 0.0)
            return CheckOutcome::fail("the 1-form of generator " + std::to_string(i) + " is not closed: d1 of it is " +
                                      fmt(curl[argMaxAbs(curl)]) + " on face " + std::to_string(argMaxAbs(curl)) +
                                      " (mind the orientation of each crossing)");
        const DenseVector<double> chain = dualLoopChain(m, g.loops[i]);
        if ((forms[i] + chain).cwiseAbs().maxCoeff() == 0.0 && maxAbs(chain) > 0.0)
            return CheckOutcome::fail("the 1-form of generator " + std::to_string(i) +
                                      " has the opposite sign everywhere: +1 goes on edges "
                                      "crossed along their dual edge (orientationSign(h) = +1)");
        for (Edge e : m.edges())
            if (forms[i][e.index()] != chain[e.index()])
                return CheckOutcome::fail("the 1-form of generator " + std::to_string(i) + " is " +
                                          fmt(forms[i][e.index()]) + " on " + edgeName(e) +
                                          ", which the loop crosses " + fmt(chain[e.index()]) +
                                          " time(s) along its dual edge (net)");
    }
    return CheckOutcome::pass();
}

struct Bases {
    std::vector<DenseVector<double>> forms;
    std::string problem;
};

Bases basesOf(const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    Bases b;
    b.forms = formsOf(run.data, "bases", m);
    b.problem = countProblem(m, b.forms.size(), "harmonic 1-forms");
    for (std::size_t i = 0; b.problem.empty() && i < b.forms.size(); ++i)
        if (maxAbs(b.forms[i]) == 0.0) b.problem = "harmonic form " + std::to_string(i) + " is zero";
    return b;
}

CheckOutcome harmonicClosed(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const Bases b = basesOf(run);
    if (!b.problem.empty()) return CheckOutcome::fail(b.problem);
    for (std::size_t i = 0; i < b.forms.size(); ++i) {
        const DenseVector<double> curl = applyD1(m, b.forms[i]);
        if (maxAbs(curl) > in.tolerance * closednessScale(m, b.forms[i]))
            return CheckOutcome::fail("harmonic form " + std::to_string(i) + " is not closed: d1 of it is " +
                                      fmt(curl[argMaxAbs(curl)]) + " on face " + std::to_string(argMaxAbs(curl)));
    }
    return CheckOutcome::pass();
}

CheckOutcome harmonicCoclosed(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const Bases b = basesOf(run);
    if (!b.problem.empty()) return CheckOutcome::fail(b.problem);
    for (std::size_t i = 0; i < b.forms.size(); ++i) {
        const DenseVector<double> div = coclosedness(m, b.forms[i]);
        if (maxAbs(div) > in.tolerance * coclosednessScale(m, b.forms[i]))
            return CheckOutcome::fail("harmonic form " + std::to_string(i) + " is not co-closed: d0^T star1 of it is " +
                                      fmt(div[argMaxAbs(div)]) + " at vertex " + std::to_string(argMaxAbs(div)) +
                                      " (was its exact part d0 alpha subtracted?)");
    }
    return CheckOutcome::pass();
}

CheckOutcome harmonicIndependent(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const Bases b = basesOf(run);
    if (!b.problem.empty()) return CheckOutcome::fail(b.problem);
    if (b.forms.empty()) return CheckOutcome::pass();
    const DenseVector<double> star1 = star1Diagonal(m);
    const auto n = static_cast<Eigen::Index>(b.forms.size());
    DenseMatrix<double> gram(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
            gram(i, j) =
                b.forms[static_cast<std::size_t>(i)].dot(star1.cwiseProduct(b.forms[static_cast<std::size_t>(j)]));
    const Eigen::SelfAdjointEigenSolver<DenseMatrix<double>> eig(gram);
    const double lo = eig.eigenvalues().minCoeff(), hi = eig.eigenvalues().maxCoeff();
    const double limit = in.params.value("max_condition", 1e6);
    if (!(lo > 0.0) || hi / lo > limit)
        return CheckOutcome::fail(
            "the Gram matrix of the harmonic forms (star1 inner products) has eigenvalues from " + fmt(lo) + " to " +
            fmt(hi) + ": the forms are (nearly) linearly dependent, not a basis (condition limit " + fmt(limit) + ")");
    return CheckOutcome::pass("Gram condition number " + fmt(hi / lo));
}

CheckOutcome harmonicFactorOnce(const CheckInput&, const MeshRun& run)
{
    const std::vector<int>& f = run.data.ints("factorizations");
    if (f.size() != 2) throw RunnerDataError("'factorizations' must have 2 counts");
    if (f[0] != 1)
        return CheckOutcome::fail(
            "HarmonicBases::build made " + std::to_string(f[0]) +
            " factorizations; factor the Laplacian once (into `laplacian`) and backsolve per generator");
    if (f[1] != 1)
        return CheckOutcome::fail("after HarmonicBases::build the member `laplacian` is empty; Connection reuses it");
    return CheckOutcome::pass();
}

// ---- Coding 20: Gauss curvature --------------------------------------------------------------------

DenseVector<double> curvatureOf(const MeshRun& run) { return vectorOf(run.data, "K", run.mesh->nVertices(), "vertex"); }

CheckOutcome gaussBonnet(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const double total = curvatureOf(run).sum(), want = 2.0 * PI * m.eulerCharacteristic();
    if (std::abs(total - want) > in.tolerance * std::max(1.0, std::abs(want)))
        return CheckOutcome::fail("the total Gauss curvature is " + fmt(total) + " but Gauss-Bonnet says 2 pi chi = " +
                                  fmt(want) + " (chi = " + std::to_string(m.eulerCharacteristic()) + ")" +
                                  (m.isClosed() ? "" : "; boundary vertices count pi minus their angles"));
    return CheckOutcome::pass();
}

CheckOutcome angleDefects(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const DenseVector<double> K = curvatureOf(run);
    for (Vertex v : m.vertices()) {
        const double want = angleDefect(v);
        if (std::abs(K[v.index()] - want) > in.tolerance)
            return CheckOutcome::fail("vertex " + std::to_string(v.index()) +
                                      (v.onBoundary() ? " (on the boundary)" : "") + " has totalGaussCurvature " +
                                      fmt(K[v.index()]) + " but its angle defect " + (v.onBoundary() ? "pi" : "2 pi") +
                                      " - (sum of angles) is " + fmt(want));
    }
    return CheckOutcome::pass();
}

// ---- Coding 21: period matrix ------------------------------------------------------------------------

CheckOutcome periodMatrix(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const Loops g = loopsOf(run.data, m);
    if (!g.problem.empty()) return CheckOutcome::fail(g.problem);
    const std::vector<DenseVector<double>> xi = formsOf(run.data, "dual_bases", m);
    const DenseMatrix<double>& P = run.data.dense("period");
    const auto n = static_cast<Eigen::Index>(g.loops.size());
    if (P.rows() != n || P.cols() != n || static_cast<Eigen::Index>(xi.size()) != n)
        return CheckOutcome::fail("the period matrix is " + std::to_string(P.rows()) + "x" + std::to_string(P.cols()) +
                                  "; with " + std::to_string(n) + " generators it must be " + std::to_string(n) + "x" +
                                  std::to_string(n));
    double scale = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
            scale = std::max(
                scale, std::abs(integrate(g.loops[static_cast<std::size_t>(i)], xi[static_cast<std::size_t>(j)])));
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) {
            const double want = integrate(g.loops[static_cast<std::size_t>(i)], xi[static_cast<std::size_t>(j)]);
            if (std::abs(P(i, j) - want) > in.tolerance * std::max(1.0, scale))
                return CheckOutcome::fail(
                    "P(" + std::to_string(i) + ", " + std::to_string(j) + ") = " + fmt(P(i, j)) +
                    " but dual basis form " + std::to_string(j) + " integrates to " + fmt(want) + " along generator " +
                    std::to_string(i) +
                    " (row = generator, column = basis form; sum orientationSign(h) * xi_j[edge(h)])");
        }
    if (n > 0) {
        const Eigen::JacobiSVD<DenseMatrix<double>> svd(P);
        const double lo = svd.singularValues().minCoeff(), hi = svd.singularValues().maxCoeff();
        if (!(lo > 1e-8 * hi))
            return CheckOutcome::fail("the period matrix is singular (singular values " + fmt(lo) + " to " + fmt(hi) +
                                      ")");
    }
    return CheckOutcome::pass();
}

// ---- Coding 22: trivial connections ----------------------------------------------------------------

DenseVector<double> anglesOf(const MeshRun& run) { return vectorOf(run.data, "angles", run.mesh->nEdges(), "edge"); }

CheckOutcome connectionCells(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const DenseVector<double> phi = anglesOf(run);
    const VertexData<int> k = ch08::randomSingularities(m, in.seed);
    const DenseVector<double> cells = applyD0Transpose(m, phi);
    // Singular vertices first: a wrong sign shows there, not at whichever vertex absorbed the rest.
    std::vector<Vertex> order;
    for (Vertex v : m.vertices())
        if (k[v] != 0) order.push_back(v);
    for (Vertex v : m.vertices())
        if (k[v] == 0) order.push_back(v);
    for (Vertex v : order) {
        const double want = -angleDefect(v) + 2.0 * PI * k[v];
        if (std::abs(cells[v.index()] - want) > in.tolerance) {
            std::string extra;
            if (std::abs(cells[v.index()] + angleDefect(v) + 2.0 * PI * k[v]) < in.tolerance)
                extra = " (the singularity's sign is flipped)";
            else if (std::abs(cells[v.index()] - angleDefect(v) - 2.0 * PI * k[v]) < in.tolerance)
                extra = " (the curvature's sign is flipped)";
            return CheckOutcome::fail("around vertex " + std::to_string(v.index()) +
                                      " (index k = " + std::to_string(k[v]) +
                                      ", angle defect K = " + fmt(angleDefect(v)) + ") d0^T phi is " +
                                      fmt(cells[v.index()]) + " but must be -K + 2 pi k = " + fmt(want) + extra);
        }
    }
    return CheckOutcome::pass();
}

CheckOutcome connectionGenerators(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const DenseVector<double> phi = anglesOf(run);
    const Loops g = loopsOf(run.data, m);
    if (!g.problem.empty()) return CheckOutcome::fail(g.problem);
    const std::string count = countProblem(m, g.loops.size(), "generators");
    if (!count.empty()) return CheckOutcome::fail(count);
    const std::vector<int> turns = ch08::randomGeneratorTurns(g.loops.size(), in.seed);
    for (std::size_t i = 0; i < g.loops.size(); ++i) {
        const double want = levicivitaHolonomy(g.loops[i]) + 2.0 * PI * turns[i], got = integrate(g.loops[i], phi);
        if (std::abs(got - want) > in.tolerance)
            return CheckOutcome::fail("phi integrates to " + fmt(got) + " along generator " + std::to_string(i) +
                                      " but its target is " + fmt(want) + " (generatorTargets[" + std::to_string(i) +
                                      "])");
    }
    return CheckOutcome::pass();
}

CheckOutcome connectionField(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const DenseVector<double> phi = anglesOf(run);
    const FaceData<double> theta = connectionToFaceAngles(m, phi);
    const FaceData<Vector3> u = connectionToFaceVectors(m, phi);
    for (Face f : m.faces())
        if (std::abs(u[f].norm() - 1.0) > 1e-12)
            return CheckOutcome::fail("face " + std::to_string(f.index()) + " gets a vector of length " +
                                      fmt(u[f].norm()) + " (unreached?)");
    // Trivial: transporting across every dual edge, not only the tree's, agrees with the neighbour.
    for (Edge e : m.edges()) {
        const HalfEdge h = e.halfedge();
        const double mismatch =
            wrapAngle(theta[h.face()] - theta[h.flip().face()] - transportAngle(e) + phi[e.index()]);
        if (std::abs(mismatch) > in.tolerance)
            return CheckOutcome::fail("the field is not consistent across " + edgeName(e) + ": transported from face " +
                                      std::to_string(h.flip().face().index()) + " it differs from face " +
                                      std::to_string(h.face().index()) + "'s vector by " + fmt(mismatch) +
                                      " rad, so the connection is not trivial");
    }
    return CheckOutcome::pass();
}

CheckOutcome connectionSmoothest(const CheckInput& in, const MeshRun& run)
{
    const Mesh& m = *run.mesh;
    const DenseVector<double> phi = anglesOf(run);
    // No exact (dual) part: star1^-1 phi is a closed primal form (coexact = star1 d0 beta, harmonic = star1 gamma).
    const DenseVector<double> star1 = star1Diagonal(m);
    for (Eigen::Index e = 0; e < star1.size(); ++e)
        if (std::abs(star1[e]) < 1e-12 * star1.cwiseAbs().maxCoeff())
            throw std::invalid_argument("this check needs a mesh whose star1 has no zero entries (edge " +
                                        std::to_string(e) + ")");
    const DenseVector<double> curl = applyD1(m, phi.cwiseQuotient(star1));
    const double scale = closednessScale(m, phi.cwiseQuotient(star1));
    if (maxAbs(curl) > in.tolerance * scale)
        return CheckOutcome::fail(
            "phi is not the smoothest such connection: it has a part d1^T a in the null space of d0^T (on face " +
            std::to_string(argMaxAbs(curl)) + " d1 star1^-1 phi = " + fmt(curl[argMaxAbs(curl)]) +
            "); build it from star1 d0 betaTilde and the harmonic dual forms only");
    return CheckOutcome::pass();
}

CheckOutcome connectionNoRefactor(const CheckInput&, const MeshRun& run)
{
    const std::vector<int>& f = run.data.ints("factorizations");
    if (f.size() != 1) throw RunnerDataError("'factorizations' must have 1 count");
    if (f[0] != 0)
        return CheckOutcome::fail(
            "Connection::compute made " + std::to_string(f[0]) +
            " factorization(s); reuse harmonicBases.laplacian so moving a singularity costs one backsolve");
    return CheckOutcome::pass();
}

const std::vector<ParamSpec> kNoParams = {};

}  // namespace

DEC_CHECK({"ch08_operator_entries",
           "ch08.operator",
           "every entry of one DEC operator (d0, d1: exact +-1 with the documented orientation and sparsity; "
           "star0/1/2: diagonal, "
           "dual areas / cotan weights / inverse face areas)",
           {{"operator", ParamType::String, true, "d0 | d1 | star0 | star1 | star2"},
            {"complex", ParamType::Boolean, false, "build it with T = Complex (imaginary parts must be zero)"}},
           MeshRequirement::Any,
           nullptr,
           operatorEntries,
           nullptr});
DEC_CHECK({"ch08_hodge_exact", "ch08.hodge",
           "the 0-form potential solves d0^T star1 d0 alpha = d0^T star1 omega (random omega from the seed)", kNoParams,
           MeshRequirement::Any, nullptr, hodgeExact, nullptr});
DEC_CHECK({"ch08_hodge_coexact", "ch08.hodge",
           "the 2-form potential gives d(delta beta) = d omega (random omega from the seed)", kNoParams,
           MeshRequirement::Any, nullptr, hodgeCoexact, nullptr});
DEC_CHECK({"ch08_hodge_harmonic", "ch08.hodge",
           "gamma = omega - d alpha - delta beta, closed and co-closed, zero on surfaces without harmonic forms",
           kNoParams, MeshRequirement::Any, nullptr, hodgeHarmonic, nullptr});
DEC_CHECK({"ch08_hodge_orthogonal", "ch08.hodge", "the three parts are mutually orthogonal in the star1 inner product",
           kNoParams, MeshRequirement::Any, nullptr, hodgeOrthogonal, nullptr});
DEC_CHECK({"ch08_hodge_solvers", "ch08.hodge", "one Cholesky for the 0-form potential, one LU for the 2-form potential",
           kNoParams, MeshRequirement::Any, nullptr, hodgeSolvers, nullptr});
DEC_CHECK({"ch08_primal_tree", "ch08.treecotree", "a spanning tree of |V| - 1 primal edges", kNoParams,
           MeshRequirement::Closed,
           [](const nlohmann::json&) {
               return nlohmann::json{{"steps", 1}};
           },
           primalTree, nullptr});
DEC_CHECK({"ch08_dual_cotree", "ch08.treecotree", "a spanning tree of |F| - 1 dual edges crossing no primal tree edge",
           kNoParams, MeshRequirement::Closed,
           [](const nlohmann::json&) {
               return nlohmann::json{{"steps", 2}};
           },
           dualCotree, nullptr});
DEC_CHECK({"ch08_generators", "ch08.treecotree",
           "exactly 2g generators, closed dual loops, each closing through one edge in neither tree and crossing no "
           "primal tree edge",
           kNoParams, MeshRequirement::Closed,
           [](const nlohmann::json&) {
               return nlohmann::json{{"steps", 3}};
           },
           generatorsValid, nullptr});
DEC_CHECK({"ch08_generators_homology", "ch08.treecotree",
           "the generators form a basis of the first homology (intersection numbers with a primal basis have "
           "determinant +-1)",
           kNoParams, MeshRequirement::Closed,
           [](const nlohmann::json&) {
               return nlohmann::json{{"steps", 3}};
           },
           generatorsBasis, nullptr});
DEC_CHECK({"ch08_closed_forms", "ch08.closedforms",
           "each generator's 1-form is its crossing chain (+1 along a dual edge), hence closed", kNoParams,
           MeshRequirement::Closed, nullptr, closedForms, nullptr});
DEC_CHECK({"ch08_harmonic_closed", "ch08.harmonic", "2g harmonic forms, each closed (d1 gamma = 0)", kNoParams,
           MeshRequirement::Closed, nullptr, harmonicClosed, nullptr});
DEC_CHECK({"ch08_harmonic_coclosed", "ch08.harmonic", "2g harmonic forms, each co-closed (d0^T star1 gamma = 0)",
           kNoParams, MeshRequirement::Closed, nullptr, harmonicCoclosed, nullptr});
DEC_CHECK({"ch08_harmonic_independent",
           "ch08.harmonic",
           "2g harmonic forms with a well-conditioned star1 Gram matrix (any basis)",
           {{"max_condition", ParamType::Number, false, "largest allowed condition number (default 1e6)"}},
           MeshRequirement::Closed,
           nullptr,
           harmonicIndependent,
           nullptr});
DEC_CHECK({"ch08_harmonic_factor_once", "ch08.harmonic",
           "building the bases factors the Laplacian exactly once and keeps the factor", kNoParams,
           MeshRequirement::Closed, nullptr, harmonicFactorOnce, nullptr});
DEC_CHECK({"ch08_gauss_bonnet", "ch08.gauss", "the angle defects sum to 2 pi chi", kNoParams, MeshRequirement::Any,
           nullptr, gaussBonnet, nullptr});
DEC_CHECK({"ch08_angle_defects", "ch08.gauss", "each vertex's total Gauss curvature is its angle defect", kNoParams,
           MeshRequirement::Any, nullptr, angleDefects, nullptr});
DEC_CHECK({"ch08_period_matrix", "ch08.period", "P(i, j) = integral of dual basis form j along generator i, invertible",
           kNoParams, MeshRequirement::GenusAtLeastOne, nullptr, periodMatrix, nullptr});
DEC_CHECK({"ch08_connection_cells", "ch08.connection",
           "d0^T phi = -K + 2 pi k around every dual cell (random k from the seed)", kNoParams, MeshRequirement::Closed,
           nullptr, connectionCells, nullptr});
DEC_CHECK({"ch08_connection_generators", "ch08.connection",
           "phi integrates to each generator's target (random whole turns from the seed)", kNoParams,
           MeshRequirement::Closed, nullptr, connectionGenerators, nullptr});
DEC_CHECK({"ch08_connection_field", "ch08.connection",
           "the transported unit field is consistent across every dual edge (a trivial connection)", kNoParams,
           MeshRequirement::Closed, nullptr, connectionField, nullptr});
DEC_CHECK({"ch08_connection_smoothest", "ch08.connection",
           "phi has no part in the null space of d0^T (the smoothest trivial connection)", kNoParams,
           MeshRequirement::Closed, nullptr, connectionSmoothest, nullptr});
DEC_CHECK({"ch08_connection_no_refactor", "ch08.connection",
           "compute() reuses the factored Laplacian: no new factorization", kNoParams, MeshRequirement::Closed, nullptr,
           connectionNoRefactor, nullptr});

}  // namespace dec::grader
