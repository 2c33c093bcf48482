// The generic matrix check: a property of an expression over named operators, all from JSON.
//
//   "check": "matrix_expression",
//   "params": { "expression": "d1*d0", "property": "zero" }
//
// Expressions: operator names (L, M, d0, d1, star0, star1, star2, E_C), numbers, + - *,
// parentheses, postfix ' (conjugate transpose) and inv(X) for a diagonal X. Properties: zero,
// symmetric, hermitian, positive_semidefinite, negative_semidefinite, constant_kernel (X·1 = 0),
// pattern (nonzeros exactly where params.pattern says: diagonal, vertex_adjacency — the diagonal
// and the edges —, edge_vertex or face_edge incidence) and shape (params.shape such as "VxV").
// Operators are in mesh element order (vertex i is row i).

#include "MessageText.h"

#include <grader/Check.h>

#include <Eigen/SparseCholesky>
#include <Eigen/Eigenvalues>

#include <cctype>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

namespace dec::grader {
namespace {

using CMatrix = SparseMatrix<Complex>;

const std::set<std::string> kOperators = {"L", "M", "d0", "d1", "star0", "star1", "star2", "E_C"};

// Recursive-descent parser; `lookup` gives the value of a name (or records it when collecting).
class Expression {
public:
    Expression(std::string text, std::function<CMatrix(const std::string&)> lookup) : text_(std::move(text)), lookup_(std::move(lookup)) {}

    CMatrix parse()
    {
        CMatrix m = sum();
        skip();
        if (at_ != text_.size()) error("unexpected '" + text_.substr(at_, 1) + "'");
        return m;
    }

private:
    [[noreturn]] void error(const std::string& why) const
    {
        throw std::invalid_argument("expression \"" + text_ + "\" at position " + std::to_string(at_ + 1) + ": " + why);
    }
    void skip()
    {
        while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    }
    bool accept(char c)
    {
        skip();
        if (at_ < text_.size() && text_[at_] == c) {
            ++at_;
            return true;
        }
        return false;
    }
    static void sameShape(const CMatrix& a, const CMatrix& b, const char* op, const Expression& e)
    {
        if (a.rows() != b.rows() || a.cols() != b.cols())
            e.error(std::string("cannot ") + op + " a " + std::to_string(a.rows()) + "x" + std::to_string(a.cols()) + " and a " +
                    std::to_string(b.rows()) + "x" + std::to_string(b.cols()) + " matrix");
    }
    CMatrix sum()
    {
        CMatrix m = product();
        for (;;) {
            if (accept('+')) {
                CMatrix r = product();
                sameShape(m, r, "add", *this);
                m = m + r;
            } else if (accept('-')) {
                CMatrix r = product();
                sameShape(m, r, "subtract", *this);
                m = m - r;
            } else {
                return m;
            }
        }
    }
    CMatrix product()
    {
        CMatrix m = unary();
        while (accept('*')) {
            CMatrix r = unary();
            if (isScalar(m) && !isScalar(r)) m = r * m.coeff(0, 0);
            else if (isScalar(r)) m = m * r.coeff(0, 0);
            else {
                if (m.cols() != r.rows())
                    error("cannot multiply a " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()) + " by a " +
                          std::to_string(r.rows()) + "x" + std::to_string(r.cols()) + " matrix");
                m = (m * r).pruned();
            }
        }
        return m;
    }
    CMatrix unary()
    {
        if (accept('-')) return -unary();
        CMatrix m = primary();
        while (accept('\'')) m = CMatrix(m.adjoint());
        return m;
    }
    CMatrix primary()
    {
        skip();
        if (accept('(')) {
            CMatrix m = sum();
            if (!accept(')')) error("missing ')'");
            return m;
        }
        if (at_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[at_])) || text_[at_] == '.')) {
            std::size_t used = 0;
            const double x = std::stod(text_.substr(at_), &used);
            at_ += used;
            CMatrix s(1, 1);
            s.insert(0, 0) = x;
            return s;
        }
        std::string name;
        while (at_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_')) name += text_[at_++];
        if (name.empty()) error("expected an operator name, a number or '('");
        if (name == "inv") {
            if (!accept('(')) error("inv needs parentheses");
            CMatrix m = sum();
            if (!accept(')')) error("missing ')'");
            return inverseOfDiagonal(m);
        }
        if (!kOperators.count(name)) error("unknown operator '" + name + "'");
        return lookup_(name);
    }
    CMatrix inverseOfDiagonal(const CMatrix& m) const
    {
        if (m.rows() != m.cols()) error("inv needs a square diagonal matrix");
        CMatrix d(m.rows(), m.cols());
        for (int k = 0; k < m.outerSize(); ++k)
            for (CMatrix::InnerIterator it(m, k); it; ++it) {
                if (it.row() != it.col() && std::abs(it.value()) != 0.0) error("inv needs a diagonal matrix");
            }
        std::vector<Triplet<Complex>> t;
        for (Eigen::Index i = 0; i < m.rows(); ++i) {
            const Complex v = m.coeff(i, i);
            if (std::abs(v) == 0.0) error("inv of a diagonal with a zero at row " + std::to_string(i));
            t.emplace_back(i, i, 1.0 / v);
        }
        d.setFromTriplets(t.begin(), t.end());
        return d;
    }
    static bool isScalar(const CMatrix& m) { return m.rows() == 1 && m.cols() == 1; }

    std::string text_;
    std::function<CMatrix(const std::string&)> lookup_;
    std::size_t at_ = 0;
};

std::vector<std::string> operatorsIn(const std::string& text)
{
    std::set<std::string> names;
    Expression(text, [&](const std::string& name) {
        names.insert(name);
        CMatrix placeholder(1, 1);  // shape-free stand-in while collecting names
        placeholder.insert(0, 0) = 1.0;
        return placeholder;
    }).parse();
    return {names.begin(), names.end()};
}

CMatrix operatorValue(const RunnerData& data, const std::string& name)
{
    if (data.has(name)) {
        try {
            return data.sparse(name).cast<Complex>();
        } catch (const RunnerDataError&) {
            return data.sparseComplex(name);
        }
    }
    return data.sparseComplex(name);  // throws the explanatory error
}

double maxAbs(const CMatrix& m)
{
    double x = 0.0;
    for (int k = 0; k < m.outerSize(); ++k)
        for (CMatrix::InnerIterator it(m, k); it; ++it) x = std::max(x, std::abs(it.value()));
    return x;
}

// The entry of largest magnitude, described as "(i, j) = value".
std::string largestEntry(const CMatrix& m)
{
    double best = -1.0;
    std::ostringstream s;
    for (int k = 0; k < m.outerSize(); ++k)
        for (CMatrix::InnerIterator it(m, k); it; ++it)
            if (std::abs(it.value()) > best) {
                best = std::abs(it.value());
                s.str("");
                s << "(" << it.row() << ", " << it.col() << ") = ";
                if (it.value().imag() == 0.0) s << it.value().real();
                else s << it.value();
            }
    return s.str();
}

// Positive semidefinite up to tol·‖A‖: dense eigenvalues for small A, else the inertia of an
// LDLᵀ factorization of A + tol·‖A‖·I.
CheckOutcome semidefinite(const CMatrix& A, const std::string& text, double tol, bool positive)
{
    if (A.rows() != A.cols()) return CheckOutcome::fail(text + " is not square");
    const CMatrix B = positive ? A : CMatrix(-A);
    const double scale = std::max(maxAbs(B), 1e-300);
    const double sign = positive ? 1.0 : -1.0;
    if (B.rows() <= 1200) {
        const Eigen::MatrixXcd dense(B);
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(0.5 * (dense + dense.adjoint()), Eigen::EigenvaluesOnly);
        const double lowest = eig.eigenvalues().minCoeff();
        if (lowest < -tol * scale)
            return CheckOutcome::fail(text + " has eigenvalue " + fmt(sign * lowest) + ", so it is not " +
                                      (positive ? "positive" : "negative") + " semidefinite (tolerance " + fmt(tol * scale) + ")");
        return CheckOutcome::pass("extreme eigenvalue " + fmt(sign * lowest));
    }
    CMatrix shifted = B;
    for (Eigen::Index i = 0; i < B.rows(); ++i) shifted.coeffRef(i, i) += tol * scale;
    Eigen::SimplicialLDLT<CMatrix> ldlt(shifted);
    if (ldlt.info() != Eigen::Success) return CheckOutcome::fail(text + " could not be factored to test its definiteness");
    const auto d = ldlt.vectorD();
    for (Eigen::Index i = 0; i < d.size(); ++i)
        if (d[i].real() < 0.0)
            return CheckOutcome::fail(text + " has a negative pivot in its LDLT factorization: it is not " +
                                      (positive ? "positive" : "negative") + " semidefinite");
    return CheckOutcome::pass();
}

long elementCount(const Mesh& m, char c)
{
    switch (c) {
    case 'V': return m.nVertices();
    case 'E': return m.nEdges();
    case 'F': return m.nFaces();
    case '1': return 1;
    default: return -1;
    }
}

// Where the nonzeros of `pattern` must be, as a set of (row, col).
std::set<std::pair<long, long>> expectedPattern(const Mesh& mesh, const std::string& pattern)
{
    std::set<std::pair<long, long>> p;
    if (pattern == "diagonal" || pattern == "vertex_adjacency") {
        const long n = pattern == "diagonal" ? -1 : mesh.nVertices();
        if (n >= 0) {
            for (Vertex v : mesh.vertices()) p.insert({v.index(), v.index()});
            for (Edge e : mesh.edges()) {
                const long a = e.halfedge().vertex().index(), b = e.halfedge().tipVertex().index();
                p.insert({a, b});
                p.insert({b, a});
            }
        }
    } else if (pattern == "edge_vertex") {
        for (Edge e : mesh.edges()) {
            p.insert({e.index(), e.halfedge().vertex().index()});
            p.insert({e.index(), e.halfedge().tipVertex().index()});
        }
    } else if (pattern == "face_edge") {
        for (Face f : mesh.faces())
            for (HalfEdge h : f.halfedges()) p.insert({f.index(), h.edge().index()});
    } else {
        throw std::invalid_argument("unknown pattern '" + pattern + "' (diagonal, vertex_adjacency, edge_vertex, face_edge)");
    }
    return p;
}

CheckOutcome evaluate(const CheckInput& in, const MeshRun& run)
{
    const std::string text = in.params.at("expression").get<std::string>();
    const std::string property = in.params.at("property").get<std::string>();
    const CMatrix A = Expression(text, [&](const std::string& name) { return operatorValue(run.data, name); }).parse();
    const double tol = in.tolerance;

    if (in.params.contains("shape")) {
        const std::string shape = in.params["shape"].get<std::string>();
        const long rows = shape.size() == 3 ? elementCount(*run.mesh, shape[0]) : -1;
        const long cols = shape.size() == 3 ? elementCount(*run.mesh, shape[2]) : -1;
        if (A.rows() != rows || A.cols() != cols)
            return CheckOutcome::fail(text + " is " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()) + "; it must be " + shape +
                                      " = " + std::to_string(rows) + "x" + std::to_string(cols));
    }
    if (property == "zero") {
        const double m = maxAbs(A);
        if (m > tol) return CheckOutcome::fail(text + " must be zero, but its largest entry is " + largestEntry(A) + " (tolerance " + fmt(tol) + ")");
        return CheckOutcome::pass("largest |entry| " + fmt(m));
    }
    if (property == "symmetric" || property == "hermitian") {
        if (A.rows() != A.cols()) return CheckOutcome::fail(text + " is not square");
        const CMatrix D = property == "hermitian" ? CMatrix(A - CMatrix(A.adjoint())) : CMatrix(A - CMatrix(A.transpose()));
        const double m = maxAbs(D), scale = std::max(1.0, maxAbs(A));
        if (m > tol * scale)
            return CheckOutcome::fail(text + " is not " + property + ": its entry minus the mirrored entry reaches " + largestEntry(D));
        return CheckOutcome::pass();
    }
    if (property == "positive_semidefinite" || property == "negative_semidefinite")
        return semidefinite(A, text, tol, property == "positive_semidefinite");
    if (property == "constant_kernel") {
        const Eigen::VectorXcd r = A * Eigen::VectorXcd::Ones(A.cols());
        Eigen::Index i = 0;
        const double m = r.cwiseAbs().maxCoeff(&i);
        if (m > tol * std::max(1.0, maxAbs(A)))
            return CheckOutcome::fail("row " + std::to_string(i) + " of " + text + " sums to " + fmt(std::abs(r[i])) +
                                      "; every row must sum to 0 (constants are in the kernel)");
        return CheckOutcome::pass();
    }
    if (property == "pattern") {
        const std::set<std::pair<long, long>> want = expectedPattern(*run.mesh, in.params.at("pattern").get<std::string>());
        const bool diagonalOnly = in.params["pattern"] == "diagonal";
        for (int k = 0; k < A.outerSize(); ++k)
            for (CMatrix::InnerIterator it(A, k); it; ++it) {
                if (std::abs(it.value()) <= tol) continue;
                const bool allowed = diagonalOnly ? it.row() == it.col() : want.count({it.row(), it.col()}) > 0;
                if (!allowed)
                    return CheckOutcome::fail(text + " has a nonzero at (" + std::to_string(it.row()) + ", " + std::to_string(it.col()) +
                                              ") where the mesh has no " + (diagonalOnly ? "diagonal" : "incidence/adjacency") + " entry");
            }
        if (!diagonalOnly)
            for (const auto& [i, j] : want)
                if (std::abs(A.coeff(i, j)) <= tol && in.params.value("require_all", true))
                    return CheckOutcome::fail(text + " is zero at (" + std::to_string(i) + ", " + std::to_string(j) +
                                              ") where the mesh has an incidence/adjacency entry");
        return CheckOutcome::pass();
    }
    throw std::invalid_argument("unknown property '" + property + "'");
}

const std::set<std::string> kProperties = {"zero", "symmetric", "hermitian", "positive_semidefinite", "negative_semidefinite",
                                           "constant_kernel", "pattern"};

}  // namespace

DEC_CHECK({
    "matrix_expression",
    "operators",
    "a property of an expression over named operators (L, M, d0, d1, star0, star1, star2, E_C)",
    {{"expression", ParamType::String, true, "e.g. \"d1*d0\" or \"L - d0'*star1*d0\""},
     {"property", ParamType::String, true,
      "zero | symmetric | hermitian | positive_semidefinite | negative_semidefinite | constant_kernel | pattern"},
     {"pattern", ParamType::String, false, "for property pattern: diagonal | vertex_adjacency | edge_vertex | face_edge"},
     {"require_all", ParamType::Boolean, false, "for pattern: every expected entry must be nonzero (default true)"},
     {"shape", ParamType::String, false, "required shape, e.g. \"VxV\", \"ExV\", \"FxE\""}},
    MeshRequirement::Any,
    [](const nlohmann::json& params) {
        const std::string property = params.at("property").get<std::string>();
        if (!kProperties.count(property)) throw std::invalid_argument("unknown property '" + property + "'");
        if (property == "pattern" && !params.contains("pattern")) throw std::invalid_argument("property pattern needs params.pattern");
        return nlohmann::json{{"operators", operatorsIn(params.at("expression").get<std::string>())}};
    },
    evaluate,
    nullptr,
});

}  // namespace dec::grader
