// Runner tasks of chapter 6 (the cotan-Laplace operator, Poisson, mean curvature flow), and the
// named operators "L" and "M" for the generic matrix checks. Every result is stored in mesh
// element order (row i = vertex i), whatever numbering indexVertices chose; the numbering itself
// is stored as "vertexIndex".

#include <grader/Random.h>
#include <grader/Task.h>

#include <dec/LinearAlgebra.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace dec;
using grader::TaskContext;

// The vertex of each row, after checking that vertexIndex is a permutation of 0..|V|-1.
std::vector<int> vertexOfRow(const Mesh& mesh)
{
    const int n = mesh.nVertices();
    if (static_cast<int>(mesh.vertexIndex.size()) != n)
        throw std::runtime_error("vertexIndex has " + std::to_string(mesh.vertexIndex.size()) + " entries for " + std::to_string(n) +
                                 " vertices (Coding 1)");
    std::vector<int> vertex(static_cast<std::size_t>(n), -1);
    for (Vertex v : mesh.vertices()) {
        const int i = mesh.vertexIndex[v];
        if (i < 0 || i >= n) throw std::runtime_error("vertexIndex of vertex " + std::to_string(v.index()) + " is " + std::to_string(i) +
                                                      ", outside 0.." + std::to_string(n - 1) + " (Coding 1)");
        if (vertex[static_cast<std::size_t>(i)] >= 0)
            throw std::runtime_error("vertices " + std::to_string(vertex[static_cast<std::size_t>(i)]) + " and " + std::to_string(v.index()) +
                                     " share vertexIndex " + std::to_string(i) + " (Coding 1)");
        vertex[static_cast<std::size_t>(i)] = v.index();
    }
    return vertex;
}

// A |V|×|V| matrix numbered by vertexIndex, renumbered in vertex order.
SparseMatrix<double> inVertexOrder(const Mesh& mesh, const SparseMatrix<double>& A, const char* what)
{
    const int n = mesh.nVertices();
    if (A.rows() != n || A.cols() != n)
        throw std::runtime_error(std::string(what) + " is " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()) + "; it must be " +
                                 std::to_string(n) + "x" + std::to_string(n) + " (one row and column per vertex)");
    const std::vector<int> vertex = vertexOfRow(mesh);
    std::vector<Triplet<double>> t;
    t.reserve(static_cast<std::size_t>(A.nonZeros()));
    for (int k = 0; k < A.outerSize(); ++k)
        for (SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
            t.emplace_back(vertex[static_cast<std::size_t>(it.row())], vertex[static_cast<std::size_t>(it.col())], it.value());
    return fromTriplets<double>(n, n, t);
}

std::vector<double> dualAreas(const Mesh& mesh)
{
    std::vector<double> a;
    for (Vertex v : mesh.vertices()) a.push_back(v.dualArea());
    return a;
}

DenseMatrix<double> positions(const Mesh& mesh)
{
    DenseMatrix<double> f(mesh.nVertices(), 3);
    for (Vertex v : mesh.vertices()) f.row(v.index()) = v.position().transpose();
    return f;
}

double number(const TaskContext& t, const char* name, double fallback)
{
    return t.params.contains(name) ? t.params[name].get<double>() : fallback;
}

// The density of a Poisson test (the judge regenerates the same one from the seed):
//   "random"    uniform in [−1, 1] per vertex, plus `offset`
//   "harmonic"  xy + (5z³ − 3z), degrees 2 and 3, plus `offset`
VertexData<double> poissonDensity(const Mesh& mesh, const nlohmann::json& params, std::uint64_t seed)
{
    const std::string kind = params.value("density", std::string("random"));
    const double offset = params.value("offset", 0.0);
    VertexData<double> rho(static_cast<std::size_t>(mesh.nVertices()));
    grader::Random random(seed);
    for (Vertex v : mesh.vertices()) {
        const Vector3& p = v.position();
        if (kind == "random") rho[v] = random.uniform(-1.0, 1.0) + offset;
        else if (kind == "harmonic") rho[v] = p.x() * p.y() + (5.0 * p.z() * p.z() * p.z() - 3.0 * p.z()) + offset;
        else throw std::invalid_argument("unknown density '" + kind + "'");
    }
    return rho;
}

}  // namespace

DEC_RUNNER_TASK("ch06.indexVertices", [](TaskContext& t) {
    t.mesh.indexVertices();
    t.out.put("vertexIndex", t.mesh.vertexIndex.raw());
});

// Cotangent of every halfedge, boundary ones included.
DEC_RUNNER_TASK("ch06.cotan", [](TaskContext& t) {
    std::vector<double> cot;
    for (HalfEdge h : t.mesh.halfedges()) cot.push_back(h.cotan());
    t.out.put("cotan", cot);
});

// Face::area of every face (real ones, then the boundary faces) and Vertex::dualArea.
DEC_RUNNER_TASK("ch06.areas", [](TaskContext& t) {
    std::vector<double> faceArea, boundaryArea;
    for (Face f : t.mesh.faces()) faceArea.push_back(f.area());
    for (Face b : t.mesh.boundaries()) boundaryArea.push_back(b.area());
    t.out.put("faceArea", faceArea);
    t.out.put("boundaryFaceArea", boundaryArea);
    if (t.params.value("dual", true)) t.out.put("dualArea", dualAreas(t.mesh));
});

DEC_RUNNER_TASK("ch06.laplacian", [](TaskContext& t) {
    t.mesh.indexVertices();
    SparseMatrix<double> L;
    t.mesh.buildLaplacian(L);
    t.out.put("L", inVertexOrder(t.mesh, L, "L"));
    t.out.put("vertexIndex", t.mesh.vertexIndex.raw());
});

// φ for the test's density; with params.shift also φ for ρ + shift.
DEC_RUNNER_TASK("ch06.poisson", [](TaskContext& t) {
    t.mesh.indexVertices();
    const VertexData<double> rho = poissonDensity(t.mesh, t.params, t.seed);
    VertexData<double> phi;
    t.mesh.solveScalarPoissonProblem(rho, phi);
    t.out.put("phi", phi.raw());
    if (t.params.contains("shift")) {
        VertexData<double> shifted = rho;
        for (double& x : shifted) x += t.params["shift"].get<double>();
        VertexData<double> phiShifted;
        t.mesh.solveScalarPoissonProblem(shifted, phiShifted);
        t.out.put("phiShifted", phiShifted.raw());
    }
});

DEC_RUNNER_TASK("ch06.flowOperator", [](TaskContext& t) {
    t.mesh.indexVertices();
    SparseMatrix<double> A;
    t.mesh.buildFlowOperator(A, number(t, "h", 0.01));
    t.out.put("A", inVertexOrder(t.mesh, A, "A"));
});

// params.steps single steps of size params.h, the positions after each ("f0", "f1", ...), and
// the same number of steps in one call on a copy ("fAll") with the factorizations it made.
DEC_RUNNER_TASK("ch06.flow", [](TaskContext& t) {
    const double h = number(t, "h", 0.01);
    const int steps = t.params.value("steps", 1);
    const Mesh start = t.mesh;
    t.out.put("f0", positions(t.mesh));
    for (int k = 1; k <= steps; ++k) {
        t.mesh.computeImplicitMeanCurvatureFlow(h, 1);
        t.out.put("f" + std::to_string(k), positions(t.mesh));
    }
    Mesh once = start;
    const long before = SparseFactor<double>::factorizationCount();
    once.computeImplicitMeanCurvatureFlow(h, steps);
    t.out.put("factorizations", std::vector<int>{static_cast<int>(SparseFactor<double>::factorizationCount() - before)});
    t.out.put("fAll", positions(once));
});

DEC_OPERATOR("L", [](TaskContext& t, const std::string& name) {
    t.mesh.indexVertices();
    SparseMatrix<double> L;
    t.mesh.buildLaplacian(L);
    t.out.put(name, inVertexOrder(t.mesh, L, "L"));
});

DEC_OPERATOR("M", [](TaskContext& t, const std::string& name) {
    const std::vector<double> a = dualAreas(t.mesh);
    t.out.put(name, diagonal<double>(Eigen::Map<const DenseVector<double>>(a.data(), static_cast<Eigen::Index>(a.size()))));
});
