// Checks of chapter 6: vertex indices, cotangents, areas, the cotan-Laplace matrix, the Poisson
// problem and mean curvature flow. Everything the judge compares against it computes itself
// from the mesh, by other means than the exercises (angles by atan2, areas face by face, the
// Laplacian assembled per corner); the generic matrix_expression check covers symmetry, the
// kernel, definiteness and the sparsity pattern through the operators "L" and "M".

#include "MessageText.h"

#include <grader/Check.h>
#include <grader/Plot.h>
#include <grader/Random.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace dec::grader {
namespace {

double degrees(double radians) { return radians * 180.0 / PI; }

// ---- the judge's own geometry --------------------------------------------------------------

// The angle at corner c of the triangle (c, a, b).
double cornerAngle(const Vector3& c, const Vector3& a, const Vector3& b)
{
    const Vector3 u = a - c, v = b - c;
    return std::atan2(u.cross(v).norm(), u.dot(v));
}

// The corner across from an interior halfedge: the tip of its next halfedge.
Vertex oppositeCorner(HalfEdge h) { return h.next().tipVertex(); }

double oppositeAngle(HalfEdge h)
{
    return cornerAngle(oppositeCorner(h).position(), h.vertex().position(), h.tipVertex().position());
}

double cotanOfAngle(double angle) { return std::cos(angle) / std::sin(angle); }

double triangleArea(Face f)
{
    const HalfEdge h = f.halfedge();
    return 0.5 * (h.vector().cross(h.next().vector())).norm();
}

// Dual areas, vertex order: a third of every real face to each of its corners.
DenseVector<double> barycentricAreas(const Mesh& mesh)
{
    DenseVector<double> a = DenseVector<double>::Zero(mesh.nVertices());
    for (Face f : mesh.faces()) {
        const double third = triangleArea(f) / 3.0;
        for (Vertex v : f.vertices()) a[v.index()] += third;
    }
    return a;
}

// The weight ½(cot α + cot β) of every edge (one angle on a boundary edge).
std::vector<double> edgeWeights(const Mesh& mesh)
{
    std::vector<double> w(static_cast<std::size_t>(mesh.nEdges()), 0.0);
    for (HalfEdge h : mesh.halfedges())
        if (!h.onBoundary()) w[static_cast<std::size_t>(h.edge().index())] += 0.5 * cotanOfAngle(oppositeAngle(h));
    return w;
}

// L in vertex order, positive semidefinite: L_ij = −w_ij, L_ii = Σ_j w_ij.
SparseMatrix<double> cotanLaplacian(const Mesh& mesh)
{
    const std::vector<double> w = edgeWeights(mesh);
    std::vector<Triplet<double>> t;
    for (Edge e : mesh.edges()) {
        const int i = e.halfedge().vertex().index(), j = e.halfedge().tipVertex().index();
        const double we = w[static_cast<std::size_t>(e.index())];
        t.emplace_back(i, j, -we);
        t.emplace_back(j, i, -we);
        t.emplace_back(i, i, we);
        t.emplace_back(j, j, we);
    }
    return fromTriplets<double>(mesh.nVertices(), mesh.nVertices(), t);
}

DenseVector<double> column(const RunnerData& data, const std::string& name, long size, const std::string& what)
{
    const DenseMatrix<double>& m = data.dense(name);
    if (m.cols() != 1 || m.rows() != size)
        throw RunnerDataError(what + " has " + std::to_string(m.rows()) + " values; expected " + std::to_string(size));
    return m.col(0);
}

DenseMatrix<double> positionsOf(const RunnerData& data, const std::string& name, const Mesh& mesh)
{
    const DenseMatrix<double>& f = data.dense(name);
    if (f.rows() != mesh.nVertices() || f.cols() != 3)
        throw RunnerDataError("'" + name + "' is " + std::to_string(f.rows()) + "x" + std::to_string(f.cols()) + ", expected |V|x3");
    return f;
}

// The same mesh with other vertex positions (rows of f).
Mesh withPositions(const Mesh& mesh, const DenseMatrix<double>& f)
{
    Mesh m = mesh;
    for (Vertex v : m.vertices()) m.position[v] = f.row(v.index()).transpose();
    return m;
}

double relativeError(double got, double expected) { return std::abs(got - expected) / std::max(1.0, std::abs(expected)); }

// "ratio r" when got ≈ r · expected for a telling r, else "".
std::string ratioDiagnosis(double got, double expected, const std::vector<std::pair<double, std::string>>& telling)
{
    if (std::abs(expected) < 1e-12) return {};
    const double r = got / expected;
    for (const auto& [ratio, meaning] : telling)
        if (std::abs(r - ratio) < 1e-6 * std::max(1.0, std::abs(ratio))) return " (" + fmt(r, 4) + " times the right value: " + meaning + ")";
    return {};
}

// ---- Coding 1 ------------------------------------------------------------------------------

CheckOutcome checkVertexIndex(const CheckInput&, const MeshRun& run)
{
    const std::vector<int>& index = run.data.ints("vertexIndex");
    const int n = run.mesh->nVertices();
    if (static_cast<int>(index.size()) != n)
        return CheckOutcome::fail("vertexIndex has " + std::to_string(index.size()) + " entries for " + std::to_string(n) +
                                  " vertices; size it to nVertices() first");
    std::vector<int> owner(static_cast<std::size_t>(n), -1);
    for (int v = 0; v < n; ++v) {
        const int i = index[static_cast<std::size_t>(v)];
        if (i < 0 || i >= n)
            return CheckOutcome::fail("vertex " + std::to_string(v) + " has index " + std::to_string(i) + ", outside 0.." + std::to_string(n - 1));
        if (owner[static_cast<std::size_t>(i)] >= 0)
            return CheckOutcome::fail("vertices " + std::to_string(owner[static_cast<std::size_t>(i)]) + " and " + std::to_string(v) +
                                      " both have index " + std::to_string(i) + "; every vertex needs a row of its own");
        owner[static_cast<std::size_t>(i)] = v;
    }
    return CheckOutcome::pass(std::to_string(n) + " distinct indices");
}

// ---- Coding 2 ------------------------------------------------------------------------------

CheckOutcome checkCotan(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const DenseVector<double> got = column(run.data, "cotan", mesh.nHalfEdges(), "the list of cotangents");
    int boundary = 0;
    for (HalfEdge h : mesh.halfedges()) {
        const double c = got[h.index()];
        const std::string which = "halfedge " + std::to_string(h.index()) + " (vertex " + std::to_string(h.vertex().index()) + " -> " +
                                  std::to_string(h.tipVertex().index()) + ")";
        if (h.onBoundary()) {
            ++boundary;
            if (c != 0.0)
                return CheckOutcome::fail(which + " lies on a boundary loop, where there is no opposite angle; cotan() must be 0 there, not " + fmt(c));
            continue;
        }
        const double angle = oppositeAngle(h), expected = cotanOfAngle(angle);
        if (relativeError(c, expected) <= in.tolerance) continue;
        std::string why;
        if (relativeError(-c, expected) <= in.tolerance) why = " The sign is flipped: with u, v the edge vectors leaving the corner, cot = (u . v) / |u x v|.";
        else if (relativeError(c, std::tan(angle)) <= in.tolerance) why = " That is the tangent, not the cotangent.";
        else
            for (HalfEdge other : {h.next(), h.next().next()})
                if (relativeError(c, cotanOfAngle(oppositeAngle(other))) <= in.tolerance)
                    why = " That is the cotangent of the angle at vertex " + std::to_string(oppositeCorner(other).index()) +
                          "; use the corner the halfedge does not touch.";
        return CheckOutcome::fail(which + ": cotan() = " + fmt(c) + ", but the angle opposite it (at vertex " +
                                  std::to_string(oppositeCorner(h).index()) + ") is " + fmt(degrees(angle), 5) + " degrees, whose cotangent is " +
                                  fmt(expected) + "." + why);
    }
    return CheckOutcome::pass(std::to_string(mesh.nHalfEdges() - boundary) + " interior and " + std::to_string(boundary) + " boundary halfedges");
}

// ---- Coding 3 ------------------------------------------------------------------------------

CheckOutcome checkFaceAreas(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const DenseVector<double> got = column(run.data, "faceArea", mesh.nFaces(), "the list of face areas");
    for (Face f : mesh.faces()) {
        const double expected = triangleArea(f);
        if (std::abs(got[f.index()] - expected) <= in.tolerance * std::max(expected, 1e-300)) continue;
        return CheckOutcome::fail("face " + std::to_string(f.index()) + ": area() = " + fmt(got[f.index()]) + ", but the triangle's area is " +
                                  fmt(expected) + ratioDiagnosis(got[f.index()], expected, {{2.0, "the area is half the length of the cross product"},
                                                                                           {-1.0, "an area is never negative"}}));
    }
    const DenseVector<double> boundary = column(run.data, "boundaryFaceArea", mesh.nBoundaryLoops(), "the list of boundary face areas");
    for (Eigen::Index k = 0; k < boundary.size(); ++k)
        if (boundary[k] != 0.0)
            return CheckOutcome::fail("boundary face " + std::to_string(mesh.nFaces() + k) + " (a virtual face standing for a boundary loop) has area() = " +
                                      fmt(boundary[k]) + "; it must be 0");
    return CheckOutcome::pass("total area " + fmt(got.sum()));
}

// The mesh names of a refinement study, in order.
std::vector<std::string> names(const std::vector<MeshRun>& runs)
{
    std::vector<std::string> out;
    for (const MeshRun& run : runs) out.push_back(run.name);
    return out;
}

// `outcome` with its convergence table attached (shown by `grade --plot`).
CheckOutcome withTable(CheckOutcome outcome, const nlohmann::json& table)
{
    outcome.measurements = table;
    return outcome;
}

CheckOutcome checkAreaConvergence(const CheckInput& in, const std::vector<MeshRun>& runs)
{
    const double minOrder = in.params.value("min_order", 1.8);
    std::vector<double> error, edge;
    for (const MeshRun& run : runs) {
        const double sum = column(run.data, "faceArea", run.mesh->nFaces(), "the list of face areas").sum();
        error.push_back(std::abs(4.0 * PI - sum));
        edge.push_back(run.mesh->meanEdgeLength());
    }
    const nlohmann::json table = convergenceMeasurements("Total area of refined icospheres", "mean edge length",
                                                         "|4 pi - total area|", 2.0, names(runs), edge, error);
    std::string orders;
    for (std::size_t k = 0; k + 1 < runs.size(); ++k) {
        const double order = std::log(error[k] / error[k + 1]) / std::log(edge[k] / edge[k + 1]);
        orders += (k ? ", " : "") + fmt(order, 3);
        if (!(order >= minOrder))
            return withTable(CheckOutcome::fail("the total area should approach 4 pi at order 2 in the edge length, but from " + runs[k].name + " to " +
                                                runs[k + 1].name + " its error went from " + fmt(error[k]) + " to " + fmt(error[k + 1]) + " (order " +
                                                fmt(order, 3) + ")"),
                             table);
    }
    return withTable(CheckOutcome::pass("measured orders " + orders), table);
}

CheckOutcome checkDualAreas(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const DenseVector<double> got = column(run.data, "dualArea", mesh.nVertices(), "the list of dual areas");
    const DenseVector<double> expected = barycentricAreas(mesh);
    for (Vertex v : mesh.vertices()) {
        const double g = got[v.index()], e = expected[v.index()];
        if (std::abs(g - e) <= in.tolerance * e) continue;
        return CheckOutcome::fail("vertex " + std::to_string(v.index()) + (v.onBoundary() ? " (on the boundary)" : "") + ": dualArea() = " + fmt(g) +
                                  ", but a third of the area of its " + std::to_string(v.degree() - (v.onBoundary() ? 1 : 0)) + " faces is " + fmt(e) +
                                  ratioDiagnosis(g, e, {{1.5, "one half instead of one third"}, {3.0, "the sum, not a third of it"}}));
    }
    const double total = got.sum(), area = mesh.totalArea();
    if (std::abs(total - area) > in.tolerance * area)
        return CheckOutcome::fail("the dual areas sum to " + fmt(total) + ", but the surface's area is " + fmt(area));
    return CheckOutcome::pass("dual areas sum to the total area " + fmt(area));
}

// ---- Coding 4 ------------------------------------------------------------------------------

// "30 and 45.5": the angles across from an edge, in degrees (one on a boundary edge).
std::string oppositeAnglesText(Edge e)
{
    std::string angles;
    for (HalfEdge s : {e.halfedge(), e.halfedge().flip()})
        if (!s.onBoundary()) angles += (angles.empty() ? "" : " and ") + fmt(degrees(oppositeAngle(s)), 5);
    return angles;
}

CheckOutcome checkLaplacianWeights(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const SparseMatrix<double>& L = run.data.sparse("L");
    const int n = mesh.nVertices();
    if (L.rows() != n || L.cols() != n)
        return CheckOutcome::fail("L is " + std::to_string(L.rows()) + "x" + std::to_string(L.cols()) + "; it must be |V|x|V| = " +
                                  std::to_string(n) + "x" + std::to_string(n));
    const std::vector<double> w = edgeWeights(mesh);
    const double scale = std::max(1.0, *std::max_element(w.begin(), w.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }));
    const double tol = in.tolerance * scale;
    int negative = 0;
    for (Edge e : mesh.edges()) {
        const HalfEdge h = e.halfedge();
        const int i = h.vertex().index(), j = h.tipVertex().index();
        const double we = w[static_cast<std::size_t>(e.index())];
        if (we < 0.0) ++negative;
        for (const auto& [r, c] : {std::pair<int, int>{i, j}, std::pair<int, int>{j, i}}) {
            const double got = L.coeff(r, c);
            if (std::abs(got + we) <= tol) continue;
            std::string why = ratioDiagnosis(got, -we, {{-1.0, "L is positive semidefinite, so L_ij = -(cot a + cot b)/2 off the diagonal"},
                                                        {2.0, "the weight is half the sum of the two cotangents"},
                                                        {0.5, "the factor 1/2 is applied twice"}});
            if (why.empty() && we < 0.0 && std::abs(got) <= tol)
                why = " (this edge has a negative weight because its opposite angles are obtuse; keep negative weights as they are)";
            if (why.empty() && e.onBoundary())
                why = " (a boundary edge: only the one real face contributes an angle; cotan() is 0 on the boundary side)";
            return CheckOutcome::fail("entry (" + std::to_string(r) + ", " + std::to_string(c) + ") of L, for the edge between vertices " +
                                      std::to_string(i) + " and " + std::to_string(j) + ", is " + fmt(got) + "; it must be -(cot a + cot b)/2 = " +
                                      fmt(-we) + " (opposite angles " + oppositeAnglesText(e) + " degrees)" + why);
        }
    }
    std::vector<double> diagonal(static_cast<std::size_t>(n), 0.0);
    for (Edge e : mesh.edges()) {
        diagonal[static_cast<std::size_t>(e.halfedge().vertex().index())] += w[static_cast<std::size_t>(e.index())];
        diagonal[static_cast<std::size_t>(e.halfedge().tipVertex().index())] += w[static_cast<std::size_t>(e.index())];
    }
    for (int i = 0; i < n; ++i) {
        const double got = L.coeff(i, i), expected = diagonal[static_cast<std::size_t>(i)];
        if (std::abs(got - expected) > tol)
            return CheckOutcome::fail("diagonal entry (" + std::to_string(i) + ", " + std::to_string(i) + ") of L is " + fmt(got) +
                                      "; it must be the sum of the weights of the edges at vertex " + std::to_string(i) + ", " + fmt(expected) +
                                      ratioDiagnosis(got, expected, {{-1.0, "the diagonal of the positive semidefinite L is positive"}}));
    }
    // Nothing else: every stored entry must be on the diagonal or on an edge.
    for (int k = 0; k < L.outerSize(); ++k)
        for (SparseMatrix<double>::InnerIterator it(L, k); it; ++it) {
            if (it.row() == it.col() || std::abs(it.value()) <= tol) continue;
            bool edge = false;
            for (Vertex u : mesh.vertex(static_cast<int>(it.row())).adjacentVertices()) edge = edge || u.index() == it.col();
            if (!edge)
                return CheckOutcome::fail("L has the entry (" + std::to_string(it.row()) + ", " + std::to_string(it.col()) + ") = " + fmt(it.value()) +
                                          ", but vertices " + std::to_string(it.row()) + " and " + std::to_string(it.col()) + " share no edge");
        }
    return CheckOutcome::pass(std::to_string(mesh.nEdges()) + " edge weights, " + std::to_string(negative) + " of them negative");
}

// ---- Coding 5 ------------------------------------------------------------------------------

// The density the runner used, regenerated from the seed (the same sequence as the task).
DenseVector<double> poissonDensity(const Mesh& mesh, const nlohmann::json& params, std::uint64_t seed)
{
    const std::string kind = params.value("density", std::string("random"));
    const double offset = params.value("offset", 0.0);
    DenseVector<double> rho(mesh.nVertices());
    Random random(seed);
    for (Vertex v : mesh.vertices()) {
        const Vector3& p = v.position();
        rho[v.index()] = (kind == "random" ? random.uniform(-1.0, 1.0) : p.x() * p.y() + (5.0 * p.z() * p.z() * p.z() - 3.0 * p.z())) + offset;
    }
    return rho;
}

// The exact potential of the "harmonic" density on the unit sphere: −Y_l / (l(l+1)).
double harmonicPotential(const Vector3& p) { return -p.x() * p.y() / 6.0 - (5.0 * p.z() * p.z() * p.z() - 3.0 * p.z()) / 12.0; }

double weightedMean(const DenseVector<double>& area, const DenseVector<double>& u) { return area.dot(u) / area.sum(); }

CheckOutcome checkPoissonResidual(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const DenseVector<double> phi = column(run.data, "phi", mesh.nVertices(), "phi");
    const DenseVector<double> rho = poissonDensity(mesh, in.params, in.seed);
    const DenseVector<double> area = barycentricAreas(mesh);
    const SparseMatrix<double> L = cotanLaplacian(mesh);
    const DenseVector<double> centred = rho.array() - weightedMean(area, rho);
    const DenseVector<double> b = -(area.asDiagonal() * centred);
    const DenseVector<double> Lphi = L * phi;
    const double relative = (Lphi - b).norm() / b.norm();
    if (relative <= in.tolerance) return CheckOutcome::pass("relative residual " + fmt(relative, 3));

    Eigen::Index worst = 0;
    (Lphi - b).cwiseAbs().maxCoeff(&worst);
    // What the solution does satisfy, if it is one of the usual slips.
    const std::vector<std::pair<DenseVector<double>, std::string>> slips = {
        {-(area.asDiagonal() * rho), "it solves L phi = -M rho: remove the area-weighted mean of rho first"},
        {area.asDiagonal() * centred, "it solves L phi = +M (rho - mean): with Delta = -M^-1 L the right-hand side is -M (rho - mean)"},
        {-centred, "it solves L phi = -(rho - mean): multiply by the dual areas M"},
        {DenseVector<double>(-rho), "it solves L phi = -rho: multiply by the dual areas and remove the mean"}};
    std::string diagnosis;
    for (const auto& [rhs, meaning] : slips) {
        const DenseVector<double> shifted = rhs.array() - rhs.mean();  // compare up to what L cannot produce
        if ((Lphi - shifted).norm() <= 1e-3 * shifted.norm()) diagnosis = "; " + meaning;
    }
    return CheckOutcome::fail("L phi + M (rho - mean rho) should vanish, but its norm is " + fmt(relative, 3) + " of the norm of M (rho - mean rho) " +
                              "(largest at vertex " + std::to_string(worst) + ": " + fmt(Lphi[worst]) + " instead of " + fmt(b[worst]) + ")" + diagnosis);
}

CheckOutcome checkPoissonMean(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const DenseVector<double> phi = column(run.data, "phi", mesh.nVertices(), "phi");
    const DenseVector<double> area = barycentricAreas(mesh);
    const double mean = weightedMean(area, phi), size = weightedMean(area, phi.cwiseAbs());
    if (std::abs(mean) <= in.tolerance * size) return CheckOutcome::pass("mean " + fmt(mean, 3));
    return CheckOutcome::fail("the area-weighted mean of phi is " + fmt(mean) + " (mean |phi| is " + fmt(size) +
                              "); shift phi by its mean so that the returned potential has mean 0" +
                              (std::abs(phi.mean()) <= in.tolerance * size ? " (its plain mean is 0: weight by the dual areas)" : ""));
}

CheckOutcome checkPoissonShift(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const DenseVector<double> phi = column(run.data, "phi", mesh.nVertices(), "phi");
    const DenseVector<double> shifted = column(run.data, "phiShifted", mesh.nVertices(), "phi for the shifted density");
    const double difference = (phi - shifted).cwiseAbs().maxCoeff(), size = phi.cwiseAbs().maxCoeff();
    if (difference <= in.tolerance * size) return CheckOutcome::pass();
    Eigen::Index worst = 0;
    (phi - shifted).cwiseAbs().maxCoeff(&worst);
    return CheckOutcome::fail("adding the constant " + fmt(in.params.at("shift").get<double>()) + " to rho changed phi at vertex " +
                              std::to_string(worst) + " from " + fmt(phi[worst]) + " to " + fmt(shifted[worst]) +
                              "; a constant density has no solution on a closed surface, so its constant part must be removed (rho - mean rho)");
}

CheckOutcome checkPoissonConvergence(const CheckInput& in, const std::vector<MeshRun>& runs)
{
    const double minOrder = in.params.value("min_order", 1.8);
    std::vector<double> error, edge;
    for (const MeshRun& run : runs) {
        const Mesh& mesh = *run.mesh;
        for (Vertex v : mesh.vertices())
            if (std::abs(v.position().norm() - 1.0) > 1e-9)
                throw std::invalid_argument(run.name + " is not inscribed in the unit sphere (vertex " + std::to_string(v.index()) + ")");
        const DenseVector<double> phi = column(run.data, "phi", mesh.nVertices(), "phi");
        const DenseVector<double> area = barycentricAreas(mesh);
        DenseVector<double> exact(mesh.nVertices());
        for (Vertex v : mesh.vertices()) exact[v.index()] = harmonicPotential(v.position());
        DenseVector<double> d = phi - exact;
        d.array() -= weightedMean(area, d);  // phi is determined up to a constant
        error.push_back(std::sqrt(d.dot(area.asDiagonal() * d)));
        edge.push_back(mesh.meanEdgeLength());
    }
    const nlohmann::json table = convergenceMeasurements("Poisson problem on refined unit icospheres", "mean edge length",
                                                         "area-weighted L2 error of phi", 2.0, names(runs), edge, error);
    std::string orders;
    for (std::size_t k = 0; k + 1 < runs.size(); ++k) {
        const double order = std::log(error[k] / error[k + 1]) / std::log(edge[k] / edge[k + 1]);
        orders += (k ? ", " : "") + fmt(order, 3);
        if (!(order >= minOrder))
            return withTable(CheckOutcome::fail("on the unit sphere phi should converge to -Y/(l(l+1)) at order 2 in the edge length, but from " + runs[k].name +
                                                " to " + runs[k + 1].name + " the area-weighted L2 error went from " + fmt(error[k]) + " to " + fmt(error[k + 1]) +
                                                " (order " + fmt(order, 3) + ", at least " + fmt(minOrder, 3) + " expected)"),
                             table);
    }
    return withTable(CheckOutcome::pass("L2 errors " + fmt(error.front(), 3) + " ... " + fmt(error.back(), 3) + ", measured orders " + orders), table);
}

// ---- Coding 6 ------------------------------------------------------------------------------

CheckOutcome checkFlowOperator(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const double h = in.params.at("h").get<double>();
    const SparseMatrix<double>& A = run.data.sparse("A");
    const int n = mesh.nVertices();
    if (A.rows() != n || A.cols() != n)
        return CheckOutcome::fail("A is " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()) + "; it must be |V|x|V|");
    const SparseMatrix<double> M = diagonal<double>(barycentricAreas(mesh)), L = cotanLaplacian(mesh);
    const SparseMatrix<double> expected = M + h * L;
    const double scale = maxAbs(expected);
    const SparseMatrix<double> difference = A - expected;
    if (maxAbs(difference) <= in.tolerance * scale) return CheckOutcome::pass();

    std::string diagnosis;
    const std::vector<std::pair<SparseMatrix<double>, std::string>> slips = {
        {M - h * L, "A = M - hL: backward Euler for df/dt = -M^-1 L f gives M + hL"},
        {identity<double>(n) + h * L, "A = I + hL: multiplying (I - h Delta) by M gives M + hL, with the dual areas on the diagonal"},
        {L + h * M, "A = L + hM: h multiplies L, not M"},
        {M + 2.0 * h * L, "A = M + 2hL: is L twice too large?"},
        {M + 0.5 * h * L, "A = M + hL/2: is L half as large as it should be?"}};
    for (const auto& [candidate, meaning] : slips)
        if (maxAbs(SparseMatrix<double>(A - candidate)) <= in.tolerance * scale) diagnosis = "; it equals " + meaning;
    double worst = 0.0;
    long wr = 0, wc = 0;
    for (int k = 0; k < difference.outerSize(); ++k)
        for (SparseMatrix<double>::InnerIterator it(difference, k); it; ++it)
            if (std::abs(it.value()) > worst) {
                worst = std::abs(it.value());
                wr = it.row();
                wc = it.col();
            }
    return CheckOutcome::fail("A(" + std::to_string(wr) + ", " + std::to_string(wc) + ") = " + fmt(A.coeff(wr, wc)) + ", but M + hL (h = " + fmt(h) +
                              ") has " + fmt(expected.coeff(wr, wc)) + " there" + diagnosis);
}

// ---- Coding 7 ------------------------------------------------------------------------------

int flowSteps(const CheckInput& in) { return in.params.value("steps", 1); }

CheckOutcome checkFlowStep(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const double h = in.params.at("h").get<double>();
    const DenseMatrix<double> f0 = positionsOf(run.data, "f0", mesh), f1 = positionsOf(run.data, "f1", mesh);
    const DenseVector<double> area = barycentricAreas(mesh);
    const SparseMatrix<double> L = cotanLaplacian(mesh);
    const SparseMatrix<double> A = diagonal<double>(area) + h * L;
    const DenseMatrix<double> rhs = area.asDiagonal() * f0;
    const double relative = (A * f1 - rhs).norm() / rhs.norm();
    if (relative <= in.tolerance) return CheckOutcome::pass("relative residual " + fmt(relative, 3));
    std::string diagnosis;
    if ((f1 - f0).norm() <= 1e-14 * f0.norm()) diagnosis = "; the positions did not change at all: write the solution back into position";
    else if (((identity<double>(mesh.nVertices()) + h * L) * f1 - f0).norm() <= 1e-6 * f0.norm())
        diagnosis = "; it solves (I + hL) f' = f: use M + hL and the right-hand side M f";
    else if ((A * f1 - f0).norm() <= 1e-6 * f0.norm()) diagnosis = "; it solves (M + hL) f' = f: the right-hand side is M f";
    else if (((diagonal<double>(area) - h * L) * f1 - rhs).norm() <= 1e-6 * rhs.norm()) diagnosis = "; it solves (M - hL) f' = M f: the sign of h is wrong";
    return CheckOutcome::fail("one step with h = " + fmt(h) + " should solve (M + hL) f' = M f with M and L from the starting positions; the residual is " +
                              fmt(relative, 3) + " of |M f|" + diagnosis);
}

struct Radii {
    double mean, spread;  // of the distances from the centroid; spread = (max − min) / mean
    double deviation;     // root-mean-square deviation from the mean, relative to the mean
};

Radii radii(const DenseMatrix<double>& f)
{
    const Eigen::RowVector3d centroid = f.colwise().mean();
    const DenseVector<double> r = (f.rowwise() - centroid).rowwise().norm();
    const double mean = r.mean();
    return {mean, (r.maxCoeff() - r.minCoeff()) / mean, std::sqrt((r.array() - mean).square().mean()) / mean};
}

CheckOutcome checkFlowSphere(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const double h = in.params.at("h").get<double>();
    const double maxSpread = in.params.value("max_spread", 0.01);
    double previousArea = mesh.totalArea(), radius = radii(positionsOf(run.data, "f0", mesh)).mean;
    for (int k = 1; k <= flowSteps(in); ++k) {
        const DenseMatrix<double> f = positionsOf(run.data, "f" + std::to_string(k), mesh);
        const double area = withPositions(mesh, f).totalArea();
        const Radii r = radii(f);
        const std::string step = "after step " + std::to_string(k) + " (h = " + fmt(h) + ")";
        if (!(area < previousArea))
            return CheckOutcome::fail(step + " the area went from " + fmt(previousArea) + " to " + fmt(area) + "; mean curvature flow must shrink it every step");
        if (!(r.spread <= maxSpread))
            return CheckOutcome::fail(step + " the distances of the vertices from the centre vary by " + fmt(100.0 * r.spread, 3) +
                                      "% of the radius; a sphere must stay round (at most " + fmt(100.0 * maxSpread, 3) + "%)");
        // Δf = −2f/r² on a sphere of radius r, so backward Euler gives r' = r / (1 + 2h/r²).
        radius /= 1.0 + 2.0 * h / (radius * radius);
        if (std::abs(r.mean - radius) > in.tolerance * radius)
            return CheckOutcome::fail(step + " the mean radius is " + fmt(r.mean) + "; backward Euler on a sphere (Delta f = -2f/r^2) predicts " +
                                      fmt(radius));
        previousArea = area;
    }
    return CheckOutcome::pass("radius " + fmt(radius, 4) + " after " + std::to_string(flowSteps(in)) + " steps");
}

CheckOutcome checkFlowSteps(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const int steps = flowSteps(in);
    const DenseMatrix<double> stepwise = positionsOf(run.data, "f" + std::to_string(steps), mesh);
    const DenseMatrix<double> once = positionsOf(run.data, "fAll", mesh);
    const double difference = (once - stepwise).norm() / stepwise.norm();
    if (difference <= in.tolerance) return CheckOutcome::pass();
    const DenseMatrix<double> first = positionsOf(run.data, "f1", mesh);
    return CheckOutcome::fail("computeImplicitMeanCurvatureFlow(h, " + std::to_string(steps) + ") differs from " + std::to_string(steps) +
                              " calls with steps = 1 (relative difference " + fmt(difference, 3) + ")" +
                              ((once - first).norm() <= 1e-12 * first.norm() ? "; it made only one step: loop `steps` times" : ""));
}

CheckOutcome checkFlowFactorizations(const CheckInput& in, const MeshRun& run)
{
    const int steps = flowSteps(in);
    const std::vector<int>& count = run.data.ints("factorizations");
    if (count.size() != 1) throw RunnerDataError("'factorizations' must hold one count");
    if (count[0] <= steps) return CheckOutcome::pass(std::to_string(count[0]) + " factorizations for " + std::to_string(steps) + " steps");
    return CheckOutcome::fail(std::to_string(steps) + " steps made " + std::to_string(count[0]) +
                              " sparse factorizations; factor M + hL once per step (SparseFactor) and solve x, y and z with it");
}

CheckOutcome checkFlowSmooths(const CheckInput& in, const MeshRun& run)
{
    const Mesh& mesh = *run.mesh;
    const double maxRatio = in.params.value("max_ratio", 0.5);
    const Radii before = radii(positionsOf(run.data, "f0", mesh));
    const Radii after = radii(positionsOf(run.data, "f" + std::to_string(flowSteps(in)), mesh));
    if (after.deviation <= maxRatio * before.deviation)
        return CheckOutcome::pass("roughness " + fmt(before.deviation, 3) + " -> " + fmt(after.deviation, 3));
    return CheckOutcome::fail("the roughness (rms deviation of the radius, relative) went from " + fmt(before.deviation, 3) + " to " +
                              fmt(after.deviation, 3) + "; the flow should remove at least " + fmt(100.0 * (1.0 - maxRatio), 3) + "% of it");
}

const ParamSpec kDensity{"density", ParamType::String, false, "random (default: uniform in [-1, 1] per vertex) or harmonic (xy + 5z^3 - 3z)"};
const ParamSpec kOffset{"offset", ParamType::Number, false, "a constant added to the density (default 0)"};
const ParamSpec kH{"h", ParamType::Number, true, "the time step"};
const ParamSpec kSteps{"steps", ParamType::Integer, false, "the number of steps (default 1)"};

}  // namespace

DEC_CHECK({"vertex_index", "ch06.indexVertices", "vertexIndex numbers the vertices 0..|V|-1, each once", {}, MeshRequirement::Any, nullptr,
           checkVertexIndex, nullptr});

DEC_CHECK({"cotan_angles", "ch06.cotan", "HalfEdge::cotan is the cotangent of the opposite angle (by atan2), 0 on boundary halfedges (relative tolerance)",
           {}, MeshRequirement::Any, nullptr, checkCotan, nullptr});

DEC_CHECK({"face_areas", "ch06.areas", "Face::area of every face (relative tolerance); 0 for boundary faces", {}, MeshRequirement::Any,
           [](const nlohmann::json&) { return nlohmann::json{{"dual", false}}; }, checkFaceAreas, nullptr});

DEC_CHECK({"area_convergence", "ch06.areas", "on refined unit icospheres the total face area approaches 4 pi at order >= min_order",
           {{"min_order", ParamType::Number, false, "the smallest acceptable order (default 1.8)"}}, MeshRequirement::Genus0Closed,
           [](const nlohmann::json&) { return nlohmann::json{{"dual", false}}; }, nullptr, checkAreaConvergence});

DEC_CHECK({"dual_areas", "ch06.areas", "Vertex::dualArea is a third of the incident face areas and they sum to the total area (relative tolerance)", {},
           MeshRequirement::Any, nullptr, checkDualAreas, nullptr});

DEC_CHECK({"laplacian_weights", "ch06.laplacian",
           "every entry of L: -(cot a + cot b)/2 on edges (angles by atan2), the weight sums on the diagonal, nothing elsewhere (tolerance times the largest weight)",
           {}, MeshRequirement::Any, nullptr, checkLaplacianWeights, nullptr});

DEC_CHECK({"poisson_residual", "ch06.poisson", "L phi + M (rho - mean rho) = 0 relative to |M (rho - mean rho)|, L and M computed by the judge",
           {kDensity, kOffset}, MeshRequirement::Any, nullptr, checkPoissonResidual, nullptr});

DEC_CHECK({"poisson_mean_zero", "ch06.poisson", "phi has area-weighted mean 0 (relative to the mean of |phi|)", {kDensity, kOffset}, MeshRequirement::Any,
           nullptr, checkPoissonMean, nullptr});

DEC_CHECK({"poisson_constant_shift", "ch06.poisson", "adding a constant to rho leaves phi unchanged (relative to max |phi|)",
           {kDensity, kOffset, {"shift", ParamType::Number, true, "the constant added to rho"}}, MeshRequirement::Any, nullptr, checkPoissonShift,
           nullptr});

DEC_CHECK({"poisson_convergence", "ch06.poisson",
           "on refined unit icospheres, phi for a spherical-harmonic density converges to -Y/(l(l+1)) in the area-weighted L2 norm at order >= min_order",
           {{"min_order", ParamType::Number, false, "the smallest acceptable order (default 1.8)"}}, MeshRequirement::Genus0Closed,
           [](const nlohmann::json&) { return nlohmann::json{{"density", "harmonic"}}; }, nullptr, checkPoissonConvergence});

DEC_CHECK({"flow_operator", "ch06.flowOperator", "A = M + hL, M and L computed by the judge (tolerance times the largest entry)", {kH},
           MeshRequirement::Any, nullptr, checkFlowOperator, nullptr});

DEC_CHECK({"flow_step", "ch06.flow", "one step solves (M + hL) f' = M f with M, L from the starting positions (relative residual)", {kH, kSteps},
           MeshRequirement::Any, nullptr, checkFlowStep, nullptr});

DEC_CHECK({"flow_sphere", "ch06.flow",
           "a sphere loses area every step, stays round within max_spread and shrinks by r' = r/(1 + 2h/r^2) per step (relative tolerance)",
           {kH, kSteps, {"max_spread", ParamType::Number, false, "largest (max - min)/mean of the radii (default 0.01)"}}, MeshRequirement::Genus0Closed,
           nullptr, checkFlowSphere, nullptr});

DEC_CHECK({"flow_steps", "ch06.flow", "computeImplicitMeanCurvatureFlow(h, N) equals N single steps (relative difference)", {kH, kSteps},
           MeshRequirement::Any, nullptr, checkFlowSteps, nullptr});

DEC_CHECK({"flow_factorizations", "ch06.flow", "at most one sparse factorization per step", {kH, kSteps}, MeshRequirement::Any, nullptr,
           checkFlowFactorizations, nullptr});

DEC_CHECK({"flow_smooths", "ch06.flow", "the relative rms deviation of the radius drops to at most max_ratio of its start", {kH, kSteps,
           {"max_ratio", ParamType::Number, false, "default 0.5"}}, MeshRequirement::Closed, nullptr, checkFlowSmooths, nullptr});

}  // namespace dec::grader
