// Chapter 8 runner tasks: they call the exercise code (DEC operators, Hodge decomposition,
// tree-cotree, harmonic bases, Gauss curvature, period matrix, trivial connections) and hand back
// what it computed. The checks in grader/checks/ch08.cpp judge it.

#include "ch08_inputs.h"

#include <grader/Task.h>

#include <dec/Connection.h>
#include <dec/DiscreteExteriorCalculus.h>
#include <dec/HarmonicBases.h>
#include <dec/HodgeDecomposition.h>
#include <dec/TreeCotree.h>

#include <stdexcept>
#include <string>

namespace {

using namespace dec;
using grader::TaskContext;
using Kind = SparseFactor<double>::Kind;

template <class T>
SparseMatrix<T> buildOperator(const Mesh& mesh, const std::string& name)
{
    SparseMatrix<T> A;
    if (name == "d0")
        ExteriorDerivative0Form<T>::build(mesh, A);
    else if (name == "d1")
        ExteriorDerivative1Form<T>::build(mesh, A);
    else if (name == "star0")
        HodgeStar0Form<T>::build(mesh, A);
    else if (name == "star1")
        HodgeStar1Form<T>::build(mesh, A);
    else if (name == "star2")
        HodgeStar2Form<T>::build(mesh, A);
    else
        throw std::invalid_argument("unknown DEC operator '" + name + "' (d0, d1, star0, star1, star2)");
    return A;
}

void putLoops(TaskContext& t, const std::vector<DualLoop>& loops)
{
    std::vector<int> lengths, halfedges;
    for (const DualLoop& loop : loops) {
        lengths.push_back(static_cast<int>(loop.size()));
        for (HalfEdge h : loop) halfedges.push_back(h.index());
    }
    t.out.put("generator_lengths", lengths);
    t.out.put("generator_halfedges", halfedges);
}

void putForms(TaskContext& t, const std::string& name, const std::vector<DenseVector<double>>& forms)
{
    DenseMatrix<double> M(t.mesh.nEdges(), static_cast<Eigen::Index>(forms.size()));
    for (std::size_t j = 0; j < forms.size(); ++j) {
        if (forms[j].size() != t.mesh.nEdges())
            throw std::runtime_error(name + " " + std::to_string(j) + " has " + std::to_string(forms[j].size()) +
                                     " values for " + std::to_string(t.mesh.nEdges()) + " edges");
        M.col(static_cast<Eigen::Index>(j)) = forms[j];
    }
    t.out.put(name, M);
}

std::vector<int> parents(const std::vector<HalfEdge>& p)
{
    std::vector<int> out;
    out.reserve(p.size());
    for (HalfEdge h : p) out.push_back(h.isValid() ? h.index() : -1);
    return out;
}

}  // namespace

// The named operators of the generic matrix-expression check, real-valued.
DEC_OPERATOR("d0",
             [](TaskContext& t, const std::string& name) { t.out.put(name, buildOperator<double>(t.mesh, "d0")); });
DEC_OPERATOR("d1",
             [](TaskContext& t, const std::string& name) { t.out.put(name, buildOperator<double>(t.mesh, "d1")); });
DEC_OPERATOR("star0",
             [](TaskContext& t, const std::string& name) { t.out.put(name, buildOperator<double>(t.mesh, "star0")); });
DEC_OPERATOR("star1",
             [](TaskContext& t, const std::string& name) { t.out.put(name, buildOperator<double>(t.mesh, "star1")); });
DEC_OPERATOR("star2",
             [](TaskContext& t, const std::string& name) { t.out.put(name, buildOperator<double>(t.mesh, "star2")); });

// One operator, params {"operator": "d0" ..., "complex": bool}, as "A".
DEC_RUNNER_TASK("ch08.operator", [](TaskContext& t) {
    const std::string name = t.params.value("operator", std::string());
    if (t.params.value("complex", false))
        t.out.put("A", buildOperator<Complex>(t.mesh, name));
    else
        t.out.put("A", buildOperator<double>(t.mesh, name));
});

// Hodge decomposition of the seed's random 1-form: alpha, beta, gamma and the factorizations each
// potential made ([Cholesky, LU] for the 0-form potential, then for the 2-form potential).
DEC_RUNNER_TASK("ch08.hodge", [](TaskContext& t) {
    const HodgeDecomposition hodge(t.mesh);
    const DenseVector<double> omega = grader::ch08::randomOneForm(t.mesh, t.seed);
    const long c0 = SparseFactor<double>::factorizationCount(Kind::Cholesky),
               l0 = SparseFactor<double>::factorizationCount(Kind::LU);
    const DenseVector<double> alpha = hodge.computeZeroFormPotential(omega);
    const long c1 = SparseFactor<double>::factorizationCount(Kind::Cholesky),
               l1 = SparseFactor<double>::factorizationCount(Kind::LU);
    const DenseVector<double> beta = hodge.computeTwoFormPotential(omega);
    const long c2 = SparseFactor<double>::factorizationCount(Kind::Cholesky),
               l2 = SparseFactor<double>::factorizationCount(Kind::LU);
    const DenseVector<double> gamma = hodge.extractHarmonicPart(omega, alpha, beta);
    t.out.put("alpha", DenseMatrix<double>(alpha));
    t.out.put("beta", DenseMatrix<double>(beta));
    t.out.put("gamma", DenseMatrix<double>(gamma));
    t.out.put("factorizations", std::vector<int>{int(c1 - c0), int(l1 - l0), int(c2 - c1), int(l2 - l1)});
});

// Tree-cotree, params {"steps": 1 (primal tree), 2 (and the cotree) or 3 (and the generators)}.
DEC_RUNNER_TASK("ch08.treecotree", [](TaskContext& t) {
    const int steps = t.params.value("steps", 3);
    TreeCotree tc(t.mesh);
    tc.buildPrimalSpanningTree();
    t.out.put("primal_parent", parents(tc.primalParent.raw()));
    if (steps < 2) return;
    tc.buildDualSpanningCoTree();
    t.out.put("dual_parent", parents(tc.dualParent.raw()));
    if (steps < 3) return;
    tc.buildCycles();
    putLoops(t, tc.generators);
});

// The closed 1-form of each generator (Coding 18), next to the generators it came from.
DEC_RUNNER_TASK("ch08.closedforms", [](TaskContext& t) {
    TreeCotree tc(t.mesh);
    tc.build();
    const HarmonicBases hb(t.mesh);
    std::vector<DenseVector<double>> forms;
    for (const DualLoop& loop : tc.generators) forms.push_back(hb.buildClosedPrimalOneForm(loop));
    putLoops(t, tc.generators);
    putForms(t, "forms", forms);
});

// Harmonic bases (Coding 19) and how many factorizations building them took.
DEC_RUNNER_TASK("ch08.harmonic", [](TaskContext& t) {
    TreeCotree tc(t.mesh);
    tc.build();
    HarmonicBases hb(t.mesh);
    std::vector<DenseVector<double>> bases;
    const long before = SparseFactor<double>::factorizationCount();
    hb.build(tc.generators, bases);
    t.out.put("factorizations",
              std::vector<int>{int(SparseFactor<double>::factorizationCount() - before), hb.laplacian.empty() ? 0 : 1});
    putLoops(t, tc.generators);
    putForms(t, "bases", bases);
});

// Vertex::totalGaussCurvature for every vertex.
DEC_RUNNER_TASK("ch08.gauss", [](TaskContext& t) {
    std::vector<double> K;
    for (Vertex v : t.mesh.vertices()) K.push_back(v.totalGaussCurvature());
    t.out.put("K", K);
});

// The period matrix (Coding 21) with the generators and harmonic dual forms it was built from.
DEC_RUNNER_TASK("ch08.period", [](TaskContext& t) {
    const Connection c(t.mesh);
    t.out.put("period", c.periodMatrix);
    putLoops(t, c.generators());
    putForms(t, "dual_bases", c.dualBases);
});

// A trivial connection (Coding 22) for the seed's random singularities, with each generator's
// target its Levi-Civita holonomy plus a random whole turn. Also the factorizations compute() made.
DEC_RUNNER_TASK("ch08.connection", [](TaskContext& t) {
    Connection c(t.mesh);
    const std::vector<int> turns = grader::ch08::randomGeneratorTurns(c.generators().size(), t.seed);
    for (std::size_t i = 0; i < turns.size(); ++i)
        c.generatorTargets[i] = levicivitaHolonomy(c.generators()[i]) + 2.0 * PI * turns[i];
    const VertexData<int> k = grader::ch08::randomSingularities(t.mesh, t.seed);
    DenseVector<double> angles;
    const long before = SparseFactor<double>::factorizationCount();
    c.compute(k, angles);
    t.out.put("factorizations", std::vector<int>{int(SparseFactor<double>::factorizationCount() - before)});
    if (angles.size() != t.mesh.nEdges())
        throw std::runtime_error("Connection::compute returned " + std::to_string(angles.size()) + " angles for " +
                                 std::to_string(t.mesh.nEdges()) + " edges");
    t.out.put("angles", DenseMatrix<double>(angles));
    putLoops(t, c.generators());
});
