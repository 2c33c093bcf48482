#include <dec/Mesh.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace dec {
namespace {

// The connected component of every row (vertexIndex order), numbered 0, 1, ... by a
// depth-first search over edges.
Eigen::VectorXi componentOfRow(const Mesh& mesh, int& components)
{
    Eigen::VectorXi component = Eigen::VectorXi::Constant(mesh.nVertices(), -1);
    std::vector<Vertex> stack;
    components = 0;
    for (Vertex seed : mesh.vertices()) {
        if (component[mesh.vertexIndex[seed]] >= 0) continue;
        component[mesh.vertexIndex[seed]] = components;
        stack.assign(1, seed);
        while (!stack.empty()) {
            const Vertex v = stack.back();
            stack.pop_back();
            for (Vertex w : v.adjacentVertices()) {
                if (component[mesh.vertexIndex[w]] >= 0) continue;
                component[mesh.vertexIndex[w]] = components;
                stack.push_back(w);
            }
        }
        ++components;
    }
    return component;
}

// The area-weighted mean of u over each component.
Eigen::VectorXd componentMeans(const DenseVector<double>& u, const DenseVector<double>& area,
                               const Eigen::VectorXi& component, int components)
{
    Eigen::VectorXd weighted = Eigen::VectorXd::Zero(components), total = Eigen::VectorXd::Zero(components);
    for (Eigen::Index i = 0; i < u.size(); ++i) {
        weighted[component[i]] += area[i] * u[i];
        total[component[i]] += area[i];
    }
    return weighted.cwiseQuotient(total);
}

}  // namespace

// Δφ = ρ with Δ ≈ −M⁻¹L becomes L φ = −M (ρ − ρ̄).
//
// L is singular: the constants (one per connected component) are its kernel, so L φ = b has a
// solution only when b sums to 0 over each component, which removing ρ̄ guarantees, and then a
// whole line of them. We pick one by grounding one vertex p per component: adding s > 0 to
// L_pp makes the matrix positive definite, and because b sums to 0 its solution has φ_p = 0
// and solves L φ = b exactly. (Adding εM to L instead would perturb every equation.) Shifting
// afterwards to area-weighted mean 0 gives the documented solution.
void Mesh::solveScalarPoissonProblem(const VertexData<double>& rho, VertexData<double>& phi) const
{
    const int n = nVertices();
    if (static_cast<int>(rho.size()) != n)
        throw std::invalid_argument("Mesh::solveScalarPoissonProblem: rho has " + std::to_string(rho.size()) +
                                    " values for " + std::to_string(n) + " vertices");
    SparseMatrix<double> L;
    buildLaplacian(L);  // also checks that vertexIndex is set

    DenseVector<double> area(n), density(n);
    for (Vertex v : vertices()) {
        area[vertexIndex[v]] = v.dualArea();
        density[vertexIndex[v]] = rho[v];
    }
    int components = 0;
    const Eigen::VectorXi component = componentOfRow(*this, components);

    const Eigen::VectorXd rhoMean = componentMeans(density, area, component, components);
    DenseVector<double> b(n);
    for (int i = 0; i < n; ++i) b[i] = -area[i] * (density[i] - rhoMean[component[i]]);

    // Ground the first row of each component with a spring as stiff as its own diagonal entry,
    // which keeps the matrix as well conditioned as L.
    std::vector<bool> grounded(static_cast<std::size_t>(components), false);
    for (int i = 0; i < n; ++i) {
        if (grounded[static_cast<std::size_t>(component[i])]) continue;
        grounded[static_cast<std::size_t>(component[i])] = true;
        const double diagonal = L.coeff(i, i);
        L.coeffRef(i, i) += diagonal > 0.0 ? diagonal : 1.0;
    }

    SparseFactor<double> factor;
    factor.build(L, SparseFactor<double>::Kind::Cholesky);
    DenseVector<double> x = factor.solve(b);

    const Eigen::VectorXd phiMean = componentMeans(x, area, component, components);
    for (int i = 0; i < n; ++i) x[i] -= phiMean[component[i]];
    phi = VertexData<double>(static_cast<std::size_t>(n));
    for (Vertex v : vertices()) phi[v] = x[vertexIndex[v]];
}

}  // namespace dec
